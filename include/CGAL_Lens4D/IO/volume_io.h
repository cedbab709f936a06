// Copyright (c) 2026 CGAL_Lens4D developers.
// SPDX-License-Identifier: LGPL-3.0-or-later
//
// Reading and writing scalar 3D volumes (the first stage of DESIGN.md 2): NIfTI-1 and NIfTI-2
// (.nii, .nii.gz, through libnifti2), INR (.inr, .inr.gz, through CGAL ImageIO), NRRD (.nrrd,
// .nhdr, through Teem) and headerless raw files. The format libraries stay behind this header:
// including it pulls in only the standard library, Eigen and the named parameters.
//
// World coordinates are millimetres in the RAS+ convention of NIfTI (x to the Right, y to the
// Anterior, z to the Superior). NRRD files in an LPS or LAS space are converted on reading; INR
// and raw files have no orientation and are axis aligned.

#ifndef CGAL_LENS4D_IO_VOLUME_IO_H
#define CGAL_LENS4D_IO_VOLUME_IO_H

#include <CGAL_Lens4D/Volume_3.h>
#include <CGAL_Lens4D/named_parameters.h>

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
/// - UNSUPPORTED_FORMAT also when the voxels would need more than `maximum_memory` bytes, or
///   for an .nhdr whose detached data file lies outside the header's folder (the message says
///   what was claimed and what is allowed).
/// Every size is checked before anything is allocated: header dims with overflow-safe products,
/// against the file size (uncompressed data; MALFORMED_FILE "the header claims N bytes, the
/// file has M") and against the budget; compressed data are read in chunks, so a short .gz
/// fails after reading what it holds. NRRD headers are pre-scanned (line length, known fields,
/// sizes) before Teem parses them; NIfTI dims, datatype, bitpix and vox_offset are checked
/// before libnifti reads data. What the format libraries print on stderr is captured and put
/// into the one-line message.
///
/// \cgalNamedParamsBegin
///   \cgalParamNBegin{maximum_memory}
///     \cgalParamDescription{the most bytes the voxels may take (as doubles, 8 per voxel, plus
///       the stored bytes)}
///     \cgalParamType{`std::uint64_t`}
///     \cgalParamDefault{`default_maximum_memory()` (half the physical memory)}
///   \cgalParamNEnd
///   \cgalParamNBegin{allow_external_data}
///     \cgalParamDescription{whether an .nhdr may name a data file outside its own folder
///       (an absolute path or one with `..`)}
///     \cgalParamType{`bool`}
///     \cgalParamDefault{`false`}
///   \cgalParamNEnd
/// \cgalNamedParamsEnd
template <typename NamedParameters = parameters::Default_named_parameters>
Volume_3 read_volume(const std::string& path,
                     const NamedParameters& np = parameters::default_values());

/// The limits a volume reader applies (the named parameters of `read_volume()`).
struct Volume_read_limits {
  std::uint64_t maximum_memory = 0; ///< 0: `default_maximum_memory()`
  bool allow_external_data = false; ///< an .nhdr may name a data file outside its folder
};

/// `read_volume()` with its limits as a struct.
Volume_3 read_volume(const std::string& path, const Volume_read_limits& limits);

/// Half the physical memory of the machine (sysconf), or 4 GiB if it cannot be known.
std::uint64_t default_maximum_memory();

/// Parses a memory size: a positive integer of bytes, optionally followed by K, M, G or T
/// (powers of 1024, case-insensitive, an optional trailing B or iB): "512M", "4G", "1000000".
/// Throws `Error` (INVALID_PARAMETER) naming `text` for anything else or a size past 2^64.
std::uint64_t parse_memory_size(const std::string& text);

/// Formats a byte count for messages: "1.0 GiB (1073741824 bytes)".
std::string memory_size_string(std::uint64_t bytes);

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

template <typename NamedParameters>
Volume_3 read_volume(const std::string& path, const NamedParameters& np) {
  using parameters::choose_parameter;
  using parameters::get_parameter;
  Volume_read_limits limits;
  limits.maximum_memory =
      choose_parameter(get_parameter(np, internal_np::maximum_memory), std::uint64_t(0));
  limits.allow_external_data =
      choose_parameter(get_parameter(np, internal_np::allow_external_data), false);
  return read_volume(path, limits);
}

/// @}
} // namespace Lens4D
} // namespace CGAL

#endif // CGAL_LENS4D_IO_VOLUME_IO_H
