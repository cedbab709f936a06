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
#include <array>
#include <cmath>
#include <cstdint>
#include <exception>
#include <limits>
#include <thread>
#include <type_traits>
#include <vector>

#if defined(__SSE2__)
#include <emmintrin.h>
#endif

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
// the tolerance) misses k is skipped; the others give the values of the plain loop over the six
// edges, the division by the edge's dz done once per cell as a product by its inverse.
struct Cell_edges {
  double py[6], dy[6], pz[6], inv_dz[6], zlo[6], zhi[6];
  bool flat[6]; // |dz| < 1e-300: the edge lies in a slice
  Cell_edges() = default;
  Cell_edges(const std::vector<Point_3>& q, const Cell& c) {
    static const int edge[6][2] = {{0, 1}, {0, 2}, {0, 3}, {1, 2}, {1, 3}, {2, 3}};
    for (int e = 0; e < 6; ++e) {
      const Point_3 &pe = q[c[edge[e][0]]], &re = q[c[edge[e][1]]];
      const double a = pe[2], b = re[2], dz = b - a;
      const double margin = 1e-6 + 1e-8 * std::abs(dz);
      zlo[e] = std::min(a, b) - margin;
      zhi[e] = std::max(a, b) + margin;
      py[e] = pe[1];
      dy[e] = re[1] - pe[1];
      pz[e] = a;
      flat[e] = std::abs(dz) < 1e-300;
      inv_dz[e] = flat[e] ? 0.0 : 1.0 / dz;
    }
  }
  void y_range(int k, double eps, double& ylo, double& yhi) const {
    ylo = std::numeric_limits<double>::infinity();
    yhi = -ylo;
    for (int e = 0; e < 6; ++e) {
      if (k < zlo[e] || k > zhi[e]) continue;
      if (flat[e]) {
        if (std::abs(pz[e] - k) <= eps) {
          ylo = std::min({ylo, py[e], py[e] + dy[e]});
          yhi = std::max({yhi, py[e], py[e] + dy[e]});
        }
        continue;
      }
      const double t = (k - pz[e]) * inv_dz[e];
      if (t < -eps || t > 1 + eps) continue;
      const double y = py[e] + std::min(1.0, std::max(0.0, t)) * dy[e];
      ylo = std::min(ylo, y);
      yhi = std::max(yhi, y);
    }
  }
};

// The y-range of the cross-section of a cell by slice z = k from the vertices sorted by z
// (z0 <= z1 <= z2 <= z3): the cross-section is the triangle on edges 01, 02, 03 below z1, the
// quadrilateral on 02, 03, 12, 13 between z1 and z2, the triangle on 03, 13, 23 above z2; the
// crossing point on an edge is clamped to the edge. A slice near z1 or z2 takes the edges of
// its side, whose clamped points are the cross-section's (a superset of its rows, each tested
// against the faces). Not for cells with an edge in a slice (Cell_edges does those).
struct Sorted_cell_edges {
  double z1, z2, py[6], dy[6], pz[6], inv_dz[6];
  bool usable = true;
  Sorted_cell_edges(const std::vector<Point_3>& q, const Cell& c) {
    int v[4] = {0, 1, 2, 3}; // sorted by z with the five exchanges of a sorting network
    const auto order = [&](int a, int b) {
      if (q[c[v[b]]][2] < q[c[v[a]]][2]) std::swap(v[a], v[b]);
    };
    order(0, 1);
    order(2, 3);
    order(0, 2);
    order(1, 3);
    order(1, 2);
    static const int edge[6][2] = {{0, 1}, {0, 2}, {0, 3}, {1, 2}, {1, 3}, {2, 3}};
    for (int e = 0; e < 6; ++e) {
      const Point_3 &pe = q[c[v[edge[e][0]]]], &re = q[c[v[edge[e][1]]]];
      const double dz = re[2] - pe[2];
      if (!(dz >= 1e-12)) usable = false;
      py[e] = pe[1];
      dy[e] = re[1] - pe[1];
      pz[e] = pe[2];
      inv_dz[e] = 1.0 / dz;
    }
    z1 = q[c[v[1]]][2];
    z2 = q[c[v[2]]][2];
  }
  double y_on(int e, int k) const {
    return py[e] + std::min(1.0, std::max(0.0, (k - pz[e]) * inv_dz[e])) * dy[e];
  }
  // The y-ranges of the slices k0..k1 into ylo[k - k0], yhi[k - k0]: the least and greatest y_on()
  // of the edges of the slice's case (above), each case on its own run of slices (k <= z1, then
  // k <= z2, then the others) instead of a test per slice.
  void y_ranges(int k0, int k1, double* ylo, double* yhi) const {
    const auto last_at_most = [&](double z) { // the last slice k <= z in k0 - 1..k1 (>= -1)
      const double c = std::min(double(k1), std::max(double(k0) - 1.0, z)); // floor(c) is it
      const int t = int(c);
      return t - int(double(t) > c);
    };
    const int a = last_at_most(z1), b = std::max(a, last_at_most(z2));
#if defined(__SSE2__)
    // the same on two slices at a time (k, k + 1) in the lanes of SSE2 registers: y_on() is
    // py + min(1, max(0, (k - pz) inv_dz)) dy in the same operations (maxpd and minpd give
    // std::max(0, t) and std::min(1, t), NaN included), and the minimum and maximum of the
    // three or four values are order-free (none is NaN: the cell's points are finite)
    const auto on = [&](int e, __m128d vk) {
      const __m128d t = _mm_mul_pd(_mm_sub_pd(vk, _mm_set1_pd(pz[e])), _mm_set1_pd(inv_dz[e]));
      const __m128d c = _mm_min_pd(_mm_max_pd(t, _mm_setzero_pd()), _mm_set1_pd(1.0));
      return _mm_add_pd(_mm_set1_pd(py[e]), _mm_mul_pd(c, _mm_set1_pd(dy[e])));
    };
    const auto run = [&](int from, int to, int e0, int e1, int e2, int e3) {
      for (int k = from; k <= to; k += 2) {
        const __m128d vk = _mm_set_pd(double(k + 1), double(k));
        const __m128d p = on(e0, vk), q = on(e1, vk), r = on(e2, vk);
        __m128d lo = _mm_min_pd(_mm_min_pd(p, q), r), hi = _mm_max_pd(_mm_max_pd(p, q), r);
        if (e3 >= 0) {
          const __m128d t = on(e3, vk);
          lo = _mm_min_pd(lo, t);
          hi = _mm_max_pd(hi, t);
        }
        _mm_storel_pd(ylo + (k - k0), lo);
        _mm_storel_pd(yhi + (k - k0), hi);
        if (k + 1 > to) break;
        _mm_storeh_pd(ylo + (k + 1 - k0), lo);
        _mm_storeh_pd(yhi + (k + 1 - k0), hi);
      }
    };
    run(k0, a, 2, 0, 1, -1);
    run(a + 1, b, 2, 1, 3, 4);
    run(b + 1, k1, 2, 4, 5, -1);
#else
    for (int k = k0; k <= a; ++k) {
      const double p = y_on(2, k), q = y_on(0, k), r = y_on(1, k);
      ylo[k - k0] = std::min({p, q, r});
      yhi[k - k0] = std::max({p, q, r});
    }
    for (int k = a + 1; k <= b; ++k) {
      const double p = y_on(2, k), q = y_on(1, k), r = y_on(3, k), t = y_on(4, k);
      ylo[k - k0] = std::min({p, q, r, t});
      yhi[k - k0] = std::max({p, q, r, t});
    }
    for (int k = b + 1; k <= k1; ++k) {
      const double p = y_on(2, k), q = y_on(4, k), r = y_on(5, k);
      ylo[k - k0] = std::min({p, q, r});
      yhi[k - k0] = std::max({p, q, r});
    }
#endif
  }
};

// One row of voxels of a deformed cell: voxels i = ib..ie of row (j, k), first voxel at linear
// index `idx`. The interpolated attribute (rasterize_spans' `attr`, affine in the cell) at voxel
// i of the row is u + g * i; that of the second attribute (`attr2`, when given) u2 + g2 * i.
struct Span {
  std::size_t idx;
  int ib, ie, j, k, cell;
  int slab; // the slab (thread) of rasterize_spans this row is in
  Eigen::Vector3d u, g, u2, g2;
  Point_3 at(int i) const { return u + double(i) * g; }
  Point_3 at2(int i) const { return u2 + double(i) * g2; }
};

// The deformed points in voxel-index coordinates of the deformation's grid.
std::vector<Point_3> points_in_voxels(const Deformation_3& d) {
  const Eigen::Matrix4d W = d.voxel_to_world.inverse();
  std::vector<Point_3> q(d.points.size());
  for (std::size_t i = 0; i < q.size(); ++i)
    q[i] = (W * d.points[i].homogeneous()).head<3>();
  return q;
}

// The four faces of a deformed cell as bounds on i along a row (j, k): face m (barycentric
// lambda_m = base_m + b_m i + cj_m j + ck_m k >= -eps) is i >= P_m + Q_m j + R_m k when b_m > 0
// (lower bound; upper bound +inf), i <= that when b_m < 0 (lower bound -inf), and when b_m == 0
// keeps the row whole or empties it: v_m = base_m + cj_m j + ck_m k + eps >= 0 or not (kept in
// the zero arrays, which are rare: faces parallel to the rows).
//
// The same bounds in three slots each (LP, LQ, LR below, UP, UQ, UR above: a cell has one to three
// of each, the others -inf / +inf with no j and k terms), `compact` when all are below 1e290 in
// magnitude: then no bound of a row overflows, and their maximum (minimum) taken in any order is
// the four faces' (no NaN in it, and one value whatever the order). The four-face arrays Plo..Rup
// are set only when the cell is not compact.
struct Cell_faces {
  double Plo[4], Qlo[4], Rlo[4], Pup[4], Qup[4], Rup[4];
  double Pz[4], Qz[4], Rz[4];
  double LP[3], LQ[3], LR[3], UP[3], UQ[3], UR[3];
  int nzero = 0;
  bool compact = true;
  Cell_faces(const Eigen::Matrix3d& T, const Point_3& q0, double eps) {
    const Eigen::Vector3d base = -(T * q0);
    double fb[4], fj[4], fk[4], f0[4];
    for (int m = 0; m < 3; ++m) {
      f0[m] = base[m];
      fb[m] = T(m, 0);
      fj[m] = T(m, 1);
      fk[m] = T(m, 2);
    }
    f0[3] = 1.0 - base.sum();
    fb[3] = -T.col(0).sum();
    fj[3] = -T.col(1).sum();
    fk[3] = -T.col(2).sum();
    const double inf = std::numeric_limits<double>::infinity();
    LP[0] = LP[1] = LP[2] = -inf;
    UP[0] = UP[1] = UP[2] = inf;
    LQ[0] = LQ[1] = LQ[2] = LR[0] = LR[1] = LR[2] = 0;
    UQ[0] = UQ[1] = UQ[2] = UR[0] = UR[1] = UR[2] = 0;
    double P[4] = {0, 0, 0, 0}, Q[4] = {0, 0, 0, 0}, R[4] = {0, 0, 0, 0};
    int side[4], nl = 0, nu = 0; // side: 1 lower bound, -1 upper, 0 parallel to the rows
    int big = 0;                 // nonzero: a coefficient not below 1e290 (or NaN)
    for (int m = 0; m < 4; ++m) {
      side[m] = fb[m] > 0 ? 1 : fb[m] < 0 ? -1 : 0;
      if (side[m] == 0) {
        Pz[nzero] = f0[m] + eps;
        Qz[nzero] = fj[m];
        Rz[nzero++] = fk[m];
        continue;
      }
      const double inv = 1.0 / fb[m];
      P[m] = (-eps - f0[m]) * inv;
      Q[m] = -fj[m] * inv;
      R[m] = -fk[m] * inv;
      big |= int(!(std::abs(P[m]) < 1e290)) | int(!(std::abs(Q[m]) < 1e290)) |
             int(!(std::abs(R[m]) < 1e290));
      const int at = side[m] > 0 ? nl++ : nu++;
      if (at >= 3) continue;
      (side[m] > 0 ? LP : UP)[at] = P[m];
      (side[m] > 0 ? LQ : UQ)[at] = Q[m];
      (side[m] > 0 ? LR : UR)[at] = R[m];
    }
    compact = !big && nl <= 3 && nu <= 3;
    if (compact) return;
    for (int m = 0; m < 4; ++m) {
      Plo[m] = side[m] > 0 ? P[m] : -inf;
      Pup[m] = side[m] < 0 ? P[m] : inf;
      Qlo[m] = side[m] > 0 ? Q[m] : 0;
      Qup[m] = side[m] < 0 ? Q[m] : 0;
      Rlo[m] = side[m] > 0 ? R[m] : 0;
      Rup[m] = side[m] < 0 ? R[m] : 0;
    }
  }
};

// The voxel box k0..k1, j0..j1, i0..i1 of a deformed cell (q: the points in voxels) in the slices
// kb <= k < ke, and T the inverse of its edge matrix; set() is false when the cell has no voxel
// there or is flat (covers no volume).
struct Cell_box {
  int k0, k1, j0, j1, i0, i1;
  Eigen::Matrix3d T;
  bool set(const std::array<int, 3>& dims, const std::vector<Point_3>& q, const Cell& c, int kb,
           int ke, double eps) {
    Point_3 lo = q[c[0]], hi = q[c[0]];
    for (int k = 1; k < 4; ++k) {
      lo = lo.cwiseMin(q[c[k]]);
      hi = hi.cwiseMax(q[c[k]]);
    }
    k0 = std::max(kb, ceil_at_least(lo[2] - eps, 0, dims[2] - 1));
    k1 = std::min(ke - 1, floor_at_most(hi[2] + eps, 0, dims[2] - 1));
    if (k0 > k1) return false; // not in this slab (or in no slice)
    j0 = ceil_at_least(lo[1] - eps, 0, dims[1] - 1);
    j1 = floor_at_most(hi[1] + eps, 0, dims[1] - 1);
    i0 = ceil_at_least(lo[0] - eps, 0, dims[0] - 1);
    i1 = floor_at_most(hi[0] + eps, 0, dims[0] - 1);
    if (i0 > i1 || j0 > j1) return false;
    Eigen::Matrix3d D;
    D << q[c[1]] - q[c[0]], q[c[2]] - q[c[0]], q[c[3]] - q[c[0]];
    const double det = D.determinant();
    if (!(std::abs(det) > 1e-14 * D.colwise().norm().prod())) return false;
    T = D.inverse();
    return true;
  }
};

// The affine map O + M x of per-vertex attribute `a` in cell c (T: the inverse of its edge
// matrix, q0 its first vertex in voxels).
inline void cell_affine(const std::vector<Point_3>& a, const Cell& c, const Eigen::Matrix3d& T,
                        const Point_3& q0, Eigen::Matrix3d& M, Eigen::Vector3d& O) {
  Eigen::Matrix3d A;
  A << a[c[1]] - a[c[0]], a[c[2]] - a[c[0]], a[c[3]] - a[c[0]];
  M = A * T;
  O = a[c[0]] - M * q0;
}

// The rows of slice k of a cell (box b, faces f, attribute map O + M x) whose y-range is
// ylo..yhi: rows.row(j, k, ib, ie, idx, u) for each row j holding voxels ib..ie (first at linear
// index idx; u = O + k M.col(2) + j M.col(1), the attribute at i = 0).
template <typename Rows>
void rasterize_slice(const Cell_box& b, const Cell_faces& f, const Eigen::Matrix3d& M,
                     const Eigen::Vector3d& O, const std::array<int, 3>& dims, int k, double ylo,
                     double yhi, Rows& rows) {
  const double eps = 1e-9;
  const int jb = ceil_at_least(ylo - eps, b.j0, b.j1), je = floor_at_most(yhi + eps, b.j0, b.j1);
  if (jb > je) return;
  double Lk[4], Uk[4], Zk[4];
  for (int m = 0; m < 4 && !f.compact; ++m) {
    Lk[m] = f.Plo[m] + f.Rlo[m] * k;
    Uk[m] = f.Pup[m] + f.Rup[m] * k;
  }
  const double L0 = f.LP[0] + f.LR[0] * k, L1 = f.LP[1] + f.LR[1] * k, L2 = f.LP[2] + f.LR[2] * k;
  const double U0 = f.UP[0] + f.UR[0] * k, U1 = f.UP[1] + f.UR[1] * k, U2 = f.UP[2] + f.UR[2] * k;
  for (int m = 0; m < f.nzero; ++m)
    Zk[m] = f.Pz[m] + f.Rz[m] * k;
  const Eigen::Vector3d Ok = O + double(k) * M.col(2);
  const double i0 = b.i0, i1 = b.i1;
  const std::size_t nx = std::size_t(dims[0]), ny = std::size_t(dims[1]);
  for (int j = jb; j <= je; ++j) {
    double from, to;
    if (f.compact) {
      from = std::max(std::max(i0, L0 + f.LQ[0] * j), std::max(L1 + f.LQ[1] * j, L2 + f.LQ[2] * j));
      to = std::min(std::min(i1, U0 + f.UQ[0] * j), std::min(U1 + f.UQ[1] * j, U2 + f.UQ[2] * j));
    } else {
      from = std::max(std::max(std::max(i0, Lk[0] + f.Qlo[0] * j), Lk[1] + f.Qlo[1] * j),
                      std::max(Lk[2] + f.Qlo[2] * j, Lk[3] + f.Qlo[3] * j));
      to = std::min(std::min(std::min(i1, Uk[0] + f.Qup[0] * j), Uk[1] + f.Qup[1] * j),
                    std::min(Uk[2] + f.Qup[2] * j, Uk[3] + f.Qup[3] * j));
    }
    for (int m = 0; m < f.nzero; ++m)
      if (Zk[m] + f.Qz[m] * j < 0) to = -1; // outside face m
    // ceil_at_least(from, b.i0, b.i1) and floor_at_most(to, b.i0, b.i1) without branches: from
    // >= i0 and to <= i1 (neither is NaN: std::max and std::min keep their first argument then)
    const double from_c = std::min(from, i1 + 1.0);
    const int ib = int(from_c) + int(double(int(from_c)) < from_c);
    const int ie = to < i0 ? b.i0 - 1 : int(to);
    if (ib > ie) continue;
    rows.row(j, k, ib, ie, std::size_t(ib) + nx * (std::size_t(j) + ny * std::size_t(k)),
             Ok + double(j) * M.col(1));
  }
}

#if defined(__SSE2__)
// rasterize_slice() for a compact cell with no face parallel to the rows, for a queued-rows
// visitor (Rows::queued_rows: rows.row_if()): the same operations in the same order (the same
// rows, bit for bit the same attribute), the rows two at a time (j, j + 1) in the two lanes of
// SSE2 registers and every constant of the cell broadcast once.
struct Compact_cell_rows {
  __m128d vi0, vi1, vi1p, vi0m, lq0, lq1, lq2, uq0, uq1, uq2;
  const Cell_box* b;
  const Cell_faces* f;
  Compact_cell_rows(const Cell_box& box, const Cell_faces& faces) : b(&box), f(&faces) {
    vi0 = _mm_set1_pd(double(box.i0));
    vi1 = _mm_set1_pd(double(box.i1));
    vi1p = _mm_set1_pd(double(box.i1) + 1.0);
    vi0m = _mm_set1_pd(double(box.i0) - 1.0);
    lq0 = _mm_set1_pd(faces.LQ[0]);
    lq1 = _mm_set1_pd(faces.LQ[1]);
    lq2 = _mm_set1_pd(faces.LQ[2]);
    uq0 = _mm_set1_pd(faces.UQ[0]);
    uq1 = _mm_set1_pd(faces.UQ[1]);
    uq2 = _mm_set1_pd(faces.UQ[2]);
  }
  template <typename Rows>
  void slice(const Eigen::Matrix3d& M, const Eigen::Vector3d& O, const std::array<int, 3>& dims,
             int k, double ylo, double yhi, Rows& rows) const {
    const double eps = 1e-9;
    const int jb = ceil_at_least(ylo - eps, b->j0, b->j1);
    const int je = floor_at_most(yhi + eps, b->j0, b->j1);
    if (jb > je) return;
    const Cell_faces& c = *f;
    const __m128d l0 = _mm_set1_pd(c.LP[0] + c.LR[0] * k), l1 = _mm_set1_pd(c.LP[1] + c.LR[1] * k),
                  l2 = _mm_set1_pd(c.LP[2] + c.LR[2] * k);
    const __m128d u0 = _mm_set1_pd(c.UP[0] + c.UR[0] * k), u1 = _mm_set1_pd(c.UP[1] + c.UR[1] * k),
                  u2 = _mm_set1_pd(c.UP[2] + c.UR[2] * k);
    const Eigen::Vector3d Ok = O + double(k) * M.col(2);
    const std::size_t nx = std::size_t(dims[0]), ny = std::size_t(dims[1]);
    const std::size_t base = nx * ny * std::size_t(k);
    for (int j = jb; j <= je; j += 2) {
      const __m128d vj = _mm_set_pd(double(j + 1), double(j));
      const __m128d from = _mm_max_pd(
          _mm_max_pd(vi0, _mm_add_pd(l0, _mm_mul_pd(lq0, vj))),
          _mm_max_pd(_mm_add_pd(l1, _mm_mul_pd(lq1, vj)), _mm_add_pd(l2, _mm_mul_pd(lq2, vj))));
      const __m128d to = _mm_min_pd(
          _mm_min_pd(vi1, _mm_add_pd(u0, _mm_mul_pd(uq0, vj))),
          _mm_min_pd(_mm_add_pd(u1, _mm_mul_pd(uq1, vj)), _mm_add_pd(u2, _mm_mul_pd(uq2, vj))));
      // ib = ceil(min(from, i1 + 1)), ie = floor(max(to, i0 - 1)): rasterize_slice()'s values
      const __m128d from_c = _mm_min_pd(from, vi1p), to_c = _mm_max_pd(to, vi0m);
      const __m128i tb = _mm_cvttpd_epi32(from_c), te = _mm_cvttpd_epi32(to_c);
      const __m128i up = _mm_castpd_si128(_mm_cmplt_pd(_mm_cvtepi32_pd(tb), from_c));
      const __m128i down = _mm_castpd_si128(_mm_cmpgt_pd(_mm_cvtepi32_pd(te), to_c));
      // the comparisons' 64-bit masks to 32-bit lanes 0 and 1, then -1 / 0 added
      const __m128i ib2 = _mm_sub_epi32(tb, _mm_shuffle_epi32(up, _MM_SHUFFLE(3, 3, 2, 0)));
      const __m128i ie2 = _mm_add_epi32(te, _mm_shuffle_epi32(down, _MM_SHUFFLE(3, 3, 2, 0)));
      const int ib = _mm_cvtsi128_si32(ib2), ie = _mm_cvtsi128_si32(ie2);
      rows.row_if(ib <= ie, j, k, ib, ie, std::size_t(ib) + nx * std::size_t(j) + base,
                  Ok + double(j) * M.col(1));
      if (j + 1 > je) break;
      const int ib1 = _mm_cvtsi128_si32(_mm_shuffle_epi32(ib2, 1));
      const int ie1 = _mm_cvtsi128_si32(_mm_shuffle_epi32(ie2, 1));
      rows.row_if(ib1 <= ie1, j + 1, k, ib1, ie1, std::size_t(ib1) + nx * std::size_t(j + 1) + base,
                  Ok + double(j + 1) * M.col(1));
    }
  }
};
#endif

// Rasterizes, in cell order, every deformed cell by scanlines of its voxel box, restricted to the
// slices kb <= k < ke: rows.cell(ci, c, T, q0, M, O) for each cell with voxels there (T: the
// inverse of its edge matrix, q0 its first vertex in voxels, O + M x: `attr`'s affine map in it,
// zero without `attr`), then rasterize_slice()'s rows.row() for each of its rows; returns
// rows.finish(). Each voxel centre is meant to be visited once, by the first cell that contains
// it (rows keep the claimed flags: Span_rows, Row_loop). A voxel's cell and values depend only
// on the cells, never on the slab: slabs that cover the grid give exactly the whole grid's
// result, whatever their number.
template <typename Rows>
std::size_t rasterize_slab(const Deformation_3& d, const std::vector<Point_3>& q,
                           const std::vector<Point_3>* attr, int kb, int ke, Rows& rows) {
  const double eps = 1e-9;
  Cell_box b;
  for (std::size_t ci = 0; ci < d.cells.size(); ++ci) {
    const Cell& c = d.cells[ci];
    if (!b.set(d.dims, q, c, kb, ke, eps)) continue;
    const Cell_faces f(b.T, q[c[0]], eps);
    Eigen::Matrix3d M = Eigen::Matrix3d::Zero();
    Eigen::Vector3d O = Eigen::Vector3d::Zero();
    if (attr) cell_affine(*attr, c, b.T, q[c[0]], M, O);
    rows.cell(ci, c, b.T, q[c[0]], M, O);
    const Sorted_cell_edges sorted(q, c);
    Cell_edges edges;
    if (!sorted.usable) edges = Cell_edges(q, c);
    for (int kc = b.k0; kc <= b.k1; kc += 32) { // the slices' y-ranges 32 at a time
      const int kl = std::min(b.k1, kc + 31);
      double ylo[32], yhi[32];
      if (sorted.usable)
        sorted.y_ranges(kc, kl, ylo, yhi);
      else
        for (int k = kc; k <= kl; ++k)
          edges.y_range(k, eps, ylo[k - kc], yhi[k - kc]);
#if defined(__SSE2__)
      // the other visitors (the per-voxel pass, the pictures' fields) keep rasterize_slice(),
      // which the resampling tests compare with this path bit for bit
      if constexpr (Rows::queued_rows) {
        if (f.compact && f.nzero == 0) {
          const Compact_cell_rows compact(b, f);
          for (int k = kc; k <= kl; ++k)
            compact.slice(M, O, d.dims, k, ylo[k - kc], yhi[k - kc], rows);
          continue;
        }
      }
#endif
      for (int k = kc; k <= kl; ++k)
        rasterize_slice(b, f, M, O, d.dims, k, ylo[k - kc], yhi[k - kc], rows);
    }
  }
  return rows.finish();
}

// f(i, idx) for the voxels i = ib..ie of a row (idx = idx0 + i - ib) whose claimed[idx] is 0,
// each claimed first; returns their number.
template <typename F>
std::size_t for_unclaimed(int ib, int ie, std::size_t idx0, char* claimed, F&& f) {
  std::size_t visited = 0, idx = idx0;
  for (int i = ib; i <= ie; ++i, ++idx) {
    if (claimed[idx]) continue;
    claimed[idx] = 1;
    ++visited;
    f(i, idx);
  }
  return visited;
}

// A slab's row visitor that visits the rows' voxels itself (a span functor that derives from it
// is given to rasterize_slab() as it is; see there): it claims (claimed[idx] = 1) and processes
// each voxel i = ib..ie (idx + i - ib) of each row whose claimed[idx] is 0, in the order of the
// rows and of i (it may do so later than row(), by finish()), and finish() returns how many.
struct Row_loop {
  char* claimed = nullptr; // set by rasterize_spans()
  static constexpr bool queued_rows = false;
};

// The row visitor of a span functor `span`: for each row, span(s) is called once and returns the
// per-voxel functor g, called as g(idx, i) for each voxel of the row not claimed by an earlier
// cell. `attr2` (may be null) is interpolated affinely in each cell into the span's u2 and g2.
template <typename Span_functor>
struct Span_rows {
  Span_functor* span;
  const std::vector<Point_3>* attr2;
  char* claimed;
  Span s;
  static constexpr bool queued_rows = false;
  Eigen::Matrix3d M2 = Eigen::Matrix3d::Zero();
  Eigen::Vector3d O2 = Eigen::Vector3d::Zero();
  std::size_t visited = 0;
  Span_rows(Span_functor& f, const std::vector<Point_3>* a2, char* c, int slab)
      : span(&f), attr2(a2), claimed(c) {
    s.slab = slab;
    s.u.setZero();
    s.g.setZero();
    s.u2.setZero();
    s.g2.setZero();
  }
  void cell(std::size_t ci, const Cell& c, const Eigen::Matrix3d& T, const Point_3& q0,
            const Eigen::Matrix3d& M, const Eigen::Vector3d&) {
    s.cell = int(ci);
    s.g = M.col(0);
    if (!attr2) return;
    cell_affine(*attr2, c, T, q0, M2, O2);
    s.g2 = M2.col(0);
  }
  void row(int j, int k, int ib, int ie, std::size_t idx, const Eigen::Vector3d& u) {
    s.idx = idx;
    s.ib = ib;
    s.ie = ie;
    s.j = j;
    s.k = k;
    s.u = u;
    if (attr2) {
      const Eigen::Vector3d Ok2 = O2 + double(k) * M2.col(2);
      s.u2 = Ok2 + double(j) * M2.col(1);
    }
    auto voxel = (*span)(s);
    visited += for_unclaimed(ib, ie, idx, claimed, [&](int i, std::size_t at) { voxel(at, i); });
  }
  std::size_t finish() const { return visited; }
};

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
std::size_t rasterize_spans(const Deformation_3& d, const std::vector<Point_3>* attr, int slabs,
                            Make_span&& make_span, const std::vector<Point_3>* attr2 = nullptr) {
  check_grid(d);
  const std::vector<Point_3> q = points_in_voxels(d);
  std::vector<char> done;
  assign_fresh(done, std::size_t(d.dims[0]) * d.dims[1] * d.dims[2], char(0));
  if (slabs <= 0) slabs = slabs_for(done.size());
  slabs = std::max(1, std::min(slabs, d.dims[2]));
  std::vector<std::size_t> visited(std::size_t(slabs), 0);
  run_slabs(d.dims[2], slabs, [&](int slab, int kb, int ke) {
    auto span = make_span(slab);
    using S = decltype(span);
    std::size_t& v = visited[std::size_t(slab)];
    if constexpr (std::is_base_of<Row_loop, S>::value) {
      span.claimed = done.data();
      v = rasterize_slab(d, q, attr, kb, ke, span);
    } else {
      Span_rows<S> rows(span, attr2, done.data(), slab);
      v = rasterize_slab(d, q, attr, kb, ke, rows);
    }
  });
  std::size_t total = 0;
  for (std::size_t v : visited)
    total += v;
  return total;
}

// Visits every voxel centre in a deformed cell once; `attr` is a per-vertex 3-vector that is
// interpolated affinely in each cell and handed to f together with the voxel index and the cell.
// With slabs != 1, f is called from several threads at once (on distinct voxels).
template <typename F>
std::size_t rasterize(const Deformation_3& d, const std::vector<Point_3>& attr, int slabs, F&& f) {
  return rasterize_spans(d, &attr, slabs, [&](int) {
    return [&](const Span& s) {
      const Eigen::Vector3d u = s.u, g = s.g;
      const int cell = s.cell;
      return [&f, u, g, cell](std::size_t idx, int i) { f(idx, cell, Point_3(u + double(i) * g)); };
    };
  });
}

} // namespace

} // namespace Lens4D
} // namespace CGAL

#endif // CGAL_LENS4D_SRC_VOLUME_RASTERIZATION_H
