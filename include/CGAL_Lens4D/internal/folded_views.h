// Copyright (c) 2026 CGAL_Lens4D developers.
// SPDX-License-Identifier: LGPL-3.0-or-later
//
// Internal hook of the lens4d program (not API): the pictures' views of the deformed lens
// distance and of the cells' distortion made by magnify_volume()'s resampling pass, which visits
// every voxel anyway, instead of by a second rasterization of the deformed mesh
// (deformed_field_views(), ~1.4 G instructions of the default ch2 run).

#ifndef CGAL_LENS4D_INTERNAL_FOLDED_VIEWS_H
#define CGAL_LENS4D_INTERNAL_FOLDED_VIEWS_H

#include <CGAL_Lens4D/volume_resampling.h>

#include <array>

namespace CGAL {
namespace Lens4D {
namespace internal {

/// While a `Folded_views_scope` of it lives on the calling thread, the trilinear resampling of
/// `magnify_volume()` also makes `views` = deformed_field_views(volume, deformation, lenses,
/// deformation.cell_distortion, voxel) (the same values) and sets `done`. `done` stays false when
/// that pass does not run (nearest interpolation) or the request does not fit (voxel outside the
/// grid): the caller then calls `deformed_field_views()` itself.
struct Folded_views_request {
  std::array<int, 3> voxel{{0, 0, 0}};
  bool done = false;
  Deformed_field_views views;
};

/// resample_volume() that, when it runs the trilinear pass (and `request.voxel` is in the grid,
/// `d` has one distortion per cell), also makes `request`'s views of `lenses` in that pass.
Volume_3 resample_volume_with_views(const Volume_3& input, const Deformation_3& d,
                                    Interpolation interpolation, const double* background,
                                    Resampling_statistics* stats, const Lens_set_3& lenses,
                                    Folded_views_request& request);

/// The request of the calling thread (null when none).
Folded_views_request*& folded_views_request();

/// Makes `r` the calling thread's request for its lifetime.
class Folded_views_scope {
public:
  explicit Folded_views_scope(Folded_views_request& r) : previous_(folded_views_request()) {
    folded_views_request() = &r;
  }
  ~Folded_views_scope() { folded_views_request() = previous_; }
  Folded_views_scope(const Folded_views_scope&) = delete;
  Folded_views_scope& operator=(const Folded_views_scope&) = delete;

private:
  Folded_views_request* previous_;
};

} // namespace internal
} // namespace Lens4D
} // namespace CGAL

#endif
