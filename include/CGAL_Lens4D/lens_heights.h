// Copyright (c) 2026 CGAL_Lens4D developers.
// SPDX-License-Identifier: LGPL-3.0-or-later
//
// The first stage of the lens: a height per vertex, and the lift of the mesh into 4D.

#ifndef CGAL_LENS4D_LENS_HEIGHTS_H
#define CGAL_LENS4D_LENS_HEIGHTS_H

#include <CGAL_Lens4D/Lens_3.h>
#include <CGAL_Lens4D/internal/options.h>

namespace CGAL {
namespace Lens4D {

/// Per-vertex heights h_i = max over lenses of s * H * profile(d(p_i)), s the lens's strength.
///
/// Named parameters (defaults as in `magnify()`): `lens_profile(Lens_profile)` (CUT_GAUSSIAN),
/// `lens_height(double)` (H in mesh length units; default: each lens's radius),
/// `gaussian_width(double)` (1), `plateau_fraction(double)` (0.5).
///
/// Throws `Error` (INVALID_LENS, INVALID_PARAMETER) for an empty set or bad values.
template <typename NP = parameters::Default_named_parameters>
std::vector<double> compute_lens_heights(const std::vector<Point_3>& points,
                                         const Lens_set_3& lenses,
                                         const NP& np = parameters::default_values()) {
  const internal::Lens_height_options o = internal::read_lens_height_options(np);
  return internal::compute_lens_heights(points, lenses, o.profile, o.lens_height, o.shape);
}

} // namespace Lens4D
} // namespace CGAL

#endif
