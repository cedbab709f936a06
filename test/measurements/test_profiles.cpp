// The lens profiles against their closed forms (Lens_3.h) over the whole support, the values
// just inside the border included, where a profile cut short would jump.
#include <CGAL_Lens4D/Lens_3.h>

#include <boost/test/unit_test.hpp>

#include <cmath>

namespace L4 = CGAL::Lens4D;

BOOST_AUTO_TEST_SUITE(profile_values)

BOOST_AUTO_TEST_CASE(profiles_are_their_closed_forms_up_to_the_border) {
  using P = L4::Lens_profile;
  L4::Profile_shape shape;
  shape.gaussian_width = 0.7;
  shape.plateau_fraction = 0.4;
  const double w2 = 0.49, tail = std::exp(-1.0 / w2);
  auto expected = [&](P p, double d) {
    const bool in = d < 1;
    switch (p) {
    case P::PAPER:
      return std::exp(-(1 - d) * (1 - d));
    case P::CUT_GAUSSIAN:
      return in ? (std::exp(-d * d / w2) - tail) / (1 - tail) : 0.0;
    case P::SPHERICAL_CAP:
      return in ? std::sqrt(1 - d * d) : 0.0;
    case P::SMOOTH_BUMP:
      return in ? std::pow(1 - d * d, 3) : 0.0;
    case P::PLATEAU: {
      if (d <= 0.4) return 1.0;
      if (!in) return 0.0;
      const double s = (d - 0.4) / 0.6; // 1 - (10 s^3 - 15 s^4 + 6 s^5)
      return 1 - (10 * std::pow(s, 3) - 15 * std::pow(s, 4) + 6 * std::pow(s, 5));
    }
    }
    return -1.0;
  };
  for (P p : {P::PAPER, P::CUT_GAUSSIAN, P::SPHERICAL_CAP, P::SMOOTH_BUMP, P::PLATEAU})
    for (double d : {0.0, 0.1, 0.35, 0.4, 0.5, 0.7, 0.85, 0.9, 0.95, 0.99, 0.999, 1.0, 1.2, 3.0})
      BOOST_TEST_CONTEXT(L4::profile_name(p) << " at d = " << d) {
        const double v = L4::profile_value(p, d, shape);
        BOOST_TEST(std::abs(v - expected(p, d)) < 1e-12, v << " != " << expected(p, d));
      }
}

BOOST_AUTO_TEST_SUITE_END()
