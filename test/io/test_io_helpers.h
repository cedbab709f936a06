// Copyright (c) 2026 CGAL_Lens4D developers.
// SPDX-License-Identifier: LGPL-3.0-or-later
//
// Shared helpers of the volume I/O tests: synthetic volumes, comparisons, scratch directories.

#ifndef CGAL_LENS4D_TEST_IO_HELPERS_H
#define CGAL_LENS4D_TEST_IO_HELPERS_H

#include <CGAL_Lens4D/IO/volume_io.h>

#include "common/scratch_dir.h"

#include <boost/test/unit_test.hpp>

#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <functional>
#include <iterator>
#include <string>
#include <vector>

namespace lens4d_test {

using namespace CGAL::Lens4D;
namespace fs = std::filesystem;

const Voxel_type all_voxel_types[] = {Voxel_type::UINT8, Voxel_type::INT16,   Voxel_type::UINT16,
                                      Voxel_type::INT32, Voxel_type::FLOAT32, Voxel_type::FLOAT64};

/// A fresh, empty directory for one test case: <build>/test/io/output/<name>.
inline std::string scratch_dir(const std::string& name) {
  return lens4d_test::make_scratch_dir(LENS4D_TEST_OUTPUT_DIR, name);
}
using lens4d_test::entries;

/// Fails the test unless the real-data file `path` exists; names its Debian package.
inline bool require_data(const std::string& path, const std::string& package) {
  const bool ok = fs::exists(path);
  BOOST_REQUIRE_MESSAGE(ok, "missing test data '" + path + "': install the Debian package " +
                                package + " (apt-get install " + package + ")");
  return ok;
}

/// A predicate for BOOST_CHECK_EXCEPTION: the Error has code `c` (and the message is printed).
struct Has_code {
  Error_code code;
  bool operator()(const Error& e) const {
    BOOST_TEST_MESSAGE("  expected error " << error_code_name(e.code()) << ": " << e.what());
    if (e.code() != code)
      BOOST_TEST_MESSAGE("  wrong code " << error_code_name(e.code()) << ", expected "
                                         << error_code_name(code));
    return e.code() == code;
  }
};
inline Has_code has_code(Error_code c) {
  return Has_code{c};
}

/// Like Has_code, and the message contains `text`.
struct Has_code_and_text {
  Error_code code;
  std::string text;
  bool operator()(const Error& e) const {
    BOOST_TEST_MESSAGE("  expected error " << error_code_name(e.code()) << ": " << e.what());
    return e.code() == code && std::string(e.what()).find(text) != std::string::npos;
  }
};

/// Values that exercise the whole range of `type` (both ends, negative values, fractions for
/// floating types), deterministic in (i, j, k).
inline double synthetic_value(Voxel_type type, int i, int j, int k) {
  const long h = 7L * i + 131L * j + 1031L * k + 3L * i * j;
  switch (type) {
  case Voxel_type::UINT8:
    return double(h % 256);
  case Voxel_type::INT16:
    return double(h % 65536 - 32768);
  case Voxel_type::UINT16:
    return double((h * 37) % 65536);
  case Voxel_type::INT32:
    return double((h * 2654435761L) % 4294967296L - 2147483648L);
  case Voxel_type::FLOAT32:
    return double(float(std::sin(double(h)) * 1000.0 + 0.1));
  case Voxel_type::FLOAT64:
    return std::sin(double(h)) * 1e6 / 3.0 + 1e-3;
  }
  return 0.0;
}

/// A small axis-aligned volume (dims 5 x 4 x 3, spacing and origin exactly representable in
/// float32 and with 6 significant digits) with synthetic values of `type`.
inline Volume_3 synthetic_volume(Voxel_type type, const std::array<int, 3>& dims = {{5, 4, 3}}) {
  Volume_3 v = make_volume(dims, {{0.5, 1.25, 2.0}}, Eigen::Vector3d(-10.5, 20.25, 3.0), type);
  for (int k = 0; k < dims[2]; ++k)
    for (int j = 0; j < dims[1]; ++j)
      for (int i = 0; i < dims[0]; ++i)
        v(i, j, k) = synthetic_value(type, i, j, k);
  // the first and last voxels take the ends of the range of the integer types
  if (is_integer_voxel_type(type)) {
    v.data.front() = voxel_type_range(type).first;
    v.data.back() = voxel_type_range(type).second;
  }
  return v;
}

/// A non-trivial voxel_to_world: a rotation of 30 degrees about (1, 2, 3), anisotropic spacing
/// (0.8, 1.1, 2.5), a reflection of the 2nd axis and an origin off the axes. With
/// `float_exact`, every entry is rounded to float32 (NIfTI-1 stores the sform in float32).
inline Eigen::Matrix4d rotated_voxel_to_world(bool float_exact) {
  const Eigen::Matrix3d r =
      Eigen::AngleAxisd(M_PI / 6.0, Eigen::Vector3d(1, 2, 3).normalized()).toRotationMatrix();
  Eigen::Matrix4d m = Eigen::Matrix4d::Identity();
  m.block<3, 3>(0, 0) = r * Eigen::Vector3d(0.8, -1.1, 2.5).asDiagonal();
  m.block<3, 1>(0, 3) = Eigen::Vector3d(-91.3, 12.7, 45.1);
  if (float_exact) // a loop: Eigen 3.4's m.cast<float>() does not round here at -O3 (GCC 12)
    for (int r = 0; r < 4; ++r)
      for (int c = 0; c < 4; ++c)
        m(r, c) = double(static_cast<float>(m(r, c)));
  return m;
}

/// Checks dims, type, spacing (relative `spacing_tol`), the 4x4 matrix (absolute `matrix_tol`)
/// and every value (exactly).
inline void check_same_volume(const Volume_3& expected, const Volume_3& actual,
                              double matrix_tol = 0.0, double spacing_tol = 0.0) {
  BOOST_CHECK(expected.dims == actual.dims);
  BOOST_CHECK_EQUAL(voxel_type_name(expected.type), voxel_type_name(actual.type));
  for (int d = 0; d < 3; ++d)
    BOOST_CHECK_MESSAGE(
        std::abs(expected.spacing[d] - actual.spacing[d]) <= spacing_tol * expected.spacing[d],
        "spacing[" << d << "]: " << expected.spacing[d] << " vs " << actual.spacing[d]);
  const double diff = (expected.voxel_to_world - actual.voxel_to_world).cwiseAbs().maxCoeff();
  BOOST_CHECK_MESSAGE(diff <= matrix_tol, "voxel_to_world differs by " << diff << ":\n"
                                                                       << expected.voxel_to_world
                                                                       << "\nvs\n"
                                                                       << actual.voxel_to_world);
  BOOST_REQUIRE_EQUAL(expected.data.size(), actual.data.size());
  std::size_t mismatches = 0, first = 0;
  for (std::size_t i = 0; i < expected.data.size(); ++i)
    if (expected.data[i] != actual.data[i] && mismatches++ == 0) first = i;
  BOOST_CHECK_MESSAGE(mismatches == 0, mismatches << " values differ, first at " << first << ": "
                                                  << (mismatches ? expected.data[first] : 0.0)
                                                  << " vs "
                                                  << (mismatches ? actual.data[first] : 0.0));
}

/// The bytes of a file.
inline std::vector<char> file_bytes(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return std::vector<char>(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
}

/// Writes `bytes` to `path`.
inline void write_bytes(const std::string& path, const std::vector<char>& bytes) {
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  out.write(bytes.data(), std::streamsize(bytes.size()));
}

/// True if the file starts with the gzip magic number.
inline bool is_gzip(const std::string& path) {
  const std::vector<char> b = file_bytes(path);
  return b.size() >= 2 && (unsigned char)b[0] == 0x1f && (unsigned char)b[1] == 0x8b;
}

/// A row of a hostile-input table: `call()` must throw an Error of `code` whose message holds
/// `fragment`, is one line and shows no raw library text (bad_alloc, a wrapped -1).
inline void check_refused(const std::function<void()>& call, Error_code code,
                          const std::string& fragment, const std::string& name) {
  try {
    call();
    BOOST_ERROR("no error");
  } catch (const Error& e) {
    const std::string what = e.what();
    BOOST_TEST_MESSAGE("  " << name << ": " << what);
    BOOST_CHECK_EQUAL(error_code_name(e.code()), error_code_name(code));
    BOOST_CHECK_MESSAGE(what.find(fragment) != std::string::npos,
                        "'" << what << "' lacks '" << fragment << "'");
    BOOST_CHECK_MESSAGE(what.find('\n') == std::string::npos, "two lines: " << what);
    BOOST_CHECK(what.find("bad_alloc") == std::string::npos);
    BOOST_CHECK(what.find("18446744073709551615") == std::string::npos);
  }
}

} // namespace lens4d_test

#endif
