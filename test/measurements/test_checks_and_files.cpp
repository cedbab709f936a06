// The input checks and file handling that the mutation check found untested: the mesh validity
// check and non-finite texture coordinates, the deformation reader and a cell vertex index equal
// to the vertex count, the atomic writer's destructor and its temporary file.
#include "common/check_error.h"
#include "common/scratch_dir.h"

#include <CGAL_Lens4D/grid_tetrahedralization.h>
#include <CGAL_Lens4D/internal/atomic_file.h>
#include <CGAL_Lens4D/volume_lens.h>

#include <boost/test/unit_test.hpp>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>
#include <stdexcept>
#include <string>

namespace L4 = CGAL::Lens4D;
using lens4d_test::check_error;

namespace {

std::string scratch(const std::string& name) {
  return lens4d_test::make_scratch_dir(LENS4D_MEASUREMENTS_OUTPUT_DIR, name);
}

// A deformation file of 5 vertices and 2 cells whose last cell index is `last`, ending with `end`.
void write_deformation_file(const std::string& path, long long last,
                            const std::string& end = "end\n") {
  std::ofstream f(path);
  f << "CGAL_Lens4D deformation 1\ndims 2 2 2\nvoxel_to_world 1 0 0 0 0 1 0 0 0 0 1 0 0 0 0 1\n"
       "vertices 5\n0 0 0 0 0 0\n1 0 0 1 0 0\n0 1 0 0 1 0\n0 0 1 0 0 1\n1 1 1 1 1 1\n"
       "cells 2 0\n0 1 2 3\n1 2 3 "
    << last << "\n"
    << end;
}

} // namespace

BOOST_AUTO_TEST_SUITE(checks_and_files)

BOOST_AUTO_TEST_CASE(validity_check_rejects_non_finite_texture_coordinates) {
  const L4::Tetrahedral_mesh_3 good = L4::make_grid_tetrahedral_mesh({0, 0, 0}, {1, 1, 1}, 3, 3, 3);
  BOOST_TEST_REQUIRE(L4::check_tetrahedral_mesh(good).is_valid());
  for (double bad : {std::nan(""), std::numeric_limits<double>::infinity(),
                     -std::numeric_limits<double>::infinity()}) {
    for (int axis = 0; axis < 3; ++axis) {
      BOOST_TEST_CONTEXT("texture coordinate " << axis << " = " << bad) {
        L4::Tetrahedral_mesh_3 m = good;
        m.texture[13][axis] = bad; // the positions stay finite
        const L4::Mesh_validity_report r = L4::check_tetrahedral_mesh(m);
        BOOST_TEST(r.non_finite_points == 1u);
        BOOST_TEST(!r.is_valid());
        check_error([&] { L4::require_valid_tetrahedral_mesh(m, true); },
                    L4::Error_code::NON_FINITE_INPUT);
      }
    }
  }
  L4::Tetrahedral_mesh_3 m = good;
  m.texture[0][0] = std::nan("");
  m.texture[26][2] = std::nan("");
  m.points[26][1] = std::nan(""); // one vertex with both: counted once
  BOOST_TEST(L4::check_tetrahedral_mesh(m).non_finite_points == 2u);
}

BOOST_AUTO_TEST_CASE(deformation_reader_rejects_a_vertex_index_equal_to_the_count) {
  const std::string dir = scratch("deformation_indices");
  const std::string path = dir + "/d.l4d";
  write_deformation_file(path, 4); // the largest valid index
  const L4::Deformation_3 d = L4::read_deformation(path);
  BOOST_TEST(d.points.size() == 5u);
  BOOST_TEST(d.cells.size() == 2u);
  BOOST_TEST(d.cells[1][3] == 4u);
  for (long long bad : {5LL, 6LL, -1LL, 4294967296LL}) {
    BOOST_TEST_CONTEXT("cell vertex index " << bad) {
      write_deformation_file(path, bad);
      check_error([&] { L4::read_deformation(path); }, L4::Error_code::MALFORMED_FILE);
    }
  }
  // a file cut after its last cell, or with something else than `end`, is refused
  for (const char* end : {"", "\n", "ending\n", "1 2 3 4\n"}) {
    BOOST_TEST_CONTEXT("file ending '" << end << "'") {
      write_deformation_file(path, 4, end);
      check_error([&] { L4::read_deformation(path); }, L4::Error_code::MALFORMED_FILE);
    }
  }
}

BOOST_AUTO_TEST_CASE(validity_check_rejects_a_vertex_index_equal_to_the_count) {
  const L4::Tetrahedral_mesh_3 good = L4::make_grid_tetrahedral_mesh({0, 0, 0}, {1, 1, 1}, 3, 3, 3);
  const L4::Index n = L4::Index(good.points.size());
  for (L4::Index bad : {n, n + 1}) {
    BOOST_TEST_CONTEXT("cell vertex index " << bad << " of " << n << " vertices") {
      L4::Tetrahedral_mesh_3 m = good;
      m.cells[7][2] = bad;
      BOOST_TEST(L4::check_tetrahedral_mesh(m).bad_indices == 1u);
      check_error([&] { L4::require_valid_tetrahedral_mesh(m, true); },
                  L4::Error_code::INVALID_MESH);
    }
  }
  L4::Tetrahedral_mesh_3 m = good;
  const L4::Cell& c = m.cells[7];
  BOOST_TEST_REQUIRE((c[0] != n - 1 && c[1] != n - 1 && c[3] != n - 1));
  m.cells[7][2] = n - 1; // the largest index is valid (the cell is then wrongly shaped, not bad)
  BOOST_TEST(L4::check_tetrahedral_mesh(m).bad_indices == 0u);
}

BOOST_AUTO_TEST_CASE(atomic_writer_destructor_removes_its_temporary_file) {
  namespace fs = std::filesystem;
  using CGAL::Lens4D::internal::Atomic_output_file;
  const std::string dir = scratch("atomic_destructor");
  std::string temporary;
  {
    Atomic_output_file f(dir + "/out.txt");
    temporary = f.temporary_path();
    f.stream() << "never committed";
    f.stream().flush();
    BOOST_TEST_REQUIRE(fs::exists(temporary));
  }
  BOOST_TEST(!fs::exists(temporary));
  BOOST_TEST(lens4d_test::entries(dir).empty());
  // an exception thrown while writing: the stack unwinds through the destructor
  try {
    Atomic_output_file f(dir + "/out.txt");
    temporary = f.temporary_path();
    f.stream() << "partial";
    throw std::runtime_error("writer failed");
  } catch (const std::runtime_error&) {
  }
  BOOST_TEST(!fs::exists(temporary));
  BOOST_TEST(lens4d_test::entries(dir).empty());
  // after commit the destructor leaves the target alone
  {
    Atomic_output_file f(dir + "/out.txt");
    f.stream() << "done";
    f.commit();
  }
  BOOST_TEST(lens4d_test::entries(dir) == std::vector<std::string>{"out.txt"});
}

BOOST_AUTO_TEST_SUITE_END()
