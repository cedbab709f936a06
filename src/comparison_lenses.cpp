// Copyright (c) 2026 CGAL_Lens4D developers.
// SPDX-License-Identifier: LGPL-3.0-or-later

#include <CGAL_Lens4D/comparison_lenses.h>

#include <chrono>
#include <cmath>
#include <limits>
#include <sstream>

namespace CGAL {
namespace Lens4D {

const char* comparison_lens_name(Comparison_lens_kind k) {
  switch (k) {
  case Comparison_lens_kind::LAMAR_LINEAR:
    return "lamar_linear";
  case Comparison_lens_kind::LAMAR_CUBIC:
    return "lamar_cubic";
  case Comparison_lens_kind::FISHEYE:
    return "fisheye";
  }
  return "unknown";
}

Comparison_lens::Comparison_lens(Comparison_lens_kind kind, const Point_3& c, double rf, double ro,
                                 double k)
    : kind_(kind), c_(c), rf_(rf), ro_(ro), k_(k) {
  validate();
}

void Comparison_lens::validate() const {
  const std::string who = std::string("comparison lens ") + name() + ": ";
  if (!c_.allFinite()) throw Error(Error_code::INVALID_LENS, who + "the centre is not finite");
  if (!(std::isfinite(ro_) && ro_ > 0))
    throw Error(Error_code::INVALID_LENS, who + "the outer radius must be finite and > 0");
  if (kind_ == Comparison_lens_kind::FISHEYE) {
    if (!(std::isfinite(k_) && k_ >= 0))
      throw Error(Error_code::INVALID_PARAMETER,
                  who + "the distortion factor d must be finite and >= 0");
    return;
  }
  if (!(std::isfinite(rf_) && rf_ > 0 && rf_ < ro_))
    throw Error(Error_code::INVALID_LENS,
                who + "the focus radius must satisfy 0 < r_f < r_o (both finite)");
  if (!(std::isfinite(k_) && k_ >= 1))
    throw Error(Error_code::INVALID_PARAMETER, who + "the zoom m must be finite and >= 1");
}

Comparison_lens Comparison_lens::lamar(const Point_3& centre, double focus_radius,
                                       double outer_radius, double zoom,
                                       Comparison_lens_kind border) {
  if (border == Comparison_lens_kind::FISHEYE)
    throw Error(Error_code::INVALID_PARAMETER,
                "comparison lens: LaMar's border is LAMAR_LINEAR or LAMAR_CUBIC");
  return Comparison_lens(border, centre, focus_radius, outer_radius, zoom);
}

Comparison_lens Comparison_lens::fisheye(const Point_3& centre, double outer_radius, double d) {
  return Comparison_lens(Comparison_lens_kind::FISHEYE, centre, 0.0, outer_radius, d);
}

Comparison_lens Comparison_lens::with_parameter(double parameter) const {
  return Comparison_lens(kind_, c_, rf_, ro_, parameter);
}

// The cubic border of LAMAR_CUBIC, in the output radius t = r_f + L u, u in [0, 1]:
// s = a + D H(u), a = r_f / m, D = r_o - a, L = r_o - r_f, H the Hermite cubic with H(0) = 0,
// H(1) = 1, H'(0) = alpha = (L / D) / m, H'(1) = beta = L / D (both in (0, 1]). H' is concave
// in u, so its minimum over [0, 1] is min(alpha, beta) > 0: H is strictly increasing.
double Comparison_lens::cubic_inverse(double u) const {
  const double a = rf_ / k_, D = ro_ - a, L = ro_ - rf_;
  const double beta = L / D, alpha = beta / k_;
  const double u2 = u * u, u3 = u2 * u;
  return alpha * (u3 - 2 * u2 + u) + (-2 * u3 + 3 * u2) + beta * (u3 - u2);
}
double Comparison_lens::cubic_inverse_derivative(double u) const {
  const double a = rf_ / k_, D = ro_ - a, L = ro_ - rf_;
  const double beta = L / D, alpha = beta / k_;
  return alpha * (3 * u * u - 4 * u + 1) + 6 * u * (1 - u) + beta * (3 * u * u - 2 * u);
}

double Comparison_lens::forward_radius(double s) const {
  if (s >= ro_) return s;
  switch (kind_) {
  case Comparison_lens_kind::FISHEYE: {
    const double x = s / ro_;
    return ro_ * (k_ + 1) * x / (k_ * x + 1);
  }
  case Comparison_lens_kind::LAMAR_LINEAR: {
    const double a = rf_ / k_;
    if (s < a) return k_ * s;
    return rf_ + (s - a) * (ro_ - rf_) / (ro_ - a);
  }
  case Comparison_lens_kind::LAMAR_CUBIC: {
    const double a = rf_ / k_;
    if (s < a) return k_ * s;
    const double q = (s - a) / (ro_ - a); // solve H(u) = q, H increasing from 0 to 1
    double lo = 0, hi = 1, u = q;
    for (int it = 0; it < 100; ++it) {
      const double h = cubic_inverse(u) - q;
      if (h > 0)
        hi = u;
      else
        lo = u;
      if (std::abs(h) <= 1e-16 || hi - lo <= 1e-16) break;
      double next = u - h / cubic_inverse_derivative(u); // Newton, kept inside the bracket
      if (!(next > lo && next < hi)) next = 0.5 * (lo + hi);
      u = next;
    }
    return rf_ + (ro_ - rf_) * u;
  }
  }
  return s;
}

double Comparison_lens::inverse_radius(double t) const {
  if (t >= ro_) return t;
  switch (kind_) {
  case Comparison_lens_kind::FISHEYE: {
    const double y = t / ro_;
    return ro_ * y / (k_ + 1 - k_ * y);
  }
  case Comparison_lens_kind::LAMAR_LINEAR: {
    if (t < rf_) return t / k_;
    const double a = rf_ / k_;
    return a + (t - rf_) * (ro_ - a) / (ro_ - rf_);
  }
  case Comparison_lens_kind::LAMAR_CUBIC: {
    if (t < rf_) return t / k_;
    const double a = rf_ / k_;
    return a + (ro_ - a) * cubic_inverse((t - rf_) / (ro_ - rf_));
  }
  }
  return t;
}

double Comparison_lens::forward_radius_derivative(double s) const {
  if (s >= ro_) return 1.0;
  switch (kind_) {
  case Comparison_lens_kind::FISHEYE: {
    const double x = s / ro_, den = k_ * x + 1;
    return (k_ + 1) / (den * den);
  }
  case Comparison_lens_kind::LAMAR_LINEAR: {
    const double a = rf_ / k_;
    return s < a ? k_ : (ro_ - rf_) / (ro_ - a);
  }
  case Comparison_lens_kind::LAMAR_CUBIC: {
    const double a = rf_ / k_;
    if (s < a) return k_;
    const double u = (forward_radius(s) - rf_) / (ro_ - rf_);
    return (ro_ - rf_) / ((ro_ - a) * cubic_inverse_derivative(u));
  }
  }
  return 1.0;
}

Point_3 Comparison_lens::forward(const Point_3& x) const {
  const Point_3 v = x - c_;
  const double s = v.norm();
  if (s >= ro_ || s == 0) return x;
  if (kind_ != Comparison_lens_kind::FISHEYE && s < rf_ / k_) return c_ + k_ * v;
  return c_ + (forward_radius(s) / s) * v;
}

Point_3 Comparison_lens::inverse(const Point_3& p) const {
  const Point_3 v = p - c_;
  const double t = v.norm();
  if (t >= ro_ || t == 0) return p;
  if (kind_ != Comparison_lens_kind::FISHEYE && t < rf_) return c_ + v / k_;
  return c_ + (inverse_radius(t) / t) * v;
}

double Comparison_lens::centre_point_zoom() const {
  return kind_ == Comparison_lens_kind::FISHEYE ? k_ + 1 : k_;
}

double Comparison_lens::analytic_centre_zoom(double f) const {
  if (!(std::isfinite(f) && f > 0))
    throw Error(Error_code::INVALID_PARAMETER,
                "analytic_centre_zoom: the centre radius fraction must be finite and > 0");
  const double s0 = f * ro_;
  if (kind_ != Comparison_lens_kind::FISHEYE && s0 <= rf_ / k_) return k_;
  return forward_radius(s0) / s0;
}

std::string Comparison_lens::description() const {
  std::ostringstream s;
  s << name() << " c=(" << c_[0] << ", " << c_[1] << ", " << c_[2] << ")";
  if (kind_ != Comparison_lens_kind::FISHEYE) s << " r_f=" << rf_;
  s << " r_o=" << ro_ << " " << parameter_name() << "=" << k_;
  return s.str();
}

Comparison_result apply_comparison_lens(const Tetrahedral_mesh_3& mesh, const Comparison_lens& lens,
                                        double f) {
  const auto t0 = std::chrono::steady_clock::now();
  if (mesh.points.empty() || mesh.cells.empty())
    throw Error(Error_code::EMPTY_MESH, "apply_comparison_lens: the mesh is empty");
  if (!(std::isfinite(f) && f > 0 && f <= 1))
    throw Error(Error_code::INVALID_PARAMETER,
                "apply_comparison_lens: the centre radius fraction must be in (0, 1]");
  require_valid_tetrahedral_mesh(mesh, /*check_conformity=*/false);
  Comparison_result r;
  r.points = mesh.points;
  r.texture.resize(mesh.points.size());
  for (std::size_t i = 0; i < mesh.points.size(); ++i)
    r.texture[i] = lens.inverse(mesh.points[i]);
  r.distortion = internal::measure_distortion(mesh.cells, r.texture, r.points,
                                              Sphere_lens_3(lens.centre(), lens.outer_radius()), f);
  r.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return r;
}

Comparison_match match_centre_magnification(const Tetrahedral_mesh_3& mesh,
                                            const Comparison_lens& lens, double target, double f,
                                            double tolerance) {
  if (!(std::isfinite(target) && target >= 1))
    throw Error(Error_code::INVALID_PARAMETER,
                "match_centre_magnification: the target zoom must be finite and >= 1");
  if (!(tolerance > 0 && tolerance < 0.5))
    throw Error(Error_code::INVALID_PARAMETER,
                "match_centre_magnification: the tolerance must be in (0, 0.5)");
  if (!(std::isfinite(f) && f > 0 && f <= 1))
    throw Error(Error_code::INVALID_PARAMETER,
                "match_centre_magnification: the centre radius fraction must be in (0, 1]");
  const double inner = tolerance / 20; // aim well inside the tolerance: evaluations are cheap
  int evaluations = 0;
  auto eval = [&](double p, Comparison_result* out) {
    ++evaluations;
    *out = apply_comparison_lens(mesh, lens.with_parameter(p), f);
    return out->centre_magnification();
  };
  const double p_id = lens.identity_parameter();
  const auto unreachable = [&]() {
    std::ostringstream s;
    s << "match_centre_magnification: " << lens.name() << " cannot reach a centre zoom of "
      << target << " (ball of " << f << " r_o)";
    return Error(Error_code::INVALID_PARAMETER, s.str());
  };
  // analytic guess
  double guess;
  if (lens.kind() == Comparison_lens_kind::FISHEYE) {
    if (f * target >= 1) throw unreachable();
    guess = (target - 1) / (1 - f * target);
  } else {
    guess = target;
  }
  double lo = p_id, z_lo = 1.0;
  double hi = std::max(guess, p_id + 1e-3);
  Comparison_result r_hi;
  double z_hi = eval(hi, &r_hi);
  Comparison_result best = r_hi;
  double best_p = hi, best_err = std::abs(z_hi / target - 1);
  while (z_hi < target) {
    if (best_err <= inner) break;
    lo = hi;
    z_lo = z_hi;
    hi = p_id + 2 * (hi - p_id);
    if (hi > 1e6) throw unreachable();
    z_hi = eval(hi, &r_hi);
    const double err = std::abs(z_hi / target - 1);
    if (err < best_err) {
      best_err = err;
      best_p = hi;
      best = r_hi;
    }
  }
  // Illinois method on z(p) - target over [lo, hi]
  double f_lo = z_lo - target, f_hi = z_hi - target;
  int side = 0;
  for (int it = 0; it < 60 && best_err > inner; ++it) {
    double p = (lo * f_hi - hi * f_lo) / (f_hi - f_lo);
    if (!(p > lo && p < hi)) p = 0.5 * (lo + hi);
    Comparison_result r;
    const double z = eval(p, &r);
    const double err = std::abs(z / target - 1);
    if (err < best_err) {
      best_err = err;
      best_p = p;
      best = r;
    }
    const double fp = z - target;
    if (fp > 0) {
      hi = p;
      f_hi = fp;
      if (side == 1) f_lo *= 0.5;
      side = 1;
    } else {
      lo = p;
      f_lo = fp;
      if (side == -1) f_hi *= 0.5;
      side = -1;
    }
    if (hi - lo <= 1e-12 * std::max(1.0, hi)) break;
  }
  if (best_err > tolerance) throw unreachable();
  return Comparison_match{lens.with_parameter(best_p), std::move(best), evaluations};
}

} // namespace Lens4D
} // namespace CGAL
