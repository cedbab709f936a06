// Copyright (c) 2026 CGAL_Lens4D developers.
// SPDX-License-Identifier: LGPL-3.0-or-later
//
// Resampling volumes through a deformation: an output voxel centre x is located in a deformed
// cell, phi(x) is interpolated barycentrically, and the input is sampled at phi(x).

#ifndef CGAL_LENS4D_VOLUME_RESAMPLING_H
#define CGAL_LENS4D_VOLUME_RESAMPLING_H

#include <CGAL_Lens4D/Deformation_3.h>
#include <CGAL_Lens4D/IO/pictures.h>
#include <CGAL_Lens4D/Volume_3.h>
#include <CGAL_Lens4D/named_parameters.h>
#include <CGAL_Lens4D/options_enums.h>

#include <functional>
#include <vector>

/// \file
/// \ingroup PkgLens4DVolumes
/// \brief Resampling volumes through a deformation: an output voxel centre x is located in a
/// deformed cell, phi(x) is interpolated barycentrically, and the input is sampled at phi(x).

namespace CGAL {
namespace Lens4D {
/// \addtogroup PkgLens4DVolumes
/// @{

/// What `resample_volume()` did (named parameter `resampling_statistics`).
struct Resampling_statistics {
  std::size_t voxels = 0;         ///< output voxels
  std::size_t outside_voxels = 0; ///< voxels in no deformed cell (given the background value)
  double seconds = 0;             ///< wall-clock time of the resampling
};

namespace internal {
Volume_3 resample_volume(const Volume_3& input, const Deformation_3& d, Interpolation interpolation,
                         const double* background, Resampling_statistics* stats,
                         std::vector<int>* cell_of_voxel);
/// The most threads the rasterization of deformed cells (resample_volume(), the pictures'
/// fields) may use: n >= 1, or 0 for the hardware's (the default). The results do not depend
/// on it (each thread takes a slab of slices, each cell in the order of the cells); for
/// benchmarks and tests.
void set_maximum_volume_threads(int n);
} // namespace internal

/// Resamples `input` through `d` onto `input`'s own grid (which must be `d`'s grid: same dims
/// and voxel_to_world, else INVALID_PARAMETER): the output voxel x shows the input at phi(x),
/// phi interpolated in the deformed cell that contains x.
///
/// Without `background_value`, a mesh that does not cover the grid (Mesh_3's, for example)
/// leaves the rest of the volume as it was; a grid mesh with a fixed boundary covers every voxel.
///
/// \cgalNamedParamsBegin
///   \np_interpolation
///   \np_background_value
///   \np_resampling_statistics
///   \np_voxel_cells
/// \cgalNamedParamsEnd
/// \cgalThrows{INVALID_PARAMETER} when <code>input</code> is not on <code>d</code>'s grid
template <typename NP = parameters::Default_named_parameters>
Volume_3 resample_volume(const Volume_3& input, const Deformation_3& d,
                         const NP& np = parameters::default_values()) {
  using parameters::choose_parameter;
  using parameters::get_parameter;
  const Interpolation interp =
      choose_parameter(get_parameter(np, internal_np::interpolation), Interpolation::AUTOMATIC);
  const double bg = choose_parameter(get_parameter(np, internal_np::background_value), 0.0);
  const bool has_bg = !parameters::is_default_parameter<NP, internal_np::background_value_t>::value;
  Resampling_statistics* stats = choose_parameter(
      get_parameter(np, internal_np::resampling_statistics), (Resampling_statistics*)nullptr);
  std::vector<int>* cells =
      choose_parameter(get_parameter(np, internal_np::voxel_cells), (std::vector<int>*)nullptr);
  return internal::resample_volume(input, d, interp, has_bg ? &bg : nullptr, stats, cells);
}

/// Calls `f(voxel linear index, cell, phi)` for every voxel centre of `d`'s grid that lies in a
/// deformed cell, phi being the interpolated texture position (world mm). The engine of
/// `resample_volume()`: each deformed cell is rasterized by scanlines of its voxel box.
/// Returns the number of voxels visited (each voxel once).
std::size_t for_each_deformed_voxel(const Deformation_3& d,
                                    const std::function<void(std::size_t, int, const Point_3&)>& f);

/// `source` carried onto the grid of `grid` (its dims and voxel_to_world; the type, label flag
/// and NIfTI fields stay those of `source`): each voxel of the grid takes the value of the
/// nearest voxel of `source` at the same world position (through both voxel-to-world
/// matrices), or `outside_value` when that position is outside `source`. Labels on another grid
/// of the same world space (the FSL MNI grid 182 x 218 x 182 and ch2's 181 x 217 x 181) are so
/// put on the input's grid. `inside` receives the number of grid voxels inside `source`.
/// Throws INVALID_PARAMETER when no voxel centre of the grid is inside `source`, or when a
/// NIfTI volume gives no orientation (qform_code and sform_code both 0).
Volume_3 resample_onto_grid(const Volume_3& source, const Volume_3& grid, double outside_value = 0,
                            std::size_t* inside = nullptr);

/// A volume on `grid` whose voxel value is f(world position of the voxel centre).
Volume_3 make_field_volume(const Volume_3& grid, const std::function<double(const Point_3&)>& f);

/// The lens region seen in the output: voxel value = normalized lens distance of phi(x)
/// (NaN outside every cell). Its level-1 contour is where the lens border ended up.
Volume_3 deformed_lens_distance(const Volume_3& grid, const Deformation_3& d,
                                const Lens_set_3& lenses);

/// Per-voxel value of a per-cell quantity (e.g. `d.cell_distortion`), NaN outside every cell.
Volume_3 cell_values_volume(const Volume_3& grid, const Deformation_3& d,
                            const std::vector<double>& cell_values);

/// The pictures' views (slices through `voxel` and minima along the axes, see `Field_views`) of
/// `make_field_volume(grid, lenses.normalized_distance)`, the same values, without that volume.
/// Throws `Error` (INVALID_PARAMETER) when `voxel` is outside the grid.
Field_views lens_distance_views(const Volume_3& grid, const Lens_set_3& lenses,
                                const std::array<int, 3>& voxel);

/// What the pictures draw of a deformation: the views of `deformed_lens_distance(grid, d,
/// lenses)` (with minima when `with_minima`) and of `cell_values_volume(grid, d, cell_values)`
/// (slices only), from one pass over the deformed cells, the same values, without those
/// volumes. Without minima the values are computed only at the voxels of the three slices (the
/// side-by-side figure of `lens4d magnify --compare` draws no projection).
struct Deformed_field_views {
  Field_views lens_distance; ///< lens distance of what each voxel shows
  Field_views cell_values;   ///< the value of the cell at each voxel (e.g. its s1/s3)
};
/// Throws `Error` (INVALID_PARAMETER) as `cell_values_volume()` or when `voxel` is outside the
/// grid or `grid` is not on `d`'s grid.
Deformed_field_views deformed_field_views(const Volume_3& grid, const Deformation_3& d,
                                          const Lens_set_3& lenses,
                                          const std::vector<double>& cell_values,
                                          const std::array<int, 3>& voxel, bool with_minima = true);

/// @}
} // namespace Lens4D
} // namespace CGAL

#endif
