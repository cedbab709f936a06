// Copyright (c) 2026 CGAL_Lens4D developers.
// SPDX-License-Identifier: LGPL-3.0-or-later
//
// Private helpers shared by the volume I/O translation units (one per format library).

#ifndef CGAL_LENS4D_SRC_IO_VOLUME_IO_INTERNAL_H
#define CGAL_LENS4D_SRC_IO_VOLUME_IO_INTERNAL_H

#include <CGAL_Lens4D/IO/volume_io.h>

#include <Eigen/Core>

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

/// A temporary file next to `target` that is removed on destruction unless `commit()` renamed
/// it onto `target`. Its name keeps the extension `extension` (the format libraries choose the
/// format and compression from the name).
class Temporary_file {
public:
  Temporary_file(const std::string& target, const std::string& extension);
  ~Temporary_file();
  Temporary_file(const Temporary_file&) = delete;
  Temporary_file& operator=(const Temporary_file&) = delete;
  const std::string& path() const { return path_; }
  /// Renames the temporary file onto the target; throws IO_ERROR on failure.
  void commit();

private:
  std::string target_, path_;
  bool committed_ = false;
};

// One reader and one writer per format library; writers receive a checked volume and write
// `path` directly (the caller gives them a temporary path); they throw on failure.
Volume_3 read_nifti(const std::string& path);
void write_nifti(const Volume_3& v, const std::string& path, Out_of_range_policy policy);
Volume_3 read_inr(const std::string& path);
void write_inr(const Volume_3& v, const std::string& path, bool compressed,
               Out_of_range_policy policy);
Volume_3 read_nrrd(const std::string& path);
void write_nrrd(const Volume_3& v, const std::string& path, Out_of_range_policy policy);

} // namespace internal
} // namespace Lens4D
} // namespace CGAL

#endif // CGAL_LENS4D_SRC_IO_VOLUME_IO_INTERNAL_H
