// The precompute / solve split: the precomputed path agrees with the one-call path (bit for
// bit when cold, to the tolerances when warm) and a warm re-solve needs fewer CG iterations.
#include "test_support.h"

#include <CGAL_Lens4D/magnify.h>
#include "internal/precomputation_data.h" // white box: the extrapolation's state (perf)

using namespace lens4d_test;
namespace P = CGAL::Lens4D::parameters;

namespace {
const L4::Tetrahedral_mesh_3& grid16() {
  static const L4::Tetrahedral_mesh_3 m =
      L4::make_grid_tetrahedral_mesh({0, 0, 0}, {1, 1, 1}, 16, 16, 16);
  return m;
}
// The lens of move k of a path across the grid: one cell (1/15) per step, the height varying.
L4::Lens_set_3 lens_of_move(int k) {
  L4::Lens_set_3 s;
  s.add(L4::Sphere_lens_3({0.3 + k / 15.0 * 0.5, 0.5, 0.48}, 0.25), 1.0 + 0.05 * (k % 3));
  return s;
}
double max_difference(const std::vector<L4::Point_3>& a, const std::vector<L4::Point_3>& b) {
  double m = 0;
  for (std::size_t i = 0; i < a.size(); ++i)
    m = std::max(m, (a[i] - b[i]).norm());
  return m;
}
int cg_iterations(const L4::Magnification_result& r) {
  return r.transfer_solve.iterations + r.flattening.solver_iterations;
}
} // namespace

BOOST_AUTO_TEST_SUITE(precomputation)

BOOST_AUTO_TEST_CASE(cold_precomputed_runs_equal_the_one_call_path_bit_for_bit) {
  L4::Magnification_precomputation pre(grid16());
  BOOST_TEST(!pre.has_previous_solution());
  for (int k = 0; k < 3; ++k) {
    const L4::Magnification_result a = L4::magnify(grid16(), lens_of_move(k));
    const L4::Magnification_result b = L4::magnify(pre, lens_of_move(k), P::warm_start(false));
    BOOST_TEST(b.warm_start == 0);
    BOOST_TEST(a.times.check > 0.0);
    BOOST_TEST(b.times.check == 0.0);
    BOOST_TEST(max_difference(a.points, b.points) == 0.0);
    BOOST_TEST(max_difference(a.texture, b.texture) == 0.0);
    BOOST_TEST(a.flattening.iterations == b.flattening.iterations);
    BOOST_TEST(a.centre_magnification() == b.centre_magnification());
  }
  BOOST_TEST(pre.has_previous_solution());
  BOOST_TEST(pre.memory_bytes() > grid16().cells.size() * sizeof(L4::Cell));
}

BOOST_AUTO_TEST_CASE(warm_re_solves_over_ten_moves_agree_with_cold_runs) {
  L4::Magnification_precomputation pre(grid16());
  const double tol_points = 2e-3; // the flattening stops at a move of 1e-4 of the diagonal
  int warm_cg = 0, cold_cg = 0;
  for (int k = 0; k < 10; ++k) {
    const L4::Magnification_result cold = L4::magnify(grid16(), lens_of_move(k));
    const L4::Magnification_result warm = L4::magnify(pre, lens_of_move(k));
    BOOST_TEST(warm.warm_start == (k == 0 ? 0 : 2)); // every move translates the lens
    BOOST_TEST(max_difference(cold.points, warm.points) < tol_points);
    BOOST_TEST(max_difference(cold.texture, warm.texture) < tol_points);
    BOOST_TEST(warm.centre_magnification() == cold.centre_magnification(),
               boost::test_tools::tolerance(2e-3));
    BOOST_TEST(warm.distortion.inverted_in_output == cold.distortion.inverted_in_output);
    BOOST_TEST(warm.flattening.converged);
    if (k > 0) {
      warm_cg += cg_iterations(warm);
      cold_cg += cg_iterations(cold);
      BOOST_TEST(warm.transfer_solve.iterations < cold.transfer_solve.iterations);
    }
  }
  BOOST_TEST_MESSAGE("CG iterations over 9 moves: warm " << warm_cg << ", cold " << cold_cg);
  BOOST_TEST(warm_cg < cold_cg);
}

BOOST_AUTO_TEST_CASE(a_strength_change_warm_starts_from_the_unshifted_solution) {
  L4::Magnification_precomputation pre(grid16());
  L4::Lens_set_3 s = lens_of_move(2);
  L4::magnify(pre, s);
  s.set_strength(0, 1.2);
  const L4::Magnification_result warm = L4::magnify(pre, s);
  const L4::Magnification_result cold = L4::magnify(grid16(), s);
  BOOST_TEST(warm.warm_start == 1);
  BOOST_TEST(cg_iterations(warm) < cg_iterations(cold));
  BOOST_TEST(max_difference(cold.points, warm.points) < 2e-3);
  // a different number of lenses: cold
  L4::Lens_set_3 two = s;
  two.add(L4::Sphere_lens_3({0.7, 0.7, 0.7}, 0.15));
  BOOST_TEST(L4::magnify(pre, two).warm_start == 0);
  // forgetting the solution: cold again, and bit-equal to the one-call path
  pre.clear_previous_solution();
  const L4::Magnification_result again = L4::magnify(pre, s);
  BOOST_TEST(again.warm_start == 0);
  BOOST_TEST(max_difference(again.points, cold.points) == 0.0);
}

// ---- perf (issue 9 item 3): extrapolated guesses and the located shift --------------------
namespace {
// A drag at constant strength: one cell (1/15) per step.
L4::Lens_set_3 drag(int k) {
  return L4::Lens_set_3(L4::Sphere_lens_3({0.3 + k / 15.0, 0.5, 0.48}, 0.25));
}
} // namespace

BOOST_AUTO_TEST_CASE(a_drag_extrapolates_the_boundary_correction_and_agrees_with_cold_runs) {
  L4::Magnification_precomputation pre(grid16()), plain(grid16());
  int iterations = 0, plain_iterations = 0;
  for (int k = 0; k < 7; ++k) {
    const L4::Magnification_result warm = L4::magnify(pre, drag(k));
    plain.data().correction_points.clear(); // the shifted guess alone
    const L4::Magnification_result p = L4::magnify(plain, drag(k));
    // the correction exists once two shifted moves kept the strength
    BOOST_TEST(pre.data().correction_points.empty() == (k < 1));
    const L4::Magnification_result cold = L4::magnify(grid16(), drag(k));
    BOOST_TEST(max_difference(cold.points, warm.points) < 2e-3);
    BOOST_TEST(max_difference(cold.texture, warm.texture) < 2e-3);
    BOOST_TEST(warm.centre_magnification() == cold.centre_magnification(),
               boost::test_tools::tolerance(2e-3));
    BOOST_TEST(warm.flattening.converged);
    if (k >= 2) {
      iterations += warm.flattening.iterations;
      plain_iterations += p.flattening.iterations;
    }
  }
  BOOST_TEST_MESSAGE("flattening iterations over moves 2..6: extrapolated "
                     << iterations << ", shifted guess only " << plain_iterations);
  BOOST_TEST(iterations < plain_iterations);
  // a strength change by q scales the guess's displacements by q and keeps the correction
  // (perf, issue 9 item 3): in place, the guess is exactly rest + q (previous - rest)
  const std::vector<L4::Point_3> previous = pre.data().previous_points;
  L4::Lens_set_3 same_place = drag(6);
  same_place.set_strength(0, 1.1);
  const L4::Magnification_result in_place = L4::magnify(pre, same_place);
  BOOST_TEST(in_place.warm_start == 1);
  const std::vector<L4::Point_3>& guess = pre.data().workspace.guess_points;
  double worst = 0;
  for (std::size_t v = 0; v < previous.size(); ++v)
    worst = std::max(
        worst, (guess[v] - (grid16().points[v] + 1.1 * (previous[v] - grid16().points[v]))).norm());
  BOOST_TEST(worst < 1e-15);
  L4::Lens_set_3 s = drag(7);
  s.set_strength(0, 1.21);
  const L4::Magnification_result moved = L4::magnify(pre, s);
  BOOST_TEST(moved.warm_start == 2);
  BOOST_TEST(!pre.data().correction_points.empty());
  const L4::Magnification_result cold = L4::magnify(grid16(), s);
  BOOST_TEST(max_difference(cold.points, moved.points) < 2e-3);
  BOOST_TEST(max_difference(cold.texture, moved.texture) < 2e-3);
  BOOST_TEST(moved.flattening.converged);
  pre.clear_previous_solution();
  BOOST_TEST(pre.data().correction_points.empty());
}

BOOST_AUTO_TEST_CASE(the_located_shift_is_reused_bit_for_bit) {
  // equal steps locate the shifted points once; locating them again changes nothing
  L4::Magnification_precomputation a(grid16()), b(grid16());
  for (int k = 0; k < 4; ++k) {
    b.data().located_cell.clear();
    const L4::Magnification_result ra = L4::magnify(a, drag(k)), rb = L4::magnify(b, drag(k));
    BOOST_TEST(max_difference(ra.points, rb.points) == 0.0);
    BOOST_TEST(max_difference(ra.texture, rb.texture) == 0.0);
  }
  BOOST_TEST(a.data().located_cell.size() == grid16().points.size());
  BOOST_TEST(a.data().located_shift[0] == 1.0 / 15.0, boost::test_tools::tolerance(1e-12));
}
// ---- end perf ----------------------------------------------------------------------------

BOOST_AUTO_TEST_CASE(target_zoom_through_a_precomputation_equals_the_one_call_search) {
  L4::Magnification_precomputation pre(grid16());
  L4::magnify(pre, lens_of_move(1)); // leaves a previous solution: the search ignores it
  const L4::Magnification_result a = L4::magnify(grid16(), lens_of_move(3), P::magnification(1.6));
  const L4::Magnification_result b = L4::magnify(pre, lens_of_move(3), P::magnification(1.6));
  BOOST_TEST(a.magnification_evaluations == b.magnification_evaluations);
  BOOST_TEST(max_difference(a.points, b.points) == 0.0);
  BOOST_TEST(b.centre_magnification() == 1.6, boost::test_tools::tolerance(0.02));
}

BOOST_AUTO_TEST_CASE(bad_inputs_are_refused_by_the_precomputation) {
  L4::Tetrahedral_mesh_3 bad = grid16();
  std::swap(bad.cells[0][0], bad.cells[0][1]); // inverted
  check_error([&] { L4::Magnification_precomputation p(bad); }, L4::Error_code::INVERTED_CELL);
  L4::Tetrahedral_mesh_3 nan = grid16();
  nan.points[5][1] = std::nan("");
  check_error([&] { L4::Magnification_precomputation p(nan); }, L4::Error_code::NON_FINITE_INPUT);
  L4::Magnification_precomputation pre(grid16());
  check_error([&] { L4::magnify(pre, L4::Lens_set_3()); }, L4::Error_code::INVALID_LENS);
  BOOST_TEST(!pre.has_previous_solution());
}

BOOST_AUTO_TEST_SUITE_END()
