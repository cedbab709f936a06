// 4D cotangent weights: linear precision, symmetry, two computations that must agree.
#include "test_support.h"

#include <CGAL_Lens4D/cotangent_weights_4.h>

using namespace lens4d_test;

namespace {

// Largest |f_i - sum_j w_ij f_j / sum_j w_ij| over interior vertices, for f = each coordinate
// (a linear function on a flat mesh), divided by the mean edge length.
double linear_precision_error(const L4::Tetrahedral_mesh_3& m, const std::vector<L4::Point_4>& p4,
                              L4::Laplacian_weights kind) {
  Eigen::SparseMatrix<double> K = L4::cotangent_laplacian_4(p4, m.cells, kind);
  double err = 0, len = 0;
  for (const L4::Cell& c : m.cells)
    len += (m.points[c[0]] - m.points[c[1]]).norm();
  len /= double(m.cells.size());
  for (int axis = 0; axis < 3; ++axis) {
    Eigen::VectorXd f(m.points.size());
    for (std::size_t i = 0; i < m.points.size(); ++i)
      f[Eigen::Index(i)] = m.points[i][axis];
    const Eigen::VectorXd Kf = K * f;
    for (std::size_t i = 0; i < m.points.size(); ++i)
      if (!m.is_boundary[i])
        err = std::max(err,
                       std::abs(Kf[Eigen::Index(i)] / K.coeff(Eigen::Index(i), Eigen::Index(i))));
  }
  return err / len;
}

} // namespace

BOOST_AUTO_TEST_SUITE(weights)

BOOST_AUTO_TEST_CASE(fem_weights_reproduce_linear_functions) {
  const Eigen::Matrix<double, 4, 3> Q = tilted_frame();
  const L4::Point_4 offset(0.3, -2.0, 1.0, 5.0);
  struct Case {
    const char* name;
    L4::Tetrahedral_mesh_3 mesh;
  };
  std::vector<Case> cases = {
      {"uniform", L4::make_grid_tetrahedral_mesh({0, 0, 0}, {1, 1, 1}, 8, 8, 8)},
      {"graded", graded_grid(8)},
      {"jittered", jittered_grid(8, 0.3)}};
  for (const Case& c : cases) {
    BOOST_TEST_CONTEXT(c.name) {
      BOOST_TEST(L4::check_tetrahedral_mesh(c.mesh).is_valid());
      const double flat = linear_precision_error(c.mesh, L4::embed_flat_4d(c.mesh.points),
                                                 L4::Laplacian_weights::FEM);
      const double tilted = linear_precision_error(c.mesh, embed(c.mesh.points, Q, offset),
                                                   L4::Laplacian_weights::FEM);
      BOOST_TEST(flat < 1e-10);
      BOOST_TEST(tilted < 1e-10);
    }
  }
  // The paper's string energy is not linearly precise on an irregular mesh: the option differs.
  const L4::Tetrahedral_mesh_3 j = jittered_grid(8, 0.3);
  const double paper =
      linear_precision_error(j, L4::embed_flat_4d(j.points), L4::Laplacian_weights::PAPER_STRING);
  BOOST_TEST_MESSAGE("paper string-energy weights, jittered grid: error "
                     << paper << " of the mean edge length");
  BOOST_TEST(paper > 1e-3);
}

BOOST_AUTO_TEST_CASE(laplacian_is_symmetric_with_zero_row_sums) {
  const L4::Tetrahedral_mesh_3 m = jittered_grid(6, 0.3);
  std::vector<L4::Point_4> p4 = L4::embed_flat_4d(m.points);
  for (std::size_t i = 0; i < p4.size(); ++i)
    p4[i][3] = 0.4 * std::sin(3 * m.points[i][0]) * m.points[i][1]; // lifted
  for (L4::Laplacian_weights kind :
       {L4::Laplacian_weights::FEM, L4::Laplacian_weights::PAPER_STRING}) {
    Eigen::SparseMatrix<double> K = L4::cotangent_laplacian_4(p4, m.cells, kind);
    Eigen::SparseMatrix<double> Kt = K.transpose();
    BOOST_TEST((K - Kt).norm() <= 1e-14 * K.norm());
    const Eigen::VectorXd ones = Eigen::VectorXd::Ones(K.cols());
    BOOST_TEST((K * ones).cwiseAbs().maxCoeff() <= 1e-12 * K.norm());
  }
  // FEM: positive semi-definite (x^T K x >= 0 for random x), as a sum of cell stiffness matrices
  Eigen::SparseMatrix<double> K =
      L4::cotangent_laplacian_4(p4, m.cells, L4::Laplacian_weights::FEM);
  std::mt19937 rng(1);
  std::normal_distribution<double> g;
  for (int t = 0; t < 20; ++t) {
    Eigen::VectorXd x(K.cols());
    for (Eigen::Index i = 0; i < x.size(); ++i)
      x[i] = g(rng);
    BOOST_TEST(x.dot(K * x) > 0);
  }
}

BOOST_AUTO_TEST_CASE(two_computations_of_fem_weights_agree) {
  // Lagrange identity in R^4 vs gradients on the isometric 3D copy, on random 4D cells.
  std::mt19937 rng(11);
  std::normal_distribution<double> g;
  for (int t = 0; t < 200; ++t) {
    std::array<L4::Point_4, 4> p;
    for (auto& q : p)
      q = L4::Point_4(g(rng), g(rng), g(rng), g(rng));
    const std::array<L4::Point_3, 4> copy = L4::isometric_copy_3(p);
    // the copy is isometric: same six edge lengths, positive orientation
    for (auto& e : L4::cell_edge_vertices)
      BOOST_TEST((copy[e[0]] - copy[e[1]]).norm() == (p[e[0]] - p[e[1]]).norm(),
                 boost::test_tools::tolerance(1e-10));
    BOOST_TEST(L4::signed_volume(copy[0], copy[1], copy[2], copy[3]) > 0);
    BOOST_TEST(L4::signed_volume(copy[0], copy[1], copy[2], copy[3]) == L4::cell_volume_4(p),
               boost::test_tools::tolerance(1e-9));
    const auto a = L4::cell_cotangent_weights_4(p, L4::Laplacian_weights::FEM);
    const auto b = L4::fem_weights_from_copy(copy);
    double scale = 0;
    for (double x : a)
      scale = std::max(scale, std::abs(x));
    for (int e = 0; e < 6; ++e)
      BOOST_TEST(std::abs(a[e] - b[e]) <= 1e-9 * scale);
  }
}

BOOST_AUTO_TEST_CASE(weights_of_a_known_tetrahedron) {
  // Corner tetrahedron (0, e1, e2, e3), by hand: K = V G G^T with V = 1/6 and gradient rows
  // G = (-1,-1,-1), e1, e2, e3, so w_0i = -V G0.Gi = 1/6 and w_ij = -V ei.ej = 0.
  std::array<L4::Point_4, 4> p = {L4::Point_4(0, 0, 0, 0), L4::Point_4(1, 0, 0, 0),
                                  L4::Point_4(0, 1, 0, 0), L4::Point_4(0, 0, 1, 0)};
  const auto w = L4::cell_cotangent_weights_4(p, L4::Laplacian_weights::FEM);
  // edges (0,1),(0,2),(0,3): w = -V * G0.Gi = 1/6; edges between unit points: -V * ei.ej = 0
  for (int e = 0; e < 3; ++e)
    BOOST_TEST(w[e] == 1.0 / 6.0, boost::test_tools::tolerance(1e-14));
  for (int e = 3; e < 6; ++e)
    BOOST_TEST(std::abs(w[e]) < 1e-15);
  // degenerate cell
  p[3] = L4::Point_4(0.5, 0.5, 0, 0);
  check_error([&] { L4::cell_cotangent_weights_4(p, L4::Laplacian_weights::FEM); },
              L4::Error_code::DEGENERATE_CELL);
  check_error([&] { L4::isometric_copy_3(p); }, L4::Error_code::DEGENERATE_CELL);
}

BOOST_AUTO_TEST_SUITE_END()
