// Copyright (c) 2026 CGAL_Lens4D developers.
// SPDX-License-Identifier: LGPL-3.0-or-later

#include "internal/cell_locator.h"

#include <Eigen/Dense>

#include <algorithm>
#include <cmath>

namespace CGAL {
namespace Lens4D {
namespace internal {

Cell_locator::Cell_locator(const std::vector<Point_3>& points, const std::vector<Cell>& cells,
                           double cells_per_bucket)
    : points_(points), cells_(cells) {
  const auto bb = bounding_box(points);
  lo_ = bb.first;
  const Point_3 ext = (bb.second - bb.first).cwiseMax(Point_3::Constant(1e-300));
  const double vol = ext.prod();
  const double buckets = std::max(1.0, double(cells.size()) / cells_per_bucket);
  const double h = std::cbrt(vol / buckets);
  for (int a = 0; a < 3; ++a) {
    n_[a] = std::max(1, std::min(1024, int(std::ceil(ext[a] / std::max(h, 1e-300)))));
    step_[a] = ext[a] / n_[a];
  }
  const std::size_t nb = std::size_t(n_[0]) * n_[1] * n_[2];
  std::vector<std::size_t> count(nb + 1, 0);
  auto for_buckets = [&](std::size_t ci, auto&& f) {
    const Cell& c = cells_[ci];
    Point_3 a = points_[c[0]], b = a;
    for (int k = 1; k < 4; ++k) {
      a = a.cwiseMin(points_[c[k]]);
      b = b.cwiseMax(points_[c[k]]);
    }
    const auto ia = bucket_of(a), ib = bucket_of(b);
    for (int i = ia[0]; i <= ib[0]; ++i)
      for (int j = ia[1]; j <= ib[1]; ++j)
        for (int k = ia[2]; k <= ib[2]; ++k)
          f((std::size_t(k) * n_[1] + j) * n_[0] + i);
  };
  for (std::size_t ci = 0; ci < cells.size(); ++ci)
    for_buckets(ci, [&](std::size_t b) { ++count[b + 1]; });
  for (std::size_t b = 0; b < nb; ++b)
    count[b + 1] += count[b];
  start_ = count;
  items_.resize(count[nb]);
  for (std::size_t ci = 0; ci < cells.size(); ++ci)
    for_buckets(ci, [&](std::size_t b) { items_[count[b]++] = std::uint32_t(ci); });
}

std::array<int, 3> Cell_locator::bucket_of(const Point_3& p) const {
  std::array<int, 3> r;
  for (int a = 0; a < 3; ++a)
    r[a] = std::max(0, std::min(n_[a] - 1, int(std::floor((p[a] - lo_[a]) / step_[a]))));
  return r;
}

std::array<double, 4> Cell_locator::barycentric(std::size_t ci, const Point_3& q) const {
  const Cell& c = cells_[ci];
  Eigen::Matrix3d M;
  for (int k = 0; k < 3; ++k)
    M.col(k) = points_[c[k + 1]] - points_[c[0]];
  const Eigen::Vector3d l = M.partialPivLu().solve(q - points_[c[0]]);
  return {{1.0 - l.sum(), l[0], l[1], l[2]}};
}

long Cell_locator::locate(const Point_3& q, std::array<double, 4>& bary) const {
  if (!q.allFinite()) return -1;
  for (int a = 0; a < 3; ++a)
    if (q[a] < lo_[a] - 1e-9 * step_[a] || q[a] > lo_[a] + n_[a] * step_[a] * (1 + 1e-12))
      return -1;
  const auto i = bucket_of(q);
  const std::size_t b = (std::size_t(i[2]) * n_[1] + i[1]) * n_[0] + i[0];
  for (std::size_t k = start_[b]; k < start_[b + 1]; ++k) {
    const std::array<double, 4> l = barycentric(items_[k], q);
    if (l[0] >= -1e-12 && l[1] >= -1e-12 && l[2] >= -1e-12 && l[3] >= -1e-12) {
      bary = l;
      return long(items_[k]);
    }
  }
  return -1;
}

} // namespace internal
} // namespace Lens4D
} // namespace CGAL
