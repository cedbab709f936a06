// Copyright (c) 2026 CGAL_Lens4D developers.
// SPDX-License-Identifier: LGPL-3.0-or-later
//
// Shared helpers of the mesh I/O tests: scratch directories, small meshes, error predicates.

#ifndef CGAL_LENS4D_TEST_MESH_IO_HELPERS_H
#define CGAL_LENS4D_TEST_MESH_IO_HELPERS_H

#include <CGAL_Lens4D/Error.h>
#include <CGAL_Lens4D/grid_tetrahedralization.h>

#include "common/scratch_dir.h"

#include <boost/test/unit_test.hpp>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <sstream>
#include <string>
#include <vector>

namespace lens4d_mesh_io_test {

using namespace CGAL::Lens4D;
namespace fs = std::filesystem;

/// A fresh, empty directory for one test case: <build>/test/mesh_io/output/<name>.
inline std::string scratch_dir(const std::string& name) {
  return lens4d_test::make_scratch_dir(LENS4D_MESH_IO_OUTPUT_DIR, name);
}
using lens4d_test::entries;

inline std::string read_text(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  BOOST_REQUIRE_MESSAGE(in, "cannot open " + path);
  return std::string(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
}

inline void write_text(const std::string& path, const std::string& text) {
  std::ofstream out(path, std::ios::binary);
  out << text;
  BOOST_REQUIRE_MESSAGE(out, "cannot write " + path);
}

/// A predicate for BOOST_CHECK_EXCEPTION: the Error has code `code` and its message contains
/// `fragment` (the message is printed with --log_level=message).
struct Has_code {
  Error_code code;
  std::string fragment;
  Has_code(Error_code c, std::string f = "") : code(c), fragment(std::move(f)) {}
  bool operator()(const Error& e) const {
    BOOST_TEST_MESSAGE("  expected error " << error_code_name(e.code()) << ": " << e.what());
    const bool ok = e.code() == code && std::string(e.what()).find(fragment) != std::string::npos;
    if (!ok)
      BOOST_TEST_MESSAGE("  wanted " << error_code_name(code) << " containing '" << fragment
                                     << "', got " << error_code_name(e.code()) << ": " << e.what());
    return ok;
  }
};

/// A grid mesh with non-representable-in-decimal coordinates (every bit of the doubles matters
/// for the round trip) and labels of both signs.
inline Tetrahedral_mesh_3 labelled_mesh(int nx = 4, int ny = 3, int nz = 5) {
  Tetrahedral_mesh_3 m =
      make_grid_tetrahedral_mesh({-1.0, 0.0, 2.0}, {1.0, 1.0 / 3.0, 3.0}, nx, ny, nz);
  for (std::size_t i = 0; i < m.points.size(); ++i)
    m.points[i] += Point_3(1e-3 * std::sin(double(i)), 1e-17 * double(i), -1e-9 / (1.0 + i));
  m.texture = m.points;
  m.labels.resize(m.cells.size());
  for (std::size_t c = 0; c < m.cells.size(); ++c)
    m.labels[c] = int(c % 7) - 3;
  return m;
}

} // namespace lens4d_mesh_io_test

#endif // CGAL_LENS4D_TEST_MESH_IO_HELPERS_H
