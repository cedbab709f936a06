// Copyright (c) 2026 CGAL_Lens4D developers.
// SPDX-License-Identifier: LGPL-3.0-or-later
//
// The gauge lens of a segmented object: the distance R(u) from the object's centre to its
// farthest boundary point along each direction of a cube map, and the gauge t / R(u).

#include "object_lens_common.h"

#include <CGAL_Lens4D/Object_lens_3.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <set>
#include <sstream>

namespace CGAL {
namespace Lens4D {

// Cube map: face 2a + (u_a < 0), the other two coordinates divided by |u_a| in [-1, 1], n x n
// nodes per face. Nodes on a face's edge are the same directions as the neighbour's, so the
// bilinear interpolation is continuous across edges.
struct Object_lens_3::Table {
  int n = 0;
  std::vector<double> r; // 6 n^2

  static void face_of(const Point_3& u, int& face, double& s, double& t) {
    int a = 0;
    for (int b = 1; b < 3; ++b)
      if (std::abs(u[b]) > std::abs(u[a])) a = b;
    face = 2 * a + (u[a] < 0);
    const double m = std::abs(u[a]);
    s = u[(a + 1) % 3] / m;
    t = u[(a + 2) % 3] / m;
  }
  static Point_3 direction(int face, double s, double t) {
    const int a = face / 2;
    Point_3 u;
    u[a] = face % 2 ? -1.0 : 1.0;
    u[(a + 1) % 3] = s;
    u[(a + 2) % 3] = t;
    return u.normalized();
  }
  double at(int face, int i, int j) const {
    return r[(std::size_t(face) * n + std::size_t(j)) * n + std::size_t(i)];
  }
  double value(const Point_3& u) const {
    int face;
    double s, t;
    face_of(u, face, s, t);
    const double x = std::min(double(n - 1), std::max(0.0, 0.5 * (s + 1) * (n - 1)));
    const double y = std::min(double(n - 1), std::max(0.0, 0.5 * (t + 1) * (n - 1)));
    const int i = std::min(n - 2, int(x)), j = std::min(n - 2, int(y));
    const double a = x - i, b = y - j;
    return (1 - a) * (1 - b) * at(face, i, j) + a * (1 - b) * at(face, i + 1, j) +
           (1 - a) * b * at(face, i, j + 1) + a * b * at(face, i + 1, j + 1);
  }
};

namespace {

struct Mask {
  std::vector<unsigned char> in;
  std::size_t count = 0;
  Point_3 centroid = Point_3::Zero();
  double reach = 0; // the largest distance from the centroid to an object voxel
};

Mask object_voxels(const Volume_3& labels, const std::vector<int>& ids) {
  if (ids.empty()) fail(Error_code::INVALID_PARAMETER, "no label id given for the object lens");
  const std::set<int> want(ids.begin(), ids.end());
  Mask m;
  m.in.assign(labels.data.size(), 0);
  for (std::size_t x = 0; x < labels.data.size(); ++x)
    if (want.count(int(std::lround(labels.data[x])))) {
      m.in[x] = 1;
      ++m.count;
    }
  if (m.count == 0) {
    std::ostringstream s;
    s << "the object lens's label(s) are absent from the label volume (" << labels.dims[0] << "x"
      << labels.dims[1] << "x" << labels.dims[2] << " voxels)";
    fail(Error_code::INVALID_PARAMETER, s.str());
  }
  for (int k = 0; k < labels.dims[2]; ++k)
    for (int j = 0; j < labels.dims[1]; ++j)
      for (int i = 0; i < labels.dims[0]; ++i)
        if (m.in[labels.index(i, j, k)]) m.centroid += labels.world_of_voxel(i, j, k);
  m.centroid /= double(m.count);
  return m;
}

bool inside(const Volume_3& labels, const Mask& m, const Point_3& p) {
  const Eigen::Vector3d u = labels.voxel_of_world(p);
  int q[3];
  for (int a = 0; a < 3; ++a) {
    q[a] = int(std::lround(u[a]));
    if (q[a] < 0 || q[a] >= labels.dims[a]) return false;
  }
  return m.in[labels.index(q[0], q[1], q[2])] != 0;
}

// The centroid, or the object voxel nearest to it when it is outside the object; and the
// largest distance from it to an object voxel.
Point_3 object_centre(const Volume_3& labels, Mask& m) {
  Point_3 c = m.centroid;
  double best = std::numeric_limits<double>::infinity();
  const bool in = inside(labels, m, c);
  for (int k = 0; k < labels.dims[2]; ++k)
    for (int j = 0; j < labels.dims[1]; ++j)
      for (int i = 0; i < labels.dims[0]; ++i)
        if (m.in[labels.index(i, j, k)]) {
          const Point_3 p = labels.world_of_voxel(i, j, k);
          if (!in && (p - m.centroid).norm() < best) {
            best = (p - m.centroid).norm();
            c = p;
          }
        }
  for (int k = 0; k < labels.dims[2]; ++k)
    for (int j = 0; j < labels.dims[1]; ++j)
      for (int i = 0; i < labels.dims[0]; ++i)
        if (m.in[labels.index(i, j, k)])
          m.reach = std::max(m.reach, (labels.world_of_voxel(i, j, k) - c).norm());
  return c;
}

} // namespace

Object_lens_3::Object_lens_3(const Volume_3& labels, const std::vector<int>& ids,
                             double support_scale, double core_fraction, int directions,
                             const std::string& name, double falloff_exponent, double core_margin,
                             double axial_slope, double height_exponent)
    : k_(support_scale), f_(core_fraction), b_(falloff_exponent), slope_(axial_slope),
      beta_(height_exponent), name_(name) {
  if (!(height_exponent >= 0 && height_exponent <= 2))
    fail(Error_code::INVALID_PARAMETER, "the object lens's height exponent must be in [0, 2]");
  if (height_exponent > 0 && axial_slope != 0)
    fail(Error_code::INVALID_PARAMETER,
         "the object lens's height exponent and axial slope cannot be combined");
  if (!(axial_slope > -1 && axial_slope < 1))
    fail(Error_code::INVALID_PARAMETER, "the object lens's axial slope must be in (-1, 1)");
  if (!(core_margin >= 0) || !std::isfinite(core_margin))
    fail(Error_code::INVALID_PARAMETER, "the object lens's core margin must be finite and >= 0");
  if (!(falloff_exponent >= 0 && falloff_exponent <= 4))
    fail(Error_code::INVALID_PARAMETER, "the object lens's fall-off exponent must be in [0, 4]");
  if (!(support_scale > 1) || !std::isfinite(support_scale))
    fail(Error_code::INVALID_PARAMETER, "the object lens's support scale must be finite and > 1");
  if (!(core_fraction > 0 && core_fraction < 1))
    fail(Error_code::INVALID_PARAMETER, "the object lens's core fraction must be in (0, 1)");
  if (directions < 3)
    fail(Error_code::INVALID_PARAMETER, "the object lens needs >= 3 directions per cube face");
  Mask m = object_voxels(labels, ids);
  centre_ = object_centre(labels, m);
  const Object_moments mo = measure_object_moments(labels, ids);
  axis_ = mo.axes.col(0);
  frame_ = mo.axes;
  semi_axis_ = mo.semi_axes[0];
  volume_ = double(m.count) * labels.spacing[0] * labels.spacing[1] * labels.spacing[2];
  // R(u): the farthest object sample along the ray, + half a step (nearest-voxel boundary)
  const double h = 0.25 * std::min({labels.spacing[0], labels.spacing[1], labels.spacing[2]});
  const double floor = 0.5 * std::min({labels.spacing[0], labels.spacing[1], labels.spacing[2]});
  auto table = std::make_shared<Table>();
  const int n = directions;
  table->n = n;
  table->r.assign(std::size_t(6) * n * n, floor);
  rmin_ = std::numeric_limits<double>::infinity();
  for (int face = 0; face < 6; ++face)
    for (int j = 0; j < n; ++j)
      for (int i = 0; i < n; ++i) {
        const Point_3 u = Table::direction(face, -1 + 2.0 * i / (n - 1), -1 + 2.0 * j / (n - 1));
        double last = -1;
        for (double t = 0; t <= m.reach + 2 * h; t += h)
          if (inside(labels, m, centre_ + t * u)) last = t;
        double& r = table->r[(std::size_t(face) * n + j) * n + i];
        r = std::max(floor, last + 0.5 * h) + core_margin;
        rmin_ = std::min(rmin_, r);
        rmax_ = std::max(rmax_, r);
        rmean_ += r / (6.0 * n * n);
      }
  table_ = table;
  for (double r : table->r)
    reach_ = std::max(reach_, r + width(r));
}

double Object_lens_3::boundary_distance(const Point_3& u) const {
  return table_->value(u);
}

double Object_lens_3::gauge(const Point_3& p) const {
  const Point_3 v = p - centre_;
  const double t = v.norm();
  if (!(t > 0)) return 0.0;
  return t / table_->value(v);
}

double Object_lens_3::width(double r) const {
  return (k_ - 1) * (b_ == 0 ? r : std::pow(r, 1 - b_) * std::pow(rmean_, b_));
}

namespace {
// The plateau profile's step 1 - S(x), S(x) = x^3 (6 x^2 - 15 x + 10), and its inverse on [0, 1].
double smooth_step(double x) {
  return x * x * x * (x * (6 * x - 15) + 10);
}
double inverse_smooth_step(double y) {
  double lo = 0, hi = 1;
  for (int i = 0; i < 48; ++i) {
    const double m = 0.5 * (lo + hi);
    (smooth_step(m) < y ? lo : hi) = m;
  }
  return 0.5 * (lo + hi);
}
} // namespace

double Object_lens_3::normalized_distance(const Point_3& p) const {
  const Point_3 v = p - centre_;
  const double t = v.norm();
  if (!(t > 0)) return 0.0;
  const double r = table_->value(v);
  if (slope_ == 0 && beta_ == 0) return t <= r ? f_ * t / r : f_ + (1 - f_) * (t - r) / width(r);
  if (beta_ > 0) return shaped_distance(v, t, r);
  // the axial slope: relative height (1 - slope |s|) (1 - S(x)), s the position along the long
  // axis over its semi-axis, x the position across the fall-off; the plateau profile's inverse
  const double x = t <= r ? 0.0 : std::min(1.0, (t - r) / width(r));
  const double along = std::abs(v.dot(axis_)) / semi_axis_;
  // a > 0: a ridge (highest at the centre); a < 0: a valley (highest at the object's ends)
  const double top =
      slope_ > 0 ? std::max(0.05, 1 - slope_ * along) : 1 + slope_ * (1 - std::min(1.0, along));
  const double eta = top * (1 - smooth_step(x));
  if (eta >= 1) return f_ * t / r;
  return f_ + (1 - f_) * inverse_smooth_step(1 - eta);
}

// The shape-keeping mode (height exponent beta > 0): the relative height is (R(u) / Rmax)^beta on
// the object's boundary, so that the 4D lift along every direction u is the same profile scaled
// by R(u) (for beta = 1); inside the object it is (t^2 + (1 - g^2) Rmin^2)^(beta / 2) / Rmax^beta,
// which is R(u)^beta on the boundary (g = 1) and Rmin^beta at the centre, smooth there; beyond,
// the boundary's value times the plateau's step over the fall-off. The normalized distance is
// the plateau profile's inverse of that relative height.
double Object_lens_3::shaped_distance(const Point_3& v, double t, double r) const {
  double eta;
  if (t <= r) {
    const double g = t / r;
    eta = std::pow((t * t + (1 - g * g) * rmin_ * rmin_) / (rmax_ * rmax_), 0.5 * beta_) *
          axis_factor(v, g);
  } else {
    const double x = std::min(1.0, (t - r) / width(r));
    eta = std::pow(r / rmax_, beta_) * axis_factor(v, 1.0) * (1 - smooth_step(x));
  }
  if (eta >= 1) return f_ * std::min(1.0, t / r);
  return f_ + (1 - f_) * inverse_smooth_step(1 - eta);
}

// The calibration's factor: g^2 q(u) + (1 - g^2) mean(w) / max(w), q(u) = sum_i w_i (u . e_i)^2 /
// max(w) for the unit direction u of v (1 without calibration).
double Object_lens_3::axis_factor(const Point_3& v, double g) const {
  if (weights_ == Eigen::Vector3d::Ones()) return 1.0;
  const double top = weights_.maxCoeff();
  const double q = internal::axis_form(frame_, weights_, v);
  const double h = std::min(1.0, g * g);
  return h * q + (1 - h) * weights_.mean() / top;
}

Object_lens_3 Object_lens_3::with_axis_weights(const Eigen::Vector3d& weights) const {
  Object_lens_3 copy = *this;
  copy.weights_ = internal::checked_axis_weights(weights, "object lens", beta_ > 0,
                                                 "the shape-keeping mode (height exponent > 0)");
  return copy;
}

double Object_lens_3::radius() const {
  return k_ * std::cbrt(3 * volume_ / (4 * M_PI));
}

bool Object_lens_3::support_box(Point_3& lo, Point_3& hi) const {
  lo = centre_ - Point_3::Constant(reach_);
  hi = centre_ + Point_3::Constant(reach_);
  return true;
}

std::string Object_lens_3::description() const {
  std::ostringstream s;
  s << "object" << (name_.empty() ? "" : " " + name_) << ": gauge about " << str(centre_) << ", "
    << volume_ << " mm^3, R in [" << rmin_ << ", " << rmax_ << "] mm, k=" << k_ << ", f=" << f_
    << ", b=" << b_ << ", slope=" << slope_;
  if (beta_ > 0) s << ", height exponent=" << beta_;
  if (weights_ != Eigen::Vector3d::Ones())
    s << ", axis weights=" << weights_[0] << "/" << weights_[1] << "/" << weights_[2];
  return s.str();
}

// The per-axis calibration's fixed point: the axes' log deviations from their mean divided by
// one slope d dev / d log w (the least-squares secant of the last two runs when it has the sign
// of the initial slope and is not smaller than a tenth of it, else the initial slope); log w
// centred, a step of at most a factor 3; the weights scaled to a largest value 1. A run worse
// than the best so far is followed by the point half way (in log w) back to the best.
Eigen::Vector3d calibrate_object_axis_weights(
    const std::function<Object_shape_change(const Eigen::Vector3d&)>& measure, int iterations,
    double spread_tolerance, double initial_slope, const Eigen::Vector3d& start,
    std::vector<Object_calibration_run>* history) {
  if (iterations < 0 || !(initial_slope != 0) || !std::isfinite(initial_slope))
    fail(Error_code::INVALID_PARAMETER,
         "the object lens's calibration needs iterations >= 0 and a finite initial slope != 0");
  auto centred = [](const Eigen::Vector3d& x) -> Eigen::Vector3d { return x.array() - x.mean(); };
  auto deviation = [&](const Object_shape_change& s) -> Eigen::Vector3d {
    return centred(s.axis_ratios.array().log());
  };
  std::vector<Object_calibration_run> runs;
  Eigen::Vector3d w = start / start.maxCoeff();
  std::size_t best = 0;
  for (int it = 0; it <= iterations; ++it) {
    runs.push_back({w, measure(w)});
    const Object_shape_change& s = runs.back().shape;
    if (s.spread < runs[best].shape.spread) best = runs.size() - 1;
    if (s.spread <= spread_tolerance || it == iterations || !(s.axis_ratios.minCoeff() > 0)) break;
    if (best != runs.size() - 1) { // worse than the best run: back half way to it (in log w)
      const Eigen::Vector3d back = (w.array() * runs[best].weights.array()).sqrt();
      w = back / back.maxCoeff();
      continue;
    }
    double slope = initial_slope;
    if (runs.size() >= 2) {
      const Object_calibration_run& p = runs[runs.size() - 2];
      const Eigen::Vector3d dw = centred(w.array().log()) - centred(p.weights.array().log());
      const double secant = (deviation(s) - deviation(p.shape)).dot(dw) / dw.squaredNorm();
      if (dw.squaredNorm() > 1e-12 && secant / initial_slope >= 0.1) slope = secant;
    }
    Eigen::Vector3d step = -deviation(s) / slope;
    step *= std::min(1.0, std::log(3.0) / step.cwiseAbs().maxCoeff());
    const Eigen::Vector3d next = w.array() * step.array().exp();
    w = next / next.maxCoeff();
  }
  if (history) *history = runs;
  return runs[best].weights;
}

namespace internal {

// The constructor's lens of object_lens_scale and plateau_fraction (validated by
// read_segmentation_options and the constructor), 33 directions, the shape mode's exponent 1.
Object_lens_3 make_object_gauge_lens(const Volume_3& labels, const std::vector<int>& ids,
                                     const Segmentation_options& s, double plateau_fraction,
                                     bool shape) {
  return Object_lens_3(labels, ids, s.object_lens_scale, plateau_fraction, 33,
                       object_lens_name(ids), 0.0, 0.0, 0.0, shape ? 1.0 : 0.0);
}

} // namespace internal

} // namespace Lens4D
} // namespace CGAL
