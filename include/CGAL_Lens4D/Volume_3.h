// Copyright (c) 2026 CGAL_Lens4D developers.
// SPDX-License-Identifier: LGPL-3.0-or-later
//
// The scalar 3D volume of the package: a regular grid of values with its voxel-to-world
// matrix (mm, RAS+), the NIfTI header it was read from, and its consistency check. Reading and
// writing files is in IO/volume_io.h; including this header pulls in only the standard
// library and Eigen.

#ifndef CGAL_LENS4D_VOLUME_3_H
#define CGAL_LENS4D_VOLUME_3_H

#include <CGAL_Lens4D/Error.h>

#include <Eigen/Core>

#include <array>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <utility>
#include <vector>

/// \file
/// \ingroup PkgLens4DVolumes
/// \brief The scalar 3D volume of the package: a regular grid of values with its voxel-to-world
/// matrix (mm, RAS+), the NIfTI header it was read from, and its consistency check.

namespace CGAL {
namespace Lens4D {
/// \addtogroup PkgLens4DVolumes
/// @{

/// The storage type of the voxels of a volume file (values are held as `double` in memory).
enum class Voxel_type { UINT8, INT16, UINT16, INT32, FLOAT32, FLOAT64 };

/// The name of a voxel type, as printed in messages ("uint8", "float32", ...).
const char* voxel_type_name(Voxel_type type);

/// The size in bytes of one voxel of type `type` (1, 2, 2, 4, 4 or 8).
std::size_t voxel_type_size(Voxel_type type);

/// True for UINT8, INT16, UINT16 and INT32.
bool is_integer_voxel_type(Voxel_type type);

/// The lowest and the highest finite value that `type` can store
/// (for FLOAT32: -FLT_MAX and FLT_MAX; for FLOAT64: -DBL_MAX and DBL_MAX).
std::pair<double, double> voxel_type_range(Voxel_type type);

/// The fields of the NIfTI header a volume was read from, kept so that writing the volume back
/// to NIfTI reproduces them (see `write_volume()`). Header extensions are not kept.
/// Matrices map (i, j, k, 1) to world coordinates in the units of the file (`xyz_units`).
struct Nifti_header {
  int version = 1;                   ///< 1 (NIfTI-1, 348-byte header) or 2 (NIfTI-2, 540 bytes)
  int datatype = 0;                  ///< NIfTI DT_* code of the file
  std::array<std::int64_t, 8> dim{}; ///< dim[0] = number of dimensions, dim[1..7] = sizes
  std::array<double, 8> pixdim{};    ///< pixdim[0] = qfac, pixdim[1..3] = voxel sizes
  int qform_code = 0;                ///< NIFTI_XFORM_* code of the qform (0 = none)
  int sform_code = 0;                ///< NIFTI_XFORM_* code of the sform (0 = none)
  double quatern_b = 0, quatern_c = 0, quatern_d = 0;  ///< qform rotation quaternion
  double qoffset_x = 0, qoffset_y = 0, qoffset_z = 0;  ///< qform translation
  double qfac = 1;                                     ///< qform handedness, 1 or -1
  Eigen::Matrix4d qform = Eigen::Matrix4d::Identity(); ///< qform matrix as computed by nifti
  Eigen::Matrix4d sform = Eigen::Matrix4d::Identity(); ///< sform matrix (srow_x, srow_y, srow_z)
  double scl_slope = 0, scl_inter = 0; ///< value = stored * slope + inter (slope 0: no scaling)
  double cal_min = 0, cal_max = 0;     ///< display range
  int xyz_units = 0, time_units = 0;   ///< NIFTI_UNITS_* codes
  int intent_code = 0;                 ///< NIFTI_INTENT_* code (1002 = label)
  double intent_p1 = 0, intent_p2 = 0, intent_p3 = 0; ///< intent parameters
  std::string intent_name, descrip, aux_file;         ///< text fields
  double toffset = 0;                                 ///< time offset
  int freq_dim = 0, phase_dim = 0, slice_dim = 0;     ///< MRI acquisition axes
  int slice_code = 0;                                 ///< slice timing pattern
  std::int64_t slice_start = 0, slice_end = 0;        ///< slice timing range
  double slice_duration = 0;                          ///< time between slices
  /// `Volume_3::voxel_to_world` as it was read: when the volume still has this geometry (and
  /// the same dims) on writing, `dim`, `pixdim`, the qform and the sform are written unchanged.
  Eigen::Matrix4d voxel_to_world_read = Eigen::Matrix4d::Identity();
};

/// A scalar 3D volume on a regular grid. Voxel (i, j, k), 0 <= i < dims[0] etc., is
/// `data[i + dims[0] * (j + dims[1] * k)]` (x fastest) and its centre is at
/// `voxel_to_world * (i, j, k, 1)` in world coordinates (mm, RAS+).
struct Volume_3 {
  std::array<int, 3> dims{{0, 0, 0}};             ///< nx, ny, nz (each >= 1)
  std::array<double, 3> spacing{{1.0, 1.0, 1.0}}; ///< voxel size in mm (> 0): the norms of the
                                                  ///< first three columns of `voxel_to_world`
  Eigen::Matrix4d voxel_to_world =
      Eigen::Matrix4d::Identity();       ///< affine, last row (0,0,0,1);
                                         ///< includes spacing, direction and origin
  Voxel_type type = Voxel_type::FLOAT32; ///< storage type in files (kept on writing)
  bool is_label_image = false;           ///< the values are labels (integer `type`); a hint for the
                               ///< pipeline (set on reading a NIfTI file with intent "label")
  std::vector<double> data;          ///< nx * ny * nz values, NIfTI scl_slope / scl_inter applied
  std::optional<Nifti_header> nifti; ///< set when read from NIfTI; used when writing NIfTI

  /// nx * ny * nz.
  std::size_t number_of_voxels() const {
    return std::size_t(dims[0]) * std::size_t(dims[1]) * std::size_t(dims[2]);
  }
  /// The position of voxel (i, j, k) in `data` (not checked).
  std::size_t index(int i, int j, int k) const {
    return std::size_t(i) + std::size_t(dims[0]) * (std::size_t(j) + std::size_t(dims[1]) * k);
  }
  /// The value of voxel (i, j, k) (not checked).
  double operator()(int i, int j, int k) const { return data[index(i, j, k)]; }
  /// The value of voxel (i, j, k) (not checked).
  double& operator()(int i, int j, int k) { return data[index(i, j, k)]; }
  /// The value of voxel (i, j, k); throws `Error` (INVALID_PARAMETER) outside the grid.
  double at(int i, int j, int k) const;
  /// The value of voxel (i, j, k); throws `Error` (INVALID_PARAMETER) outside the grid.
  double& at(int i, int j, int k);

  /// The world position (mm) of the continuous voxel coordinates (i, j, k).
  Eigen::Vector3d world_of_voxel(double i, double j, double k) const {
    return (voxel_to_world * Eigen::Vector4d(i, j, k, 1.0)).head<3>();
  }
  /// The continuous voxel coordinates of the world point `p` (mm). Throws `Error`
  /// (INVALID_PARAMETER) when `voxel_to_world` is singular.
  Eigen::Vector3d voxel_of_world(const Eigen::Vector3d& p) const;
  /// The inverse of `voxel_to_world`; throws `Error` (INVALID_PARAMETER) when it is singular.
  Eigen::Matrix4d world_to_voxel() const;
  /// True when this volume has `dims` and, up to a relative 1e-6, `voxel_to_world` `m`: the
  /// grid test of resampling and of label volumes.
  bool is_on_grid(const std::array<int, 3>& other_dims, const Eigen::Matrix4d& m) const;
  /// The world position (mm) of the centre of voxel (0, 0, 0).
  Eigen::Vector3d origin() const { return voxel_to_world.block<3, 1>(0, 3); }
  /// Sets `voxel_to_world` and the `spacing` that it implies (its column norms). Throws
  /// `Error` (NON_FINITE_INPUT) for a non-finite matrix, (INVALID_PARAMETER) for a singular
  /// one or a last row other than (0, 0, 0, 1).
  void set_voxel_to_world(const Eigen::Matrix4d& m);
  /// The smallest and the largest value; throws `Error` (INVALID_PARAMETER) if `data` is empty.
  std::pair<double, double> value_range() const;
};

/// The geometric mean of the voxel spacing of `v`, (sx sy sz)^(1/3) in mm: the length of "one
/// voxel", with which lens radii and mesh sizes given in voxels are converted to mm.
inline double mean_spacing(const Volume_3& v) {
  return std::cbrt(v.spacing[0] * v.spacing[1] * v.spacing[2]);
}

/// An axis-aligned volume of `dims` voxels of `spacing` mm whose voxel (0, 0, 0) is at
/// `origin` (mm), all values equal to `value`, stored as `type`.
/// Throws `Error` (INVALID_PARAMETER) if a dim is < 1 or a spacing is not > 0,
/// (NON_FINITE_INPUT) if the spacing, origin or value is not finite.
Volume_3 make_volume(const std::array<int, 3>& dims, const std::array<double, 3>& spacing,
                     const Eigen::Vector3d& origin, Voxel_type type, double value = 0.0);

/// Checks that `v` is a consistent volume: dims >= 1, `data.size()` equal to nx * ny * nz,
/// `voxel_to_world` finite, invertible, with last row (0, 0, 0, 1), `spacing` > 0 and equal to
/// its column norms (relative tolerance 1e-6), `is_label_image` only with an integer type, every
/// value finite. Throws `Error` (INVALID_PARAMETER) or, for non-finite values, (NON_FINITE_INPUT).
void check_volume(const Volume_3& v);

/// \var Nifti_header::quatern_b
/// Qform quaternion b.
/// \var Nifti_header::quatern_c
/// Qform quaternion c.
/// \var Nifti_header::quatern_d
/// Qform quaternion d.
/// \var Nifti_header::qoffset_x
/// Qform offset x.
/// \var Nifti_header::qoffset_y
/// Qform offset y.
/// \var Nifti_header::qoffset_z
/// Qform offset z.
/// \var Nifti_header::scl_slope
/// Value = stored * scl_slope + scl_inter (slope 0: no scaling).
/// \var Nifti_header::scl_inter
/// See `scl_slope`.
/// \var Nifti_header::cal_min
/// Display range, low.
/// \var Nifti_header::cal_max
/// Display range, high.
/// \var Nifti_header::xyz_units
/// NIFTI_UNITS_* code of space.
/// \var Nifti_header::time_units
/// NIFTI_UNITS_* code of time.
/// \var Nifti_header::intent_p1
/// Intent parameter 1.
/// \var Nifti_header::intent_p2
/// Intent parameter 2.
/// \var Nifti_header::intent_p3
/// Intent parameter 3.
/// \var Nifti_header::intent_name
/// Intent name.
/// \var Nifti_header::descrip
/// Description.
/// \var Nifti_header::aux_file
/// Auxiliary file name.
/// \var Nifti_header::freq_dim
/// Frequency-encoding axis.
/// \var Nifti_header::phase_dim
/// Phase-encoding axis.
/// \var Nifti_header::slice_dim
/// Slice axis.
/// \var Nifti_header::slice_start
/// First slice of the timing pattern.
/// \var Nifti_header::slice_end
/// Last slice of the timing pattern.
/// @}
} // namespace Lens4D
} // namespace CGAL

#endif
