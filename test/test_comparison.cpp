// Comparison lenses (LaMar et al. 2001, Sarkar-Brown fisheye): the radial maps, their analytic
// zoom measured by measure_distortion, identity outside r_o, uniform focus, no fold, errors.
#include "test_support.h"

#include <CGAL_Lens4D/comparison_lenses.h>

#include <limits>

using namespace lens4d_test;

namespace {
const L4::Point_3 kC(0.5, 0.5, 0.5);
constexpr double kRo = 0.3;

const L4::Tetrahedral_mesh_3& grid30() {
  static const L4::Tetrahedral_mesh_3 m =
      L4::make_grid_tetrahedral_mesh({0, 0, 0}, {1, 1, 1}, 30, 30, 30);
  return m;
}

/// A representative set of lenses: every kind, mild to strong.
std::vector<L4::Comparison_lens> lens_zoo() {
  std::vector<L4::Comparison_lens> v;
  for (L4::Comparison_lens_kind k :
       {L4::Comparison_lens_kind::LAMAR_LINEAR, L4::Comparison_lens_kind::LAMAR_CUBIC})
    for (double rf : {0.05, 0.15, 0.25})
      for (double m : {1.0, 1.5, 2.0, 3.0, 6.0})
        v.push_back(L4::Comparison_lens::lamar(kC, rf, kRo, m, k));
  for (double d : {0.0, 0.5, 1.0, 2.0, 5.0, 20.0})
    v.push_back(L4::Comparison_lens::fisheye(kC, kRo, d));
  return v;
}
} // namespace

BOOST_AUTO_TEST_SUITE(comparison_lenses)

BOOST_AUTO_TEST_CASE(radial_maps_are_continuous_increasing_and_inverted_exactly) {
  for (const L4::Comparison_lens& lens : lens_zoo()) {
    BOOST_TEST_CONTEXT(lens.description()) {
      const int n = 20000;
      const double smax = 1.3 * kRo, ds = smax / n;
      // largest slope of g: the centre (m, d + 1) or the border
      double gmax = lens.forward_radius_derivative(0.0), prev = lens.forward_radius(0.0);
      BOOST_TEST(prev == 0.0);
      bool increasing = true, magnifies = true, inverse_ok = true, derivative_ok = true;
      double jump = 0;
      for (int i = 1; i <= n; ++i) {
        const double s = i * ds, g = lens.forward_radius(s);
        if (!(g > prev)) increasing = false;
        if (g < s * (1 - 1e-14)) magnifies = false; // g(s) >= s: nothing is shrunk radially
        if (std::abs(lens.inverse_radius(g) - s) > 1e-12) inverse_ok = false;
        gmax = std::max(gmax, lens.forward_radius_derivative(s));
        jump = std::max(jump, (g - prev) / ds);
        // the derivative against a central difference (away from the kinks)
        const double h = 1e-7;
        const double fd = (lens.forward_radius(s + h) - lens.forward_radius(s - h)) / (2 * h);
        const double der = lens.forward_radius_derivative(s);
        const double a = lens.kind() == L4::Comparison_lens_kind::FISHEYE
                             ? -1.0
                             : lens.focus_radius() / lens.parameter();
        if (std::abs(s - a) > 2 * h && std::abs(s - kRo) > 2 * h && std::abs(fd - der) > 1e-5 * der)
          derivative_ok = false;
        prev = g;
      }
      BOOST_TEST(increasing);
      BOOST_TEST(magnifies);
      BOOST_TEST(inverse_ok);
      BOOST_TEST(derivative_ok);
      // continuity: no difference quotient beyond the largest derivative
      BOOST_TEST(jump <= gmax * (1 + 1e-6) + 1e-9);
      BOOST_TEST(lens.forward_radius(kRo) == kRo);
      BOOST_TEST(lens.forward_radius(kRo * (1 - 1e-12)) == kRo, boost::test_tools::tolerance(1e-9));
      BOOST_TEST(lens.centre_point_zoom() == lens.forward_radius_derivative(0.0),
                 boost::test_tools::tolerance(1e-12));
      // C1 for the cubic border: slopes m at r_f / m and 1 at r_o from both sides
      if (lens.kind() == L4::Comparison_lens_kind::LAMAR_CUBIC) {
        const double a = lens.focus_radius() / lens.parameter(), e = 1e-12;
        BOOST_TEST(lens.forward_radius_derivative(a - e) == lens.parameter());
        BOOST_TEST(lens.forward_radius_derivative(a) == lens.parameter(),
                   boost::test_tools::tolerance(1e-9));
        BOOST_TEST(lens.forward_radius_derivative(a + e) == lens.parameter(),
                   boost::test_tools::tolerance(1e-6));
        BOOST_TEST(lens.forward_radius_derivative(kRo - e) == 1.0,
                   boost::test_tools::tolerance(1e-6));
      }
    }
  }
  // the fisheye's zoom: d + 1 at the centre point
  BOOST_TEST(L4::Comparison_lens::fisheye(kC, kRo, 1.0).centre_point_zoom() == 2.0);
  BOOST_TEST(L4::Comparison_lens::lamar(kC, 0.15, kRo, 2.5).centre_point_zoom() == 2.5);
}

BOOST_AUTO_TEST_CASE(measured_centre_zoom_is_the_analytic_one) {
  // 30^3 unit-box grid, r_o = 0.3: measure_distortion's centre magnification (ball d < 0.1)
  std::vector<L4::Comparison_lens> lenses;
  for (double m : {1.5, 2.0, 3.0}) {
    lenses.push_back(L4::Comparison_lens::lamar(kC, 0.15, kRo, m));
    lenses.push_back(
        L4::Comparison_lens::lamar(kC, 0.15, kRo, m, L4::Comparison_lens_kind::LAMAR_CUBIC));
  }
  for (double d : {0.5, 1.0, 2.0, 5.0})
    lenses.push_back(L4::Comparison_lens::fisheye(kC, kRo, d));
  for (const L4::Comparison_lens& lens : lenses) {
    const L4::Comparison_result r = L4::apply_comparison_lens(grid30(), lens);
    BOOST_TEST_MESSAGE(lens.description() << ": measured " << r.centre_magnification()
                                          << ", analytic " << lens.analytic_centre_zoom()
                                          << ", point zoom " << lens.centre_point_zoom());
    BOOST_TEST(r.centre_magnification() == lens.analytic_centre_zoom(0.1),
               boost::test_tools::tolerance(0.02));
    if (lens.kind() != L4::Comparison_lens_kind::FISHEYE)
      BOOST_TEST(lens.analytic_centre_zoom(0.1) == lens.parameter());
    else
      BOOST_TEST(lens.analytic_centre_zoom(0.1) ==
                     (lens.parameter() + 1) / (0.1 * lens.parameter() + 1),
                 boost::test_tools::tolerance(1e-12));
  }
}

BOOST_AUTO_TEST_CASE(identity_outside_the_outer_radius) {
  for (const L4::Comparison_lens& lens :
       {L4::Comparison_lens::lamar(kC, 0.15, kRo, 2.0),
        L4::Comparison_lens::lamar(kC, 0.15, kRo, 3.0, L4::Comparison_lens_kind::LAMAR_CUBIC),
        L4::Comparison_lens::fisheye(kC, kRo, 1.0)}) {
    BOOST_TEST_CONTEXT(lens.description()) {
      const L4::Comparison_result r = L4::apply_comparison_lens(grid30(), lens);
      BOOST_TEST(r.points == grid30().points);
      std::size_t outside = 0, moved = 0;
      for (std::size_t i = 0; i < r.points.size(); ++i)
        if ((r.points[i] - kC).norm() >= kRo) {
          ++outside;
          if (r.texture[i] != r.points[i]) ++moved; // exactly equal
        }
      BOOST_TEST(outside > 20000u);
      BOOST_TEST(moved == 0u);
      BOOST_TEST(r.distortion.max_context_displacement == 0.0);
      // every cell with its four vertices at or beyond r_o is the identity
      std::size_t cells = 0, bad = 0;
      for (std::size_t c = 0; c < grid30().cells.size(); ++c) {
        bool out = true;
        for (L4::Index v : grid30().cells[c])
          out = out && (r.points[v] - kC).norm() >= kRo;
        if (!out) continue;
        ++cells;
        if (std::abs(r.distortion.distortion[c] - 1) > 1e-12 ||
            std::abs(r.distortion.magnification[c] - 1) > 1e-12)
          ++bad;
      }
      BOOST_TEST(cells > 100000u);
      BOOST_TEST(bad == 0u);
      // the context (by output) is not shrunk or stretched on average
      BOOST_TEST(r.distortion.context.magnification_mean == 1.0,
                 boost::test_tools::tolerance(0.01));
    }
  }
}

BOOST_AUTO_TEST_CASE(lamar_focus_zoom_is_uniform) {
  // r_f = 0.22 > 0.5 r_o + the largest cell diameter (sqrt(3)/29 = 0.06): every focus cell
  // (output centroid within 0.5 r_o) lies in the constant-zoom disc.
  for (L4::Comparison_lens_kind k :
       {L4::Comparison_lens_kind::LAMAR_LINEAR, L4::Comparison_lens_kind::LAMAR_CUBIC}) {
    for (double m : {1.5, 2.0, 3.0}) {
      const L4::Comparison_lens lens = L4::Comparison_lens::lamar(kC, 0.22, kRo, m, k);
      const L4::Comparison_result r = L4::apply_comparison_lens(grid30(), lens);
      const L4::Region_statistics& f = r.distortion.lenses[0].focus;
      BOOST_TEST_CONTEXT(lens.description()) {
        BOOST_TEST(f.cells > 1000u);
        BOOST_TEST(f.magnification_min == m, boost::test_tools::tolerance(1e-9));
        BOOST_TEST(f.magnification_max == m, boost::test_tools::tolerance(1e-9));
        BOOST_TEST(f.distortion_max == 1.0, boost::test_tools::tolerance(1e-9));
        BOOST_TEST(r.centre_magnification() == m, boost::test_tools::tolerance(1e-9));
      }
    }
  }
}

BOOST_AUTO_TEST_CASE(no_inverted_cells) {
  const L4::Tetrahedral_mesh_3 jittered = jittered_grid(20, 0.15);
  BOOST_TEST_REQUIRE(L4::check_tetrahedral_mesh(jittered).is_valid());
  for (const L4::Comparison_lens& lens : lens_zoo()) {
    for (const L4::Tetrahedral_mesh_3* m : {&grid30(), &jittered}) {
      const L4::Comparison_result r = L4::apply_comparison_lens(*m, lens);
      BOOST_TEST_CONTEXT(lens.description() << " on " << m->points.size() << " vertices") {
        BOOST_TEST(r.distortion.inverted_in_texture == 0u);
        BOOST_TEST(r.distortion.inverted_in_output == 0u);
        BOOST_TEST(r.distortion.degenerate_in_texture == 0u);
      }
    }
  }
}

BOOST_AUTO_TEST_CASE(parameter_search_reaches_the_measured_zoom) {
  for (const L4::Comparison_lens& lens :
       {L4::Comparison_lens::lamar(kC, 0.15, kRo, 1.0),
        L4::Comparison_lens::lamar(kC, 0.15, kRo, 1.0, L4::Comparison_lens_kind::LAMAR_CUBIC),
        L4::Comparison_lens::fisheye(kC, kRo, 0.0)}) {
    for (double target : {1.5, 3.0}) {
      const L4::Comparison_match mt = L4::match_centre_magnification(grid30(), lens, target);
      BOOST_TEST_MESSAGE(mt.lens.description()
                         << ": measured " << mt.result.centre_magnification() << " for " << target
                         << " in " << mt.evaluations << " evaluations");
      BOOST_TEST(mt.result.centre_magnification() == target, boost::test_tools::tolerance(0.02));
      BOOST_TEST(mt.evaluations <= 20);
      // the result is that of the lens returned
      BOOST_TEST(L4::apply_comparison_lens(grid30(), mt.lens).centre_magnification() ==
                     mt.result.centre_magnification(),
                 boost::test_tools::tolerance(1e-12));
    }
  }
}

BOOST_AUTO_TEST_CASE(bad_parameters_throw) {
  using L4::Comparison_lens;
  using L4::Error_code;
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const double inf = std::numeric_limits<double>::infinity();
  check_error([&] { Comparison_lens::lamar(kC, 0.15, kRo, 0.9); }, Error_code::INVALID_PARAMETER);
  check_error([&] { Comparison_lens::lamar(kC, 0.15, kRo, nan); }, Error_code::INVALID_PARAMETER);
  check_error([&] { Comparison_lens::lamar(kC, 0.15, kRo, inf); }, Error_code::INVALID_PARAMETER);
  check_error([&] { Comparison_lens::lamar(kC, 0.3, kRo, 2); }, Error_code::INVALID_LENS);
  check_error([&] { Comparison_lens::lamar(kC, 0.4, kRo, 2); }, Error_code::INVALID_LENS);
  check_error([&] { Comparison_lens::lamar(kC, 0.0, kRo, 2); }, Error_code::INVALID_LENS);
  check_error([&] { Comparison_lens::lamar(kC, -0.1, kRo, 2); }, Error_code::INVALID_LENS);
  check_error([&] { Comparison_lens::lamar(kC, 0.1, inf, 2); }, Error_code::INVALID_LENS);
  check_error([&] { Comparison_lens::lamar(kC, nan, kRo, 2); }, Error_code::INVALID_LENS);
  check_error([&] { Comparison_lens::lamar(L4::Point_3(nan, 0, 0), 0.1, kRo, 2); },
              Error_code::INVALID_LENS);
  check_error([&] { Comparison_lens::lamar(kC, 0.1, kRo, 2, L4::Comparison_lens_kind::FISHEYE); },
              Error_code::INVALID_PARAMETER);
  check_error([&] { Comparison_lens::fisheye(kC, kRo, -0.5); }, Error_code::INVALID_PARAMETER);
  check_error([&] { Comparison_lens::fisheye(kC, kRo, nan); }, Error_code::INVALID_PARAMETER);
  check_error([&] { Comparison_lens::fisheye(kC, 0.0, 1); }, Error_code::INVALID_LENS);
  check_error([&] { Comparison_lens::fisheye(kC, -1.0, 1); }, Error_code::INVALID_LENS);
  check_error([&] { Comparison_lens::fisheye(L4::Point_3(0, inf, 0), kRo, 1); },
              Error_code::INVALID_LENS);
  const Comparison_lens good = Comparison_lens::lamar(kC, 0.15, kRo, 2);
  check_error([&] { good.with_parameter(0.5); }, Error_code::INVALID_PARAMETER);
  check_error([&] { good.analytic_centre_zoom(0.0); }, Error_code::INVALID_PARAMETER);
  const L4::Tetrahedral_mesh_3 small =
      L4::make_grid_tetrahedral_mesh({0, 0, 0}, {1, 1, 1}, 6, 6, 6);
  check_error([&] { L4::apply_comparison_lens(L4::Tetrahedral_mesh_3(), good); },
              Error_code::EMPTY_MESH);
  check_error([&] { L4::apply_comparison_lens(small, good, 0.0); }, Error_code::INVALID_PARAMETER);
  check_error([&] { L4::apply_comparison_lens(small, good, 1.5); }, Error_code::INVALID_PARAMETER);
  check_error([&] { L4::match_centre_magnification(small, good, 0.5); },
              Error_code::INVALID_PARAMETER);
  check_error([&] { L4::match_centre_magnification(small, good, nan); },
              Error_code::INVALID_PARAMETER);
  check_error([&] { L4::match_centre_magnification(small, good, 2.0, 0.1, 0.0); },
              Error_code::INVALID_PARAMETER);
  // the fisheye's ball zoom stays below 1 / f = 10
  check_error(
      [&] { L4::match_centre_magnification(small, Comparison_lens::fisheye(kC, kRo, 1), 12.0); },
      Error_code::INVALID_PARAMETER);
}

BOOST_AUTO_TEST_SUITE_END()
