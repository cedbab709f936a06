// Target zoom: magnification(m) finds the lens heights that give the requested measured zoom.
#include "test_support.h"

#include <CGAL_Lens4D/magnify.h>

using namespace lens4d_test;
namespace P = CGAL::Lens4D::parameters;

BOOST_AUTO_TEST_SUITE(target_zoom)

BOOST_AUTO_TEST_CASE(requested_zoom_is_measured_within_2_percent) {
  const L4::Tetrahedral_mesh_3 m = L4::make_grid_tetrahedral_mesh({0, 0, 0}, {1, 1, 1}, 24, 24, 24);
  const L4::Sphere_lens_3 lens({0.5, 0.5, 0.5}, 0.3);
  for (double target : {1.5, 2.0, 3.0}) {
    for (L4::Lens_profile prof : {L4::Lens_profile::SMOOTH_BUMP, L4::Lens_profile::SPHERICAL_CAP}) {
      BOOST_TEST_CONTEXT("zoom " << target << ", " << L4::profile_name(prof)) {
        try {
          const L4::Magnification_result r =
              L4::magnify(m, lens, P::magnification(target).lens_profile(prof));
          BOOST_TEST_MESSAGE(L4::profile_name(prof)
                             << ": zoom " << target << " -> measured " << r.centre_magnification()
                             << " at H = " << r.lens_heights[0] << " after "
                             << r.magnification_evaluations << " runs");
          BOOST_TEST(std::abs(r.centre_magnification() / target - 1.0) <= 0.02);
          BOOST_TEST(r.distortion.inverted_in_output == 0u);
          BOOST_TEST(r.distortion.inverted_in_texture == 0u);
          // the height found reproduces the zoom when given directly
          const L4::Magnification_result again =
              L4::magnify(m, lens, P::lens_height(r.lens_heights[0]).lens_profile(prof));
          BOOST_TEST(again.centre_magnification() == r.centre_magnification(),
                     boost::test_tools::tolerance(1e-9));
        } catch (const L4::Error& e) {
          BOOST_TEST((e.code() == L4::Error_code::MAGNIFICATION_OUT_OF_REACH), e.what());
          BOOST_TEST_MESSAGE(L4::profile_name(prof)
                             << ": zoom " << target << " out of reach: " << e.what());
        }
      }
    }
  }
  // the 2x zoom of the default profile must be reachable
  BOOST_TEST(std::abs(L4::magnify(m, lens, P::magnification(2.0)).centre_magnification() / 2.0 -
                      1.0) <= 0.02);
}

BOOST_AUTO_TEST_CASE(two_lenses_end_equal) {
  const L4::Tetrahedral_mesh_3 m = L4::make_grid_tetrahedral_mesh({0, 0, 0}, {2, 1, 1}, 40, 20, 20);
  L4::Lens_set_3 set;
  set.add(L4::Sphere_lens_3({0.55, 0.5, 0.5}, 0.3)).add(L4::Sphere_lens_3({1.4, 0.45, 0.5}, 0.22));
  const L4::Magnification_result r = L4::magnify(m, set, P::magnification(2.0));
  const double a = r.distortion.lenses[0].centre_magnification,
               b = r.distortion.lenses[1].centre_magnification;
  BOOST_TEST_MESSAGE("two lenses asked for 2x: "
                     << a << " and " << b << " at heights " << r.lens_heights[0] << ", "
                     << r.lens_heights[1] << " (" << r.magnification_evaluations << " runs)");
  BOOST_TEST(std::abs(a / b - 1.0) <= 0.02);
  BOOST_TEST(std::abs(a / 2.0 - 1.0) <= 0.02);
  BOOST_TEST(r.lens_heights[0] != r.lens_heights[1]); // different radii need different heights
}

BOOST_AUTO_TEST_CASE(out_of_reach_and_bad_requests) {
  const L4::Tetrahedral_mesh_3 m = L4::make_grid_tetrahedral_mesh({0, 0, 0}, {1, 1, 1}, 14, 14, 14);
  const L4::Sphere_lens_3 lens({0.5, 0.5, 0.5}, 0.3);
  check_error([&] { L4::magnify(m, lens, P::magnification(40.0)); },
              L4::Error_code::MAGNIFICATION_OUT_OF_REACH);
  check_error([&] { L4::magnify(m, lens, P::magnification(0.5)); },
              L4::Error_code::INVALID_PARAMETER);
  check_error([&] { L4::magnify(m, lens, P::magnification(std::nan(""))); },
              L4::Error_code::NON_FINITE_INPUT);
  check_error([&] { L4::magnify(m, lens, P::magnification(2.0).magnification_tolerance(0.0)); },
              L4::Error_code::INVALID_PARAMETER);
  // zoom 1 is the identity
  BOOST_TEST(std::abs(L4::magnify(m, lens, P::magnification(1.0)).centre_magnification() - 1.0) <=
             0.02);
}

BOOST_AUTO_TEST_SUITE_END()
