// Copyright (c) 2026 CGAL_Lens4D developers.
// SPDX-License-Identifier: LGPL-3.0-or-later
//
// Procedural watermelon and kiwi textures, volume textures, seed tracking.

#include <CGAL_Lens4D/solid_texture.h>
#include <CGAL_Lens4D/volume_lens.h>

#include <Eigen/Dense>

#include <algorithm>
#include <cmath>
#include <random>

namespace CGAL {
namespace Lens4D {
namespace {

Rgb_colour rgb(int r, int g, int b) {
  return Rgb_colour{std::uint8_t(r), std::uint8_t(g), std::uint8_t(b)};
}

Rgb_colour scaled(Rgb_colour c, double f) {
  auto s = [f](std::uint8_t v) { return std::uint8_t(std::clamp(v * f, 0.0, 255.0)); };
  return Rgb_colour{s(c.r), s(c.g), s(c.b)};
}

// A small reproducible hash noise in [0, 1) of a lattice point (value noise without tables).
double hash_noise(const Point_3& p, double cell) {
  const long x = long(std::floor(p[0] / cell)), y = long(std::floor(p[1] / cell)),
             z = long(std::floor(p[2] / cell));
  std::uint64_t h = std::uint64_t(x) * 0x9E3779B97F4A7C15ull ^
                    std::uint64_t(y) * 0xC2B2AE3D27D4EB4Full ^
                    std::uint64_t(z) * 0x165667B19E3779F9ull;
  h ^= h >> 31;
  h *= 0xBF58476D1CE4E5B9ull;
  h ^= h >> 29;
  return double(h >> 11) * (1.0 / 9007199254740992.0);
}

void require_box(const Point_3& lo, const Point_3& hi) {
  if (!(lo.allFinite() && hi.allFinite() && (hi - lo).minCoeff() > 0))
    throw Error(Error_code::INVALID_PARAMETER, "solid texture: the box is empty or not finite");
}

// A seed at `centre` with its long semi-axis along `radial` (unit) and the two others orthogonal.
Solid_seed oriented_seed(const Point_3& centre, const Point_3& radial, double a0, double a1,
                         double a2) {
  Point_3 u = radial.unitOrthogonal();
  const Point_3 w = radial.cross(u);
  Solid_seed s;
  s.centre = centre;
  s.axes.col(0) = a0 * radial;
  s.axes.col(1) = a1 * u;
  s.axes.col(2) = a2 * w;
  return s;
}

bool far_from_all(const std::vector<Solid_seed>& seeds, const Point_3& p, double gap) {
  for (const Solid_seed& s : seeds)
    if ((s.centre - p).norm() < gap) return false;
  return true;
}

} // namespace

bool Solid_seed::contains(const Point_3& p) const {
  return axes.partialPivLu().solve(p - centre).squaredNorm() <= 1.0;
}

double Solid_seed::largest_semi_axis() const {
  return std::max({axes.col(0).norm(), axes.col(1).norm(), axes.col(2).norm()});
}

int Solid_texture_3::seed_at(const Point_3& phi) const {
  for (std::size_t i = 0; i < seeds_.size(); ++i) {
    const double r = seeds_[i].largest_semi_axis();
    if ((phi - seeds_[i].centre).squaredNorm() <= r * r && seeds_[i].contains(phi)) return int(i);
  }
  return -1;
}

// ---- watermelon ---------------------------------------------------------------------------

Watermelon_texture_3::Watermelon_texture_3(const Point_3& lo, const Point_3& hi, unsigned seed,
                                           int seed_count)
    : c_(0.5 * (lo + hi)), a_(0.5 * (hi - lo)) {
  require_box(lo, hi);
  if (seed_count < 0) throw Error(Error_code::INVALID_PARAMETER, "watermelon: seed_count < 0");
  std::mt19937 gen(seed);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  const double s = a_.minCoeff();
  for (int attempt = 0; int(seeds_.size()) < seed_count && attempt < 100000; ++attempt) {
    const Point_3 q(u(gen), u(gen), u(gen));
    const double rho = q.norm();
    if (rho < 0.25 || rho > 0.75) continue;
    const Point_3 p = c_ + a_.cwiseProduct(q);
    if (!far_from_all(seeds_, p, 0.22 * s)) continue;
    const Point_3 radial = (p - c_).normalized();
    seeds_.push_back(oriented_seed(p, radial, 0.09 * s, 0.05 * s, 0.03 * s));
  }
}

Fruit_material Watermelon_texture_3::material(const Point_3& phi) const {
  const double rho = (phi - c_).cwiseQuotient(a_).norm();
  if (rho > 1.0) return Fruit_material::OUTSIDE;
  if (rho > 0.93) return Fruit_material::SKIN;
  if (rho > 0.85) return Fruit_material::LAYER;
  if (rho > 0.2 && rho < 0.8 && seed_at(phi) >= 0) return Fruit_material::SEED;
  return Fruit_material::FLESH;
}

double Watermelon_texture_3::value(const Point_3& phi) const {
  return double(material(phi));
}

Rgb_colour Watermelon_texture_3::colour(const Point_3& phi) const {
  const Fruit_material m = material(phi);
  const Point_3 q = (phi - c_).cwiseQuotient(a_);
  switch (m) {
  case Fruit_material::OUTSIDE:
  case Fruit_material::SKIN: {
    int axis = 0;
    a_.maxCoeff(&axis);
    const double t = std::atan2(q[(axis + 2) % 3], q[(axis + 1) % 3]);
    const bool dark = std::sin(12 * t + 1.5 * std::sin(3 * M_PI * q[axis])) > 0;
    return dark ? rgb(28, 88, 32) : rgb(110, 170, 62);
  }
  case Fruit_material::LAYER:
    return rgb(236, 244, 208);
  case Fruit_material::SEED:
    return rgb(22, 16, 12);
  default: {
    const double rho = q.norm();
    return scaled(rgb(222, 44, 56),
                  0.92 + 0.1 * rho + 0.05 * hash_noise(phi, 0.02 * a_.minCoeff()));
  }
  }
}

// ---- kiwi ---------------------------------------------------------------------------------

Kiwi_texture_3::Kiwi_texture_3(const Point_3& lo, const Point_3& hi, unsigned seed, int seed_count)
    : c_(0.5 * (lo + hi)), a_(0.5 * (hi - lo)), axis_(0) {
  require_box(lo, hi);
  if (seed_count < 0) throw Error(Error_code::INVALID_PARAMETER, "kiwi: seed_count < 0");
  a_.maxCoeff(&axis_);
  const int i1 = (axis_ + 1) % 3, i2 = (axis_ + 2) % 3;
  const double s = std::min(a_[i1], a_[i2]);
  std::mt19937 gen(seed);
  std::uniform_real_distribution<double> angle(0, 2 * M_PI), along(-0.55, 0.55), ring(0.3, 0.4);
  for (int attempt = 0; int(seeds_.size()) < seed_count && attempt < 100000; ++attempt) {
    const double t = angle(gen), x = along(gen), r = ring(gen);
    Point_3 q = Point_3::Zero();
    q[axis_] = x;
    q[i1] = r * std::cos(t);
    q[i2] = r * std::sin(t);
    const Point_3 p = c_ + a_.cwiseProduct(q);
    if (!far_from_all(seeds_, p, 0.19 * s)) continue;
    Point_3 radial = Point_3::Zero();
    radial[i1] = std::cos(t);
    radial[i2] = std::sin(t);
    seeds_.push_back(oriented_seed(p, radial, 0.09 * s, 0.045 * s, 0.03 * s));
  }
}

Fruit_material Kiwi_texture_3::material(const Point_3& phi) const {
  const Point_3 q = (phi - c_).cwiseQuotient(a_);
  const double rho = q.norm();
  if (rho > 1.0) return Fruit_material::OUTSIDE;
  if (rho > 0.96) return Fruit_material::SKIN;
  const double x = q[axis_];
  const double rp = std::hypot(q[(axis_ + 1) % 3], q[(axis_ + 2) % 3]);
  if ((rp / 0.22) * (rp / 0.22) + (x / 0.8) * (x / 0.8) < 1) return Fruit_material::CORE;
  if (rp > 0.2 && rp < 0.5 && seed_at(phi) >= 0) return Fruit_material::SEED;
  return Fruit_material::FLESH;
}

double Kiwi_texture_3::value(const Point_3& phi) const {
  return double(material(phi));
}

Rgb_colour Kiwi_texture_3::colour(const Point_3& phi) const {
  const Point_3 q = (phi - c_).cwiseQuotient(a_);
  switch (material(phi)) {
  case Fruit_material::OUTSIDE:
  case Fruit_material::SKIN:
    return scaled(rgb(122, 84, 44), 0.8 + 0.4 * hash_noise(phi, 0.015 * a_.minCoeff()));
  case Fruit_material::CORE:
    return rgb(242, 240, 214);
  case Fruit_material::SEED:
    return rgb(18, 14, 10);
  default: {
    const double t = std::atan2(q[(axis_ + 2) % 3], q[(axis_ + 1) % 3]);
    const double rp = std::hypot(q[(axis_ + 1) % 3], q[(axis_ + 2) % 3]);
    const bool streak = rp > 0.25 && rp < 0.75 && std::cos(36 * t + 4 * rp) > 0.85;
    return streak ? rgb(178, 220, 104) : scaled(rgb(118, 184, 48), 1.05 - 0.2 * rp);
  }
  }
}

// ---- volume -------------------------------------------------------------------------------

Volume_texture_3::Volume_texture_3(Volume_3 volume, const Point_3& lo, const Point_3& hi)
    : v_(std::move(volume)), lo_(lo), hi_(hi) {
  require_box(lo, hi);
  if (v_.number_of_voxels() == 0 || v_.data.size() != v_.number_of_voxels())
    throw Error(Error_code::INVALID_PARAMETER, "volume texture: empty volume");
  window_ = percentile_window(v_);
}

double Volume_texture_3::value(const Point_3& phi) const {
  double t[3];
  int i0[3];
  for (int k = 0; k < 3; ++k) {
    const double x = (phi[k] - lo_[k]) / (hi_[k] - lo_[k]) * (v_.dims[k] - 1);
    if (!(x >= 0 && x <= v_.dims[k] - 1)) return std::numeric_limits<double>::quiet_NaN();
    i0[k] = std::min(int(x), std::max(v_.dims[k] - 2, 0));
    t[k] = v_.dims[k] > 1 ? x - i0[k] : 0.0;
  }
  double r = 0;
  for (int c = 0; c < 8; ++c) {
    double w = 1;
    int idx[3];
    for (int k = 0; k < 3; ++k) {
      const int b = (c >> k) & 1;
      w *= b ? t[k] : 1 - t[k];
      idx[k] = std::min(i0[k] + b, v_.dims[k] - 1);
    }
    if (w != 0) r += w * v_(idx[0], idx[1], idx[2]);
  }
  return r;
}

Rgb_colour Volume_texture_3::colour(const Point_3& phi) const {
  const double v = value(phi);
  if (!std::isfinite(v)) return invalid_value_colour;
  const double g = std::clamp((v - window_.first) / (window_.second - window_.first), 0.0, 1.0);
  const std::uint8_t b = std::uint8_t(std::lround(255 * g));
  return Rgb_colour{b, b, b};
}

std::unique_ptr<Solid_texture_3> make_solid_texture(const std::string& name, const Point_3& lo,
                                                    const Point_3& hi, unsigned seed) {
  if (name == "watermelon") return std::make_unique<Watermelon_texture_3>(lo, hi, seed);
  if (name == "kiwi") return std::make_unique<Kiwi_texture_3>(lo, hi, seed);
  return std::make_unique<Volume_texture_3>(read_volume(name), lo, hi);
}

} // namespace Lens4D
} // namespace CGAL
