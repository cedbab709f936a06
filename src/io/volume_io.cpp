// Copyright (c) 2026 CGAL_Lens4D developers.
// SPDX-License-Identifier: LGPL-3.0-or-later
//
// Volume_3, value conversion, atomic writing, dispatch on the extension and raw files. The
// format libraries are used in volume_io_nifti.cpp, volume_io_inr.cpp and volume_io_nrrd.cpp.

#include "volume_io_internal.h"

#include "../internal/fresh_buffer.h"
#include "../internal/rounding.h"

#include <CGAL_Lens4D/internal/atomic_file.h>
#include <CGAL_Lens4D/internal/byte_order.h>

#include <Eigen/LU>

#include <algorithm>
#include <atomic>
#include <cctype>
#include <cerrno>
#include <cfloat>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <limits>
#include <sstream>
#include <type_traits>

#include <unistd.h>

namespace CGAL {
namespace Lens4D {

// ---- voxel types ---------------------------------------------------------------------------

const char* voxel_type_name(Voxel_type type) {
  switch (type) {
  case Voxel_type::UINT8:
    return "uint8";
  case Voxel_type::INT16:
    return "int16";
  case Voxel_type::UINT16:
    return "uint16";
  case Voxel_type::INT32:
    return "int32";
  case Voxel_type::FLOAT32:
    return "float32";
  case Voxel_type::FLOAT64:
    return "float64";
  }
  return "unknown";
}

std::size_t voxel_type_size(Voxel_type type) {
  switch (type) {
  case Voxel_type::UINT8:
    return 1;
  case Voxel_type::INT16:
    return 2;
  case Voxel_type::UINT16:
    return 2;
  case Voxel_type::INT32:
    return 4;
  case Voxel_type::FLOAT32:
    return 4;
  case Voxel_type::FLOAT64:
    return 8;
  }
  return 0;
}

bool is_integer_voxel_type(Voxel_type type) {
  return type != Voxel_type::FLOAT32 && type != Voxel_type::FLOAT64;
}

std::pair<double, double> voxel_type_range(Voxel_type type) {
  switch (type) {
  case Voxel_type::UINT8:
    return {0.0, 255.0};
  case Voxel_type::INT16:
    return {-32768.0, 32767.0};
  case Voxel_type::UINT16:
    return {0.0, 65535.0};
  case Voxel_type::INT32:
    return {-2147483648.0, 2147483647.0};
  case Voxel_type::FLOAT32:
    return {-double(FLT_MAX), double(FLT_MAX)};
  case Voxel_type::FLOAT64:
    return {-DBL_MAX, DBL_MAX};
  }
  return {0.0, 0.0};
}

// ---- Volume_3 ------------------------------------------------------------------------------

namespace {

void check_inside(const Volume_3& v, int i, int j, int k) {
  if (i < 0 || j < 0 || k < 0 || i >= v.dims[0] || j >= v.dims[1] || k >= v.dims[2] ||
      v.data.size() != v.number_of_voxels()) {
    std::ostringstream os;
    os << "voxel (" << i << ", " << j << ", " << k << ") is outside the " << v.dims[0] << " x "
       << v.dims[1] << " x " << v.dims[2] << " volume";
    internal::fail(Error_code::INVALID_PARAMETER, os.str());
  }
}

} // namespace

double Volume_3::at(int i, int j, int k) const {
  check_inside(*this, i, j, k);
  return data[index(i, j, k)];
}

double& Volume_3::at(int i, int j, int k) {
  check_inside(*this, i, j, k);
  return data[index(i, j, k)];
}

bool Volume_3::is_on_grid(const std::array<int, 3>& other_dims, const Eigen::Matrix4d& m) const {
  if (dims != other_dims) return false;
  const double scale =
      voxel_to_world.topLeftCorner<3, 3>().norm() + voxel_to_world.col(3).head<3>().norm();
  return (voxel_to_world - m).norm() <= 1e-6 * (1.0 + scale);
}

Eigen::Matrix4d Volume_3::world_to_voxel() const {
  Eigen::Matrix4d inverse;
  bool invertible = false;
  double determinant = 0.0;
  voxel_to_world.computeInverseAndDetWithCheck(inverse, determinant, invertible, 0.0);
  if (!invertible || !std::isfinite(determinant) || !inverse.allFinite())
    internal::fail(Error_code::INVALID_PARAMETER, "voxel_to_world is singular");
  return inverse;
}

Eigen::Vector3d Volume_3::voxel_of_world(const Eigen::Vector3d& p) const {
  return (world_to_voxel() * Eigen::Vector4d(p.x(), p.y(), p.z(), 1.0)).head<3>();
}

void Volume_3::set_voxel_to_world(const Eigen::Matrix4d& m) {
  if (!m.allFinite())
    internal::fail(Error_code::NON_FINITE_INPUT, "voxel_to_world has a non-finite entry");
  if (m(3, 0) != 0.0 || m(3, 1) != 0.0 || m(3, 2) != 0.0 || m(3, 3) != 1.0)
    internal::fail(Error_code::INVALID_PARAMETER, "voxel_to_world: last row is not (0, 0, 0, 1)");
  const double det = m.block<3, 3>(0, 0).determinant();
  const std::array<double, 3> norms = internal::column_norms(m);
  if (!(std::abs(det) > 1e-12 * norms[0] * norms[1] * norms[2]) || !std::isfinite(det))
    internal::fail(Error_code::INVALID_PARAMETER, "voxel_to_world is singular");
  voxel_to_world = m;
  spacing = norms;
}

std::pair<double, double> Volume_3::value_range() const {
  if (data.empty()) internal::fail(Error_code::INVALID_PARAMETER, "value_range: empty volume");
  const auto mm = std::minmax_element(data.begin(), data.end());
  return {*mm.first, *mm.second};
}

Volume_3 make_volume(const std::array<int, 3>& dims, const std::array<double, 3>& spacing,
                     const Eigen::Vector3d& origin, Voxel_type type, double value) {
  for (int d = 0; d < 3; ++d) {
    if (dims[d] < 1)
      internal::fail(Error_code::INVALID_PARAMETER, "make_volume: dims[" + std::to_string(d) +
                                                        "] = " + std::to_string(dims[d]) +
                                                        " is not >= 1");
    if (!std::isfinite(spacing[d]))
      internal::fail(Error_code::NON_FINITE_INPUT, "make_volume: non-finite spacing");
    if (!(spacing[d] > 0.0))
      internal::fail(Error_code::INVALID_PARAMETER,
                     "make_volume: spacing[" + std::to_string(d) + "] is not > 0");
  }
  if (!origin.allFinite() || !std::isfinite(value))
    internal::fail(Error_code::NON_FINITE_INPUT, "make_volume: non-finite origin or value");
  Volume_3 v;
  v.dims = dims;
  v.spacing = spacing;
  v.voxel_to_world = internal::axis_aligned_voxel_to_world(spacing, origin);
  v.type = type;
  v.data.assign(v.number_of_voxels(), value);
  return v;
}

void check_volume(const Volume_3& v) {
  using internal::fail;
  for (int d = 0; d < 3; ++d)
    if (v.dims[d] < 1)
      fail(Error_code::INVALID_PARAMETER, "volume: dims[" + std::to_string(d) +
                                              "] = " + std::to_string(v.dims[d]) + " is not >= 1");
  if (v.data.size() != v.number_of_voxels()) {
    std::ostringstream os;
    os << "volume: data has " << v.data.size() << " values, dims " << v.dims[0] << " x "
       << v.dims[1] << " x " << v.dims[2] << " need " << v.number_of_voxels();
    fail(Error_code::INVALID_PARAMETER, os.str());
  }
  const Eigen::Matrix4d& m = v.voxel_to_world;
  if (!m.allFinite()) fail(Error_code::INVALID_PARAMETER, "volume: non-finite voxel_to_world");
  if (m(3, 0) != 0.0 || m(3, 1) != 0.0 || m(3, 2) != 0.0 || m(3, 3) != 1.0)
    fail(Error_code::INVALID_PARAMETER, "volume: voxel_to_world last row is not (0, 0, 0, 1)");
  const std::array<double, 3> norms = internal::column_norms(m);
  for (int d = 0; d < 3; ++d) {
    if (!(v.spacing[d] > 0.0) || !std::isfinite(v.spacing[d]))
      fail(Error_code::INVALID_PARAMETER, "volume: spacing[" + std::to_string(d) +
                                              "] = " + std::to_string(v.spacing[d]) +
                                              " is not a positive number");
    if (std::abs(norms[d] - v.spacing[d]) > 1e-6 * v.spacing[d]) {
      std::ostringstream os;
      os << "volume: spacing[" << d << "] = " << v.spacing[d] << " differs from the norm of column "
         << d << " of voxel_to_world (" << norms[d] << "); use set_voxel_to_world()";
      fail(Error_code::INVALID_PARAMETER, os.str());
    }
  }
  const double det = m.block<3, 3>(0, 0).determinant();
  if (!(std::abs(det) > 1e-12 * norms[0] * norms[1] * norms[2]))
    fail(Error_code::INVALID_PARAMETER, "volume: voxel_to_world is singular");
  if (v.is_label_image && !is_integer_voxel_type(v.type))
    fail(Error_code::INVALID_PARAMETER, std::string("volume: a label image needs an integer "
                                                    "type, not ") +
                                            voxel_type_name(v.type));
  std::size_t bad = 0;
  for (double x : v.data)
    if (!std::isfinite(x)) ++bad;
  if (bad > 0)
    fail(Error_code::NON_FINITE_INPUT,
         "volume: " + std::to_string(bad) + " values are NaN or infinite");
}

// ---- helpers -------------------------------------------------------------------------------

namespace internal {

void fail(Error_code code, const std::string& message) {
  throw Error(code, message);
}

void require_readable_file(const std::string& path) {
  std::error_code ec;
  const auto status = std::filesystem::status(path, ec);
  if (ec || !std::filesystem::exists(status))
    fail(Error_code::IO_ERROR, "cannot read '" + path + "': no such file");
  if (!std::filesystem::is_regular_file(status))
    fail(Error_code::IO_ERROR, "cannot read '" + path + "': not a regular file");
  std::ifstream in(path, std::ios::binary);
  if (!in) fail(Error_code::IO_ERROR, "cannot open '" + path + "': " + std::strerror(errno));
}

std::string lower_case(const std::string& path) {
  std::string s = path;
  std::transform(s.begin(), s.end(), s.begin(),
                 [](unsigned char c) { return char(std::tolower(c)); });
  return s;
}

bool ends_with(const std::string& s, const std::string& suffix) {
  return s.size() >= suffix.size() &&
         s.compare(s.size() - suffix.size(), suffix.size(), suffix) == 0;
}

namespace {

template <typename T>
void decode_as(const unsigned char* in, std::size_t n, bool scale, double slope, double inter,
               std::vector<double>& out) {
  for (std::size_t i = 0; i < n; ++i) {
    T x;
    std::memcpy(&x, in + i * sizeof(T), sizeof(T));
    out[i] = scale ? double(x) * slope + inter : double(x);
  }
}

template <typename T>
void store_as(double x, unsigned char* out) {
  const T y = static_cast<T>(x);
  std::memcpy(out, &y, sizeof(T));
}

bool uses_scaling(double slope, double inter) {
  return slope != 0.0 && std::isfinite(slope) && std::isfinite(inter) &&
         !(slope == 1.0 && inter == 0.0);
}

} // namespace

std::vector<double> decode_values(const void* buffer, Voxel_type type, std::size_t n, double slope,
                                  double inter) {
  // on huge pages: the zero fill of a fresh 57 MB buffer was 14 000 page faults, the larger
  // part of reading ch2 on a virtual machine
  std::vector<double> out;
  assign_fresh(out, n, 0.0);
  const auto* in = static_cast<const unsigned char*>(buffer);
  const bool scale = uses_scaling(slope, inter);
  switch (type) {
  case Voxel_type::UINT8:
    decode_as<std::uint8_t>(in, n, scale, slope, inter, out);
    break;
  case Voxel_type::INT16:
    decode_as<std::int16_t>(in, n, scale, slope, inter, out);
    break;
  case Voxel_type::UINT16:
    decode_as<std::uint16_t>(in, n, scale, slope, inter, out);
    break;
  case Voxel_type::INT32:
    decode_as<std::int32_t>(in, n, scale, slope, inter, out);
    break;
  case Voxel_type::FLOAT32:
    decode_as<float>(in, n, scale, slope, inter, out);
    break;
  case Voxel_type::FLOAT64:
    decode_as<double>(in, n, scale, slope, inter, out);
    break;
  }
  return out;
}

namespace {
// The values out of a voxel type's range met by encode_as().
struct Outside_values {
  std::size_t count = 0;
  double lowest = std::numeric_limits<double>::infinity(), highest = -lowest;
};

// encode_values() for one voxel type T: the type's switch out of the per-voxel loop.
template <typename T>
void encode_as(const std::vector<double>& data, bool scale, double slope, double inter,
               const std::pair<double, double>& range, unsigned char* out, Outside_values& o) {
  const std::size_t n = data.size();
  for (std::size_t i = 0; i < n; ++i) {
    double x = scale ? (data[i] - inter) / slope : data[i];
    if (std::is_integral<T>::value) x = internal::round_half_away(x);
    if (!(x >= range.first && x <= range.second)) {
      ++o.count;
      o.lowest = std::min(o.lowest, x);
      o.highest = std::max(o.highest, x);
      x = std::clamp(x, range.first, range.second);
    }
    store_as<T>(x, out + i * sizeof(T));
  }
}
} // namespace

std::vector<unsigned char> encode_values(const Volume_3& v, Out_of_range_policy policy,
                                         double slope, double inter) {
  const std::size_t size = voxel_type_size(v.type);
  const std::size_t n = v.data.size();
  std::vector<unsigned char> out(n * size);
  const bool scale = uses_scaling(slope, inter);
  const auto range = voxel_type_range(v.type);
  Outside_values o;
  unsigned char* b = out.data();
  switch (v.type) {
  case Voxel_type::UINT8:
    encode_as<std::uint8_t>(v.data, scale, slope, inter, range, b, o);
    break;
  case Voxel_type::INT16:
    encode_as<std::int16_t>(v.data, scale, slope, inter, range, b, o);
    break;
  case Voxel_type::UINT16:
    encode_as<std::uint16_t>(v.data, scale, slope, inter, range, b, o);
    break;
  case Voxel_type::INT32:
    encode_as<std::int32_t>(v.data, scale, slope, inter, range, b, o);
    break;
  case Voxel_type::FLOAT32:
    encode_as<float>(v.data, scale, slope, inter, range, b, o);
    break;
  case Voxel_type::FLOAT64:
    encode_as<double>(v.data, scale, slope, inter, range, b, o);
    break;
  }
  const std::size_t outside = o.count;
  const double lowest = o.lowest, highest = o.highest;
  if (outside > 0 && policy == Out_of_range_policy::THROW) {
    std::ostringstream os;
    os << outside << " of " << n << " values" << (scale ? " (after scl_slope/scl_inter)" : "")
       << " are outside the range [" << range.first << ", " << range.second << "] of "
       << voxel_type_name(v.type) << " (they span [" << lowest << ", " << highest
       << "]); set Volume_3::type to a wider type or use Out_of_range_policy::CLAMP";
    fail(Error_code::INVALID_PARAMETER, os.str());
  }
  return out;
}

void check_finite_values(const std::vector<double>& data, const std::string& path) {
  std::size_t bad = 0;
  for (double x : data)
    if (!std::isfinite(x)) ++bad;
  if (bad > 0)
    fail(Error_code::NON_FINITE_INPUT, "'" + path + "': " + std::to_string(bad) + " of " +
                                           std::to_string(data.size()) +
                                           " voxels are NaN or infinite");
}

std::array<double, 3> column_norms(const Eigen::Matrix4d& m) {
  return {{m.block<3, 1>(0, 0).norm(), m.block<3, 1>(0, 1).norm(), m.block<3, 1>(0, 2).norm()}};
}

Eigen::Matrix4d axis_aligned_voxel_to_world(const std::array<double, 3>& spacing,
                                            const Eigen::Vector3d& origin) {
  Eigen::Matrix4d m = Eigen::Matrix4d::Identity();
  for (int d = 0; d < 3; ++d) {
    m(d, d) = spacing[d];
    m(d, 3) = origin[d];
  }
  return m;
}

void set_geometry_read(Volume_3& v, const Eigen::Matrix4d& m, const std::string& path) {
  if (!m.allFinite())
    fail(Error_code::MALFORMED_FILE, "'" + path + "': non-finite voxel-to-world transform");
  const std::array<double, 3> norms = column_norms(m);
  for (int d = 0; d < 3; ++d)
    if (!(norms[d] > 0.0))
      fail(Error_code::MALFORMED_FILE,
           "'" + path + "': voxel size along axis " + std::to_string(d) + " is zero");
  const double det = m.block<3, 3>(0, 0).determinant();
  if (!(std::abs(det) > 1e-12 * norms[0] * norms[1] * norms[2]))
    fail(Error_code::MALFORMED_FILE, "'" + path + "': singular voxel-to-world transform");
  v.voxel_to_world = m;
  v.voxel_to_world.row(3) = Eigen::RowVector4d(0, 0, 0, 1);
  v.spacing = norms;
}

} // namespace internal

// ---- raw files -----------------------------------------------------------------------------

namespace {

void swap_bytes(std::vector<unsigned char>& bytes, std::size_t word) {
  if (word < 2) return;
  for (std::size_t i = 0; i + word <= bytes.size(); i += word)
    std::reverse(bytes.begin() + i, bytes.begin() + i + word);
}

void write_raw_file(const Volume_3& v, const std::string& path, Out_of_range_policy policy) {
  std::vector<unsigned char> bytes = internal::encode_values(v, policy);
  if (!internal::host_is_little_endian()) swap_bytes(bytes, voxel_type_size(v.type));
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  if (!out)
    internal::fail(Error_code::IO_ERROR, "cannot create '" + path + "': " + std::strerror(errno));
  out.write(reinterpret_cast<const char*>(bytes.data()), std::streamsize(bytes.size()));
  out.close();
  if (!out) internal::fail(Error_code::IO_ERROR, "cannot write '" + path + "'");
}

struct Format {
  enum Kind { NIFTI, INR, INR_GZ, NRRD, NHDR, RAW, UNKNOWN } kind;
  std::string extension; // as spelled in the path
};

Format format_of(const std::string& path) {
  const std::string lower = internal::lower_case(path);
  const auto tail = [&](std::size_t n) { return path.substr(path.size() - n); };
  using internal::ends_with;
  if (ends_with(lower, ".nii.gz")) return {Format::NIFTI, tail(7)};
  if (ends_with(lower, ".nii")) return {Format::NIFTI, tail(4)};
  if (ends_with(lower, ".inr.gz")) return {Format::INR_GZ, tail(7)};
  if (ends_with(lower, ".inr")) return {Format::INR, tail(4)};
  if (ends_with(lower, ".nrrd")) return {Format::NRRD, tail(5)};
  if (ends_with(lower, ".nhdr")) return {Format::NHDR, tail(5)};
  if (ends_with(lower, ".raw")) return {Format::RAW, tail(4)};
  return {Format::UNKNOWN, ""};
}

} // namespace

Volume_3 read_raw_volume(const std::string& path, const std::array<int, 3>& dims, Voxel_type type,
                         const std::array<double, 3>& spacing, const Eigen::Vector3d& origin) {
  for (int d = 0; d < 3; ++d) {
    if (dims[d] < 1)
      internal::fail(Error_code::INVALID_PARAMETER, "read_raw_volume: dims[" + std::to_string(d) +
                                                        "] = " + std::to_string(dims[d]) +
                                                        " is not >= 1");
    if (!(spacing[d] > 0.0) || !std::isfinite(spacing[d]))
      internal::fail(Error_code::INVALID_PARAMETER,
                     "read_raw_volume: spacing[" + std::to_string(d) +
                         "] = " + std::to_string(spacing[d]) + " is not a positive number");
  }
  if (!origin.allFinite())
    internal::fail(Error_code::INVALID_PARAMETER, "read_raw_volume: non-finite origin");
  internal::require_readable_file(path);
  Volume_3 v;
  v.dims = dims;
  v.type = type;
  v.spacing = spacing;
  v.voxel_to_world = internal::axis_aligned_voxel_to_world(spacing, origin);
  Volume_read_limits limits;
  const std::size_t expected = internal::check_volume_size(
      {std::uint64_t(dims[0]), std::uint64_t(dims[1]), std::uint64_t(dims[2])}, type, limits, path);
  std::error_code ec;
  const auto actual = std::filesystem::file_size(path, ec);
  if (ec) internal::fail(Error_code::IO_ERROR, "cannot read the size of '" + path + "'");
  if (actual != expected) {
    std::ostringstream os;
    os << "'" << path << "' has " << actual << " bytes, expected " << expected << " (" << dims[0]
       << " x " << dims[1] << " x " << dims[2] << " voxels of " << voxel_type_size(type)
       << " bytes, " << voxel_type_name(type) << ")";
    internal::fail(Error_code::MALFORMED_FILE, os.str());
  }
  std::vector<unsigned char> bytes(expected);
  std::ifstream in(path, std::ios::binary);
  in.read(reinterpret_cast<char*>(bytes.data()), std::streamsize(expected));
  if (!in || std::size_t(in.gcount()) != expected)
    internal::fail(Error_code::IO_ERROR,
                   "cannot read " + std::to_string(expected) + " bytes from '" + path + "'");
  if (!internal::host_is_little_endian()) swap_bytes(bytes, voxel_type_size(type));
  v.data = internal::decode_values(bytes.data(), type, v.number_of_voxels());
  internal::check_finite_values(v.data, path);
  return v;
}

Volume_3 read_volume(const std::string& path, const Volume_read_limits& limits) {
  const Format f = format_of(path);
  Volume_3 v;
  try {
    switch (f.kind) {
    case Format::NIFTI:
      v = internal::read_nifti(path, limits);
      break;
    case Format::INR:
    case Format::INR_GZ:
      v = internal::read_inr(path, limits);
      break;
    case Format::NRRD:
    case Format::NHDR:
      v = internal::read_nrrd(path, limits);
      break;
    default:
      break;
    }
  } catch (const std::bad_alloc&) {
    internal::fail(Error_code::UNSUPPORTED_FORMAT,
                   "'" + path + "': out of memory while reading (memory budget " +
                       memory_size_string(internal::budget_of(limits)) +
                       "; lower it with --max-memory to fail before allocating)");
  }
  switch (f.kind) {
  case Format::NIFTI:
  case Format::INR:
  case Format::INR_GZ:
  case Format::NRRD:
  case Format::NHDR:
    break;
  case Format::RAW:
    internal::fail(Error_code::UNSUPPORTED_FORMAT,
                   "'" + path +
                       "': a raw file has no header; use read_raw_volume() with its "
                       "dims, voxel type and spacing");
  case Format::UNKNOWN:
    internal::fail(Error_code::UNSUPPORTED_FORMAT,
                   "'" + path +
                       "': unknown volume format (known extensions: .nii, .nii.gz, "
                       ".inr, .inr.gz, .nrrd, .nhdr)");
  }
  internal::check_finite_values(v.data, path);
  return v;
}

void write_volume(const Volume_3& v, const std::string& path, Out_of_range_policy policy) {
  const Format f = format_of(path);
  if (f.kind == Format::UNKNOWN)
    internal::fail(Error_code::UNSUPPORTED_FORMAT,
                   "cannot write '" + path +
                       "': unknown volume format (known extensions: .nii, "
                       ".nii.gz, .inr, .inr.gz, .nrrd, .raw)");
  if (f.kind == Format::NHDR)
    internal::fail(Error_code::UNSUPPORTED_FORMAT,
                   "cannot write '" + path +
                       "': .nhdr (detached header, two files) is only "
                       "read; write .nrrd");
  check_volume(v);
  // The format libraries write the temporary file by name, beside the (empty) stream of `tmp`;
  // commit() then closes that stream, which wrote nothing, and renames the file into place.
  internal::Atomic_output_file tmp(path);
  const std::string& file = tmp.temporary_path();
  switch (f.kind) {
  case Format::NIFTI:
    internal::write_nifti(v, path, file, policy);
    break;
  case Format::INR:
    internal::write_inr(v, file, false, policy);
    break;
  case Format::INR_GZ:
    internal::write_inr(v, file, true, policy);
    break;
  case Format::NRRD:
    internal::write_nrrd(v, file, policy);
    break;
  case Format::RAW:
    write_raw_file(v, file, policy);
    break;
  case Format::NHDR:
  case Format::UNKNOWN:
    break; // rejected above
  }
  tmp.commit();
}

void write_raw_volume(const Volume_3& v, const std::string& path, Out_of_range_policy policy) {
  check_volume(v);
  internal::Atomic_output_file tmp(path);
  write_raw_file(v, tmp.temporary_path(), policy);
  tmp.commit();
}

} // namespace Lens4D
} // namespace CGAL
