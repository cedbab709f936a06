// Copyright (c) 2026 CGAL_Lens4D developers.
// SPDX-License-Identifier: LGPL-3.0-or-later
//
// Internal: the pieces of deformed_field_views() that the resampling pass also uses when it makes
// the pictures' views in its own pass over the voxels (internal::Folded_views_request).

#ifndef CGAL_LENS4D_SRC_VOLUME_DEFORMED_VIEWS_INTERNAL_H
#define CGAL_LENS4D_SRC_VOLUME_DEFORMED_VIEWS_INTERNAL_H

#include <CGAL_Lens4D/IO/pictures.h>
#include <CGAL_Lens4D/volume_resampling.h>

#include <cmath>
#include <limits>
#include <vector>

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
      if (!fl->minima[0].empty()) { // with_minima = false: slices only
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

} // namespace

} // namespace Lens4D
} // namespace CGAL

#endif
