// Copyright (c) 2026 CGAL_Lens4D developers.
// SPDX-License-Identifier: LGPL-3.0-or-later
//
// Comparison lenses: the classical magnification lenses a user would pick instead of the 4D
// lens, measured with the same yardstick (`measure_distortion`) on the same mesh.
//
// A 4D-lens result is a pair (output positions, texture phi) per vertex. A classical lens is a
// displacement of the texture map instead: the mesh keeps its positions p and shows at p the
// texture point phi = F^{-1}(p), where F (texture point -> screen point) is the lens's forward
// map. Both lenses here are radially symmetric around a centre c and the identity at and beyond
// an outer radius r_o:  F(x) = c + g(|x - c|) (x - c) / |x - c|  with a radial map g, continuous,
// strictly increasing, g(s) = s for s >= r_o. So the pair (p, F^{-1}(p)) plugs into
// `measure_distortion` and into `Deformation_3` / `resample_volume` unchanged
// (points = p, texture = phi).
//
// - LaMar, Hamann & Joy (2001), "A magnification lens for interactive volume visualization":
//   a constant zoom m inside the focus radius r_f (an output radius: g(s) = m s for
//   s < r_f / m), the identity beyond r_o, and a border ring that maps [r_f / m, r_o] onto
//   [r_f, r_o]:
//   * LAMAR_LINEAR (the paper's): linear in radius, g(s) = r_f + (s - r_f/m) (r_o - r_f) /
//     (r_o - r_f/m); continuous, not C1 (slopes m | (r_o - r_f)/(r_o - r_f/m) | 1).
//   * LAMAR_CUBIC (smooth): the inverse map is the cubic Hermite in the output radius t from
//     (r_f, r_f/m, slope 1/m) to (r_o, r_o, slope 1), so g is C1 (slopes m and 1 at the ends).
//     Written in the output radius on purpose: its normalized end slopes are both <= 1, so it
//     is strictly increasing for every m >= 1 and 0 < r_f < r_o, and phi = F^{-1}(p) is in
//     closed form. (The cubic written in the texture radius, with end slopes m and 1, folds by
//     the Fritsch-Carlson criterion as soon as m >= 2.5 when r_f = r_o / 2.)
// - The graphical fisheye of Sarkar & Brown (1992), radial and compact:
//   g(s) = r_o (d + 1) x / (d x + 1), x = s / r_o, for s < r_o; identity beyond. Its zoom at the
//   very centre is d + 1 and it falls off at once (fisheye): the zoom of a small ball of radius
//   f r_o around c is (d + 1) / (d f + 1). Continuous at r_o, not C1 (slope 1 / (d + 1) inside).
//
// Which zoom is which: `centre_point_zoom()` is g'(0) (m, or d + 1); `analytic_centre_zoom(f)`
// is g(f r_o) / (f r_o), the exact value of what `measure_distortion` reports as
// `centre_magnification` (the volume ratio of the texture ball d < f, cube-rooted: a radial map
// sends that ball onto the ball of radius g(f r_o)). The two agree for LaMar whenever the
// ball lies in the focus (f r_o <= r_f / m).

#ifndef CGAL_LENS4D_COMPARISON_LENSES_H
#define CGAL_LENS4D_COMPARISON_LENSES_H

#include <CGAL_Lens4D/Error.h>
#include <CGAL_Lens4D/Tetrahedral_mesh_3.h>
#include <CGAL_Lens4D/distortion.h>
#include <CGAL_Lens4D/named_parameters.h>

#include <string>
#include <vector>

/// \file
/// \ingroup PkgLens4DLenses
/// \brief Comparison lenses: the classical magnification lenses a user would pick instead of the 4D
/// lens, measured with the same yardstick (`measure_distortion`) on the same mesh.

namespace CGAL {
namespace Lens4D {
/// \addtogroup PkgLens4DLenses
/// @{

/// The comparison lenses.
enum class Comparison_lens_kind {
  LAMAR_LINEAR, ///< LaMar et al. 2001, linear border (the paper's)
  LAMAR_CUBIC,  ///< LaMar et al. with a C1 cubic border
  FISHEYE       ///< Sarkar-Brown graphical fisheye, radial, identity beyond r_o
};

/// "lamar_linear", "lamar_cubic", "fisheye".
const char* comparison_lens_name(Comparison_lens_kind k);

/// A radially symmetric texture-displacement lens (see the file comment for the maps).
class Comparison_lens {
public:
  /// LaMar's lens: zoom `zoom` (m >= 1) inside the output radius `focus_radius` (r_f), the
  /// identity beyond `outer_radius` (r_o), 0 < r_f < r_o; `border` is LAMAR_LINEAR or
  /// LAMAR_CUBIC. Throws `Error`: INVALID_LENS (non-finite centre, radii not 0 < r_f < r_o,
  /// not finite), INVALID_PARAMETER (m < 1 or not finite, `border` == FISHEYE).
  static Comparison_lens lamar(const Point_3& centre, double focus_radius, double outer_radius,
                               double zoom,
                               Comparison_lens_kind border = Comparison_lens_kind::LAMAR_LINEAR);
  /// The Sarkar-Brown fisheye with distortion factor d >= 0 (d = 0: identity; centre point zoom
  /// d + 1) inside `outer_radius`. Throws `Error`: INVALID_LENS (non-finite centre, radius not
  /// finite and > 0), INVALID_PARAMETER (d < 0 or not finite).
  static Comparison_lens fisheye(const Point_3& centre, double outer_radius, double d);

  Comparison_lens_kind kind() const { return kind_; }
  const char* name() const { return comparison_lens_name(kind_); }
  const Point_3& centre() const { return c_; }
  double outer_radius() const { return ro_; }
  /// r_f (LaMar); 0 for the fisheye.
  double focus_radius() const { return rf_; }
  /// The zoom parameter: m (LaMar) or d (fisheye).
  double parameter() const { return k_; }
  /// "m" or "d".
  const char* parameter_name() const { return kind_ == Comparison_lens_kind::FISHEYE ? "d" : "m"; }
  /// The smallest valid parameter (1 for m, 0 for d): the identity.
  double identity_parameter() const { return kind_ == Comparison_lens_kind::FISHEYE ? 0.0 : 1.0; }
  /// A copy with another parameter (validated as by the factories).
  Comparison_lens with_parameter(double parameter) const;

  /// The radial forward map g (texture radius s >= 0 -> output radius); g(s) = s for s >= r_o.
  double forward_radius(double s) const;
  /// g^{-1} (output radius t >= 0 -> texture radius); exactly t for t >= r_o.
  double inverse_radius(double t) const;
  /// g'(s) (the one-sided derivative from the right at the kinks).
  double forward_radius_derivative(double s) const;
  /// F(x): the screen point of texture point x. Returns x itself for |x - c| >= r_o.
  Point_3 forward(const Point_3& x) const;
  /// F^{-1}(p): the texture point shown at p. Returns p itself for |p - c| >= r_o.
  Point_3 inverse(const Point_3& p) const;

  /// g'(0): m for LaMar, d + 1 for the fisheye.
  double centre_point_zoom() const;
  /// g(f r_o) / (f r_o), f = `centre_radius_fraction` > 0: the exact centre magnification
  /// that `measure_distortion` measures on the ball d < f (m for LaMar when f r_o <= r_f / m;
  /// (d + 1) / (d f + 1) for the fisheye when f < 1).
  double analytic_centre_zoom(double centre_radius_fraction = 0.1) const;
  /// "lamar_linear c=(..) r_f=.. r_o=.. m=..".
  std::string description() const;

private:
  Comparison_lens(Comparison_lens_kind kind, const Point_3& c, double rf, double ro, double k);
  void validate() const;
  double cubic_inverse(double u) const; // normalized Hermite H(u)
  double cubic_inverse_derivative(double u) const;

  Comparison_lens_kind kind_;
  Point_3 c_;
  double rf_, ro_, k_;
};

/// What `apply_comparison_lens()` returns: the same pair as a `Magnification_result`.
struct Comparison_result {
  std::vector<Point_3> points;  ///< output positions: the input mesh's positions
  std::vector<Point_3> texture; ///< phi = F^{-1}(points)
  Distortion_report distortion; ///< regions of Sphere_lens_3(c, r_o)
  double seconds = 0;           ///< wall-clock time of the map and the measurement

  /// Centre magnification (see `Lens_statistics::centre_magnification`).
  double centre_magnification() const { return distortion.lenses.at(0).centre_magnification; }
};

/// Applies `lens` to `mesh`: points = mesh.points, texture = F^{-1}(points) (closed form), and
/// the distortion of texture -> points measured by `measure_distortion` with the regions of
/// `Sphere_lens_3(lens.centre(), lens.outer_radius())` and `centre_radius_fraction` f.
/// The lens acts on the positions: `mesh.texture` is not used (a fresh mesh has texture ==
/// points; for another texture, compose it with the result by resampling).
/// Throws `Error`: EMPTY_MESH, the errors of `require_valid_tetrahedral_mesh` (conformity not
/// checked), INVALID_PARAMETER for f not in (0, 1].
Comparison_result apply_comparison_lens(const Tetrahedral_mesh_3& mesh, const Comparison_lens& lens,
                                        double centre_radius_fraction = 0.1);

/// What `match_centre_magnification()` returns.
struct Comparison_match {
  Comparison_lens lens;     ///< `lens` with the parameter found
  Comparison_result result; ///< its application to the mesh
  int evaluations = 0;      ///< applications of the lens during the search
};

/// Finds the parameter (m or d) of `lens` whose *measured* centre magnification on `mesh`
/// (`apply_comparison_lens(mesh, ., f).centre_magnification()`) equals `target`, within the
/// relative `tolerance`: bracketing from the identity and the analytic guess, then the
/// Illinois (regula falsi) method; the measured zoom increases with the parameter.
/// Throws `Error` (INVALID_PARAMETER) for target < 1 or not finite, a tolerance not in
/// (0, 0.5), or a target the lens cannot reach (the fisheye's ball zoom stays below 1 / f;
/// LaMar's below r_f / (f r_o) + 1 - r_f / r_o).
Comparison_match match_centre_magnification(const Tetrahedral_mesh_3& mesh,
                                            const Comparison_lens& lens, double target,
                                            double centre_radius_fraction = 0.1,
                                            double tolerance = 0.02);

// ---- the lenses from their own named parameters (cliwork2, issue 10 item 3) ----------------

/// The classical lens of kind `kind` on the sphere (`centre`, `radius`) with its own parameters
/// read from `np`: LaMar's focus radius is `lamar_focus_radius_fraction` times `radius` (its
/// zoom m = 1, to be set by `Comparison_lens::with_parameter()` or
/// `match_centre_magnification()`); the fisheye's distortion factor is `fisheye_distortion`.
///
/// \param kind LAMAR_LINEAR, LAMAR_CUBIC or FISHEYE
/// \param centre the lens's centre
/// \param radius the outer radius r_o (mm)
/// \param np the named parameters below
/// \return the lens
///
/// \cgalNamedParamsBegin
///   \cgalParamNBegin{lamar_focus_radius_fraction}
///     \cgalParamDescription{LaMar's focus radius over `radius`, in (0, 1)}
///     \cgalParamType{double}
///     \cgalParamDefault{0.5}
///   \cgalParamNEnd
///   \cgalParamNBegin{fisheye_distortion}
///     \cgalParamDescription{the fisheye's distortion factor d >= 0 (centre point zoom d + 1)}
///     \cgalParamType{double}
///     \cgalParamDefault{0 (the identity, to be set or searched)}
///   \cgalParamNEnd
/// \cgalNamedParamsEnd
/// \cgalThrows{INVALID_PARAMETER} when the fraction is not in (0, 1) or d is negative or not
/// finite; the factories' errors otherwise
template <typename NP = parameters::Default_named_parameters>
Comparison_lens make_comparison_lens(Comparison_lens_kind kind, const Point_3& centre,
                                     double radius, const NP& np = parameters::default_values()) {
  using parameters::choose_parameter;
  using parameters::get_parameter;
  if (kind == Comparison_lens_kind::FISHEYE)
    return Comparison_lens::fisheye(
        centre, radius, choose_parameter(get_parameter(np, internal_np::fisheye_distortion), 0.0));
  const double f =
      choose_parameter(get_parameter(np, internal_np::lamar_focus_radius_fraction), 0.5);
  if (!(f > 0 && f < 1))
    throw Error(Error_code::INVALID_PARAMETER, "parameter lamar_focus_radius_fraction = " +
                                                   std::to_string(f) + " must be in (0, 1)");
  return Comparison_lens::lamar(centre, f * radius, radius, 1.0, kind);
}

/// \var Comparison_lens::kind
/// Which classical lens.
/// \var Comparison_lens::name
/// Its name (`comparison_lens_name()`).
/// \var Comparison_lens::centre
/// The centre.
/// \var Comparison_lens::outer_radius
/// The radius beyond which the lens is the identity.
/// @}
} // namespace Lens4D
} // namespace CGAL

#endif // CGAL_LENS4D_COMPARISON_LENSES_H
