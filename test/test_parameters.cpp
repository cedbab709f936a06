// Named parameters: defaults, chaining order, CGAL's parameters mixed in.
#include "test_support.h"

#include <CGAL_Lens4D/magnify.h>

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

BOOST_AUTO_TEST_SUITE_END()
