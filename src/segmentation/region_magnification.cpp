// Copyright (c) 2026 CGAL_Lens4D developers.
// SPDX-License-Identifier: LGPL-3.0-or-later

#include <CGAL_Lens4D/region_magnification.h>

#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>
#include <functional>
#include <set>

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

} // namespace Lens4D
} // namespace CGAL
