// Copyright (c) 2026 CGAL_Lens4D developers.
// SPDX-License-Identifier: LGPL-3.0-or-later
//
// Medit .mesh: exact round trip, tolerant reading of other sections, every malformed or
// truncated file rejected with MALFORMED_FILE, atomic writing.

#include "test_mesh_io_helpers.h"

#include <CGAL_Lens4D/IO/mesh_io.h>

#include <limits>

using namespace lens4d_mesh_io_test;

namespace {

void check_same_mesh(const Tetrahedral_mesh_3& a, const Tetrahedral_mesh_3& b) {
  BOOST_REQUIRE_EQUAL(a.points.size(), b.points.size());
  BOOST_REQUIRE_EQUAL(a.cells.size(), b.cells.size());
  std::size_t different_points = 0, different_cells = 0;
  for (std::size_t i = 0; i < a.points.size(); ++i)
    if (a.points[i] != b.points[i]) ++different_points; // exact, bit for bit
  for (std::size_t c = 0; c < a.cells.size(); ++c)
    if (a.cells[c] != b.cells[c]) ++different_cells;
  BOOST_TEST(different_points == 0u);
  BOOST_TEST(different_cells == 0u);
  BOOST_TEST(a.labels == b.labels);
}

/// A small valid file: two tetrahedra sharing a face, labels 1 and 2.
const std::string two_tets = "MeshVersionFormatted 2\n"
                             "Dimension 3\n"
                             "Vertices\n"
                             "5\n"
                             "0 0 0 1\n"
                             "1 0 0 1\n"
                             "0 1 0 1\n"
                             "0 0 1 1\n"
                             "1 1 1 1\n"
                             "Tetrahedra\n"
                             "2\n"
                             "1 2 3 4 1\n"
                             "2 3 4 5 2\n"
                             "End\n";

} // namespace

BOOST_AUTO_TEST_SUITE(medit)

BOOST_AUTO_TEST_CASE(round_trip_is_exact_and_keeps_labels) {
  const std::string dir = scratch_dir("medit_round_trip");
  const Tetrahedral_mesh_3 m = labelled_mesh();
  write_medit_mesh(m, dir + "/m.mesh");
  BOOST_TEST(entries(dir) == std::vector<std::string>{"m.mesh"});
  const Tetrahedral_mesh_3 r = read_medit_mesh(dir + "/m.mesh");
  check_same_mesh(m, r);
  BOOST_TEST((r.texture == r.points));
  BOOST_TEST(r.is_boundary.empty());

  const std::string text = read_text(dir + "/m.mesh");
  BOOST_TEST(text.rfind("MeshVersionFormatted 2\nDimension 3\n\nVertices\n60\n", 0) == 0u);
  BOOST_TEST(text.find("\nTetrahedra\n" + std::to_string(m.cells.size()) + "\n") !=
             std::string::npos);
  BOOST_TEST(text.substr(text.size() - 5) == "\nEnd\n");
}

BOOST_AUTO_TEST_CASE(extreme_doubles_round_trip_exactly) {
  const std::string dir = scratch_dir("medit_extreme");
  Tetrahedral_mesh_3 m = make_grid_tetrahedral_mesh({0, 0, 0}, {1, 1, 1}, 2, 2, 2);
  m.points[0] = Point_3(std::numeric_limits<double>::denorm_min(), -0.0, 1e308);
  m.points[1] =
      Point_3(std::numeric_limits<double>::max(), -std::numeric_limits<double>::min(), 0.1 + 0.2);
  m.points[2] = Point_3(1.0 / 3.0, -2.0 / 3.0, 123456789.123456789);
  write_medit_mesh(m, dir + "/x.mesh");
  const Tetrahedral_mesh_3 r = read_medit_mesh(dir + "/x.mesh");
  check_same_mesh(m, r);
  BOOST_TEST(std::signbit(r.points[0][1])); // -0 stays -0
}

BOOST_AUTO_TEST_CASE(a_mesh_without_labels_reads_back_without_labels) {
  const std::string dir = scratch_dir("medit_no_labels");
  Tetrahedral_mesh_3 m = make_grid_tetrahedral_mesh({0, 0, 0}, {1, 2, 3}, 3, 3, 3);
  write_medit_mesh(m, dir + "/m.mesh");
  const Tetrahedral_mesh_3 r = read_medit_mesh(dir + "/m.mesh");
  check_same_mesh(m, r);
  BOOST_TEST(!r.has_labels());
}

BOOST_AUTO_TEST_CASE(other_sections_comments_and_layouts_are_read_over) {
  const std::string dir = scratch_dir("medit_tolerant");
  const std::string text = "# written by hand\n"
                           "MeshVersionFormatted 1   # old version\n"
                           "\n"
                           "Dimension\n3\n"
                           "vertices 5\n" // lower case, count on the same line
                           "0 0 0 1  1 0 0 1\n"
                           "0 1 0 1\r\n"
                           "0 0 1 1\n"
                           "+1.0 1e0 1.0E+00 7\n"
                           "Edges\n2\n1 2 0\n2 3 0\n"
                           "Triangles\n1\n1 2 3 5\n"
                           "Corners 2 1 2\n"
                           "Normals 1 0.5 0.5 0.5\n"
                           "SomeUnknownKeyword 3 1.5 2 nan\n"
                           "Tetrahedra\n"
                           "2\n"
                           "1 2 3 4 0\n"
                           "2 3 4 5 -9\n"
                           "RequiredVertices 1 4\n"
                           "End\n"
                           "anything after End is ignored";
  write_text(dir + "/t.mesh", text);
  const Tetrahedral_mesh_3 r = read_medit_mesh(dir + "/t.mesh");
  BOOST_REQUIRE_EQUAL(r.points.size(), 5u);
  BOOST_REQUIRE_EQUAL(r.cells.size(), 2u);
  BOOST_TEST((r.points[4] == Point_3(1, 1, 1)));
  BOOST_TEST((r.cells[0] == Cell{0, 1, 2, 3}));
  BOOST_TEST((r.cells[1] == Cell{1, 2, 3, 4}));
  BOOST_TEST(r.labels == (std::vector<int>{0, -9}));

  // Tetrahedra before Vertices (unusual but legal): indices checked at the end.
  write_text(dir + "/order.mesh", "MeshVersionFormatted 2\nDimension 3\nTetrahedra 1\n1 2 3 4 5\n"
                                  "Vertices 4\n0 0 0 0\n1 0 0 0\n0 1 0 0\n0 0 1 0\nEnd\n");
  const Tetrahedral_mesh_3 o = read_medit_mesh(dir + "/order.mesh");
  BOOST_TEST(o.points.size() == 4u);
  BOOST_TEST(o.labels == std::vector<int>{5});
}

BOOST_AUTO_TEST_CASE(malformed_files_are_rejected_with_line_context) {
  const std::string dir = scratch_dir("medit_malformed");
  struct Case {
    const char* name;
    std::string text;
    const char* fragment; // part of the expected message
  };
  const std::string head = "MeshVersionFormatted 2\nDimension 3\n";
  const std::string verts = "Vertices\n4\n0 0 0 0\n1 0 0 0\n0 1 0 0\n0 0 1 0\n";
  const Case cases[] = {
      {"empty", "", "empty"},
      {"blank", "  \n # only a comment\n", "empty"},
      {"not_medit", "ply\nformat ascii 1.0\n", "MeshVersionFormatted"},
      {"bad_version", "MeshVersionFormatted 9\nDimension 3\nEnd\n", "version"},
      {"version_not_a_number", "MeshVersionFormatted two\n", "line 1"},
      {"no_end", head + verts + "Tetrahedra\n1\n1 2 3 4 0\n", "End"},
      {"no_vertices", head + "Tetrahedra\n0\nEnd\n", "no Vertices"},
      {"no_tetrahedra", head + verts + "Triangles\n1\n1 2 3 0\nEnd\n", "no Tetrahedra"},
      {"vertices_truncated", head + "Vertices\n2\n0 0 0 0\n1.25 0.5 0.75", "line 6"},
      {"vertices_cut_by_keyword", head + "Vertices\n3\n0 0 0 0\n1 0 0 0\nTetrahedra\n0\nEnd\n",
       "line 7"},
      {"vertex_not_a_number", head + "Vertices\n2\n0 0 0 0\n1 x 0 0\nEnd\n", "'x'"},
      {"vertex_nan", head + "Vertices\n2\n0 0 0 0\n1 nan 0 0\nEnd\n", "not finite"},
      {"vertex_reference_real", head + "Vertices\n1\n0 0 0 0.5\nEnd\n", "line 5"},
      {"negative_count", head + "Vertices\n-4\nEnd\n", "negative"},
      {"count_too_large", head + "Vertices\n1000000000000\n0 0 0 0\nEnd\n", "truncated"},
      {"count_overflow", head + "Vertices\n99999999999999999999999\nEnd\n", "line 4"},
      {"tetra_truncated", head + verts + "Tetrahedra\n2\n1 2 3 4 0\n1 2 3 4   ", "line 12"},
      {"tetra_index_zero", head + verts + "Tetrahedra\n1\n0 1 2 3 0\nEnd\n", "outside 1..4"},
      {"tetra_index_too_large", head + verts + "Tetrahedra\n1\n1 2 3 5 0\nEnd\n", "outside 1..4"},
      {"tetra_index_negative", head + verts + "Tetrahedra\n1\n1 2 3 -1 0\nEnd\n", "outside"},
      {"tetra_index_real", head + verts + "Tetrahedra\n1\n1 2 3 4.0 0\nEnd\n", "'4.0'"},
      {"tetra_reference_overflow", head + verts + "Tetrahedra\n1\n1 2 3 4 9999999999\nEnd\n",
       "does not fit"},
      {"late_vertices_out_of_range", head + "Tetrahedra 1\n1 2 3 9 0\n" + verts + "End\n",
       "outside 1..4"},
      {"two_vertex_sections", head + verts + verts + "End\n", "second Vertices"},
      {"two_tetra_sections", head + verts + "Tetrahedra 0\nTetrahedra 0\nEnd\n",
       "second Tetrahedra"},
      {"two_dimensions", head + "Dimension 3\nEnd\n", "second Dimension"},
      {"number_instead_of_keyword", head + verts + "17\nEnd\n", "keyword"},
      {"ignored_section_truncated", head + verts + "Tetrahedra 0\nTriangles\n2\n1 2 3 0\n",
       "truncated"},
      {"ignored_section_bad_number", head + verts + "Triangles 1\n1 2 zz 0\nEnd\n", "'zz'"},
  };
  for (const Case& c : cases) {
    BOOST_TEST_CONTEXT("case " << c.name) {
      const std::string path = dir + "/" + c.name + ".mesh";
      write_text(path, c.text);
      BOOST_CHECK_EXCEPTION(read_medit_mesh(path), Error,
                            Has_code(Error_code::MALFORMED_FILE, c.fragment));
      BOOST_CHECK_EXCEPTION(read_medit_mesh(path), Error,
                            Has_code(Error_code::MALFORMED_FILE, path));
    }
  }
  // The reference file itself is fine.
  write_text(dir + "/ok.mesh", two_tets);
  BOOST_TEST(read_medit_mesh(dir + "/ok.mesh").labels == (std::vector<int>{1, 2}));
}

BOOST_AUTO_TEST_CASE(every_truncation_of_a_written_file_is_rejected) {
  const std::string dir = scratch_dir("medit_truncated");
  write_medit_mesh(labelled_mesh(3, 3, 3), dir + "/full.mesh");
  const std::string text = read_text(dir + "/full.mesh");
  // Cut at many places, including inside numbers, at line ends and just before "End".
  std::vector<std::size_t> cuts;
  for (std::size_t k = 1; k < 40; ++k)
    cuts.push_back(text.size() * k / 40);
  cuts.push_back(text.size() - 5); // "\nEnd\n" removed
  cuts.push_back(text.size() - 2); // "En"
  std::size_t rejected = 0;
  for (const std::size_t cut : cuts) {
    const std::string path = dir + "/cut.mesh";
    write_text(path, text.substr(0, cut));
    try {
      read_medit_mesh(path);
      BOOST_ERROR("a file cut at " << cut << " of " << text.size() << " bytes was accepted");
    } catch (const Error& e) {
      BOOST_TEST(error_code_name(e.code()) == std::string("MALFORMED_FILE"));
      ++rejected;
    }
  }
  BOOST_TEST(rejected == cuts.size());
}

BOOST_AUTO_TEST_CASE(unsupported_dimension_and_binary_files) {
  const std::string dir = scratch_dir("medit_unsupported");
  write_text(dir + "/d2.mesh", "MeshVersionFormatted 2\nDimension 2\nVertices 0\nEnd\n");
  BOOST_CHECK_EXCEPTION(read_medit_mesh(dir + "/d2.mesh"), Error,
                        Has_code(Error_code::UNSUPPORTED_FORMAT, "Dimension 2"));
  write_text(dir + "/b.mesh", std::string("\x01\x00\x00\x00\x02\x00\x00\x00", 8));
  BOOST_CHECK_EXCEPTION(read_medit_mesh(dir + "/b.mesh"), Error,
                        Has_code(Error_code::UNSUPPORTED_FORMAT, "binary"));
  write_text(dir + "/x.meshb", two_tets);
  BOOST_CHECK_EXCEPTION(read_medit_mesh(dir + "/x.meshb"), Error,
                        Has_code(Error_code::UNSUPPORTED_FORMAT, ".meshb"));
}

BOOST_AUTO_TEST_CASE(missing_file_and_directory_are_io_errors) {
  const std::string dir = scratch_dir("medit_missing");
  BOOST_CHECK_EXCEPTION(read_medit_mesh(dir + "/none.mesh"), Error,
                        Has_code(Error_code::IO_ERROR, dir + "/none.mesh"));
  BOOST_CHECK_EXCEPTION(read_medit_mesh(dir), Error, Has_code(Error_code::IO_ERROR, "directory"));
}

BOOST_AUTO_TEST_CASE(writing_into_a_missing_directory_leaves_nothing) {
  const std::string dir = scratch_dir("medit_write_missing_dir");
  const std::string path = dir + "/missing/m.mesh";
  BOOST_CHECK_EXCEPTION(write_medit_mesh(labelled_mesh(), path), Error,
                        Has_code(Error_code::IO_ERROR, path));
  BOOST_TEST(!fs::exists(dir + "/missing"));
  BOOST_TEST(entries(dir).empty());
}

BOOST_AUTO_TEST_CASE(invalid_meshes_are_not_written_and_old_files_are_kept) {
  const std::string dir = scratch_dir("medit_invalid");
  const std::string path = dir + "/m.mesh";
  write_text(path, "old");

  Tetrahedral_mesh_3 bad_index = labelled_mesh();
  bad_index.cells[3][2] = static_cast<Index>(bad_index.points.size());
  BOOST_CHECK_EXCEPTION(write_medit_mesh(bad_index, path), Error,
                        Has_code(Error_code::INVALID_MESH, "cell 3"));

  Tetrahedral_mesh_3 bad_labels = labelled_mesh();
  bad_labels.labels.pop_back();
  BOOST_CHECK_EXCEPTION(write_medit_mesh(bad_labels, path), Error,
                        Has_code(Error_code::INVALID_MESH, "labels"));

  Tetrahedral_mesh_3 nan_point = labelled_mesh();
  nan_point.points[7][1] = std::numeric_limits<double>::quiet_NaN();
  BOOST_CHECK_EXCEPTION(write_medit_mesh(nan_point, path), Error,
                        Has_code(Error_code::NON_FINITE_INPUT, "vertex 7"));

  BOOST_TEST(read_text(path) == "old");
  BOOST_TEST(entries(dir) == std::vector<std::string>{"m.mesh"});

  // Overwriting with a valid mesh replaces the file.
  write_medit_mesh(labelled_mesh(), path);
  check_same_mesh(read_medit_mesh(path), labelled_mesh());
  BOOST_TEST(entries(dir) == std::vector<std::string>{"m.mesh"});
}

BOOST_AUTO_TEST_SUITE_END()
