// Copyright (c) 2026 CGAL_Lens4D developers.
// SPDX-License-Identifier: LGPL-3.0-or-later

#include <CGAL_Lens4D/Object_lens_3.h>
#include <CGAL_Lens4D/region_magnification.h>

#include <Eigen/Eigenvalues>
#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>
#include <functional>
#include <set>
#include <sstream>

namespace CGAL {
namespace Lens4D {

namespace {
[[noreturn]] void fail(Error_code c, const std::string& m) {
  throw Error(c, m);
}
} // namespace

double Region_magnification::linear() const {
  return std::cbrt(volume_ratio());
}

std::size_t count_label_voxels(const Volume_3& labels, const std::vector<int>& ids) {
  const std::set<int> want(ids.begin(), ids.end());
  std::size_t n = 0;
  for (double v : labels.data)
    n += want.count(int(std::lround(v))) != 0;
  return n;
}

// ---- zoom of a region --------------------------------------------------------------------------

Region_magnification measure_region_magnification(const Deformation_3& d,
                                                  const std::function<bool(const Point_3&)>& inside,
                                                  int n) {
  if (n < 1) fail(Error_code::INVALID_PARAMETER, "samples_per_axis must be >= 1");
  if (d.cells.empty() || d.points.size() != d.texture.size())
    fail(Error_code::INVALID_MESH, "the deformation is empty or inconsistent");
  // n^3 cube samples mapped to the simplex by sorting coordinates (measure preserving)
  std::vector<std::array<double, 4>> bary;
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j)
      for (int k = 0; k < n; ++k) {
        double x[3] = {(i + 0.5) / n, (j + 0.5) / n, (k + 0.5) / n};
        std::sort(x, x + 3, std::greater<double>());
        bary.push_back({{1 - x[0], x[0] - x[1], x[1] - x[2], x[2]}});
      }
  Region_magnification r;
  for (const Cell& c : d.cells) {
    const Point_3 *t[4], *p[4];
    for (int k = 0; k < 4; ++k) {
      t[k] = &d.texture[c[k]];
      p[k] = &d.points[c[k]];
    }
    int in = 0;
    for (const auto& b : bary)
      in += inside(b[0] * *t[0] + b[1] * *t[1] + b[2] * *t[2] + b[3] * *t[3]);
    if (!in) continue;
    const double f = double(in) / double(bary.size());
    r.input_volume += f * std::abs(signed_volume(*t[0], *t[1], *t[2], *t[3]));
    r.output_volume += f * std::abs(signed_volume(*p[0], *p[1], *p[2], *p[3]));
    ++r.cells;
  }
  return r;
}

Region_magnification measure_object_magnification(const Deformation_3& d, const Volume_3& labels,
                                                  const std::vector<int>& ids, int n) {
  const std::set<int> want(ids.begin(), ids.end());
  std::vector<char> in(labels.data.size());
  for (std::size_t i = 0; i < in.size(); ++i)
    in[i] = want.count(int(std::lround(labels.data[i]))) != 0;
  const Eigen::Matrix4d W = labels.world_to_voxel();
  return measure_region_magnification(
      d,
      [&](const Point_3& p) {
        const Eigen::Vector3d u = (W * p.homogeneous()).head<3>();
        int q[3];
        for (int a = 0; a < 3; ++a) {
          q[a] = int(std::lround(u[a]));
          if (q[a] < 0 || q[a] >= labels.dims[a]) return false;
        }
        return in[labels.index(q[0], q[1], q[2])] != 0;
      },
      n);
}

// ---- moment ellipsoids and shape change ---------------------------------------------------------

Object_moments measure_object_moments(const Volume_3& labels, const std::vector<int>& ids) {
  const std::set<int> want(ids.begin(), ids.end());
  Object_moments m;
  Eigen::Vector3d sum = Eigen::Vector3d::Zero();
  Eigen::Matrix3d sum2 = Eigen::Matrix3d::Zero();
  for (int k = 0; k < labels.dims[2]; ++k)
    for (int j = 0; j < labels.dims[1]; ++j)
      for (int i = 0; i < labels.dims[0]; ++i)
        if (want.count(int(std::lround(labels(i, j, k))))) {
          const Eigen::Vector3d p = labels.world_of_voxel(i, j, k);
          sum += p;
          sum2 += p * p.transpose();
          ++m.voxels;
        }
  if (m.voxels == 0) fail(Error_code::INVALID_PARAMETER, "the object has no voxel: no moments");
  const double n = double(m.voxels);
  m.volume = n * labels.spacing[0] * labels.spacing[1] * labels.spacing[2];
  m.centroid = sum / n;
  const Eigen::Matrix3d cov = sum2 / n - m.centroid * m.centroid.transpose();
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> es(cov);
  for (int a = 0; a < 3; ++a) { // ascending eigenvalues -> largest first
    m.semi_axes[a] = std::sqrt(5.0 * std::max(0.0, es.eigenvalues()[2 - a]));
    m.axes.col(a) = es.eigenvectors().col(2 - a);
  }
  return m;
}

Object_shape_change object_shape_change(const Object_moments& before, const Object_moments& after) {
  Object_shape_change c;
  c.volume_ratio = before.volume > 0 ? after.volume / before.volume : 0.0;
  for (int a = 0; a < 3; ++a)
    c.axis_ratios[a] = before.semi_axes[a] > 0 ? after.semi_axes[a] / before.semi_axes[a] : 0.0;
  c.spread =
      c.axis_ratios.minCoeff() > 0 ? c.axis_ratios.maxCoeff() / c.axis_ratios.minCoeff() : 0.0;
  return c;
}

Object_cell_distortion measure_object_cell_distortion(const Deformation_3& d,
                                                      const Volume_3& labels,
                                                      const std::vector<int>& ids) {
  if (d.cell_distortion.size() != d.cells.size())
    fail(Error_code::INVALID_MESH, "the deformation has no per-cell distortion");
  const std::set<int> want(ids.begin(), ids.end());
  Object_cell_distortion r;
  double sum = 0;
  for (std::size_t c = 0; c < d.cells.size(); ++c) {
    const Cell& cell = d.cells[c];
    const Point_3 g =
        0.25 * (d.texture[cell[0]] + d.texture[cell[1]] + d.texture[cell[2]] + d.texture[cell[3]]);
    const Eigen::Vector3d u = labels.voxel_of_world(g);
    int q[3];
    bool in = true;
    for (int a = 0; a < 3 && in; ++a) {
      q[a] = int(std::lround(u[a]));
      in = q[a] >= 0 && q[a] < labels.dims[a];
    }
    if (!in || !want.count(int(std::lround(labels(q[0], q[1], q[2]))))) continue;
    if (!(d.cell_distortion[c] > 0)) continue; // degenerate in phi
    ++r.cells;
    sum += d.cell_distortion[c];
    r.max = std::max(r.max, d.cell_distortion[c]);
  }
  r.mean = r.cells ? sum / double(r.cells) : 0.0;
  return r;
}

// ---- the height for a requested ratio ---------------------------------------------------------

double search_lens_height(const std::function<double(double)>& ratio, double target,
                          double first_height, double tolerance, int max_evaluations,
                          int* evaluations, double* reached) {
  if (!(target > 1) || !std::isfinite(target))
    fail(Error_code::INVALID_PARAMETER, "the requested ratio must be finite and > 1");
  if (!(first_height > 0) || !(tolerance > 0) || max_evaluations < 1)
    fail(Error_code::INVALID_PARAMETER,
         "the height search needs a first height > 0, a tolerance > 0 and >= 1 evaluation");
  int n = 0;
  double lo = 0, rlo = 1, hi = -1, rhi = 0; // ratio(0) = 1: no lens
  double h = first_height;
  const double lt = std::log(target);
  while (n < max_evaluations) {
    const double r = ratio(h);
    ++n;
    if (evaluations) *evaluations = n;
    if (reached) *reached = r;
    if (std::abs(r / target - 1) <= tolerance) return h;
    if (r < target) {
      if (h > lo && r < rlo)
        fail(Error_code::MAGNIFICATION_OUT_OF_REACH,
             "the ratio stopped increasing with the height");
      lo = h;
      rlo = r;
    } else {
      hi = h;
      rhi = r;
    }
    if (hi < 0) {
      h *= 2; // not bracketed yet
      continue;
    }
    // secant on log ratio between the bracket's ends, kept inside the bracket
    const double a = std::log(std::max(rlo, 1e-12)), b = std::log(rhi);
    double next = b > a ? lo + (lt - a) * (hi - lo) / (b - a) : 0.5 * (lo + hi);
    const double w = hi - lo;
    if (!(next > lo + 0.05 * w && next < hi - 0.05 * w)) next = 0.5 * (lo + hi);
    h = next;
  }
  std::ostringstream s;
  s << "the requested ratio " << target << " was not reached within " << tolerance * 100 << "% in "
    << max_evaluations << " evaluations";
  fail(Error_code::MAGNIFICATION_OUT_OF_REACH, s.str());
}

} // namespace Lens4D
} // namespace CGAL
