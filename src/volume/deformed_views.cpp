// Copyright (c) 2026 CGAL_Lens4D developers.
// SPDX-License-Identifier: LGPL-3.0-or-later
//
// The pictures' views of the lens distance before and after a deformation and of a per-cell
// value, computed voxel by voxel in slabs of slices (one thread each) without the fields'
// volumes: the default run's pictures once made three 56 MB volumes for six slices and six
// projections.

#include "deformed_views_internal.h"
#include "rasterization.h"

#include <CGAL_Lens4D/volume_resampling.h>

#include <cmath>
#include <limits>

namespace CGAL {
namespace Lens4D {

namespace {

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
