// Copyright (c) 2026 CGAL_Lens4D developers.
// SPDX-License-Identifier: LGPL-3.0-or-later
//
// Reading and writing scalar 3D volumes (the first stage of DESIGN.md 2): NIfTI-1 and NIfTI-2
// (.nii, .nii.gz, through libnifti2), INR (.inr, .inr.gz, through CGAL ImageIO), NRRD (.nrrd,
// .nhdr, through Teem) and headerless raw files. The format libraries stay behind this header:
// including it pulls in only the standard library and Eigen.
//
// World coordinates are millimetres in the RAS+ convention of NIfTI (x to the Right, y to the
// Anterior, z to the Superior). NRRD files in an LPS or LAS space are converted on reading; INR
// and raw files have no orientation and are axis aligned.

#ifndef CGAL_LENS4D_IO_VOLUME_IO_H
#define CGAL_LENS4D_IO_VOLUME_IO_H

#include <CGAL_Lens4D/Volume_3.h>

#include <Eigen/Core>

#include <array>
#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <utility>
#include <vector>

/// \file
/// \ingroup PkgLens4DIO
/// \brief Reading and writing scalar 3D volumes (the first stage of DESIGN.md 2): NIfTI-1 and
/// NIfTI-2 (.nii, .nii.gz, through libnifti2), INR (.inr, .inr.gz, through CGAL ImageIO), NRRD
/// (.nrrd, .nhdr, through Teem) and headerless raw files.

namespace CGAL {
namespace Lens4D {
/// \addtogroup PkgLens4DIO
/// @{

/// Reads the volume in `path`; the format is chosen by the (case-insensitive) extension:
/// .nii / .nii.gz (NIfTI-1 or NIfTI-2; `voxel_to_world` is the sform if sform_code > 0, else the
/// qform, else diag(pixdim); converted to mm if xyz_units is metres or microns), .inr /
/// .inr.gz (axis aligned; origin from TX/TY/TZ), .nrrd / .nhdr (space directions and space origin
/// if present, else spacings and axis mins; a missing spacing counts as 1 mm).
/// Voxel types: uint8, int16, uint16, int32, float32 and float64.
/// Throws `Error` with
/// - IO_ERROR: the file does not exist or cannot be opened (the message names `path`);
/// - MALFORMED_FILE: unreadable header, truncated or corrupt data, zero, negative or non-finite
///   spacing, singular orientation;
/// - UNSUPPORTED_FORMAT: unknown extension (use `read_raw_volume()` for raw data), another voxel
///   type, more than one component (RGB, vector) or more than 3 dimensions (e.g. dim[4] > 1);
/// - NON_FINITE_INPUT: NaN or infinite voxels (the message gives their count).
/// Libnifti diagnostics on stderr are switched off (nifti_set_debug_level(0)); CGAL ImageIO and
/// Teem may still print to stderr.
Volume_3 read_volume(const std::string& path);

/// Reads a headerless file of `dims[0] * dims[1] * dims[2]` little-endian voxels of `type`,
/// x fastest, with voxel size `spacing` (mm) and voxel (0, 0, 0) at `origin` (mm), axis aligned.
/// Throws `Error` with IO_ERROR (cannot open `path`), INVALID_PARAMETER (a dim < 1, a spacing
/// not > 0, a non-finite origin), MALFORMED_FILE (the file size differs from the expected one;
/// the message gives both byte counts), NON_FINITE_INPUT (NaN or infinite voxels).
Volume_3 read_raw_volume(const std::string& path, const std::array<int, 3>& dims, Voxel_type type,
                         const std::array<double, 3>& spacing = {{1.0, 1.0, 1.0}},
                         const Eigen::Vector3d& origin = Eigen::Vector3d::Zero());

/// What `write_volume()` does with a value outside the range of the storage type.
enum class Out_of_range_policy {
  THROW, ///< throw `Error` (INVALID_PARAMETER) naming the count and range; nothing is written
  CLAMP  ///< clamp it to the nearest value of the range
};

/// Writes `v` to `path` in the format given by the (case-insensitive) extension: .nii / .nii.gz
/// (NIfTI-1; NIfTI-2 when `v.nifti->version == 2` or a dim exceeds 32767), .inr (uncompressed)
/// / .inr.gz, .nrrd
/// (raw encoding, space "right-anterior-superior"), .raw (data only, as `write_raw_volume()`).
/// Values are converted to `v.type`: integer types are rounded to the nearest integer (halves
/// away from zero); a value outside the range of the type is handled by `policy`. For NIfTI,
/// when `v.nifti` is set, its other fields are written back, scl_slope / scl_inter are kept
/// (stored = (value - inter) / slope) if `v.type` still matches its datatype, and dim, pixdim,
/// qform and sform are written unchanged if `v` still has the geometry that was read; otherwise
/// the sform is `voxel_to_world` and the qform its closest rigid-plus-scaling form.
/// Precision: NIfTI-1 stores matrices as float32; CGAL's INR writer prints the spacing and the
/// origin (a float32) with 6 significant digits; NIfTI-2, NRRD and raw keep doubles. The file is
/// written completely or not at all: it is written to a temporary file in the same directory,
/// checked, then renamed onto `path`. Throws `Error` with
/// - INVALID_PARAMETER: `check_volume()` fails, or a value is out of range with THROW;
/// - NON_FINITE_INPUT: a value is NaN or infinite;
/// - UNSUPPORTED_FORMAT: unknown extension (.nhdr is read-only: it makes two files), or INR for
///   a volume that is not axis aligned with positive directions (INR has no orientation);
/// - IO_ERROR: the directory does not exist, the file cannot be created, written or renamed.
void write_volume(const Volume_3& v, const std::string& path,
                  Out_of_range_policy policy = Out_of_range_policy::THROW);

/// Writes the voxel values of `v` only (no geometry), converted to `v.type` as in
/// `write_volume()`, little-endian, x fastest, atomically (temporary file then rename). The
/// result reads back with `read_raw_volume(path, v.dims, v.type, v.spacing, v.origin())`.
/// Throws `Error` as `write_volume()`.
void write_raw_volume(const Volume_3& v, const std::string& path,
                      Out_of_range_policy policy = Out_of_range_policy::THROW);

/// @}
} // namespace Lens4D
} // namespace CGAL

#endif // CGAL_LENS4D_IO_VOLUME_IO_H
