// Copyright (c) 2026 CGAL_Lens4D developers.
// SPDX-License-Identifier: LGPL-3.0-or-later
//
// The pictures' views of the lens distance before and after a deformation and of a per-cell
// value, computed voxel by voxel in slabs of slices (one thread each) without the fields'
// volumes: the default run's pictures once made three 56 MB volumes for six slices and six
// projections.

#include "rasterization.h"

#include <CGAL_Lens4D/volume_resampling.h>

#include <cmath>
#include <limits>

namespace CGAL {
namespace Lens4D {

namespace {

// Slab s's views merged into the first, in slab order (the order of the minima of a pass over
// the whole grid).
Field_views merged(std::vector<Field_views>& slabs) {
  for (std::size_t s = 1; s < slabs.size(); ++s)
    slabs[0].merge(slabs[s]);
  return std::move(slabs[0]);
}

// The voxel box lo..hi (inclusive, clamped to the grid; lo > hi on an axis when empty) outside
// which every voxel centre of `grid` is outside every lens's support box, so that its
// normalized distance is exactly 2 (Lens_set_3::normalized_distance()): the voxel-space box of
// the support boxes' corners, widened by one voxel. False when a lens has no support box.
bool support_voxel_box(const Volume_3& grid, const Lens_set_3& lenses, std::array<int, 3>& lo,
                       std::array<int, 3>& hi) {
  Eigen::Vector3d blo = Eigen::Vector3d::Constant(std::numeric_limits<double>::infinity());
  Eigen::Vector3d bhi = -blo;
  for (const Lens_set_3::Entry& e : lenses.entries()) {
    if (!e.has_box) return false;
    for (int c = 0; c < 8; ++c) {
      const Point_3 w((c & 1) ? e.hi[0] : e.lo[0], (c & 2) ? e.hi[1] : e.lo[1],
                      (c & 4) ? e.hi[2] : e.lo[2]);
      const Eigen::Vector3d u = grid.voxel_of_world(w);
      blo = blo.cwiseMin(u);
      bhi = bhi.cwiseMax(u);
    }
  }
  for (int a = 0; a < 3; ++a) {
    if (!std::isfinite(blo[a]) || !std::isfinite(bhi[a])) return false;
    const double n = grid.dims[std::size_t(a)];
    lo[std::size_t(a)] = int(std::max(0.0, std::floor(blo[a]) - 1));
    hi[std::size_t(a)] = int(std::min(n - 1, std::ceil(bhi[a]) + 1));
  }
  return true;
}

// `f` (views of the voxels of box lo..hi only, NaN elsewhere) completed with the value `outside`
// at every other voxel: the slices' NaNs take it, and so do the minima of the rays that leave
// the box.
void complete_outside_box(Field_views& f, const std::array<int, 3>& lo,
                          const std::array<int, 3>& hi, double outside) {
  for (int a = 0; a < 3; ++a) {
    const std::size_t sa = std::size_t(a);
    for (double& x : f.slices[sa])
      if (std::isnan(x)) x = outside;
    const std::size_t u = a == 0 ? 1 : 0, v = a == 2 ? 1 : 2; // the view's axes
    const bool ray_leaves = lo[sa] > 0 || hi[sa] < f.dims[sa] - 1 || lo[sa] > hi[sa];
    for (int iv = 0; iv < f.dims[v]; ++iv)
      for (int iu = 0; iu < f.dims[u]; ++iu) {
        const bool out = ray_leaves || iu < lo[u] || iu > hi[u] || iv < lo[v] || iv > hi[v];
        double& m = f.minima[sa][std::size_t(iu) + std::size_t(f.dims[u]) * std::size_t(iv)];
        if (out && !(m <= outside)) m = outside; // as Field_views::add(): NaN is none yet
      }
  }
}

// Per cell: whether its deformed texture (widened by far more than the rasterizer's tolerance
// moves a voxel's phi out of it) is outside every lens's support box, so that the normalized
// distance of every voxel it holds is 2; none when a lens has no box.
std::vector<char> cells_outside_lenses(const Deformation_3& d, const Lens_set_3& lenses) {
  std::vector<char> out(d.cells.size(), 0);
  for (const Lens_set_3::Entry& e : lenses.entries())
    if (!e.has_box) return out;
  for (std::size_t c = 0; c < d.cells.size(); ++c) {
    const Cell& t = d.cells[c];
    Point_3 lo = d.texture[t[0]], hi = lo;
    for (int m = 1; m < 4; ++m) {
      lo = lo.cwiseMin(d.texture[t[m]]);
      hi = hi.cwiseMax(d.texture[t[m]]);
    }
    const Point_3 margin =
        Point_3::Constant(1e-6 * (1 + lo.cwiseAbs().maxCoeff() + hi.cwiseAbs().maxCoeff()));
    lo -= margin;
    hi += margin;
    bool meets = false;
    for (const Lens_set_3::Entry& e : lenses.entries())
      meets = meets || ((lo.array() <= e.hi.array()).all() && (hi.array() >= e.lo.array()).all());
    out[c] = !meets;
  }
  return out;
}

// A slab's views of the lens distance (with minima) and of the cell values (slices), filled row
// by row as Field_views::add() of each voxel would: the minimum along axis 0 of a row is folded
// once, when the next row starts (and at finish()).
struct Row_views {
  Field_views *fl, *fc;
  std::size_t nx, ny;
  int j = -1, k = -1;
  double row_minimum = std::numeric_limits<double>::quiet_NaN(), value = 0;
  bool on1 = false, on2 = false; // the row is in slice 1 (j == voxel[1]), in slice 2
  double *s1 = nullptr, *s2 = nullptr, *m1 = nullptr, *m2 = nullptr, *c1 = nullptr, *c2 = nullptr;
  Row_views(Field_views& l, Field_views& c)
      : fl(&l), fc(&c), nx(std::size_t(l.dims[0])), ny(std::size_t(l.dims[1])) {}
  static void fold(double& minimum, double v) {
    if (!(minimum <= v)) minimum = v; // as Field_views: NaN is none yet, the first equal stays
  }
  void finish() {
    if (j >= 0 && !std::isnan(row_minimum) && !fl->minima[0].empty())
      fold(fl->minima[0][std::size_t(j) + ny * std::size_t(k)], row_minimum);
    row_minimum = std::numeric_limits<double>::quiet_NaN();
  }
  void start(int row_j, int row_k, double cell_value) {
    if (row_j != j || row_k != k) {
      finish();
      j = row_j;
      k = row_k;
      on1 = j == fl->voxel[1];
      on2 = k == fl->voxel[2];
      const std::size_t o1 = nx * std::size_t(k), o2 = nx * std::size_t(j);
      s1 = fl->slices[1].data() + o1;
      s2 = fl->slices[2].data() + o2;
      if (!fl->minima[0].empty()) {
        m1 = fl->minima[1].data() + o1;
        m2 = fl->minima[2].data() + o2;
      }
      c1 = fc->slices[1].data() + o1;
      c2 = fc->slices[2].data() + o2;
    }
    value = cell_value;
  }
  void add(int i, double v) {
    const std::size_t ui = std::size_t(i);
    if (i == fl->voxel[0]) {
      const std::size_t p0 = std::size_t(j) + ny * std::size_t(k);
      fl->slices[0][p0] = v;
      fc->slices[0][p0] = value;
    }
    if (on1) {
      s1[ui] = v;
      c1[ui] = value;
    }
    if (on2) {
      s2[ui] = v;
      c2[ui] = value;
    }
    if (m1 == nullptr || !std::isfinite(v)) return;
    fold(m1[ui], v);
    fold(m2[ui], v);
    fold(row_minimum, v);
  }
};

// The per-voxel functor of a row of deformed_field_views().
struct Row_voxel {
  Row_views* r;
  const Lens_set_3* lenses;
  Span s;
  bool outside_lenses;
  int only_i; // >= 0: without minima, a row off slices 1 and 2 has one voxel on slice 0
  void operator()(std::size_t, int i) const {
    if (only_i >= 0 && i != only_i) return;
    r->add(i, outside_lenses ? 2.0 : lenses->normalized_distance(s.at(i)));
  }
};

} // namespace

Field_views lens_distance_views(const Volume_3& grid, const Lens_set_3& lenses,
                                const std::array<int, 3>& voxel) {
  const Field_views empty(grid.dims, voxel, true); // checks the grid and the voxel
  // only the voxels that may be in a lens's support box are computed, when the lenses bound it
  std::array<int, 3> lo{{0, 0, 0}}, hi{{grid.dims[0] - 1, grid.dims[1] - 1, grid.dims[2] - 1}};
  const bool boxed = support_voxel_box(grid, lenses, lo, hi);
  const int kb0 = lo[2], nk = std::max(0, hi[2] - lo[2] + 1);
  const int slabs = std::max(1, std::min(slabs_for(grid.number_of_voxels()), std::max(1, nk)));
  std::vector<Field_views> views(std::size_t(slabs), empty);
  if (nk > 0 && lo[0] <= hi[0] && lo[1] <= hi[1])
    run_slabs(nk, slabs, [&](int s, int kb, int ke) {
      Field_views& f = views[std::size_t(s)];
      for (int k = kb0 + kb; k < kb0 + ke; ++k)
        for (int j = lo[1]; j <= hi[1]; ++j)
          for (int i = lo[0]; i <= hi[0]; ++i) // as make_field_volume()
            f.add(i, j, k, lenses.normalized_distance(grid.world_of_voxel(i, j, k)));
    });
  Field_views f = merged(views);
  if (boxed) complete_outside_box(f, lo, hi, 2.0);
  return f;
}

Deformed_field_views deformed_field_views(const Volume_3& grid, const Deformation_3& d,
                                          const Lens_set_3& lenses,
                                          const std::vector<double>& cell_values,
                                          const std::array<int, 3>& voxel, bool with_minima) {
  if (cell_values.size() != d.cells.size())
    throw Error(Error_code::INVALID_PARAMETER, "one value per deformed cell is needed");
  if (!grid.is_on_grid(d.dims, d.voxel_to_world))
    throw Error(Error_code::INVALID_PARAMETER,
                "the pictures' grid is not the grid the deformation was computed for");
  const Field_views lens_empty(grid.dims, voxel, with_minima), cell_empty(grid.dims, voxel, false);
  const int slabs =
      std::max(1, std::min(slabs_for(std::size_t(d.dims[0]) * d.dims[1] * d.dims[2]), d.dims[2]));
  std::vector<Field_views> lens(std::size_t(slabs), lens_empty),
      cells(std::size_t(slabs), cell_empty);
  const std::vector<char> outside = cells_outside_lenses(d, lenses);
  std::vector<Row_views> rows;
  for (int slab = 0; slab < slabs; ++slab)
    rows.emplace_back(lens[std::size_t(slab)], cells[std::size_t(slab)]);
  rasterize_spans(d, &d.texture, slabs, [&](int slab) {
    Row_views& r = rows[std::size_t(slab)];
    return [&](const Span& s) {
      r.start(s.j, s.k, cell_values[std::size_t(s.cell)]);
      // without minima only the three slices count: off the two slices that hold whole rows,
      // a row has one voxel on the third (i = voxel[0])
      const int only_i = with_minima || r.on1 || r.on2 ? -1 : voxel[0];
      // as deformed_lens_distance(): 2 outside every box
      return Row_voxel{&r, &lenses, s, outside[std::size_t(s.cell)] != 0, only_i};
    };
  });
  for (Row_views& r : rows)
    r.finish();
  return {merged(lens), merged(cells)};
}

} // namespace Lens4D
} // namespace CGAL
