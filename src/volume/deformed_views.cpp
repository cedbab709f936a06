// Copyright (c) 2026 CGAL_Lens4D developers.
// SPDX-License-Identifier: LGPL-3.0-or-later
//
// The pictures' views of the lens distance before and after a deformation and of a per-cell
// value, computed voxel by voxel in slabs of slices (one thread each) without the fields'
// volumes: the default run's pictures once made three 56 MB volumes for six slices and six
// projections.

#include "rasterization.h"

#include <CGAL_Lens4D/volume_resampling.h>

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

} // namespace

Field_views lens_distance_views(const Volume_3& grid, const Lens_set_3& lenses,
                                const std::array<int, 3>& voxel) {
  const Field_views empty(grid.dims, voxel, true); // checks the grid and the voxel
  const int slabs = std::max(1, std::min(slabs_for(grid.number_of_voxels()), grid.dims[2]));
  std::vector<Field_views> views(std::size_t(slabs), empty);
  run_slabs(grid.dims[2], slabs, [&](int s, int kb, int ke) {
    Field_views& f = views[std::size_t(s)];
    for (int k = kb; k < ke; ++k)
      for (int j = 0; j < grid.dims[1]; ++j)
        for (int i = 0; i < grid.dims[0]; ++i) // as make_field_volume()
          f.add(i, j, k, lenses.normalized_distance(grid.world_of_voxel(i, j, k)));
  });
  return merged(views);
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
  const std::size_t nx = std::size_t(d.dims[0]), ny = std::size_t(d.dims[1]);
  rasterize_spans(d, slabs, [&](int slab) {
    Field_views& fl = lens[std::size_t(slab)];
    Field_views& fc = cells[std::size_t(slab)];
    return [&](const Span& s) {
      const Row_interpolant phi(d, d.texture, s); // as deformed_lens_distance()
      const int j = int((s.idx / nx) % ny), k = int(s.idx / (nx * ny));
      const double value = cell_values[std::size_t(s.cell)];
      // without minima only the three slices count: off the two slices that hold whole rows,
      // a row has one voxel on the third (i = voxel[0])
      const int only_i = with_minima || j == voxel[1] || k == voxel[2] ? -1 : voxel[0];
      return [&fl, &fc, &lenses, phi, j, k, value, only_i](std::size_t, int i) {
        if (only_i >= 0 && i != only_i) return;
        fl.add(i, j, k, lenses.normalized_distance(phi(i)));
        fc.add(i, j, k, value);
      };
    };
  });
  return {merged(lens), merged(cells)};
}

} // namespace Lens4D
} // namespace CGAL
