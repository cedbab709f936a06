// Copyright (c) 2026 CGAL_Lens4D developers.
// SPDX-License-Identifier: LGPL-3.0-or-later

#include <CGAL_Lens4D/Lens_3.h>
#include <CGAL_Lens4D/lens_heights.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <ostream>
#include <sstream>

namespace CGAL {
namespace Lens4D {

const char* profile_name(Lens_profile p) {
  switch (p) {
  case Lens_profile::PAPER:
    return "paper";
  case Lens_profile::CUT_GAUSSIAN:
    return "cut_gaussian";
  case Lens_profile::SPHERICAL_CAP:
    return "spherical_cap";
  case Lens_profile::SMOOTH_BUMP:
    return "smooth_bump";
  case Lens_profile::PLATEAU:
    return "plateau";
  }
  return "unknown";
}

std::ostream& operator<<(std::ostream& s, Lens_profile p) {
  return s << profile_name(p);
}

Lens_profile profile_from_name(const std::string& s) {
  for (Lens_profile p :
       {Lens_profile::PAPER, Lens_profile::CUT_GAUSSIAN, Lens_profile::SPHERICAL_CAP,
        Lens_profile::SMOOTH_BUMP, Lens_profile::PLATEAU})
    if (s == profile_name(p)) return p;
  throw Error(Error_code::INVALID_PARAMETER, "unknown lens profile '" + s +
                                                 "' (expected paper, cut_gaussian, spherical_cap, "
                                                 "smooth_bump or plateau)");
}

double profile_value(Lens_profile p, double d, const Profile_shape& shape) {
  d = std::max(d, 0.0);
  switch (p) {
  case Lens_profile::PAPER:
    return std::exp(-(1.0 - d) * (1.0 - d));
  case Lens_profile::CUT_GAUSSIAN: {
    if (d >= 1) return 0.0;
    const double w2 = shape.gaussian_width * shape.gaussian_width;
    const double tail = std::exp(-1.0 / w2);
    return (std::exp(-d * d / w2) - tail) / (1.0 - tail);
  }
  case Lens_profile::SPHERICAL_CAP:
    return d >= 1 ? 0.0 : std::sqrt(1.0 - d * d);
  case Lens_profile::SMOOTH_BUMP: {
    if (d >= 1) return 0.0;
    const double t = 1.0 - d * d;
    return t * t * t;
  }
  case Lens_profile::PLATEAU: {
    const double t = shape.plateau_fraction;
    if (d <= t) return 1.0;
    if (d >= 1) return 0.0;
    const double s = (d - t) / (1.0 - t);
    return 1.0 - s * s * s * (s * (6.0 * s - 15.0) + 10.0);
  }
  }
  return 0.0;
}

Sphere_lens_3::Sphere_lens_3(const Point_3& centre, double radius) : c_(centre), r_(radius) {
  if (!centre.allFinite())
    throw Error(Error_code::INVALID_LENS, "sphere lens centre is not finite");
  if (!(radius > 0) || !std::isfinite(radius)) {
    std::ostringstream s;
    s << "sphere lens radius must be finite and > 0, got " << radius;
    throw Error(Error_code::INVALID_LENS, s.str());
  }
}

std::string Sphere_lens_3::description() const {
  std::ostringstream s;
  s << "sphere centre=(" << c_[0] << ", " << c_[1] << ", " << c_[2] << ") radius=" << r_;
  return s.str();
}

Lens_set_3& Lens_set_3::add_shared(std::shared_ptr<const Lens_3> lens, double strength) {
  if (!lens) throw Error(Error_code::INVALID_LENS, "null lens");
  if (!(strength > 0) || !std::isfinite(strength))
    throw Error(Error_code::INVALID_PARAMETER, "lens strength must be finite and > 0");
  Entry e;
  e.lens = std::move(lens);
  e.strength = strength;
  e.has_box = e.lens->support_box(e.lo, e.hi);
  entries_.push_back(e);
  return *this;
}

void Lens_set_3::set_strength(std::size_t i, double s) {
  if (!(s >= 0) || !std::isfinite(s))
    throw Error(Error_code::INVALID_PARAMETER, "lens strength must be finite and >= 0");
  entries_.at(i).strength = s;
}

double Lens_set_3::normalized_distance(const Point_3& p, std::size_t* which) const {
  double best = std::numeric_limits<double>::infinity();
  std::size_t w = 0;
  for (std::size_t i = 0; i < entries_.size(); ++i) {
    if (!entries_[i].may_contain(p)) continue;
    double d = entries_[i].lens->normalized_distance(p);
    if (d < best) {
      best = d;
      w = i;
    }
  }
  if (which) *which = w;
  return std::isfinite(best) ? best : 2.0;
}

namespace internal {
double profile_rim_slope_ratio(Lens_profile p, const Profile_shape& shape) {
  switch (p) {
  case Lens_profile::SPHERICAL_CAP:
    return 1.0; // vertical at the rim: its steepest slope
  case Lens_profile::CUT_GAUSSIAN: {
    // f'(d) = -(2 d / w^2) exp(-d^2 / w^2) / (1 - exp(-1 / w^2)): |f'| is largest at
    // d = w / sqrt(2) when that is inside the lens (else at the rim), and the ratio of the rim's
    // slope to it, sqrt(2) / w exp(1/2 - 1 / w^2), needs no normalization (no underflow)
    const double w = shape.gaussian_width;
    if (w >= std::sqrt(2.0)) return 1.0;
    return std::sqrt(2.0) / w * std::exp(0.5 - 1.0 / (w * w));
  }
  case Lens_profile::SMOOTH_BUMP: // (1 - d^2)^3: slope 0 at the rim
  case Lens_profile::PLATEAU:     // the quintic smoothstep: slope 0 at both ends, any t
  case Lens_profile::PAPER:       // no rim: exp(-(1 - d)^2) is smooth through d = 1
    return 0.0;
  }
  return 0.0;
}

bool profile_has_rim_kink(Lens_profile p, const Profile_shape& shape) {
  return profile_rim_slope_ratio(p, shape) > rim_kink_slope_ratio;
}

std::vector<double> compute_lens_heights(const std::vector<Point_3>& points,
                                         const Lens_set_3& lenses, Lens_profile profile,
                                         double lens_height, const Profile_shape& shape) {
  if (lenses.empty()) throw Error(Error_code::INVALID_LENS, "no lens given");
  if (std::isnan(lens_height)) throw Error(Error_code::NON_FINITE_INPUT, "lens height is NaN");
  std::vector<double> h(points.size(), 0.0);
  for (const auto& e : lenses.entries()) {
    const double H = (lens_height < 0 ? e.lens->radius() : lens_height) * e.strength;
    if (!std::isfinite(H)) throw Error(Error_code::NON_FINITE_INPUT, "lens height is not finite");
    if (H == 0) continue;
    const bool compact = profile != Lens_profile::PAPER; // the paper's profile is not 0 outside
    for (std::size_t i = 0; i < points.size(); ++i) {
      if (compact && !e.may_contain(points[i])) continue;
      const double d = e.lens->normalized_distance(points[i]);
      if (!std::isfinite(d))
        throw Error(Error_code::INVALID_LENS,
                    "lens distance is not finite at vertex " + std::to_string(i));
      h[i] = std::max(h[i], H * profile_value(profile, d, shape));
    }
  }
  return h;
}
} // namespace internal

std::vector<Point_4> lift_to_4d(const std::vector<Point_3>& points,
                                const std::vector<double>& heights) {
  if (points.size() != heights.size())
    throw Error(Error_code::INVALID_MESH, "one height per vertex is needed");
  std::vector<Point_4> p4(points.size());
  for (std::size_t i = 0; i < points.size(); ++i)
    p4[i] << points[i], heights[i];
  return p4;
}

} // namespace Lens4D
} // namespace CGAL
