// Copyright (c) 2026 CGAL_Lens4D developers.
// SPDX-License-Identifier: LGPL-3.0-or-later
//
// A volume carried onto another grid of the same world space (nearest voxel through the two
// voxel-to-world matrices): labels on the FSL MNI grid used with ch2, for instance.

#include <CGAL_Lens4D/volume_resampling.h>

#include <cmath>

namespace CGAL {
namespace Lens4D {

namespace {

// True when the volume was read from a NIfTI file that gives no orientation (qform_code and
// sform_code 0: libnifti then makes a matrix from the voxel sizes only).
bool orientation_unknown(const Volume_3& v) {
  return v.nifti && v.nifti->qform_code <= 0 && v.nifti->sform_code <= 0;
}

} // namespace

Volume_3 resample_onto_grid(const Volume_3& source, const Volume_3& grid, double outside_value,
                            std::size_t* inside) {
  if (orientation_unknown(source) || orientation_unknown(grid))
    throw Error(Error_code::INVALID_PARAMETER,
                "the orientation of a volume cannot be read (NIfTI qform_code and sform_code are "
                "both 0): it cannot be put on another grid");
  if (source.data.size() != source.number_of_voxels() || source.number_of_voxels() == 0)
    throw Error(Error_code::INVALID_PARAMETER,
                "the volume's data size does not match its dimensions");
  // grid voxel (i, j, k) -> source voxel coordinates
  const Eigen::Matrix4d M = source.world_to_voxel() * grid.voxel_to_world;
  Volume_3 out = source;
  out.dims = grid.dims;
  out.set_voxel_to_world(grid.voxel_to_world);
  out.data.assign(grid.number_of_voxels(), outside_value);
  const int sx = source.dims[0], sy = source.dims[1], sz = source.dims[2];
  std::size_t hits = 0, idx = 0;
  for (int k = 0; k < grid.dims[2]; ++k)
    for (int j = 0; j < grid.dims[1]; ++j) {
      const Eigen::Vector3d row =
          M.block<3, 1>(0, 3) + M.block<3, 1>(0, 1) * j + M.block<3, 1>(0, 2) * k;
      for (int i = 0; i < grid.dims[0]; ++i, ++idx) {
        const Eigen::Vector3d u = row + M.block<3, 1>(0, 0) * i;
        const double a = std::floor(u[0] + 0.5), b = std::floor(u[1] + 0.5),
                     c = std::floor(u[2] + 0.5);
        if (a < 0 || b < 0 || c < 0 || a >= sx || b >= sy || c >= sz) continue;
        out.data[idx] = source(int(a), int(b), int(c));
        ++hits;
      }
    }
  if (hits == 0)
    throw Error(Error_code::INVALID_PARAMETER,
                "the volume does not overlap the grid it is to be put on (no voxel centre of the "
                "grid is in it)");
  if (inside) *inside = hits;
  return out;
}

} // namespace Lens4D
} // namespace CGAL
