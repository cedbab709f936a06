// The flattening's stopping rule against its definition: iterations stop at the first one whose
// largest vertex move, divided by the bounding-box diagonal, is below the threshold. The moves
// are measured here from the positions alone: the run limited to k iterations returns X_k.
// And the transfer's boundary values: an affine texture on a flat lift is reproduced exactly.
#include <CGAL_Lens4D/flatten_4d_mesh.h>
#include <CGAL_Lens4D/grid_tetrahedralization.h>

#include <boost/test/unit_test.hpp>

#include <algorithm>
#include <cmath>
#include <vector>

namespace L4 = CGAL::Lens4D;
namespace P = CGAL::Lens4D::parameters;

namespace {

struct Lifted {
  L4::Tetrahedral_mesh_3 mesh;
  std::vector<L4::Point_4> p4;
  double diagonal = 0;
};

// A 7 x 7 x 7 grid of a 2 x 1 x 1 box lifted by a bump off the centre.
const Lifted& lifted() {
  static const Lifted l = [] {
    Lifted r;
    r.mesh = L4::make_grid_tetrahedral_mesh({0, 0, 0}, {2, 1, 1}, 7, 7, 7);
    for (const L4::Point_3& p : r.mesh.points) {
      const double h = 0.4 * std::exp(-(p - L4::Point_3(0.8, 0.5, 0.45)).squaredNorm() / 0.08);
      r.p4.push_back(L4::Point_4(p[0], p[1], p[2], h));
    }
    r.diagonal = std::sqrt(6.0);
    return r;
  }();
  return l;
}

double largest_move(const std::vector<L4::Point_3>& a, const std::vector<L4::Point_3>& b) {
  double m = 0;
  for (std::size_t i = 0; i < a.size(); ++i)
    m = std::max(m, (a[i] - b[i]).norm());
  return m;
}

} // namespace

BOOST_AUTO_TEST_SUITE(flattening_stop)

BOOST_AUTO_TEST_CASE(moves_and_stop_follow_the_definition) {
  const Lifted& l = lifted();
  const int K = 10;
  // X_0: the projection (fixed vertices at the input: here the same points)
  std::vector<std::vector<L4::Point_3>> X(1, l.mesh.points);
  std::vector<double> moves; // measured from the positions
  for (int k = 1; k <= K; ++k) {
    const L4::Flattening_result r =
        L4::flatten_4d_mesh(l.mesh, l.p4, P::convergence_threshold(1e-300).number_of_iterations(k));
    BOOST_TEST_REQUIRE(r.iterations == k);
    BOOST_TEST(!r.converged);
    BOOST_TEST(r.energies.size() == std::size_t(k + 1));
    BOOST_TEST_REQUIRE(r.moves.size() == std::size_t(k));
    X.push_back(r.points);
    moves.push_back(largest_move(X[k], X[k - 1]) / l.diagonal);
    // the reported move of the last iteration is the measured one
    BOOST_TEST(r.moves.back() == moves.back(), boost::test_tools::tolerance(1e-9));
  }
  BOOST_TEST_MESSAGE("measured moves / diagonal: " << moves[0] << " ... " << moves[K - 1]);
  BOOST_TEST_REQUIRE(moves[0] > 1e-3); // the lift is strong enough to need several iterations
  // a threshold between two successive moves stops exactly at the first move below it
  int tested = 0;
  for (int j = 2; j <= K; ++j) {
    const double tau = std::sqrt(moves[j - 1] * moves[j - 2]);
    // only thresholds that the moves cross for the first time at iteration j
    if (!(moves[j - 1] < tau) || *std::min_element(moves.begin(), moves.begin() + (j - 1)) < tau)
      continue;
    ++tested;
    BOOST_TEST_CONTEXT("threshold " << tau << " between moves " << j - 1 << " and " << j) {
      const L4::Flattening_result r =
          L4::flatten_4d_mesh(l.mesh, l.p4, P::convergence_threshold(tau).number_of_iterations(50));
      BOOST_TEST(r.converged);
      BOOST_TEST(r.iterations == j);
      BOOST_TEST(r.moves.size() == std::size_t(j));
      // measured from the positions: the last move below the threshold, the one before above it
      BOOST_TEST(largest_move(r.points, X[j - 1]) / l.diagonal < tau);
      BOOST_TEST(largest_move(X[j - 1], X[j - 2]) / l.diagonal >= tau);
      BOOST_TEST(largest_move(r.points, X[j]) == 0.0);
    }
  }
  BOOST_TEST(tested >= 3);
  // the iteration limit stops a run that has not converged
  const L4::Flattening_result r = L4::flatten_4d_mesh(
      l.mesh, l.p4, P::convergence_threshold(moves[K - 1] / 10).number_of_iterations(K));
  BOOST_TEST(!r.converged);
  BOOST_TEST(r.iterations == K);
  BOOST_TEST(largest_move(r.points, X[K]) == 0.0);
  // a threshold above the first move stops after one iteration
  const L4::Flattening_result one = L4::flatten_4d_mesh(
      l.mesh, l.p4, P::convergence_threshold(moves[0] * 1.01).number_of_iterations(K));
  BOOST_TEST(one.converged);
  BOOST_TEST(one.iterations == 1);
}

BOOST_AUTO_TEST_SUITE_END()

BOOST_AUTO_TEST_SUITE(transfer_values)

// On a flat lift the FEM Laplacian reproduces affine functions: with the texture an affine map
// of the positions (not the positions themselves), the harmonic transfer returns it at every
// vertex, the boundary values included.
BOOST_AUTO_TEST_CASE(affine_texture_is_reproduced_from_its_boundary_values) {
  L4::Tetrahedral_mesh_3 m = L4::make_grid_tetrahedral_mesh({0, 0, 0}, {2, 1, 1}, 7, 6, 5);
  Eigen::Matrix3d M;
  M << 0.8, 0.3, -0.2, 0.1, 1.4, 0.25, -0.3, 0.2, 0.6;
  const L4::Point_3 t(5, -3, 0.5);
  for (std::size_t i = 0; i < m.points.size(); ++i)
    m.texture[i] = M * m.points[i] + t;
  std::vector<L4::Point_4> p4;
  for (const L4::Point_3& p : m.points)
    p4.push_back(L4::Point_4(p[0], p[1], p[2], 0.0));
  const std::vector<L4::Point_3> phi =
      L4::harmonic_texture_transfer(m, p4, P::solver_tolerance(1e-12));
  BOOST_TEST_REQUIRE(phi.size() == m.points.size());
  double worst = 0;
  for (std::size_t i = 0; i < phi.size(); ++i)
    worst = std::max(worst, (phi[i] - m.texture[i]).norm());
  BOOST_TEST(worst < 1e-8);
}

BOOST_AUTO_TEST_SUITE_END()
