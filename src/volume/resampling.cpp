// Copyright (c) 2026 CGAL_Lens4D developers.
// SPDX-License-Identifier: LGPL-3.0-or-later

#include "../internal/stage_clock.h"

#include <CGAL_Lens4D/volume_resampling.h>

#include <Eigen/Dense>

#ifdef __linux__
#include <sys/mman.h>
#endif

#include <array>
#include <cmath>
#include <cstdint>
#include <limits>

namespace CGAL {
namespace Lens4D {

// ---- volume-sized buffers ---------------------------------------------------------------------

namespace {

// Reserves room for n values in an empty vector; on Linux, asks for transparent huge pages on the
// new buffer before it is first written. A 56 MB volume is otherwise 14 000 page faults when it
// is first written, which on a virtual machine cost more than the pass that writes it (the
// default ch2 run spent a fifth of its time in them). Only a hint: nothing changes if the kernel
// does not take it, and memory already faulted in (a reused heap block) is unaffected.
// CGAL_LENS4D_NO_HUGE_PAGES turns it off.
template <typename T>
void reserve_fresh(std::vector<T>& v, std::size_t n) {
  v.clear();
  v.reserve(n);
#if defined(__linux__) && !defined(CGAL_LENS4D_NO_HUGE_PAGES)
  const std::uintptr_t huge = std::uintptr_t(2) << 20;
  const std::uintptr_t begin = (std::uintptr_t(v.data()) + huge - 1) & ~(huge - 1);
  const std::uintptr_t end = (std::uintptr_t(v.data() + n)) & ~(huge - 1);
  if (end > begin) madvise(reinterpret_cast<void*>(begin), end - begin, MADV_HUGEPAGE);
#endif
}

// v = n copies of x, in a fresh buffer (reserve_fresh).
template <typename T>
void assign_fresh(std::vector<T>& v, std::size_t n, const T& x) {
  reserve_fresh(v, n);
  v.assign(n, x);
}

} // namespace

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
  Eigen::Vector3d a, b;
};

// Rasterizes every deformed cell by scanlines of its voxel box, in cell order; for each row of a
// cell, span(s) is called once and returns the per-voxel functor g, called as g(idx, i) for each
// voxel of the row not claimed by an earlier cell (each voxel centre is visited once, by the first
// cell that contains it). Returns the number of voxels visited.
template <typename Span_functor>
std::size_t rasterize_spans(const Deformation_3& d, Span_functor&& span) {
  check_grid(d);
  const Eigen::Matrix4d W = d.voxel_to_world.inverse();
  std::vector<Point_3> q(d.points.size());
  for (std::size_t i = 0; i < q.size(); ++i)
    q[i] = (W * d.points[i].homogeneous()).head<3>();
  const int nx = d.dims[0], ny = d.dims[1], nz = d.dims[2];
  std::vector<char> done;
  assign_fresh(done, std::size_t(nx) * ny * nz, char(0));
  char* const claimed = done.data();
  std::size_t visited = 0;
  const double eps = 1e-9;
  Span s;
  for (std::size_t ci = 0; ci < d.cells.size(); ++ci) {
    const Cell& c = d.cells[ci];
    Eigen::Matrix3d D;
    D << q[c[1]] - q[c[0]], q[c[2]] - q[c[0]], q[c[3]] - q[c[0]];
    const double det = D.determinant();
    if (!(std::abs(det) > 1e-14 * D.colwise().norm().prod()))
      continue; // flat cell: covers no volume
    const Eigen::Matrix3d T = D.inverse();
    Point_3 lo = q[c[0]], hi = q[c[0]];
    for (int k = 1; k < 4; ++k) {
      lo = lo.cwiseMin(q[c[k]]);
      hi = hi.cwiseMax(q[c[k]]);
    }
    const int j0 = ceil_at_least(lo[1] - eps, 0, ny - 1),
              j1 = floor_at_most(hi[1] + eps, 0, ny - 1);
    const int k0 = ceil_at_least(lo[2] - eps, 0, nz - 1),
              k1 = floor_at_most(hi[2] + eps, 0, nz - 1);
    const int i0 = ceil_at_least(lo[0] - eps, 0, nx - 1),
              i1 = floor_at_most(hi[0] + eps, 0, nx - 1);
    if (i0 > i1 || j0 > j1 || k0 > k1) continue;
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

// Visits every voxel centre in a deformed cell once; `attr` is a per-vertex 3-vector that is
// interpolated barycentrically and handed to f together with the voxel index and the cell.
template <typename F>
std::size_t rasterize(const Deformation_3& d, const std::vector<Point_3>& attr, F&& f) {
  return rasterize_spans(d, [&](const Span& s) {
    const Cell& c = d.cells[std::size_t(s.cell)];
    const Point_3 A0 = attr[c[0]], A1 = attr[c[1]], A2 = attr[c[2]], A3 = attr[c[3]];
    const Eigen::Vector3d a = s.a, b = s.b;
    const int cell = s.cell;
    return [&f, A0, A1, A2, A3, a, b, cell](std::size_t idx, int i) {
      const double l1 = a[0] + b[0] * i, l2 = a[1] + b[1] * i, l3 = a[2] + b[2] * i;
      const double l0 = 1.0 - l1 - l2 - l3;
      f(idx, cell, Point_3(l0 * A0 + l1 * A1 + l2 * A2 + l3 * A3));
    };
  });
}

// u snapped to the nearest integer when within 1e-9 of it. r is the nearest integer whenever u is
// that close (and then equals std::round(u)); otherwise |u - r| >= 1e-9 whichever integer r is.
inline double snap(double u) {
  if (!(std::abs(u) < 1e9)) return u; // beyond, a double within 1e-9 of an integer is one
  const double r = double((long long)(u + (u >= 0 ? 0.5 : -0.5)));
  return std::abs(u - r) < 1e-9 ? r : u;
}

// std::min(n - 1, std::max(0, int(std::lround(u)))) (rounding half away from zero).
inline int round_clamped(double u, int n) {
  if (!(u > 0)) return 0;
  if (u >= n - 1) return n - 1;
  const int t = int(u);
  return u - t >= 0.5 ? t + 1 : t; // u - t is exact
}

// Trilinear interpolation of a volume at a point in voxel-index coordinates, snapped to the voxel
// grid within 1e-9 and clamped to the volume: exact at voxel centres.
struct Trilinear_sampler {
  const double* src;
  int nx, ny, nz;
  std::size_t sy, sz, ox, oy, oz;
  Trilinear_sampler(const double* values, const std::array<int, 3>& dims)
      : src(values), nx(dims[0]), ny(dims[1]), nz(dims[2]), sy(std::size_t(nx)),
        sz(std::size_t(nx) * std::size_t(ny)), ox(nx > 1 ? 1 : 0), oy(ny > 1 ? sy : 0),
        oz(nz > 1 ? sz : 0) {}
  double operator()(double ux, double uy, double uz) const {
    const double x = std::min(double(nx - 1), std::max(0.0, snap(ux)));
    const double y = std::min(double(ny - 1), std::max(0.0, snap(uy)));
    const double z = std::min(double(nz - 1), std::max(0.0, snap(uz)));
    const int i = std::min(nx - 2 < 0 ? 0 : nx - 2, int(x)),
              j = std::min(ny - 2 < 0 ? 0 : ny - 2, int(y)),
              k = std::min(nz - 2 < 0 ? 0 : nz - 2, int(z));
    const double fx = nx > 1 ? x - i : 0, fy = ny > 1 ? y - j : 0, fz = nz > 1 ? z - k : 0;
    const std::size_t o = std::size_t(i) + sy * j + sz * k;
    // (1 - f) a + f b is exact at f = 0 and f = 1 (a + f (b - a) is not at f = 1)
    auto lerp = [](double a, double b, double f) { return (1.0 - f) * a + f * b; };
    const double c00 = lerp(src[o], src[o + ox], fx);
    const double c10 = lerp(src[o + oy], src[o + oy + ox], fx);
    const double c01 = lerp(src[o + oz], src[o + oz + ox], fx);
    const double c11 = lerp(src[o + oz + oy], src[o + oz + oy + ox], fx);
    return lerp(lerp(c00, c10, fy), lerp(c01, c11, fy), fz);
  }
};

} // namespace

// `v` without its voxel values (a copy of 7 M doubles costs as much as a resampling pass); every
// field of Volume_3 but `data`.
static Volume_3 copy_without_data(const Volume_3& v) {
  Volume_3 out;
  out.dims = v.dims;
  out.spacing = v.spacing;
  out.voxel_to_world = v.voxel_to_world;
  out.type = v.type;
  out.is_label_image = v.is_label_image;
  out.nifti = v.nifti;
  return out;
}

std::size_t
for_each_deformed_voxel(const Deformation_3& d,
                        const std::function<void(std::size_t, int, const Point_3&)>& f) {
  return rasterize(d, d.texture, f);
}

namespace internal {

Volume_3 resample_volume(const Volume_3& in, const Deformation_3& d, Interpolation interp,
                         const double* background, Resampling_statistics* stats,
                         std::vector<int>* cell_of_voxel) {
  const Time_point t0 = now();
  if (!in.is_on_grid(d.dims, d.voxel_to_world))
    throw Error(Error_code::INVALID_PARAMETER, "the volume is not on the grid the deformation was "
                                               "computed for (dims or voxel-to-world differ)");
  if (background && !std::isfinite(*background))
    throw Error(Error_code::NON_FINITE_INPUT, "background value is not finite");
  if (in.data.size() != in.number_of_voxels())
    throw Error(Error_code::INVALID_PARAMETER,
                "the volume's data size does not match its dimensions");
  if (interp == Interpolation::AUTOMATIC)
    interp = in.is_label_image ? Interpolation::NEAREST : Interpolation::TRILINEAR;
  // voxels in no deformed cell keep their value, unless a background is given
  Volume_3 out = copy_without_data(in);
  reserve_fresh(out.data, in.number_of_voxels());
  if (background)
    out.data.assign(in.number_of_voxels(), *background);
  else
    out.data.assign(in.data.begin(), in.data.end());
  if (cell_of_voxel) cell_of_voxel->assign(in.number_of_voxels(), -1);
  // phi in input voxel-index coordinates, interpolated directly
  const Eigen::Matrix4d W = in.world_to_voxel();
  std::vector<Point_3> phi_idx(d.texture.size());
  for (std::size_t i = 0; i < phi_idx.size(); ++i)
    phi_idx[i] = (W * d.texture[i].homogeneous()).head<3>();
  const int nx = in.dims[0], ny = in.dims[1], nz = in.dims[2];
  const double* src = in.data.data();
  double* dst = out.data.data();
  std::size_t visited;
  if (interp == Interpolation::NEAREST) {
    visited = rasterize(d, phi_idx, [&](std::size_t idx, int cell, const Point_3& u) {
      const int i = round_clamped(u[0], nx), j = round_clamped(u[1], ny),
                k = round_clamped(u[2], nz);
      dst[idx] = src[std::size_t(i) + std::size_t(nx) * (std::size_t(j) + std::size_t(ny) * k)];
      if (cell_of_voxel) (*cell_of_voxel)[idx] = cell;
    });
  } else {
    const Trilinear_sampler sample(src, in.dims);
#ifdef LENS4D_RESAMPLE_AFFINE
    visited = rasterize_spans(d, [&](const Span& s) {
      const Cell& c = d.cells[std::size_t(s.cell)];
      const Point_3 &A0 = phi_idx[c[0]], &A1 = phi_idx[c[1]], &A2 = phi_idx[c[2]],
                    &A3 = phi_idx[c[3]];
      const double a0 = 1.0 - s.a.sum(), b0 = -s.b.sum();
      const Point_3 U = a0 * A0 + s.a[0] * A1 + s.a[1] * A2 + s.a[2] * A3;
      const Point_3 G = b0 * A0 + s.b[0] * A1 + s.b[1] * A2 + s.b[2] * A3;
      const int cell = s.cell;
      return [&, U, G, cell](std::size_t idx, int i) {
        dst[idx] = sample(U[0] + G[0] * i, U[1] + G[1] * i, U[2] + G[2] * i);
        if (cell_of_voxel) (*cell_of_voxel)[idx] = cell;
      };
    });
#else
    visited = rasterize(d, phi_idx, [&](std::size_t idx, int cell, const Point_3& u) {
      dst[idx] = sample(u[0], u[1], u[2]);
      if (cell_of_voxel) (*cell_of_voxel)[idx] = cell;
    });
#endif
  }
  if (stats) {
    stats->voxels = in.number_of_voxels();
    stats->outside_voxels = stats->voxels - visited;
    stats->seconds = seconds_since(t0);
  }
  return out;
}

} // namespace internal

namespace {
// A float volume on `grid` without values.
Volume_3 empty_field_volume(const Volume_3& grid) {
  Volume_3 out = copy_without_data(grid);
  out.type = Voxel_type::FLOAT32;
  out.is_label_image = false;
  out.nifti.reset();
  return out;
}
} // namespace

Volume_3 make_field_volume(const Volume_3& grid, const std::function<double(const Point_3&)>& f) {
  Volume_3 out = empty_field_volume(grid);
  // appended in memory order (i fastest): each value written once, no zero fill first
  reserve_fresh(out.data, grid.number_of_voxels());
  for (int k = 0; k < grid.dims[2]; ++k)
    for (int j = 0; j < grid.dims[1]; ++j)
      for (int i = 0; i < grid.dims[0]; ++i)
        out.data.push_back(f(grid.world_of_voxel(i, j, k)));
  return out;
}

Volume_3 deformed_lens_distance(const Volume_3& grid, const Deformation_3& d,
                                const Lens_set_3& lenses) {
  Volume_3 out = empty_field_volume(grid);
  assign_fresh(out.data, grid.number_of_voxels(), std::numeric_limits<double>::quiet_NaN());
  rasterize(d, d.texture, [&](std::size_t idx, int, const Point_3& phi) {
    out.data[idx] = lenses.normalized_distance(phi);
  });
  return out;
}

Volume_3 cell_values_volume(const Volume_3& grid, const Deformation_3& d,
                            const std::vector<double>& values) {
  if (values.size() != d.cells.size())
    throw Error(Error_code::INVALID_PARAMETER, "one value per deformed cell is needed");
  Volume_3 out = empty_field_volume(grid);
  assign_fresh(out.data, grid.number_of_voxels(), std::numeric_limits<double>::quiet_NaN());
  rasterize(d, d.texture, [&](std::size_t idx, int cell, const Point_3&) {
    out.data[idx] = values[std::size_t(cell)];
  });
  return out;
}

} // namespace Lens4D
} // namespace CGAL
