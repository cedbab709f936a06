// Copyright (c) 2026 CGAL_Lens4D developers.
// SPDX-License-Identifier: LGPL-3.0-or-later
//
// Private helpers shared by the volume I/O translation units (one per format library).

#ifndef CGAL_LENS4D_SRC_IO_VOLUME_IO_INTERNAL_H
#define CGAL_LENS4D_SRC_IO_VOLUME_IO_INTERNAL_H

#include <CGAL_Lens4D/IO/volume_io.h>

#include <Eigen/Core>

#include <cstdint>
#include <cstdio>
#include <string>
#include <vector>

namespace CGAL {
namespace Lens4D {
namespace internal {

/// Throws `Error(code, message)`.
[[noreturn]] void fail(Error_code code, const std::string& message);

/// Throws IO_ERROR naming `path` unless it is an existing regular file that can be opened.
void require_readable_file(const std::string& path);

/// `path` in lower case, for extension tests.
std::string lower_case(const std::string& path);

/// True if `s` ends with `suffix`.
bool ends_with(const std::string& s, const std::string& suffix);

/// Converts `n` native-endian voxels of `type` at `buffer` to doubles:
/// `out[i] = stored[i] * slope + inter`, or `stored[i]` if `slope` is 0 or (1, 0).
std::vector<double> decode_values(const void* buffer, Voxel_type type, std::size_t n,
                                  double slope = 0.0, double inter = 0.0);

/// Converts `v.data` to native-endian bytes of `v.type` (stored = (value - inter) / slope when
/// `slope` is neither 0 nor (1, 0)), rounding for integer types and applying `policy` to values
/// out of range. Throws INVALID_PARAMETER (out of range with THROW).
std::vector<unsigned char> encode_values(const Volume_3& v, Out_of_range_policy policy,
                                         double slope = 0.0, double inter = 0.0);

/// Throws NON_FINITE_INPUT with the count of NaN / infinite values of `data` read from `path`.
void check_finite_values(const std::vector<double>& data, const std::string& path);

/// The column norms of the 3x3 part of `m`.
std::array<double, 3> column_norms(const Eigen::Matrix4d& m);

/// The affine map of an axis-aligned grid.
Eigen::Matrix4d axis_aligned_voxel_to_world(const std::array<double, 3>& spacing,
                                            const Eigen::Vector3d& origin);

/// Sets `v.voxel_to_world` and `v.spacing` from the matrix `m` read from `path`; throws
/// MALFORMED_FILE for a non-finite matrix, a zero / negative / non-finite spacing or a singular
/// matrix.
void set_geometry_read(Volume_3& v, const Eigen::Matrix4d& m, const std::string& path);

// ---- limits (volume_io_limits.cpp) ----

/// `limits.maximum_memory`, or `default_maximum_memory()` when it is 0.
std::uint64_t budget_of(const Volume_read_limits& limits);

/// Checks the dims a header of `path` claims (each >= 1, the first three <= 2^30, products
/// without overflow) and that the voxels (stored bytes plus doubles) fit the budget; returns
/// the stored bytes. Throws MALFORMED_FILE or UNSUPPORTED_FORMAT (over the budget).
std::uint64_t check_volume_size(const std::vector<std::uint64_t>& dims, Voxel_type type,
                                const Volume_read_limits& limits, const std::string& path);
/// The same for voxels of `word` bytes named `type_name`.
std::uint64_t check_volume_size(const std::vector<std::uint64_t>& dims, std::size_t word,
                                const std::string& type_name, const Volume_read_limits& limits,
                                const std::string& path);

/// True if `path` starts with the gzip magic bytes.
bool is_gzip_file(const std::string& path);

/// Throws MALFORMED_FILE unless `data_path` holds `bytes` bytes after `offset`.
void check_data_fits_file(std::uint64_t bytes, std::uint64_t offset, const std::string& data_path,
                          const std::string& path);

/// Sends stderr (file descriptor 2) to a temporary file while it lives; `text()` gives what was
/// written, on one line. For the format libraries, which print their own diagnostics.
class Stderr_capture {
public:
  Stderr_capture();
  ~Stderr_capture();
  Stderr_capture(const Stderr_capture&) = delete;
  Stderr_capture& operator=(const Stderr_capture&) = delete;
  /// Restores stderr and returns what was captured (newlines folded, at most ~300 characters).
  std::string text();

private:
  void restore();
  std::FILE* file_ = nullptr;
  int saved_ = -1;
};

/// `message`, followed by what the library printed (if anything) in parentheses.
std::string with_library_text(const std::string& message, Stderr_capture& capture);

/// Checks the header of the .nrrd / .nhdr `path` before Teem parses it (nrrd_scan.cpp): lines
/// of at most 512 characters, known fields only, sizes within the budget and the file, a
/// detached data file inside the header's folder unless `limits.allow_external_data`.
void scan_nrrd_header(const std::string& path, const Volume_read_limits& limits);

// One reader and one writer per format library; writers receive a checked volume and write
// `file` (a temporary file next to `path`, whose name does not tell the format); they throw
// on failure.
Volume_3 read_nifti(const std::string& path, const Volume_read_limits& limits);
void write_nifti(const Volume_3& v, const std::string& path, const std::string& file,
                 Out_of_range_policy policy);
Volume_3 read_inr(const std::string& path, const Volume_read_limits& limits);
void write_inr(const Volume_3& v, const std::string& file, bool compressed,
               Out_of_range_policy policy);
Volume_3 read_nrrd(const std::string& path, const Volume_read_limits& limits);
void write_nrrd(const Volume_3& v, const std::string& file, Out_of_range_policy policy);

} // namespace internal
} // namespace Lens4D
} // namespace CGAL

#endif // CGAL_LENS4D_SRC_IO_VOLUME_IO_INTERNAL_H
