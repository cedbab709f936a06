// Copyright (c) 2026 CGAL_Lens4D developers.
// SPDX-License-Identifier: LGPL-3.0-or-later
//
// Internal (src/volume): the scanline rasterizer of deformed cells shared by the resampling and
// the pictures' fields, and the volume-sized buffers they fill. Included by one .cpp each of the
// volume area; everything is in an unnamed namespace.

#ifndef CGAL_LENS4D_SRC_VOLUME_RASTERIZATION_H
#define CGAL_LENS4D_SRC_VOLUME_RASTERIZATION_H

#include <CGAL_Lens4D/Deformation_3.h>
#include <CGAL_Lens4D/Error.h>

#include "../internal/fresh_buffer.h"

#include <Eigen/Dense>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <exception>
#include <limits>
#include <thread>
#include <vector>

namespace CGAL {
namespace Lens4D {
namespace internal {
/// The most threads the rasterizer may use (set_maximum_volume_threads(); 0: the hardware's).
int maximum_volume_threads();
} // namespace internal

// ---- rasterization ---------------------------------------------------------------------------

namespace {

// The rounding below is std::ceil / std::floor / std::round / std::lround done with a truncating
// conversion (a libm call each otherwise, without SSE4.1, which dominated the per-voxel cost);
// every result equals the std:: function's on the ranges where it is used.

// max(lo, ceil(x)), or hi + 1 when x > hi (an empty range); lo >= 0. NaN gives hi + 1.
inline int ceil_at_least(double x, int lo, int hi) {
  if (!(x <= hi)) return hi + 1;
  if (x <= lo) return lo;
  const int t = int(x); // x > lo >= 0: truncation is floor
  return t < x ? t + 1 : t;
}

// min(hi, floor(x)), or lo - 1 when x < lo (an empty range); lo >= 0. NaN gives lo - 1.
inline int floor_at_most(double x, int lo, int hi) {
  if (!(x >= lo)) return lo - 1;
  if (x >= hi) return hi;
  return int(x); // x >= lo >= 0
}

void check_grid(const Deformation_3& d) {
  if (d.points.size() != d.texture.size() || d.points.empty() || d.cells.empty())
    throw Error(Error_code::INVALID_MESH,
                "the deformation is empty or its points and texture differ in size");
  for (int a = 0; a < 3; ++a)
    if (d.dims[a] < 1)
      throw Error(Error_code::INVALID_PARAMETER, "the deformation's grid has no voxel");
}

// The six edges of a deformed cell, for the y-range of its cross-section by a slice z = k (the
// cross-section's vertices lie on the edges). An edge whose z-range (widened by far more than
// the tolerance) misses k is skipped before its division; the others give exactly the values of
// the plain loop over the six edges.
struct Cell_edges {
  const Point_3* p[6];
  const Point_3* r[6];
  double zlo[6], zhi[6];
  Cell_edges(const std::vector<Point_3>& q, const Cell& c) {
    static const int edge[6][2] = {{0, 1}, {0, 2}, {0, 3}, {1, 2}, {1, 3}, {2, 3}};
    for (int e = 0; e < 6; ++e) {
      p[e] = &q[c[edge[e][0]]];
      r[e] = &q[c[edge[e][1]]];
      const double a = (*p[e])[2], b = (*r[e])[2];
      const double margin = 1e-6 + 1e-8 * std::abs(b - a);
      zlo[e] = std::min(a, b) - margin;
      zhi[e] = std::max(a, b) + margin;
    }
  }
  void y_range(int k, double eps, double& ylo, double& yhi) const {
    ylo = std::numeric_limits<double>::infinity();
    yhi = -ylo;
    for (int e = 0; e < 6; ++e) {
      if (k < zlo[e] || k > zhi[e]) continue;
      const Point_3 &pe = *p[e], &re = *r[e];
      const double dz = re[2] - pe[2];
      if (std::abs(dz) < 1e-300) {
        if (std::abs(pe[2] - k) <= eps) {
          ylo = std::min({ylo, pe[1], re[1]});
          yhi = std::max({yhi, pe[1], re[1]});
        }
        continue;
      }
      const double t = (k - pe[2]) / dz;
      if (t < -eps || t > 1 + eps) continue;
      const double y = pe[1] + std::min(1.0, std::max(0.0, t)) * (re[1] - pe[1]);
      ylo = std::min(ylo, y);
      yhi = std::max(yhi, y);
    }
  }
};

// One row of voxels of a deformed cell: voxels i = ib..ie of row (j, k), first voxel at linear
// index `idx`; the barycentric coordinates of voxel i are lambda_m = a[m] + b[m] * i (m = 1..3,
// the vertices c[1..3]) and lambda_0 = 1 - lambda_1 - lambda_2 - lambda_3.
struct Span {
  std::size_t idx;
  int ib, ie, cell;
  int slab; // the slab (thread) of rasterize_spans this row is in
  Eigen::Vector3d a, b;
};

// The deformed points in voxel-index coordinates of the deformation's grid.
std::vector<Point_3> points_in_voxels(const Deformation_3& d) {
  const Eigen::Matrix4d W = d.voxel_to_world.inverse();
  std::vector<Point_3> q(d.points.size());
  for (std::size_t i = 0; i < q.size(); ++i)
    q[i] = (W * d.points[i].homogeneous()).head<3>();
  return q;
}

// Rasterizes, in cell order, every deformed cell by scanlines of its voxel box, restricted to the
// slices kb <= k < ke; for each row of a cell, span(s) is called once and returns the per-voxel
// functor g, called as g(idx, i) for each voxel of the row not claimed by an earlier cell (each
// voxel centre is visited once, by the first cell that contains it). Returns the number of voxels
// visited. A voxel's cell and values depend only on the cells, never on the slab: slabs that
// cover the grid give exactly the whole grid's result, whatever their number.
template <typename Span_functor>
std::size_t rasterize_slab(const Deformation_3& d, const std::vector<Point_3>& q, char* claimed,
                           int slab, int kb, int ke, Span_functor& span) {
  const int nx = d.dims[0], ny = d.dims[1], nz = d.dims[2];
  std::size_t visited = 0;
  const double eps = 1e-9;
  Span s;
  s.slab = slab;
  for (std::size_t ci = 0; ci < d.cells.size(); ++ci) {
    const Cell& c = d.cells[ci];
    Point_3 lo = q[c[0]], hi = q[c[0]];
    for (int k = 1; k < 4; ++k) {
      lo = lo.cwiseMin(q[c[k]]);
      hi = hi.cwiseMax(q[c[k]]);
    }
    const int k0 = std::max(kb, ceil_at_least(lo[2] - eps, 0, nz - 1)),
              k1 = std::min(ke - 1, floor_at_most(hi[2] + eps, 0, nz - 1));
    if (k0 > k1) continue; // not in this slab (or in no slice)
    Eigen::Matrix3d D;
    D << q[c[1]] - q[c[0]], q[c[2]] - q[c[0]], q[c[3]] - q[c[0]];
    const double det = D.determinant();
    if (!(std::abs(det) > 1e-14 * D.colwise().norm().prod()))
      continue; // flat cell: covers no volume
    const Eigen::Matrix3d T = D.inverse();
    const int j0 = ceil_at_least(lo[1] - eps, 0, ny - 1),
              j1 = floor_at_most(hi[1] + eps, 0, ny - 1);
    const int i0 = ceil_at_least(lo[0] - eps, 0, nx - 1),
              i1 = floor_at_most(hi[0] + eps, 0, nx - 1);
    if (i0 > i1 || j0 > j1) continue;
    // lambda_m(i, j, k) = a_m + b_m i + c_m j + e_m k for m = 1..3, lambda_0 = 1 - sum
    const Eigen::Vector3d b = T.col(0), cj = T.col(1), ck = T.col(2);
    const Eigen::Vector3d base = -(T * q[c[0]]);
    const double b0 = -b.sum();
    double inv_b[4];
    for (int m = 0; m < 4; ++m) {
      const double bm = m < 3 ? b[m] : b0;
      inv_b[m] = bm != 0 ? 1.0 / bm : 0.0;
    }
    s.cell = int(ci);
    s.b = b;
    const Cell_edges edges(q, c);
    for (int k = k0; k <= k1; ++k) {
      double ylo, yhi;
      edges.y_range(k, eps, ylo, yhi);
      const int jb = ceil_at_least(ylo - eps, j0, j1), je = floor_at_most(yhi + eps, j0, j1);
      const Eigen::Vector3d ak = base + double(k) * ck;
      for (int j = jb; j <= je; ++j) {
        const Eigen::Vector3d a = ak + double(j) * cj;
        const double a0 = 1.0 - a.sum();
        double from = i0, to = i1;
        const double am[4] = {a[0], a[1], a[2], a0}, bm[4] = {b[0], b[1], b[2], b0};
        for (int m = 0; m < 4; ++m) {
          if (bm[m] > 0)
            from = std::max(from, (-eps - am[m]) * inv_b[m]);
          else if (bm[m] < 0)
            to = std::min(to, (-eps - am[m]) * inv_b[m]);
          else if (am[m] < -eps)
            to = -1;
        }
        const int ib = ceil_at_least(from, i0, i1), ie = floor_at_most(to, i0, i1);
        if (ib > ie) continue;
        s.idx = std::size_t(ib) + std::size_t(nx) * (std::size_t(j) + std::size_t(ny) * k);
        s.ib = ib;
        s.ie = ie;
        s.a = a;
        auto voxel = span(s);
        std::size_t idx = s.idx;
        for (int i = ib; i <= ie; ++i, ++idx) {
          if (claimed[idx]) continue;
          claimed[idx] = 1;
          ++visited;
          voxel(idx, i);
        }
      }
    }
  }
  return visited;
}

// Runs f(slab, kb, ke) for `slabs` consecutive ranges of [0, nz), slab 0 on the calling thread
// and each other on its own thread; an exception of a slab is rethrown after all have ended.
template <typename F>
void run_slabs(int nz, int slabs, const F& f) {
  slabs = std::max(1, std::min(slabs, nz));
  const auto begin = [&](int s) { return int((long long)(nz)*s / slabs); };
  std::vector<std::exception_ptr> errors(static_cast<std::size_t>(slabs));
  std::vector<std::thread> threads;
  for (int s = 1; s < slabs; ++s)
    threads.emplace_back([&, s] {
      try {
        f(s, begin(s), begin(s + 1));
      } catch (...) {
        errors[std::size_t(s)] = std::current_exception();
      }
    });
  try {
    f(0, 0, begin(1));
  } catch (...) {
    errors[0] = std::current_exception();
  }
  for (std::thread& t : threads)
    t.join();
  for (const std::exception_ptr& e : errors)
    if (e) std::rethrow_exception(e);
}

// The number of slabs (threads) for a grid of n voxels: one below 2^18 voxels.
int slabs_for(std::size_t n) {
  if (n < (std::size_t(1) << 18)) return 1;
  const int hw = std::max(1, int(std::thread::hardware_concurrency()));
  const int m = internal::maximum_volume_threads();
  return std::min(m > 0 ? m : hw, 8);
}

// Rasterizes every deformed cell (see rasterize_slab) on `slabs` slabs of the grid, in parallel
// (0: slabs_for() the grid); make_span(slab) gives the span functor of a slab. The result does
// not depend on the slabs.
template <typename Make_span>
std::size_t rasterize_spans(const Deformation_3& d, int slabs, Make_span&& make_span) {
  check_grid(d);
  const std::vector<Point_3> q = points_in_voxels(d);
  std::vector<char> done;
  assign_fresh(done, std::size_t(d.dims[0]) * d.dims[1] * d.dims[2], char(0));
  if (slabs <= 0) slabs = slabs_for(done.size());
  slabs = std::max(1, std::min(slabs, d.dims[2]));
  std::vector<std::size_t> visited(std::size_t(slabs), 0);
  run_slabs(d.dims[2], slabs, [&](int slab, int kb, int ke) {
    auto span = make_span(slab);
    visited[std::size_t(slab)] = rasterize_slab(d, q, done.data(), slab, kb, ke, span);
  });
  std::size_t total = 0;
  for (std::size_t v : visited)
    total += v;
  return total;
}

// The barycentric interpolation of a per-vertex 3-vector `attr` along the row of span s: at
// voxel i of the row, lambda_m = a_m + b_m i (m = 1..3), lambda_0 = 1 - the others.
struct Row_interpolant {
  Point_3 A0, A1, A2, A3;
  Eigen::Vector3d a, b;
  Row_interpolant(const Deformation_3& d, const std::vector<Point_3>& attr, const Span& s)
      : a(s.a), b(s.b) {
    const Cell& c = d.cells[std::size_t(s.cell)];
    A0 = attr[c[0]];
    A1 = attr[c[1]];
    A2 = attr[c[2]];
    A3 = attr[c[3]];
  }
  Point_3 operator()(int i) const {
    const double l1 = a[0] + b[0] * i, l2 = a[1] + b[1] * i, l3 = a[2] + b[2] * i;
    const double l0 = 1.0 - l1 - l2 - l3;
    return Point_3(l0 * A0 + l1 * A1 + l2 * A2 + l3 * A3);
  }
};

// Visits every voxel centre in a deformed cell once; `attr` is a per-vertex 3-vector that is
// interpolated barycentrically and handed to f together with the voxel index and the cell. With
// slabs != 1, f is called from several threads at once (on distinct voxels).
template <typename F>
std::size_t rasterize(const Deformation_3& d, const std::vector<Point_3>& attr, int slabs, F&& f) {
  return rasterize_spans(d, slabs, [&](int) {
    return [&](const Span& s) {
      const Row_interpolant phi(d, attr, s);
      const int cell = s.cell;
      return [&f, phi, cell](std::size_t idx, int i) { f(idx, cell, phi(i)); };
    };
  });
}

} // namespace

} // namespace Lens4D
} // namespace CGAL

#endif // CGAL_LENS4D_SRC_VOLUME_RASTERIZATION_H
