// Copyright (c) 2026 CGAL_Lens4D developers.
// SPDX-License-Identifier: LGPL-3.0-or-later
//
// The skeleton lens of a segmented object (paper Sec. 4, Fig. 3b): an arbitrary-shape lens
// whose core is the object's curve skeleton. For a point p, d(p) is its distance to the
// skeleton polylines and d_m the largest such distance over the object (its boundary and its
// voxels), plus an optional margin; the normalized distance is d / d_m, so the whole object lies
// in the lens (d / d_m <= 1) and the lens follows its shape. It plugs into `magnify()`,
// `magnify_volume()` and `Lens_set_3` like any `Lens_3`; several objects are several lenses,
// each with its own strength, combined by the maximum of their heights.

#ifndef CGAL_LENS4D_SKELETON_LENS_3_H
#define CGAL_LENS4D_SKELETON_LENS_3_H

#include <CGAL_Lens4D/Lens_3.h>
#include <CGAL_Lens4D/segmentation.h>

#include <memory>
#include <string>
#include <vector>

/// \file
/// \ingroup PkgLens4DSegmentation
/// \brief The skeleton lens of a segmented object (paper Sec. 4, Fig. 3b): an arbitrary-shape lens
/// whose core is the object's curve skeleton.

namespace CGAL {
namespace Lens4D {
/// \addtogroup PkgLens4DSegmentation
/// @{

namespace internal {
class Polyline_distance_3;
}

/// A lens whose core is a set of polylines (a skeleton).
///
/// Distances are exact. Queries use a uniform grid over the skeleton's box grown by 2 d_m, whose
/// cells store the few segments that can be nearest to a point of the cell (exact culling), and
/// bounding spheres of runs of segments elsewhere; the structure is shared between copies
/// (copying a lens is cheap) and queries are thread-safe.
class Skeleton_lens_3 : public Lens_3 {
public:
  /// `polylines`: the skeleton (world mm; at least one polyline of >= 2 points in all);
  /// `radius`: d_m in mm (> 0); `centre_hint`: the lens centre is the skeleton point nearest to
  /// it (e.g. the object's centroid); `name`: for `description()`.
  /// Throws `Error` (INVALID_LENS) for an empty skeleton, non-finite points or radius <= 0.
  Skeleton_lens_3(const std::vector<std::vector<Point_3>>& polylines, double radius,
                  const Point_3& centre_hint, const std::string& name = "");

  /// d(p) / d_m.
  double normalized_distance(const Point_3& p) const override { return distance(p) / dm_; }
  /// d_m (mm).
  double radius() const override { return dm_; }
  /// The skeleton point nearest to the centre hint.
  Point_3 centre() const override { return centre_; }
  /// "skeleton NAME: P polylines, V points, d_m=... mm, centre=(...)".
  std::string description() const override;
  bool support_box(Point_3& lo, Point_3& hi) const override;

  /// The distance (mm) from p to the skeleton.
  double distance(const Point_3& p) const;
  /// The skeleton point nearest to p.
  Point_3 closest_point(const Point_3& p) const;
  /// The skeleton's polylines.
  const std::vector<std::vector<Point_3>>& polylines() const;

private:
  std::shared_ptr<const internal::Polyline_distance_3> index_;
  double dm_;
  Point_3 centre_;
  std::string name_;
};

/// The figures of `make_skeleton_lens()`.
struct Skeleton_lens_statistics {
  Boundary_statistics boundary;     ///< the surface (when made from a labelled volume)
  Skeleton_statistics skeleton;     ///< the skeleton
  double max_boundary_distance = 0; ///< max over surface vertices of d (mm)
  double max_voxel_distance = 0;    ///< max over the object's voxel centres of d (mm; 0 if none)
  double margin = 0;                ///< the `lens_margin` added (mm)
  double d_m = 0;                   ///< = max(max_boundary, max_voxel) + margin: the radius
  Point_3 object_centroid = Point_3::Zero(); ///< of the voxels (or of the surface's volume)
  double object_volume = 0; ///< mm^3: voxels x voxel volume (or enclosed by the surface)
  double lens_seconds = 0;  ///< building the distance structure and d_m
  double total_seconds = 0; ///< everything, boundary extraction included
};

/// A skeleton lens with its statistics and the surface it was made from.
struct Skeleton_lens_result {
  Skeleton_lens_3 lens;
  Skeleton_lens_statistics statistics;
  Triangle_surface_3 surface;
  Skeleton_3 skeleton;
};

namespace internal {
Skeleton_lens_result make_skeleton_lens(const Volume_3& labels, const std::vector<int>& ids,
                                        const Segmentation_options& o);
Skeleton_lens_result make_skeleton_lens(const Triangle_surface_3& surface,
                                        const Segmentation_options& o);
} // namespace internal

/// The skeleton lens of the object made of the voxels of `labels` (any grid; world mm) whose
/// value is one of `label_ids`: `extract_object_boundary()`, `compute_skeleton()`, then
/// d_m = the largest distance to the skeleton over the surface vertices and the object's voxel
/// centres, plus `lens_margin`; the centre is the skeleton point nearest the voxels' centroid.
///
/// \cgalNamedParamsBegin
///   \np_seg_mesh_facet_angle
///   \np_seg_mesh_facet_size
///   \np_seg_mesh_facet_distance
///   \np_random_seed
///   \np_lens_margin
///   \np_extend_skeleton
///   \np_centre_skeleton
///   \np_progress_stream
/// \cgalNamedParamsEnd
/// \exception Error the errors of <code>extract_object_boundary()</code> and <code>compute_skeleton()</code>
template <typename NP = parameters::Default_named_parameters>
Skeleton_lens_result make_skeleton_lens(const Volume_3& labels, const std::vector<int>& label_ids,
                                        const NP& np = parameters::default_values()) {
  return internal::make_skeleton_lens(labels, label_ids, internal::read_segmentation_options(np));
}

/// The skeleton lens of a closed manifold surface (world mm): `compute_skeleton()`, d_m = the
/// largest distance over its vertices plus `lens_margin`, centre nearest its volume centroid.
///
/// \cgalNamedParamsBegin
///   \np_lens_margin
///   \np_extend_skeleton
///   \np_centre_skeleton
///   \np_progress_stream
/// \cgalNamedParamsEnd
/// \exception Error the errors of <code>compute_skeleton()</code> (INVALID_PARAMETER for an open or
/// non-manifold surface)
template <typename NP = parameters::Default_named_parameters>
Skeleton_lens_result make_skeleton_lens(const Triangle_surface_3& surface,
                                        const NP& np = parameters::default_values()) {
  return internal::make_skeleton_lens(surface, internal::read_segmentation_options(np));
}


/// \var Skeleton_lens_result::lens
/// The lens.
/// \var Skeleton_lens_result::statistics
/// What making it did.
/// \var Skeleton_lens_result::surface
/// The object's boundary (world mm).
/// \var Skeleton_lens_result::skeleton
/// Its curve skeleton (world mm).
/// @}
} // namespace Lens4D
} // namespace CGAL

#endif
