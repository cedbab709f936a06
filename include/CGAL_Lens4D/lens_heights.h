// Copyright (c) 2026 CGAL_Lens4D developers.
// SPDX-License-Identifier: LGPL-3.0-or-later
//
// The first stage of the lens: a height per vertex, and the lift of the mesh into 4D.

#ifndef CGAL_LENS4D_LENS_HEIGHTS_H
#define CGAL_LENS4D_LENS_HEIGHTS_H

#include <CGAL_Lens4D/Lens_3.h>
#include <CGAL_Lens4D/internal/options.h>

/// \file
/// \ingroup PkgLens4DHeights
/// \brief The first stage of the lens: a height per vertex, and the lift of the mesh into 4D.

namespace CGAL {
namespace Lens4D {
/// \addtogroup PkgLens4DHeights
/// @{

/// Per-vertex heights h_i = max over lenses of s * H * profile(d(p_i)), s the lens's strength.
///
/// \param points the vertex positions (the mesh's length unit, mm for volumes)
/// \param lenses the lenses (at least one)
/// \param np the named parameters below
/// \return one height per point, in the unit of `points`, >= 0 (`PAPER` excepted, which is
/// not zero outside the lens)
///
/// \cgalNamedParamsBegin
///   \np_heights
/// \cgalNamedParamsEnd
/// \cgalThrows{INVALID_LENS} for an empty lens set
/// \cgalThrows{INVALID_PARAMETER} or <code>NON_FINITE_INPUT</code> for a bad parameter value
template <typename NP = parameters::Default_named_parameters>
std::vector<double> compute_lens_heights(const std::vector<Point_3>& points,
                                         const Lens_set_3& lenses,
                                         const NP& np = parameters::default_values()) {
  const internal::Lens_height_options o = internal::read_lens_height_options(np);
  return internal::compute_lens_heights(points, lenses, o.profile, o.lens_height, o.shape);
}

/// @}

namespace internal {
/// The slope of profile p just inside the rim d = 1 over its steepest slope on [0, 1] (the
/// jump of the slope there, relative; 0: C1 at the rim): 1 for `SPHERICAL_CAP` (vertical at
/// the rim); sqrt(2) / w exp(1/2 - 1/w^2) for `CUT_GAUSSIAN` of width w < sqrt(2) (1 from
/// sqrt(2) on, where the rim is the steepest point), which is not 0 for any width but 1.2e-4 at
/// w = 0.3 (the Gaussian has then fallen to e^-11 at the rim); 0 for `SMOOTH_BUMP`
/// and `PLATEAU` (any plateau fraction: the smoothstep's slope is 0 at both ends) and for
/// `PAPER`, which has no rim (its cone tip at d = 0 is a peak, not a wall).
double profile_rim_slope_ratio(Lens_profile p, const Profile_shape& shape);
/// Relative rim slope above which a profile's rim is a kink (`profile_has_rim_kink()`): a
/// crease of 1e-3 of the profile's steepest slope bends the lift less than its curvature
/// elsewhere; the cut Gaussian crosses it at w = 0.336.
inline constexpr double rim_kink_slope_ratio = 1e-3;
/// Whether the slope of profile p jumps at the rim d = 1, so that the lift has a C0 kink there:
/// `profile_rim_slope_ratio(p, shape)` > `rim_kink_slope_ratio` (the spherical cap; the cut
/// Gaussian of width > 0.336, which includes the default 1; no other profile). The refinement
/// keeps the linear lift across such a kink.
bool profile_has_rim_kink(Lens_profile p, const Profile_shape& shape);
} // namespace internal
} // namespace Lens4D
} // namespace CGAL

#endif
