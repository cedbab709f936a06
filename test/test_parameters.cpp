// Named parameters: defaults, chaining order, CGAL's parameters mixed in.
#include "test_support.h"

#include <CGAL_Lens4D/lens_heights.h>
#include <CGAL_Lens4D/magnify.h>

#include <algorithm>
#include <cmath>

using namespace lens4d_test;
namespace P = CGAL::Lens4D::parameters;

namespace {
void check_same(const L4::Magnification_result& a, const L4::Magnification_result& b) {
  BOOST_TEST_REQUIRE(a.points.size() == b.points.size());
  for (std::size_t i = 0; i < a.points.size(); ++i) {
    BOOST_TEST_REQUIRE((a.points[i] - b.points[i]).norm() == 0.0);
    BOOST_TEST_REQUIRE((a.texture[i] - b.texture[i]).norm() == 0.0);
  }
  BOOST_TEST(a.flattening.iterations == b.flattening.iterations);
}
const L4::Tetrahedral_mesh_3& grid() {
  static const L4::Tetrahedral_mesh_3 m =
      L4::make_grid_tetrahedral_mesh({0, 0, 0}, {1, 1, 1}, 12, 12, 12);
  return m;
}
const L4::Sphere_lens_3 lens({0.5, 0.5, 0.5}, 0.3);
} // namespace

BOOST_AUTO_TEST_SUITE(named_parameters)

BOOST_AUTO_TEST_CASE(defaults_equal_every_default_spelled_out) {
  const L4::Magnification_result d = L4::magnify(grid(), lens);
  const L4::Magnification_result e =
      L4::magnify(grid(), lens,
                  P::lens_profile(L4::Lens_profile::CUT_GAUSSIAN)
                      .lens_height(0.3) // the default is the lens radius
                      .gaussian_width(1.0)
                      .plateau_fraction(0.5)
                      .texture_transfer(true)
                      .laplacian_weights(L4::Laplacian_weights::FEM)
                      .flattening_weights(L4::Flattening_weights::COTANGENT)
                      .linear_solver(L4::Linear_solver::AUTOMATIC)
                      .solver_tolerance(1e-8)
                      .convergence_threshold(1e-4)
                      .number_of_iterations(100)
                      .centre_radius_fraction(0.1));
  check_same(d, e);
  BOOST_TEST(d.lens_height_used == 0.3);
  BOOST_TEST(d.centre_magnification() == e.centre_magnification());
}

BOOST_AUTO_TEST_CASE(chaining_order_does_not_matter) {
  const auto a = L4::magnify(
      grid(), lens, P::lens_height(0.25).number_of_iterations(20).convergence_threshold(1e-5));
  const auto b = L4::magnify(
      grid(), lens, P::number_of_iterations(20).convergence_threshold(1e-5).lens_height(0.25));
  const auto c = L4::magnify(
      grid(), lens, P::convergence_threshold(1e-5).lens_height(0.25).number_of_iterations(20));
  check_same(a, b);
  check_same(a, c);
  // the parameters really arrive: a one-iteration limit is honoured
  const auto one = L4::magnify(grid(), lens, P::lens_height(0.25).number_of_iterations(1));
  BOOST_TEST(one.flattening.iterations == 1);
  BOOST_TEST(!one.flattening.converged);
}

BOOST_AUTO_TEST_CASE(cgal_parameters_mix_in_and_unknown_ones_are_ignored) {
  // CGAL's own pack type is accepted (number_of_iterations is CGAL's parameter) ...
  const auto cgal_pack = L4::magnify(grid(), lens, CGAL::parameters::number_of_iterations(2));
  BOOST_TEST(cgal_pack.flattening.iterations <= 2);
  const auto ours = L4::magnify(grid(), lens, P::number_of_iterations(2));
  check_same(cgal_pack, ours);
  // ... and CGAL parameters that we do not use are ignored, wherever they stand in the chain
  const auto base = L4::magnify(grid(), lens, P::lens_height(0.2));
  const auto mixed = L4::magnify(
      grid(), lens, P::verbose(true).lens_height(0.2).random_seed(42u).do_project(false));
  check_same(base, mixed);
}

BOOST_AUTO_TEST_CASE(each_parameter_changes_the_result) {
  // a parameter that is silently dropped would leave the result (positions or texture) unchanged
  const auto base = L4::magnify(grid(), lens);
  auto differs = [&](const L4::Magnification_result& r) {
    double d = 0;
    for (std::size_t i = 0; i < r.points.size(); ++i)
      d = std::max(
          {d, (r.points[i] - base.points[i]).norm(), (r.texture[i] - base.texture[i]).norm()});
    return d > 1e-6;
  };
  BOOST_TEST(differs(L4::magnify(grid(), lens, P::lens_profile(L4::Lens_profile::SPHERICAL_CAP))));
  BOOST_TEST(differs(L4::magnify(grid(), lens, P::lens_height(0.2))));
  BOOST_TEST(differs(
      L4::magnify(grid(), lens, P::lens_profile(L4::Lens_profile::PLATEAU).plateau_fraction(0.3))));
  BOOST_TEST(differs(L4::magnify(grid(), lens, P::texture_transfer(false))));
  BOOST_TEST(differs(
      L4::magnify(grid(), lens, P::laplacian_weights(L4::Laplacian_weights::PAPER_STRING))));
  BOOST_TEST(differs(
      L4::magnify(grid(), lens, P::flattening_weights(L4::Flattening_weights::SCALED_COTANGENT))));
  BOOST_TEST(differs(L4::magnify(grid(), lens, P::convergence_threshold(0.05))));
  const auto ldlt = L4::magnify(grid(), lens, P::linear_solver(L4::Linear_solver::SIMPLICIAL_LDLT));
  BOOST_TEST(ldlt.transfer_solve.solver == L4::Linear_solver::SIMPLICIAL_LDLT);
  BOOST_TEST(base.transfer_solve.solver == L4::Linear_solver::CONJUGATE_GRADIENT_SSOR);
  // two solvers agree: to the convergence rule by default (the conjugate gradients of a
  // flattening step are inexact, perf issue 9), and to 1e-6 once the outer iterations converge
  // tightly (both then reach the same fixed point)
  auto max_difference = [](const L4::Magnification_result& a, const L4::Magnification_result& b) {
    double d = 0;
    for (std::size_t i = 0; i < a.points.size(); ++i)
      d = std::max(d, (a.points[i] - b.points[i]).norm());
    return d;
  };
  BOOST_TEST(max_difference(ldlt, base) < 5e-4);
  const auto tight = P::convergence_threshold(1e-7);
  const double d_tight = max_difference(
      L4::magnify(grid(), lens, tight),
      L4::magnify(grid(), lens, tight.linear_solver(L4::Linear_solver::SIMPLICIAL_LDLT)));
  BOOST_TEST_MESSAGE("CG vs LDLT: " << max_difference(ldlt, base) << " by default, " << d_tight
                                    << " at a convergence threshold of 1e-7");
  BOOST_TEST(d_tight < 1e-6);
  const auto c1 = L4::magnify(grid(), lens,
                              P::lens_profile(L4::Lens_profile::CUT_GAUSSIAN).gaussian_width(0.3));
  const auto c2 = L4::magnify(grid(), lens,
                              P::lens_profile(L4::Lens_profile::CUT_GAUSSIAN).gaussian_width(0.6));
  BOOST_TEST(c1.centre_magnification() != c2.centre_magnification());
  const auto f1 = L4::magnify(grid(), lens, P::centre_radius_fraction(0.3));
  BOOST_TEST(f1.distortion.lenses[0].centre_cells > base.distortion.lenses[0].centre_cells);
}

BOOST_AUTO_TEST_CASE(enum_names_round_trip) {
  for (auto w : {L4::Laplacian_weights::FEM, L4::Laplacian_weights::PAPER_STRING})
    BOOST_TEST((L4::laplacian_weights_from_name(L4::laplacian_weights_name(w)) == w));
  for (auto w : {L4::Flattening_weights::COTANGENT, L4::Flattening_weights::SCALED_COTANGENT,
                 L4::Flattening_weights::PAPER, L4::Flattening_weights::UNIFORM})
    BOOST_TEST((L4::flattening_weights_from_name(L4::flattening_weights_name(w)) == w));
  for (auto s : {L4::Linear_solver::AUTOMATIC, L4::Linear_solver::CONJUGATE_GRADIENT,
                 L4::Linear_solver::CONJUGATE_GRADIENT_SSOR, L4::Linear_solver::SIMPLICIAL_LDLT,
                 L4::Linear_solver::SPARSE_LU})
    BOOST_TEST((L4::linear_solver_from_name(L4::linear_solver_name(s)) == s));
  check_error([] { L4::flattening_weights_from_name("arap"); }, L4::Error_code::INVALID_PARAMETER);
}

// profile_has_rim_kink() follows the profile's shape: its relative rim slope agrees with finite
// differences of profile_value() (the rim slope over the steepest slope sampled on [0, 1]) for
// every profile and several widths and plateau fractions, and the cut Gaussian's kink goes away
// for narrow widths (its slope at the rim is then negligible) but not for wide ones.
BOOST_AUTO_TEST_CASE(rim_kink_follows_the_profile_shape) {
  using L = L4::Lens_profile;
  const auto numeric_ratio = [](L p, const L4::Profile_shape& s) {
    const double h = 1e-7;
    const double rim = std::abs(L4::profile_value(p, 1 - h, s) - L4::profile_value(p, 1, s)) / h;
    double steepest = rim;
    for (int i = 0; i < 100000; ++i) {
      const double d = (i + 0.5) / 100000;
      steepest = std::max(
          steepest,
          std::abs(L4::profile_value(p, d + h, s) - L4::profile_value(p, d - h, s)) / (2 * h));
    }
    return rim / steepest;
  };
  for (L p : {L::CUT_GAUSSIAN, L::SMOOTH_BUMP, L::PLATEAU, L::PAPER, L::SPHERICAL_CAP})
    for (double w : {0.1, 0.25, 0.3, 0.4, 0.6, 1.0, 2.0, 10.0})
      for (double t : {0.0, 0.5, 0.9}) {
        L4::Profile_shape s;
        s.gaussian_width = w;
        s.plateau_fraction = t;
        const double a = L4::internal::profile_rim_slope_ratio(p, s), n = numeric_ratio(p, s);
        BOOST_TEST_CONTEXT(L4::profile_name(p) << " w " << w << " t " << t) {
          // the cap's numeric slope at 1 - h is sqrt(2 / h), not infinite: the ratio is 1 either
          // way
          BOOST_TEST(std::abs(a - n) <= 1e-3 + 1e-3 * a, a << " vs " << n);
          BOOST_TEST(L4::internal::profile_has_rim_kink(p, s) ==
                     (n > L4::internal::rim_kink_slope_ratio));
        }
      }
  L4::Profile_shape narrow, wide;
  narrow.gaussian_width = 0.25;
  wide.gaussian_width = 3;
  BOOST_TEST(!L4::internal::profile_has_rim_kink(L::CUT_GAUSSIAN, narrow));
  BOOST_TEST(L4::internal::profile_has_rim_kink(L::CUT_GAUSSIAN, wide));
  BOOST_TEST(L4::internal::profile_has_rim_kink(L::CUT_GAUSSIAN, L4::Profile_shape()));
  BOOST_TEST(L4::internal::profile_rim_slope_ratio(L::CUT_GAUSSIAN, wide) == 1.0);
}

BOOST_AUTO_TEST_SUITE_END()
