// Copyright (c) 2026 CGAL_Lens4D developers.
// SPDX-License-Identifier: LGPL-3.0-or-later

#include "../internal/stage_clock.h"
#include "deformed_views_internal.h"
#include "rasterization.h"

#include <CGAL_Lens4D/internal/folded_views.h>
#include <CGAL_Lens4D/volume_resampling.h>

#include <array>
#include <atomic>
#include <cmath>
#include <cstdint>
#include <limits>
#include <type_traits>

#if defined(__SSE2__)
#include <emmintrin.h>
#endif

namespace CGAL {
namespace Lens4D {

namespace {

// The corner t and the weight f along one axis of n voxels of the trilinear sample at voxel
// coordinate u: u clamped to [0, n - 1], snapped to the nearest integer when within 1e-9 of it
// (exact at voxel centres), t = min(n - 2, floor), f = the rest (0 when n == 1). The snap is
// decided on the rest: x - int(x) is exact, and x is within 1e-9 of an integer exactly when the
// rest or one minus it (also exact, for a rest above 1/2) is below 1e-9; so this equals clamping
// the value rounded by a std::round (which it was until issue 10) bit for bit, for less work.
inline void axis_corner(double u, int n, int& t, double& f) {
  const double x = std::min(double(n - 1), std::max(0.0, u)); // NaN: 0
  t = int(x);
  f = x - t;
  if (f < 1e-9) {
    f = 0;
  } else if (1.0 - f < 1e-9) {
    ++t;
    f = 0;
  }
  if (t > n - 2) { // at n - 1: the last cell at its far end
    t = n > 1 ? n - 2 : 0;
    f = n > 1 ? 1.0 : 0.0;
  }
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
    int i, j, k;
    double fx, fy, fz;
    axis_corner(ux, nx, i, fx);
    axis_corner(uy, ny, j, fy);
    axis_corner(uz, nz, k, fz);
    return at(i, j, k, fx, fy, fz);
  }
  // Whether every coordinate of u is in [-0.5, n - 1 - 1e-3] (on its axis): a cell whose four
  // vertices are so has every voxel it claims in (-1, n - 1 - 1e-9) (a voxel is at most 1e-9
  // outside the cell in barycentric terms), where interior() may be used.
  bool is_interior(const Point_3& u) const {
    return nx > 1 && ny > 1 && nz > 1 && u[0] >= -0.5 && u[1] >= -0.5 && u[2] >= -0.5 &&
           u[0] <= nx - 1 - 1e-3 && u[1] <= ny - 1 - 1e-3 && u[2] <= nz - 1 - 1e-3;
  }
  // The sample at u in (-1, n - 1 - 1e-9) on every axis: there the clamps of axis_corner() and
  // its last-cell case do nothing, and its snap is done with one truncation.
  double interior(double ux, double uy, double uz) const {
    int i, j, k;
    double fx, fy, fz;
    interior_corner(ux, i, fx);
    interior_corner(uy, j, fy);
    interior_corner(uz, k, fz);
    // the rests are 0 or in [1e-9, 1 - 1e-9], never 1: a + f (b - a) is exact at 0 and one
    // product shorter than at()'s form
    const double* p = src + (std::size_t(i) + sy * std::size_t(j) + sz * std::size_t(k));
    auto lerp = [](double a, double b, double f) { return a + f * (b - a); };
    const double c00 = lerp(p[0], p[1], fx), c10 = lerp(p[sy], p[sy + 1], fx);
    const double c01 = lerp(p[sz], p[sz + 1], fx), c11 = lerp(p[sz + sy], p[sz + sy + 1], fx);
    return lerp(lerp(c00, c10, fy), lerp(c01, c11, fy), fz);
  }

  // interior() at u + g i for the voxels i = ib..ie of a row whose claimed[idx] is 0 (idx =
  // idx0 + i - ib), written to dst[idx] and claimed; returns their number. The same operations
  // in the same order as interior() (bit for bit its values), on two lanes where it has two
  // independent ones: x and y, the rows (j, k) and (j, k + 1), then (j + 1, k) and (j + 1, k + 1).
  std::size_t interior_row(const double* u, const double* g, int ib, int ie, std::size_t idx0,
                           char* claimed, double* dst) const {
    std::size_t visited = 0, idx = idx0;
#if defined(__SSE2__)
    const __m128d uxy = _mm_set_pd(u[1], u[0]), gxy = _mm_set_pd(g[1], g[0]);
    const __m128d tiny = _mm_set1_pd(1e-9);
    const double uz = u[2], gz = g[2];
    const double* const values = src;
    const std::size_t row = sy, slice = sz;
    visited += for_unclaimed(ib, ie, idx, claimed, [&](int i, std::size_t idx) {
      const double di = i;
      const __m128d xy = _mm_add_pd(uxy, _mm_mul_pd(gxy, _mm_set1_pd(di)));
      const double z = uz + gz * di;
      const __m128i t = _mm_cvttpd_epi32(_mm_add_pd(xy, tiny)); // interior_corner() of x, y
      __m128d f = _mm_sub_pd(xy, _mm_cvtepi32_pd(t));
      f = _mm_andnot_pd(_mm_cmplt_pd(f, tiny), f);
      int tk;
      double fz;
      interior_corner(z, tk, fz);
      const int ti = _mm_cvtsi128_si32(t), tj = _mm_cvtsi128_si32(_mm_shuffle_epi32(t, 1));
      const double* p =
          values + (std::size_t(ti) + row * std::size_t(tj) + slice * std::size_t(tk));
      const __m128d fx = _mm_unpacklo_pd(f, f), fy = _mm_unpackhi_pd(f, f);
      const __m128d r0 = _mm_loadu_pd(p), r1 = _mm_loadu_pd(p + slice);
      const __m128d r2 = _mm_loadu_pd(p + row), r3 = _mm_loadu_pd(p + row + slice);
      const __m128d a0 = _mm_unpacklo_pd(r0, r1), b0 = _mm_unpackhi_pd(r0, r1);
      const __m128d a1 = _mm_unpacklo_pd(r2, r3), b1 = _mm_unpackhi_pd(r2, r3);
      const __m128d c0 = _mm_add_pd(a0, _mm_mul_pd(fx, _mm_sub_pd(b0, a0))); // c00, c01
      const __m128d c1 = _mm_add_pd(a1, _mm_mul_pd(fx, _mm_sub_pd(b1, a1))); // c10, c11
      const __m128d c = _mm_add_pd(c0, _mm_mul_pd(fy, _mm_sub_pd(c1, c0)));
      const double lo = _mm_cvtsd_f64(c), hi = _mm_cvtsd_f64(_mm_unpackhi_pd(c, c));
      dst[idx] = lo + fz * (hi - lo);
    });
#else
    visited += for_unclaimed(ib, ie, idx, claimed, [&](int i, std::size_t idx) {
      const double di = i;
      dst[idx] = interior(u[0] + g[0] * di, u[1] + g[1] * di, u[2] + g[2] * di);
    });
#endif
    return visited;
  }

  // Whether u + g i is in (-1 + 1e-6, n - 1 - 1e-6) on every axis for i = ib and i = ie, so
  // for every voxel between (the coordinates are affine in i): there operator() needs no clamp.
  bool row_in_range(const double* u, const double* g, int ib, int ie) const {
    const int n[3] = {nx, ny, nz};
    bool in = nx > 1 && ny > 1 && nz > 1;
    for (int a = 0; a < 3; ++a) {
      const double b = u[a] + g[a] * ib, e = u[a] + g[a] * ie, hi = n[a] - 1 - 1e-6;
      in = in && b > -1 + 1e-6 && e > -1 + 1e-6 && b < hi && e < hi;
    }
    return in;
  }
  // operator() at u + g i for the unclaimed voxels i = ib..ie of a row_in_range() row, as
  // interior_row(): there axis_corner()'s clamps and last-cell case do nothing (below 0 its
  // truncation and snap give t = 0, f = 0 as the clamp does), and its snap and at()'s lerps,
  // (1 - f) a + f b, are done on two lanes in the same operations.
  std::size_t unclamped_row(const double* u, const double* g, int ib, int ie, std::size_t idx,
                            char* claimed, double* dst) const {
    std::size_t visited = 0;
#if defined(__SSE2__)
    const __m128d uxy = _mm_set_pd(u[1], u[0]), gxy = _mm_set_pd(g[1], g[0]);
    const __m128d tiny = _mm_set1_pd(1e-9), one = _mm_set1_pd(1.0);
    visited += for_unclaimed(ib, ie, idx, claimed, [&](int i, std::size_t idx) {
      const double di = i;
      const __m128d xy = _mm_add_pd(uxy, _mm_mul_pd(gxy, _mm_set1_pd(di)));
      __m128i t = _mm_cvttpd_epi32(xy);
      __m128d f = _mm_sub_pd(xy, _mm_cvtepi32_pd(t));
      const __m128d snap = _mm_cmplt_pd(f, tiny);
      const __m128d up = _mm_andnot_pd(snap, _mm_cmplt_pd(_mm_sub_pd(one, f), tiny));
      t = _mm_sub_epi32(t, _mm_shuffle_epi32(_mm_castpd_si128(up), _MM_SHUFFLE(3, 3, 2, 0)));
      f = _mm_andnot_pd(_mm_or_pd(snap, up), f);
      const double z = u[2] + g[2] * di;
      int tk = int(z);
      double fz = z - tk;
      if (fz < 1e-9) {
        fz = 0;
      } else if (1.0 - fz < 1e-9) {
        ++tk;
        fz = 0;
      }
      const int ti = _mm_cvtsi128_si32(t), tj = _mm_cvtsi128_si32(_mm_shuffle_epi32(t, 1));
      const double* p = src + (std::size_t(ti) + sy * std::size_t(tj) + sz * std::size_t(tk));
      const __m128d fx = _mm_unpacklo_pd(f, f), fy = _mm_unpackhi_pd(f, f);
      const __m128d gx = _mm_sub_pd(one, fx), gy = _mm_sub_pd(one, fy);
      const __m128d r0 = _mm_loadu_pd(p), r1 = _mm_loadu_pd(p + sz);
      const __m128d r2 = _mm_loadu_pd(p + sy), r3 = _mm_loadu_pd(p + sy + sz);
      const __m128d c0 = _mm_add_pd(_mm_mul_pd(gx, _mm_unpacklo_pd(r0, r1)),
                                    _mm_mul_pd(fx, _mm_unpackhi_pd(r0, r1))); // c00, c01
      const __m128d c1 = _mm_add_pd(_mm_mul_pd(gx, _mm_unpacklo_pd(r2, r3)),
                                    _mm_mul_pd(fx, _mm_unpackhi_pd(r2, r3))); // c10, c11
      const __m128d c = _mm_add_pd(_mm_mul_pd(gy, c0), _mm_mul_pd(fy, c1));
      const double lo = _mm_cvtsd_f64(c), hi = _mm_cvtsd_f64(_mm_unpackhi_pd(c, c));
      dst[idx] = (1.0 - fz) * lo + fz * hi;
    });
#else
    visited += for_unclaimed(ib, ie, idx, claimed, [&](int i, std::size_t idx) {
      const double di = i;
      dst[idx] = (*this)(u[0] + g[0] * di, u[1] + g[1] * di, u[2] + g[2] * di);
    });
#endif
    return visited;
  }

private:
  // axis_corner() of x in (-1, n - 1 - 1e-9): x within 1e-9 below an integer truncates to it,
  // then a rest below 1e-9 (negative for those) is 0. (It may differ from axis_corner() when
  // x + 1e-9 rounds across an integer: x within 1e-16 of 1e-9 of it, a change of the value
  // below 1e-9 of a voxel difference.)
  static void interior_corner(double x, int& t, double& f) {
    t = int(x + 1e-9);
    f = x - t;
    f = f < 1e-9 ? 0.0 : f;
  }
  double at(int i, int j, int k, double fx, double fy, double fz) const {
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

// The trilinear pass without cells or views asked for: the rows of interior cells by
// Trilinear_sampler::interior_row(), the other rows that need no clamp by unclamped_row(), the
// rest voxel by voxel (operator()).
struct Trilinear_rows : Row_loop {
  const Trilinear_sampler* sample;
  const std::vector<char>* interior_cell;
  double* dst;
  // the rows are queued and sampled by batches (the sampling loop then runs without the
  // rasterizer's branches between its voxels)
  struct Row {
    double u[3], g[3];
    std::size_t idx;
    int ib, ie;
    bool interior;
  };
  static constexpr int capacity = 512;
  Row rows[capacity];
  int n = 0;
  std::size_t visited = 0;
  double g[3] = {0, 0, 0};
  bool interior = false;
  void flush() {
    for (int r = 0; r < n; ++r) {
      const Row& w = rows[r];
      if (w.interior) {
        visited += sample->interior_row(w.u, w.g, w.ib, w.ie, w.idx, claimed, dst);
        continue;
      }
      if (sample->row_in_range(w.u, w.g, w.ib, w.ie)) {
        visited += sample->unclamped_row(w.u, w.g, w.ib, w.ie, w.idx, claimed, dst);
        continue;
      }
      std::size_t idx = w.idx;
      visited += for_unclaimed(w.ib, w.ie, idx, claimed, [&](int i, std::size_t idx) {
        const double di = i;
        dst[idx] = (*sample)(w.u[0] + w.g[0] * di, w.u[1] + w.g[1] * di, w.u[2] + w.g[2] * di);
      });
    }
    n = 0;
  }
  std::size_t finish() {
    flush();
    return visited;
  }
  // For the source prefetch: the cells and the texture in input voxels.
  const std::vector<Cell>* cells = nullptr;
  const std::vector<Point_3>* texture = nullptr;
  // Asks for the input rows that cell c samples to be brought into the cache: the lines from
  // its texture box's first voxel, in each row (j, k) of the box widened by the sample's second
  // corner; nothing for a box of more than 16 x 16 rows or 4 lines (a large cell, whose rows the
  // prefetch would not cover in time). Only a hint: no value depends on it.
  void prefetch_source(const Cell& c) const {
    const std::vector<Point_3>& t = *texture;
    Point_3 lo = t[c[0]], hi = t[c[0]];
    for (int a = 1; a < 4; ++a) {
      lo = lo.cwiseMin(t[c[a]]);
      hi = hi.cwiseMax(t[c[a]]);
    }
    const int n[3] = {sample->nx, sample->ny, sample->nz};
    int b0[3], b1[3];
    for (int a = 0; a < 3; ++a) {
      if (!(lo[a] > -1.0 && hi[a] < double(n[a]))) return; // also NaN
      b0[a] = std::max(0, int(lo[a]));
      b1[a] = std::min(n[a] - 1, int(hi[a]) + 1);
    }
    if (b1[1] - b0[1] >= 16 || b1[2] - b0[2] >= 16 || b1[0] - b0[0] >= 32) return;
    for (int k = b0[2]; k <= b1[2]; ++k)
      for (int j = b0[1]; j <= b1[1]; ++j) {
        const double* row =
            sample->src + (std::size_t(j) * sample->sy + std::size_t(k) * sample->sz);
        for (int i = b0[0]; i <= b1[0] + 7; i += 8)
          __builtin_prefetch(row + std::min(i, b1[0]));
      }
  }
  void cell(std::size_t ci, const Cell&, const Eigen::Matrix3d&, const Point_3&,
            const Eigen::Matrix3d& M, const Eigen::Vector3d&) {
    // every sixth cell, the source of the cell twelve ahead: a grid tetrahedralization's cells
    // come six per cube along the rows of cubes, so this is the cube two ahead (measured best
    // on the 256^3 benchmark: 2% faster; the input lines are not yet in the cache there)
    if (ci % 6 == 0 && ci + 12 < cells->size()) prefetch_source((*cells)[ci + 12]);
    interior = (*interior_cell)[ci] != 0;
    for (int a = 0; a < 3; ++a)
      g[a] = M(a, 0);
  }
  static constexpr bool queued_rows = true;
  // row() when `keep`, without a branch on it (the row is written to the queue either way and
  // counted only when kept), for Compact_cell_rows
  void row_if(bool keep, int, int, int ib, int ie, std::size_t idx, const Eigen::Vector3d& u) {
    Row& w = rows[n];
    for (int a = 0; a < 3; ++a) {
      w.u[a] = u[a];
      w.g[a] = g[a];
    }
    w.idx = idx;
    w.ib = ib;
    w.ie = ie;
    w.interior = interior;
    n += int(keep);
    if (n == capacity) flush();
  }
  void row(int j, int k, int ib, int ie, std::size_t idx, const Eigen::Vector3d& u) {
    row_if(true, j, k, ib, ie, idx, u);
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
  return rasterize(d, d.texture, 1, f); // f need not be thread-safe
}

namespace internal {

namespace {
std::atomic<int> maximum_threads{0}; // 0: the hardware's

// The pictures' views of a Folded_views_request made in the resampling pass: per slab, the views
// deformed_field_views() makes in its own rasterization (same cells, same voxels, same order).
struct Pass_views {
  const Lens_set_3* lenses;
  const std::vector<double>* cell_values;
  std::vector<char> outside; // cells_outside_lenses()
  std::vector<Field_views> lens, cells;
  std::vector<Row_views> rows;
  Pass_views(const Volume_3& grid, const Deformation_3& d, const Lens_set_3& l,
             const std::array<int, 3>& voxel, int slabs)
      : lenses(&l), cell_values(&d.cell_distortion), outside(cells_outside_lenses(d, l)),
        lens(std::size_t(slabs), Field_views(grid.dims, voxel, true)),
        cells(std::size_t(slabs), Field_views(grid.dims, voxel, false)) {
    for (int s = 0; s < slabs; ++s)
      rows.emplace_back(lens[std::size_t(s)], cells[std::size_t(s)]);
  }
  Deformed_field_views finish() {
    for (Row_views& r : rows)
      r.finish();
    return {merged(lens), merged(cells)};
  }
};
} // namespace

Folded_views_request*& folded_views_request() {
  thread_local Folded_views_request* request = nullptr;
  return request;
}

void set_maximum_volume_threads(int n) {
  maximum_threads.store(std::max(0, n));
}
int maximum_volume_threads() {
  return maximum_threads.load();
}

namespace {
// resample_volume(); with `views`, the trilinear pass also fills them (at every voxel it visits).
Volume_3 resample_with(const Volume_3& in, const Deformation_3& d, Interpolation interp,
                       const double* background, Resampling_statistics* stats,
                       std::vector<int>* cell_of_voxel, Pass_views* views) {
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
  // the per-voxel work, with or without the cell index (decided once, not per voxel)
  const auto run = [&](auto value_at, auto with_cells) {
    return rasterize_spans(d, &phi_idx, 0, [&](int) {
      return [&](const Span& s) {
        const Eigen::Vector3d u = s.u, g = s.g;
        const int cell = s.cell;
        return [&, u, g, cell](std::size_t idx, int i) {
          const double di = i;
          dst[idx] = value_at(u[0] + g[0] * di, u[1] + g[1] * di, u[2] + g[2] * di);
          if (decltype(with_cells)::value) (*cell_of_voxel)[idx] = cell;
        };
      };
    });
  };
  const auto run_cells = [&](auto value_at) {
    return cell_of_voxel ? run(value_at, std::true_type()) : run(value_at, std::false_type());
  };
  const auto run_trilinear = [&](const Trilinear_sampler& sample,
                                 const std::vector<char>& interior_cell, auto with_cells,
                                 auto with_views) {
    constexpr bool viewed = decltype(with_views)::value;
    const auto make_span = [&](int) {
      return [&](const Span& s) {
        const int cell = s.cell;
        const bool interior = interior_cell[std::size_t(cell)] != 0;
        Row_views* row = nullptr;
        bool outside_lenses = false;
        if (viewed) { // as deformed_field_views()
          row = &views->rows[std::size_t(s.slab)];
          row->start(s.j, s.k, (*views->cell_values)[std::size_t(cell)]);
          outside_lenses = views->outside[std::size_t(cell)] != 0;
        }
        return [&, cell, interior, row, outside_lenses](std::size_t idx, int i) {
          const double di = i; // s lives while its row is visited
          const double x = s.u[0] + s.g[0] * di, y = s.u[1] + s.g[1] * di, z = s.u[2] + s.g[2] * di;
          dst[idx] = interior ? sample.interior(x, y, z) : sample(x, y, z);
          if (decltype(with_cells)::value) (*cell_of_voxel)[idx] = cell;
          if (viewed)
            row->add(i, outside_lenses ? 2.0 : views->lenses->normalized_distance(s.at2(i)));
        };
      };
    };
    return viewed ? rasterize_spans(d, &phi_idx, int(views->rows.size()), make_span, &d.texture)
                  : rasterize_spans(d, &phi_idx, 0, make_span);
  };
  if (interp == Interpolation::NEAREST) {
    visited = run_cells([&](double x, double y, double z) {
      const int i = round_clamped(x, nx), j = round_clamped(y, ny), k = round_clamped(z, nz);
      return src[std::size_t(i) + std::size_t(nx) * (std::size_t(j) + std::size_t(ny) * k)];
    });
  } else {
    const Trilinear_sampler sample(src, in.dims);
    std::vector<char> interior_cell(d.cells.size());
    for (std::size_t c = 0; c < d.cells.size(); ++c) {
      const Cell& t = d.cells[c];
      interior_cell[c] = sample.is_interior(phi_idx[t[0]]) && sample.is_interior(phi_idx[t[1]]) &&
                         sample.is_interior(phi_idx[t[2]]) && sample.is_interior(phi_idx[t[3]]);
    }
    const std::false_type no;
    visited = cell_of_voxel ? run_trilinear(sample, interior_cell, std::true_type(), no)
              : views       ? run_trilinear(sample, interior_cell, no, std::true_type())
                            : rasterize_spans(d, &phi_idx, 0, [&](int) {
                          Trilinear_rows rows;
                          rows.sample = &sample;
                          rows.interior_cell = &interior_cell;
                          rows.dst = dst;
                          rows.cells = &d.cells;
                          rows.texture = &phi_idx;
                          return rows;
                        });
  }
  if (stats) {
    stats->voxels = in.number_of_voxels();
    stats->outside_voxels = stats->voxels - visited;
    stats->seconds = seconds_since(t0);
  }
  return out;
}
} // namespace

Volume_3 resample_volume(const Volume_3& in, const Deformation_3& d, Interpolation interp,
                         const double* background, Resampling_statistics* stats,
                         std::vector<int>* cell_of_voxel) {
  return resample_with(in, d, interp, background, stats, cell_of_voxel, nullptr);
}

Volume_3 resample_volume_with_views(const Volume_3& in, const Deformation_3& d,
                                    Interpolation interp, const double* background,
                                    Resampling_statistics* stats, const Lens_set_3& lenses,
                                    Folded_views_request& request) {
  request.done = false;
  const Interpolation used = interp != Interpolation::AUTOMATIC ? interp
                             : in.is_label_image                ? Interpolation::NEAREST
                                                                : Interpolation::TRILINEAR;
  bool fits = used == Interpolation::TRILINEAR && d.cell_distortion.size() == d.cells.size() &&
              in.is_on_grid(d.dims, d.voxel_to_world);
  for (int a = 0; a < 3; ++a)
    fits = fits && request.voxel[std::size_t(a)] >= 0 &&
           request.voxel[std::size_t(a)] < in.dims[std::size_t(a)];
  if (!fits) return resample_with(in, d, interp, background, stats, nullptr, nullptr);
  const int slabs = std::max(1, std::min(slabs_for(in.number_of_voxels()), d.dims[2]));
  Pass_views views(in, d, lenses, request.voxel, slabs);
  Volume_3 out = resample_with(in, d, interp, background, stats, nullptr, &views);
  request.views = views.finish();
  request.done = true;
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
  rasterize(d, d.texture, 0, [&](std::size_t idx, int, const Point_3& phi) {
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
  rasterize(d, d.texture, 0, [&](std::size_t idx, int cell, const Point_3&) {
    out.data[idx] = values[std::size_t(cell)];
  });
  return out;
}

} // namespace Lens4D
} // namespace CGAL
