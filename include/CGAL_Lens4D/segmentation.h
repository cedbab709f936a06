// Copyright (c) 2026 CGAL_Lens4D developers.
// SPDX-License-Identifier: LGPL-3.0-or-later
//
// Segmented objects (DESIGN.md 2): the closed boundary surface of an object of a labelled
// volume, its curve skeleton (medial axis), conforming tetrahedral meshes of labelled volumes
// whose cells carry their label, the lens pipeline on such meshes, and the measured zoom of a
// region. The meshing is done by CGAL Mesh_3 and the skeleton by CGAL's mean curvature flow;
// those headers stay inside the library (src/segmentation/): this header includes neither.
//
// Coordinates are world millimetres (`Volume_3::voxel_to_world`, oblique grids included).
// Mesh_3 works on an image whose axes are the voxel axes scaled by the spacing, and every point
// it makes is mapped through the volume's direction and origin, so meshing criteria are in mm.

#ifndef CGAL_LENS4D_SEGMENTATION_H
#define CGAL_LENS4D_SEGMENTATION_H

#include <CGAL_Lens4D/internal/segmentation_options.h>
#include <CGAL_Lens4D/Triangle_surface_3.h>
#include <CGAL_Lens4D/region_magnification.h>
#include <CGAL_Lens4D/volume_lens.h>

#include <array>
#include <functional>
#include <vector>

/// \file
/// \ingroup PkgLens4DSegmentation
/// \brief Segmented objects (DESIGN.md 2): the closed boundary surface of an object of a labelled
/// volume, its curve skeleton (medial axis), conforming tetrahedral meshes of labelled volumes
/// whose cells carry their label, the lens pipeline on such meshes, and the measured zoom of a
/// region.

namespace CGAL {
namespace Lens4D {
/// \addtogroup PkgLens4DSegmentation
/// @{

/// What `extract_object_boundary()` did.
struct Boundary_statistics {
  std::size_t object_voxels = 0;       ///< voxels carrying one of the label ids
  std::size_t vertices = 0, faces = 0; ///< of the surface returned (largest component)
  std::size_t components = 0;          ///< connected components Mesh_3 produced
  std::size_t dropped_vertices = 0, dropped_faces = 0; ///< of the other, dropped components
  double seconds = 0;                                  ///< Mesh_3 and the conversion
};

/// A curve skeleton: polylines of world points (mm). Two polylines share a point where they
/// meet at a junction; a polyline has at least 2 points.
struct Skeleton_3 {
  std::vector<std::vector<Point_3>> polylines;
  /// The number of distinct points.
  std::size_t number_of_vertices() const;
  /// The number of segments.
  std::size_t number_of_segments() const;
};

struct Skeleton_statistics;
namespace internal {
Skeleton_3 compute_skeleton(const Triangle_surface_3& surface, bool extend_ends,
                            Skeleton_statistics* stats, bool centre);
}

/// What `compute_skeleton()` did.
struct Skeleton_statistics {
  std::size_t vertices = 0;      ///< skeleton vertices (of the mean curvature flow skeleton)
  std::size_t edges = 0;         ///< skeleton edges
  std::size_t polylines = 0;     ///< after `split_graph_into_polylines`
  std::size_t extended_ends = 0; ///< leaf ends extended to the boundary (`extend_skeleton`)
  std::size_t pruned_spurs = 0;  ///< spurs removed before the centring (`centre`)
  double centring_shift = 0;     ///< mm, largest move of a point by the centring (`centre`)
  double seconds = 0;
};

/// Throws `Error` (INVALID_PARAMETER) unless `labels` and `other` have the same dims and the
/// same voxel_to_world (relative tolerance 1e-6); `what` names the volumes in the message.
void require_same_grid(const Volume_3& labels, const Volume_3& other, const std::string& what);

namespace internal {
Triangle_surface_3 extract_object_boundary(const Volume_3& labels, const std::vector<int>& ids,
                                           const Segmentation_options& o,
                                           Boundary_statistics* stats);
}

/// The closed boundary surface (world mm) of the object made of the voxels of `labels` whose
/// value is one of `label_ids`: CGAL Mesh_3 on the binary image of the object (trilinear
/// indicator, iso-value 1/2, manifold criteria), then `facets_in_complex_3_to_triangle_mesh`;
/// only the largest connected component is kept (`stats` says what was dropped).
///
/// s below is the geometric mean of the voxel spacing; the boundary defaults apply.
///
/// \cgalNamedParamsBegin
///   \np_seg_mesh_facet_angle
///   \np_seg_mesh_facet_size
///   \np_seg_mesh_facet_distance
///   \np_random_seed
/// \cgalNamedParamsEnd
/// \cgalThrows{INVALID_PARAMETER} for an empty id list or an id absent from <code>labels</code>
/// \cgalThrows{INVALID_LENS} for an object too thin to mesh (no voxel whose 6 neighbours are
/// in the object, or no surface found)
/// \exception Error the errors of <code>check_volume()</code>
template <typename NP = parameters::Default_named_parameters>
Triangle_surface_3 extract_object_boundary(const Volume_3& labels,
                                           const std::vector<int>& label_ids,
                                           const NP& np = parameters::default_values(),
                                           Boundary_statistics* stats = nullptr) {
  return internal::extract_object_boundary(labels, label_ids,
                                           internal::read_segmentation_options(np), stats);
}

/// The mean curvature flow skeleton (CGAL::Mean_curvature_flow_skeletonization, default
/// parameters) of a closed manifold surface, split into polylines
/// (CGAL::split_graph_into_polylines). The result is a function of the surface only (the same
/// polylines, to the bit, from one call or process to the next).
///
/// With `centre` (the default; named parameter `centre_skeleton` of the skeleton lens), the
/// flow's polylines are then moved onto the medial ridge, since the flow cuts the corner of
/// bends (quarter torus, R = 4 r: by 0.46 r): spurs (leaf branches shorter than the local
/// radius at their junction) are removed and the polylines that then meet two by two joined;
/// each point that is not a junction moves, in the plane normal to the local tangent, towards
/// the area centroid of the object's cross-section there, by at most its distance to the
/// surface per round and in all the radius of the flow's point, and only if that does not bring
/// it nearer the surface; three rounds, each with one light smoothing (1/4, 1/2, 1/4) of the
/// interior points. Junctions stay, so the polylines stay connected.
///
/// With `extend_ends` (the default of the skeleton lens), each leaf end is then extended up to
/// the surface, so that the skeleton reaches the object's tips (the flow leaves them about one
/// local radius short): with `centre`, in steps of a quarter of the local radius, each step
/// re-centred in its cross-section (the extension follows a bend to the cap); without, along
/// the end tangent in a straight line.
///
/// `centre` and `extend_ends` are the named parameters `centre_skeleton` and `extend_skeleton`.
///
/// \cgalNamedParamsBegin
///   \np_extend_skeleton
///   \np_centre_skeleton
///   \np_skeleton_statistics
/// \cgalNamedParamsEnd
/// \cgalThrows{INVALID_PARAMETER} when <code>check_closed_manifold_surface()</code> fails
/// \cgalThrows{INVALID_LENS} when the flow yields no skeleton edge (object too thin or small)
template <typename NP = parameters::Default_named_parameters>
Skeleton_3 compute_skeleton(const Triangle_surface_3& surface,
                            const NP& np = parameters::default_values()) {
  using parameters::choose_parameter;
  using parameters::get_parameter;
  return internal::compute_skeleton(
      surface, choose_parameter(get_parameter(np, internal_np::extend_skeleton), true),
      choose_parameter(get_parameter(np, internal_np::skeleton_statistics),
                       (Skeleton_statistics*)nullptr),
      choose_parameter(get_parameter(np, internal_np::centre_skeleton), true));
}

/// The Mesh_3 criteria a labelled mesh was made with (defaults resolved), mm and degrees.
struct Labeled_mesh_criteria {
  double facet_angle = 0, facet_size = 0, facet_distance = 0;
  double cell_size = 0, cell_radius_edge_ratio = 0;
};

/// Mesh_3's own figures of a labelled mesh.
struct Labeled_mesh_statistics {
  std::size_t vertices = 0;                 ///< vertices used by cells of the complex
  std::size_t cells = 0;                    ///< cells of the complex
  std::size_t facets = 0;                   ///< surface facets of the complex (label boundaries)
  std::vector<int> labels;                  ///< the labels of the subdomains, ascending
  std::vector<std::size_t> cells_per_label; ///< cells of each of `labels` (same order)
  Labeled_mesh_criteria criteria;           ///< the criteria used
  std::size_t flipped_cells = 0;            ///< cells re-oriented (a left-handed voxel_to_world)
  std::size_t outside_voxels = 0;           ///< voxel centres of the grid in no cell (see below)
  double seconds = 0;                       ///< make_mesh_3
  double conversion_seconds = 0;            ///< to `Tetrahedral_mesh_3`
};

/// A Mesh_3 mesh of a labelled volume and its statistics.
struct Labeled_tetrahedral_mesh {
  Tetrahedral_mesh_3 mesh;
  Labeled_mesh_statistics statistics;
};

namespace internal {
Labeled_tetrahedral_mesh make_labeled_tetrahedral_mesh(const Volume_3& labels,
                                                       const Segmentation_options& o);
}

/// A conforming tetrahedral mesh of a labelled volume by CGAL Mesh_3 (labelled image domain,
/// labellized trilinear interpolation as in `create_labeled_image_mesh_domain`), cells
/// positively oriented, `mesh.labels[c]` the label of cell c (its subdomain), so that the
/// boundaries between labels are mesh faces; texture = points (world mm), outer-boundary flags
/// computed. The result can be given to `magnify()` and `magnify_volume(volume, mesh, lenses)`.
///
/// With `mesh_background(true)` (the default) label 0 is a subdomain too: the mesh covers the
/// box of the voxel centres, whose outer boundary is then fixed by the lens, as with the grid
/// mesh. Mesh_3 does not protect the box's edges, so a thin layer of voxel centres along the
/// box edges and corners lies in no cell (`statistics.outside_voxels`; the volume pipeline keeps
/// their input values). With `mesh_background(false)` only the labelled objects are meshed and
/// their outer surface is fixed.
///
/// After the refinement, sliver perturbation and exudation run without time limit (Mesh_3's
/// default limit is wall-clock time, which made the mesh vary from run to run), the exudation
/// to a minimal dihedral angle of 25 degrees: the same volume and parameters give the same mesh.
///
/// s below is the geometric mean of the voxel spacing; the tetrahedral-mesh defaults apply.
///
/// \cgalNamedParamsBegin
///   \np_seg_mesh_facet_angle
///   \np_seg_mesh_facet_size
///   \np_seg_mesh_facet_distance
///   \np_seg_mesh_cell_size
///   \np_seg_mesh_cell_radius_edge_ratio
///   \np_mesh_background
///   \np_mesh_label_ids
///   \np_random_seed
///   \np_progress_stream
/// \cgalNamedParamsEnd
/// \cgalThrows{INVALID_PARAMETER} for bad criteria, a non-integer label, no label to mesh
/// (with <code>mesh_background(false)</code>) or a listed label absent from the volume
/// \cgalThrows{INVALID_MESH} when Mesh_3 makes no cell
/// \exception Error the errors of <code>check_volume()</code>
template <typename NP = parameters::Default_named_parameters>
Labeled_tetrahedral_mesh
make_labeled_tetrahedral_mesh(const Volume_3& labels, const NP& np = parameters::default_values()) {
  return internal::make_labeled_tetrahedral_mesh(labels, internal::read_segmentation_options(np));
}


/// \var Boundary_statistics::vertices
/// Vertices of the surface returned (largest component).
/// \var Boundary_statistics::faces
/// Faces of the surface returned.
/// \var Boundary_statistics::dropped_vertices
/// Vertices of the other, dropped components.
/// \var Boundary_statistics::dropped_faces
/// Faces of the dropped components.
/// \var Skeleton_3::polylines
/// The polylines, world mm.
/// \var Skeleton_statistics::seconds
/// Time of the skeletonization.
/// \var Labeled_mesh_criteria::facet_angle
/// Degrees.
/// \var Labeled_mesh_criteria::facet_size
/// Mm.
/// \var Labeled_mesh_criteria::facet_distance
/// Mm.
/// \var Labeled_mesh_criteria::cell_size
/// Mm (circumradius bound).
/// \var Labeled_mesh_criteria::cell_radius_edge_ratio
/// Radius-edge ratio bound.
/// \var Labeled_tetrahedral_mesh::mesh
/// The mesh (world mm), a label per cell.
/// \var Labeled_tetrahedral_mesh::statistics
/// Mesh_3's figures.
/// @}
} // namespace Lens4D
} // namespace CGAL

#endif
