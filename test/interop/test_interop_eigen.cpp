// libigl-style V/T <-> Tetrahedral_mesh_3 (include/CGAL_Lens4D/interop/eigen_matrices.h), and
// the clear error of magnify() for a vertex of no cell.
#include <CGAL_Lens4D/grid_tetrahedralization.h>
#include <CGAL_Lens4D/interop/eigen_matrices.h>

#include "common/check_error.h"

#include <boost/test/unit_test.hpp>

#include <algorithm>
#include <string>
#include <utility>

namespace L4 = CGAL::Lens4D;
namespace P = CGAL::Lens4D::parameters;
using lens4d_test::check_error;

namespace {

L4::Tetrahedral_mesh_3 grid(int n) {
  L4::Tetrahedral_mesh_3 m = L4::make_grid_tetrahedral_mesh({0, 0, 0}, {1, 1, 1}, n, n, n);
  m.labels.resize(m.cells.size());
  for (std::size_t c = 0; c < m.cells.size(); ++c)
    m.labels[c] = int(c % 3) + 1;
  return m;
}

} // namespace

BOOST_AUTO_TEST_SUITE(interop_eigen)

BOOST_AUTO_TEST_CASE(matrices_round_trip_exactly) {
  const L4::Tetrahedral_mesh_3 m = grid(4);
  Eigen::MatrixXd V;
  Eigen::MatrixXi T;
  L4::tetrahedral_mesh_to_matrices(m, V, T);
  BOOST_TEST(V.rows() == Eigen::Index(m.points.size()));
  BOOST_TEST(T.rows() == Eigen::Index(m.cells.size()));
  const Eigen::VectorXi L = Eigen::Map<const Eigen::VectorXi>(m.labels.data(), m.labels.size());
  std::size_t flipped = 99;
  const L4::Tetrahedral_mesh_3 back =
      L4::make_tetrahedral_mesh_from_matrices(V, T, P::cell_labels(L).flipped_cell_count(&flipped));
  BOOST_TEST(flipped == 0u);
  BOOST_TEST((back.points == m.points));
  BOOST_TEST((back.cells == m.cells));
  BOOST_TEST((back.labels == m.labels));
  BOOST_TEST((back.texture == m.points));
  BOOST_TEST((back.is_boundary == m.is_boundary));
  // and out again: the same matrices
  Eigen::MatrixXd V2;
  Eigen::MatrixXi T2;
  L4::tetrahedral_mesh_to_matrices(back, V2, T2);
  BOOST_TEST((V2 == V));
  BOOST_TEST((T2 == T));
}

BOOST_AUTO_TEST_CASE(negative_rows_unreferenced_rows_texture_and_bad_input) {
  const L4::Tetrahedral_mesh_3 m = grid(3);
  Eigen::MatrixXd V;
  Eigen::MatrixXi T;
  L4::tetrahedral_mesh_to_matrices(m, V, T);
  // an unreferenced row in front, and two rows turned over
  Eigen::MatrixXd V1(V.rows() + 1, 3);
  V1.row(0) << 5, 5, 5;
  V1.bottomRows(V.rows()) = V;
  Eigen::MatrixXi T1 = T.array() + 1;
  std::swap(T1(2, 0), T1(2, 1));
  std::swap(T1(7, 1), T1(7, 3));
  const Eigen::MatrixXd W = 2 * V1; // a texture
  std::size_t flipped = 0;
  std::vector<L4::Index> kept;
  const L4::Tetrahedral_mesh_3 b = L4::make_tetrahedral_mesh_from_matrices(
      V1, T1, P::flipped_cell_count(&flipped).kept_vertices(&kept).vertex_texture(W));
  BOOST_TEST(flipped == 2u);
  BOOST_TEST(b.points.size() == m.points.size()); // the unreferenced vertex is left out
  BOOST_TEST((b.points == m.points));
  BOOST_TEST(kept.size() == m.points.size());
  BOOST_TEST(kept.front() == 1u);
  BOOST_TEST(b.texture.size() == m.points.size());
  BOOST_TEST((b.texture[3] == 2 * m.points[3]));
  BOOST_TEST(L4::check_tetrahedral_mesh(b).is_valid(), L4::check_tetrahedral_mesh(b).to_string());
  BOOST_TEST(L4::check_tetrahedral_mesh(b).isolated_vertices == 0u);
  // turned rows come back positive, as the same cells
  for (std::size_t c = 0; c < b.cells.size(); ++c) {
    L4::Cell x = b.cells[c], y = m.cells[c];
    std::sort(x.begin(), x.end());
    std::sort(y.begin(), y.end());
    BOOST_TEST((x == y));
  }
  BOOST_TEST((b.cells[0] == m.cells[0]));
  // bad input
  Eigen::MatrixXi Tbad = T;
  Tbad(4, 2) = int(V.rows());
  check_error([&] { L4::make_tetrahedral_mesh_from_matrices(V, Tbad); },
              L4::Error_code::INVALID_MESH);
  check_error([&] { L4::make_tetrahedral_mesh_from_matrices(V, T.leftCols(3)); },
              L4::Error_code::INVALID_MESH);
  check_error(
      [&] { L4::make_tetrahedral_mesh_from_matrices(V, T, P::cell_labels(std::vector<int>(2))); },
      L4::Error_code::INVALID_MESH);
  check_error([&] { L4::make_tetrahedral_mesh_from_matrices(V, Eigen::MatrixXi(0, 4)); },
              L4::Error_code::EMPTY_MESH);
}

BOOST_AUTO_TEST_CASE(magnification_as_matrix) {
  const L4::Tetrahedral_mesh_3 m = L4::make_grid_tetrahedral_mesh({0, 0, 0}, {1, 1, 1}, 8, 8, 8);
  const L4::Magnification_result r =
      L4::magnify(m, L4::Sphere_lens_3({0.5, 0.5, 0.5}, 0.3), P::lens_height(0.3));
  Eigen::MatrixXd V;
  L4::magnification_to_matrix(r, V);
  BOOST_TEST_REQUIRE(V.rows() == Eigen::Index(r.points.size()));
  for (std::size_t i = 0; i < r.points.size(); ++i)
    BOOST_TEST((V.row(Eigen::Index(i)).transpose() == r.points[i]));
}

BOOST_AUTO_TEST_CASE(magnify_names_a_vertex_of_no_cell) {
  L4::Tetrahedral_mesh_3 m = L4::make_grid_tetrahedral_mesh({0, 0, 0}, {1, 1, 1}, 6, 6, 6);
  m.points.push_back({0.5, 0.5, 0.5});
  m.texture.push_back({0.5, 0.5, 0.5});
  m.is_boundary.push_back(0);
  BOOST_TEST(L4::check_tetrahedral_mesh(m).isolated_vertices == 1u);
  const L4::Sphere_lens_3 lens({0.5, 0.5, 0.5}, 0.3);
  check_error([&] { L4::magnify(m, lens); }, L4::Error_code::INVALID_MESH);
  try {
    L4::magnify(m, lens);
  } catch (const L4::Error& e) {
    BOOST_TEST(std::string(e.what()).find("no cell") != std::string::npos, e.what());
  }
  // flagged as fixed, nothing needs to hold it: the lens runs
  m.is_boundary.back() = 1;
  BOOST_CHECK_NO_THROW(L4::magnify(m, lens));
}

BOOST_AUTO_TEST_SUITE_END()
