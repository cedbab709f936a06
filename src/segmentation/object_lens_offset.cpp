// Copyright (c) 2026 CGAL_Lens4D developers.
// SPDX-License-Identifier: LGPL-3.0-or-later
//
// The offset lens of a segmented object: a flat top on the object and a fall-off band of
// constant width around it (the Euclidean distance, or the band's harmonic coordinate).

#include "object_lens_common.h"

#include <CGAL_Lens4D/Object_lens_3.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <set>
#include <sstream>

namespace CGAL {
namespace Lens4D {
namespace {

// The squared Euclidean distance transform along one line (Felzenszwalb and Huttenlocher's lower
// envelope of parabolas): d[p] = min_q ((p - q) s)^2 + f[q], in place; f = inf where no seed.
void distance_line(std::vector<double>& f, double s, std::vector<double>& d, std::vector<int>& v,
                   std::vector<double>& z) {
  const int n = int(f.size());
  const double inf = std::numeric_limits<double>::infinity();
  int k = -1;
  for (int q = 0; q < n; ++q) {
    if (!(f[q] < inf)) continue;
    double x = -inf;
    while (k >= 0) {
      const int r = v[k];
      x = ((f[q] + q * q * s * s) - (f[r] + r * r * s * s)) / (2 * s * s * (q - r));
      if (x > z[k]) break;
      --k;
    }
    ++k;
    v[k] = q;
    z[k] = k == 0 ? -inf : x;
  }
  if (k < 0) return; // no seed on this line
  int j = 0;
  for (int p = 0; p < n; ++p) {
    while (j < k && z[j + 1] < p)
      ++j;
    const double dp = (p - v[j]) * s;
    d[p] = dp * dp + f[v[j]];
  }
  for (int p = 0; p < n; ++p)
    f[p] = d[p];
}

// The distance (mm) from every voxel centre of an n[0] x n[1] x n[2] grid of spacing s to the
// nearest voxel with seed[x] != 0 (infinite without seeds).
std::vector<double> distance_transform(const std::vector<char>& seed, const std::array<int, 3>& n,
                                       const std::array<double, 3>& s) {
  const double inf = std::numeric_limits<double>::infinity();
  std::vector<double> g(seed.size());
  for (std::size_t x = 0; x < seed.size(); ++x)
    g[x] = seed[x] ? 0.0 : inf;
  const std::size_t stride[3] = {1, std::size_t(n[0]), std::size_t(n[0]) * n[1]};
  for (int a = 0; a < 3; ++a) {
    const int b = (a + 1) % 3, c = (a + 2) % 3;
    std::vector<double> f(n[a]), d(n[a]), z(n[a] + 1);
    std::vector<int> v(n[a]);
    for (int j = 0; j < n[c]; ++j)
      for (int i = 0; i < n[b]; ++i) {
        const std::size_t base = i * stride[b] + j * stride[c];
        for (int p = 0; p < n[a]; ++p)
          f[p] = g[base + p * stride[a]];
        distance_line(f, s[a], d, v, z);
        for (int p = 0; p < n[a]; ++p)
          g[base + p * stride[a]] = f[p];
      }
  }
  for (double& x : g)
    x = std::sqrt(x);
  return g;
}

// Laplace's equation on the band 0 < x < 1 (x: the initial guess, fixed where it is 0 or 1), by
// successive over-relaxation with the grid's spacing, until the largest change is below 1e-5.
void harmonic_band(std::vector<float>& x, const std::array<int, 3>& n,
                   const std::array<double, 3>& s) {
  const double w[3] = {1 / (s[0] * s[0]), 1 / (s[1] * s[1]), 1 / (s[2] * s[2])};
  const std::size_t stride[3] = {1, std::size_t(n[0]), std::size_t(n[0]) * n[1]};
  std::vector<std::size_t> free;
  for (int k = 1; k + 1 < n[2]; ++k)
    for (int j = 1; j + 1 < n[1]; ++j)
      for (int i = 1; i + 1 < n[0]; ++i) {
        const std::size_t c = i + stride[1] * j + stride[2] * k;
        if (x[c] > 0 && x[c] < 1) free.push_back(c);
      }
  const double total = 2 * (w[0] + w[1] + w[2]);
  for (int it = 0; it < 2000; ++it) {
    double change = 0;
    for (std::size_t c : free) {
      double sum = 0;
      for (int a = 0; a < 3; ++a)
        sum += w[a] * (double(x[c - stride[a]]) + x[c + stride[a]]);
      const double next = x[c] + 1.8 * (sum / total - x[c]);
      change = std::max(change, std::abs(next - x[c]));
      x[c] = float(std::min(1.0, std::max(0.0, next)));
    }
    if (change < 1e-5) break;
  }
}

} // namespace

Object_offset_lens_3::Object_offset_lens_3(const Volume_3& labels, const std::vector<int>& ids,
                                           double width, double core_fraction, double core_margin,
                                           bool harmonic, const std::string& name)
    : world_to_voxel_(labels.world_to_voxel()), width_(width), f_(core_fraction),
      margin_(core_margin), harmonic_(harmonic), name_(name) {
  if (!(width > 0) || !std::isfinite(width))
    fail(Error_code::INVALID_PARAMETER, "the offset lens's width must be finite and > 0");
  if (!(core_fraction > 0 && core_fraction < 1))
    fail(Error_code::INVALID_PARAMETER, "the offset lens's core fraction must be in (0, 1)");
  if (!(core_margin >= 0) || !std::isfinite(core_margin))
    fail(Error_code::INVALID_PARAMETER, "the offset lens's core margin must be finite and >= 0");
  if (ids.empty()) fail(Error_code::INVALID_PARAMETER, "no label id given for the offset lens");
  const std::set<int> want(ids.begin(), ids.end());
  std::array<int, 3> lo{{labels.dims[0], labels.dims[1], labels.dims[2]}}, hi{{-1, -1, -1}};
  std::size_t count = 0;
  for (int k = 0; k < labels.dims[2]; ++k)
    for (int j = 0; j < labels.dims[1]; ++j)
      for (int i = 0; i < labels.dims[0]; ++i)
        if (want.count(int(std::lround(labels(i, j, k))))) {
          const int c[3] = {i, j, k};
          for (int a = 0; a < 3; ++a) {
            lo[a] = std::min(lo[a], c[a]);
            hi[a] = std::max(hi[a], c[a]);
          }
          centre_ += labels.world_of_voxel(i, j, k);
          ++count;
        }
  if (count == 0)
    fail(Error_code::INVALID_PARAMETER,
         "the offset lens's label(s) are absent from the label volume");
  centre_ /= double(count);
  frame_ = measure_object_moments(labels, ids).axes;
  const std::array<double, 3>& s = labels.spacing;
  volume_ = double(count) * s[0] * s[1] * s[2];
  for (int a = 0; a < 3; ++a) {
    const int pad = int(std::ceil((width + core_margin) / s[a])) + 3;
    lo_[a] = lo[a] - pad;
    n_[a] = hi[a] + pad - lo_[a] + 1;
  }
  const std::size_t size = std::size_t(n_[0]) * n_[1] * n_[2];
  std::vector<char> in(size, 0), out(size, 1);
  for (int k = 0; k < n_[2]; ++k)
    for (int j = 0; j < n_[1]; ++j)
      for (int i = 0; i < n_[0]; ++i) {
        const int q[3] = {i + lo_[0], j + lo_[1], k + lo_[2]};
        bool grid = true;
        for (int a = 0; a < 3; ++a)
          grid = grid && q[a] >= 0 && q[a] < labels.dims[a];
        const std::size_t x = i + std::size_t(n_[0]) * (j + std::size_t(n_[1]) * k);
        in[x] = grid && want.count(int(std::lround(labels(q[0], q[1], q[2])))) ? 1 : 0;
        out[x] = !in[x];
      }
  // signed distance to the nearest-voxel boundary: half a voxel from the centres' distances
  const double half = 0.5 * std::min({s[0], s[1], s[2]});
  const std::vector<double> to_in = distance_transform(in, n_, s);
  const std::vector<double> to_out = distance_transform(out, n_, s);
  auto sd = std::make_shared<std::vector<float>>(size);
  auto band = std::make_shared<std::vector<float>>(size);
  for (std::size_t x = 0; x < size; ++x) {
    (*sd)[x] = float(in[x] ? half - to_out[x] : to_in[x] - half);
    depth_ = std::max(depth_, double(-(*sd)[x]) + margin_);
    (*band)[x] = float(std::min(1.0, std::max(0.0, ((*sd)[x] - margin_) / width_)));
  }
  if (harmonic_) harmonic_band(*band, n_, s);
  sd_ = sd;
  band_ = band;
  box_lo_ = Point_3::Constant(std::numeric_limits<double>::infinity());
  box_hi_ = -box_lo_;
  for (int c = 0; c < 8; ++c) {
    const Point_3 p =
        labels.world_of_voxel(lo_[0] + (c & 1 ? n_[0] - 1 : 0), lo_[1] + (c & 2 ? n_[1] - 1 : 0),
                              lo_[2] + (c & 4 ? n_[2] - 1 : 0));
    box_lo_ = box_lo_.cwiseMin(p);
    box_hi_ = box_hi_.cwiseMax(p);
  }
}

double Object_offset_lens_3::trilinear(const std::vector<float>& f, const Point_3& p) const {
  const Eigen::Vector3d u = (world_to_voxel_ * p.homogeneous()).head<3>();
  double x[3];
  int q[3];
  for (int a = 0; a < 3; ++a) {
    x[a] = u[a] - lo_[a];
    if (!(x[a] >= 0 && x[a] <= n_[a] - 1)) return std::numeric_limits<double>::quiet_NaN();
    q[a] = std::min(n_[a] - 2, int(x[a]));
    x[a] -= q[a];
  }
  double v = 0;
  for (int c = 0; c < 8; ++c) {
    const int i = q[0] + (c & 1), j = q[1] + (c >> 1 & 1), k = q[2] + (c >> 2 & 1);
    const double w =
        (c & 1 ? x[0] : 1 - x[0]) * (c & 2 ? x[1] : 1 - x[1]) * (c & 4 ? x[2] : 1 - x[2]);
    v += w * f[i + std::size_t(n_[0]) * (j + std::size_t(n_[1]) * k)];
  }
  return v;
}

double Object_offset_lens_3::signed_distance(const Point_3& p) const {
  const double d = trilinear(*sd_, p);
  return std::isnan(d) ? width_ + margin_ + 1 : d;
}

double Object_offset_lens_3::normalized_distance(const Point_3& p) const {
  const double d = signed_distance(p) - margin_;
  if (d <= 0) return f_ * std::max(0.0, 1 + d / depth_);
  if (weights_ != Eigen::Vector3d::Ones()) { // the calibrated width W q(u)
    const double q = internal::axis_form(frame_, weights_, p - centre_);
    return f_ + (1 - f_) * std::min(1.0, d / (width_ * q));
  }
  const double b = trilinear(*band_, p);
  return f_ + (1 - f_) * (std::isnan(b) ? 1.0 : std::max(b, 1e-9));
}

Object_offset_lens_3 Object_offset_lens_3::with_axis_weights(const Eigen::Vector3d& w) const {
  Object_offset_lens_3 copy = *this;
  copy.weights_ = internal::checked_axis_weights(w, "offset lens", !harmonic_,
                                                 "the distance band (not the harmonic one)");
  return copy;
}

double Object_offset_lens_3::radius() const {
  return std::cbrt(3 * volume_ / (4 * M_PI)) + width_;
}

bool Object_offset_lens_3::support_box(Point_3& lo, Point_3& hi) const {
  lo = box_lo_;
  hi = box_hi_;
  return true;
}

std::string Object_offset_lens_3::description() const {
  std::ostringstream s;
  s << "object" << (name_.empty() ? "" : " " + name_) << ": offset band " << width_ << " mm (+ "
    << margin_ << " mm), " << volume_ << " mm^3, f=" << f_
    << (harmonic_ ? ", harmonic" : ", distance");
  if (weights_ != Eigen::Vector3d::Ones())
    s << ", axis weights=" << weights_[0] << "/" << weights_[1] << "/" << weights_[2];
  return s.str();
}

namespace internal {

// The constructor's lens of the band width, core margin and band coordinate (validated by
// read_segmentation_options and the constructor), calibrated when the weights are not ones.
Object_offset_lens_3 make_object_offset_lens(const Volume_3& labels, const std::vector<int>& ids,
                                             const Segmentation_options& s,
                                             double plateau_fraction) {
  const Object_offset_lens_3 lens(labels, ids, s.object_band_width, plateau_fraction,
                                  s.object_core_margin, s.object_band == Object_band::HARMONIC,
                                  object_lens_name(ids));
  const Axis_weights_3& w = s.object_band_axis_weights;
  const Eigen::Vector3d weights(w[0], w[1], w[2]);
  return weights == Eigen::Vector3d::Ones() ? lens : lens.with_axis_weights(weights);
}

} // namespace internal

} // namespace Lens4D
} // namespace CGAL
