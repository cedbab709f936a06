// Copyright (c) 2026 CGAL_Lens4D developers.
// SPDX-License-Identifier: LGPL-3.0-or-later
//
// Solid models (DESIGN.md 2, issue 11): a closed triangle surface (OFF, OBJ, PLY, STL) is
// checked with CGAL Polygon_mesh_processing, oriented outward and filled with tetrahedra by
// TetGen 1.5 or by CGAL Mesh_3 on a polyhedral domain. The result is the package's
// `Tetrahedral_mesh_3` (texture = rest position, outer-surface vertices flagged), ready for
// `magnify()`, which keeps the outer surface fixed.
//
// TetGen is AGPL-3+: it is compiled in only with the CMake option CGAL_LENS4D_WITH_TETGEN (ON
// by default) and stays inside src/solid/tetgen.cpp; without it, TETGEN throws
// UNSUPPORTED_FORMAT. No header of TetGen or Mesh_3 is included here.

#ifndef CGAL_LENS4D_SOLID_MESH_H
#define CGAL_LENS4D_SOLID_MESH_H

#include <CGAL_Lens4D/Lens_3.h>
#include <CGAL_Lens4D/Triangle_surface_3.h>
#include <CGAL_Lens4D/named_parameters.h>

#include <iosfwd>
#include <string>

/// \file
/// \ingroup PkgLens4DSolids
/// \brief Solid models (DESIGN.md 2, issue 11): a closed triangle surface (OFF, OBJ, PLY, STL) is
/// checked with CGAL Polygon_mesh_processing, oriented outward and filled with tetrahedra by TetGen
/// 1.5 or by CGAL Mesh_3 on a polyhedral domain.

namespace CGAL {
namespace Lens4D {
/// \addtogroup PkgLens4DSolids
/// @{

/// The two meshers of `make_solid_tetrahedral_mesh()`.
enum class Solid_mesher {
  TETGEN, ///< TetGen 1.5 (constrained Delaunay, quality refinement; can keep the surface as is)
  MESH_3  ///< CGAL Mesh_3 on a polyhedral domain (re-samples the surface)
};
/// "tetgen", "mesh3".
const char* mesher_name(Solid_mesher m);
/// Inverse of `mesher_name()` ("mesh_3" accepted too); throws INVALID_PARAMETER otherwise.
Solid_mesher mesher_from_name(const std::string& name);

/// What `prepare_closed_surface()` found and did.
struct Closed_surface_report {
  std::size_t vertices = 0, triangles = 0;
  std::size_t merged_points = 0;         ///< duplicate points merged on reading (STL)
  std::size_t triangulated_polygons = 0; ///< polygons of more than 3 corners split into a fan
  bool reoriented = false;               ///< the surface was inward oriented and was reversed
  double volume = 0;                     ///< enclosed volume (PMP::volume, after orientation)
};

/// Checks `s` and orients it outward, in place. In this order, each failure its own error:
/// indices/points (INVALID_MESH, NON_FINITE_INPUT), an edge of three or more triangles or a
/// pinched vertex (SURFACE_NOT_MANIFOLD), a border edge (SURFACE_NOT_CLOSED, with
/// CGAL::is_closed), two triangles running through an edge in the same direction
/// (SURFACE_NOT_ORIENTED), |volume| below 1e-9 of the bounding box volume
/// (SURFACE_ZERO_VOLUME), intersecting triangles (SURFACE_SELF_INTERSECTS,
/// PMP::does_self_intersect). A surface enclosing a negative volume (inward normals) is reversed.
Closed_surface_report prepare_closed_surface(Triangle_surface_3& s);

/// Reads a closed surface with CGAL::IO::read_polygon_soup (OFF, OBJ, PLY, STL, ...), merges
/// duplicate points, splits polygons into triangle fans and calls `prepare_closed_surface()`.
/// Throws IO_ERROR for a missing file, MALFORMED_FILE for an unreadable or empty one, and the
/// errors of `prepare_closed_surface()`.
Triangle_surface_3 read_closed_surface(const std::string& path,
                                       Closed_surface_report* report = nullptr);

/// The volume enclosed by a closed, outward oriented surface (CGAL::PMP::volume).
double enclosed_volume(const Triangle_surface_3& s);

/// Sum of the cells' volumes.
double tetrahedral_mesh_volume(const Tetrahedral_mesh_3& m);

/// Shape figures of a tetrahedral mesh.
struct Tetrahedral_mesh_quality {
  double min_dihedral_angle = 0;    ///< degrees, over all cells
  double max_dihedral_angle = 0;    ///< degrees
  double max_radius_edge_ratio = 0; ///< circumradius / shortest edge (regular tet: 0.612)
  double mean_radius_edge_ratio = 0;
};
/// The dihedral angles and radius-edge ratios of the cells of `m`.
Tetrahedral_mesh_quality tetrahedral_mesh_quality(const Tetrahedral_mesh_3& m);

/// The options of `make_solid_tetrahedral_mesh()` (read from named parameters).
struct Solid_mesh_options {
  Solid_mesher mesher = Solid_mesher::TETGEN;
  double radius_edge_ratio = 2.0; ///< quality bound (TetGen -q, Mesh_3 cell_radius_edge_ratio)
  double max_cell_volume = -1;    ///< <= 0: from cell_size
  double cell_size = -1;          ///< circumradius bound; <= 0: bbox diagonal / 12
  double facet_size = -1;         ///< Mesh_3; <= 0: cell_size
  double facet_distance = -1;     ///< Mesh_3; <= 0: bbox diagonal / 1000
  double facet_angle = 25;        ///< Mesh_3, degrees
  int keep_surface_vertices = -1; ///< -1: TetGen yes, Mesh_3 no
  unsigned random_seed = 0;       ///< Mesh_3
  std::ostream* progress = nullptr;
};

/// What `make_solid_tetrahedral_mesh()` did.
struct Solid_mesh_statistics {
  Solid_mesher mesher = Solid_mesher::TETGEN;
  std::size_t vertices = 0, cells = 0, boundary_vertices = 0;
  std::size_t flipped_cells = 0; ///< cells the mesher gave negatively oriented (reordered)
  double surface_volume = 0, mesh_volume = 0;
  Tetrahedral_mesh_quality quality;
  double max_cell_volume = 0, cell_size = 0; ///< the bounds used (resolved defaults)
  double seconds = 0;                        ///< the mesher itself
};

namespace internal {
Solid_mesh_options read_solid_mesh_options_checked(Solid_mesh_options o);
Tetrahedral_mesh_3 make_solid_tetrahedral_mesh(const Triangle_surface_3& s,
                                               const Solid_mesh_options& o,
                                               Solid_mesh_statistics* stats);

template <typename NP>
Solid_mesh_options read_solid_mesh_options(const NP& np) {
  using parameters::choose_parameter;
  using parameters::get_parameter;
  const Solid_mesh_options d;
  Solid_mesh_options o;
  o.mesher = choose_parameter(get_parameter(np, internal_np::mesher), d.mesher);
  o.radius_edge_ratio = choose_parameter(
      get_parameter(np, internal_np::mesh_cell_radius_edge_ratio), d.radius_edge_ratio);
  o.max_cell_volume =
      choose_parameter(get_parameter(np, internal_np::mesh_max_cell_volume), d.max_cell_volume);
  o.cell_size = choose_parameter(get_parameter(np, internal_np::mesh_cell_size), d.cell_size);
  o.facet_size = choose_parameter(get_parameter(np, internal_np::mesh_facet_size), d.facet_size);
  o.facet_distance =
      choose_parameter(get_parameter(np, internal_np::mesh_facet_distance), d.facet_distance);
  o.facet_angle = choose_parameter(get_parameter(np, internal_np::mesh_facet_angle), d.facet_angle);
  o.keep_surface_vertices = int(choose_parameter(
      get_parameter(np, internal_np::keep_surface_vertices), d.keep_surface_vertices));
  o.random_seed = unsigned(
      choose_parameter(get_parameter(np, CGAL::internal_np::random_seed), int(d.random_seed)));
  o.progress = choose_parameter(get_parameter(np, internal_np::progress_stream), d.progress);
  return read_solid_mesh_options_checked(o);
}
} // namespace internal

/// A tetrahedral mesh of the solid bounded by `surface` (closed, manifold, outward oriented:
/// see `prepare_closed_surface()`, which is called on a copy). Every cell is positively
/// oriented, `texture == points`, `is_boundary` flags the vertices of the outer surface. With
/// the surface kept, every input vertex is a mesh vertex at the same coordinates and the mesh
/// volume equals the surface's.
///
/// \cgalNamedParamsBegin
///   \np_mesher
///   \np_solid_mesh_cell_radius_edge_ratio
///   \np_solid_mesh_cell_size
///   \np_mesh_max_cell_volume
///   \np_keep_surface_vertices
///   \np_solid_mesh_facet_size
///   \np_solid_mesh_facet_distance
///   \np_solid_mesh_facet_angle
///   \np_random_seed
///   \np_progress_stream
/// \cgalNamedParamsEnd
/// \cgalThrows{INVALID_PARAMETER} for a bad value
/// \cgalThrows{MESHER_FAILED} when the mesher fails or makes no cell
/// \cgalThrows{UNSUPPORTED_FORMAT} for TETGEN when the package was built without it
/// \exception Error the errors of <code>prepare_closed_surface()</code>
template <typename NP = parameters::Default_named_parameters>
Tetrahedral_mesh_3 make_solid_tetrahedral_mesh(const Triangle_surface_3& surface,
                                               const NP& np = parameters::default_values(),
                                               Solid_mesh_statistics* stats = nullptr) {
  return internal::make_solid_tetrahedral_mesh(surface, internal::read_solid_mesh_options(np),
                                               stats);
}

/// The cell of `m` containing `p` (barycentric coordinates >= -1e-12), or -1. Linear time.
long locate_in_mesh(const Tetrahedral_mesh_3& m, const Point_3& p);

/// Throws `Error` (INVALID_LENS) naming the lens unless the core point (`Lens_3::centre()`) of
/// every lens lies in a cell of `m`: a lens outside a solid model would magnify nothing.
void require_lenses_inside(const Tetrahedral_mesh_3& m, const Lens_set_3& lenses);


/// \var Closed_surface_report::vertices
/// Vertices of the surface.
/// \var Closed_surface_report::triangles
/// Triangles of the surface.
/// \var Tetrahedral_mesh_quality::mean_radius_edge_ratio
/// Mean circumradius / shortest edge.
/// \var Solid_mesh_options::mesher
/// TetGen or Mesh_3 (named parameter `mesher`).
/// \var Solid_mesh_options::progress
/// Progress lines (named parameter `progress_stream`).
/// \var Solid_mesh_statistics::mesher
/// The mesher that ran.
/// \var Solid_mesh_statistics::vertices
/// Vertices of the mesh.
/// \var Solid_mesh_statistics::cells
/// Cells of the mesh.
/// \var Solid_mesh_statistics::boundary_vertices
/// Vertices on the surface.
/// \var Solid_mesh_statistics::surface_volume
/// Volume enclosed by the surface.
/// \var Solid_mesh_statistics::mesh_volume
/// Sum of the cells' volumes.
/// \var Solid_mesh_statistics::quality
/// Shape figures of the cells.
/// \var Solid_mesh_statistics::max_cell_volume
/// The cell volume bound used.
/// \var Solid_mesh_statistics::cell_size
/// The cell size bound used.
/// @}
} // namespace Lens4D
} // namespace CGAL

#endif // CGAL_LENS4D_SOLID_MESH_H
