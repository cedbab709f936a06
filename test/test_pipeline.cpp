// Texture transfer, flattening and the one-call pipeline: invariants and analytic cases.
#include "test_support.h"

#include "internal/dirichlet.h"
#include "internal/extreme_eigenvalues.h"
#include "internal/polar_3.h"
#include "internal/sparse_solver.h"
#include <CGAL_Lens4D/magnify.h>

#include <random>

using namespace lens4d_test;
namespace P = CGAL::Lens4D::parameters;

namespace {
bool all_finite(const std::vector<L4::Point_3>& v) {
  for (const auto& p : v)
    if (!p.allFinite()) return false;
  return true;
}
const L4::Tetrahedral_mesh_3& grid30() {
  static const L4::Tetrahedral_mesh_3 m =
      L4::make_grid_tetrahedral_mesh({0, 0, 0}, {1, 1, 1}, 30, 30, 30);
  return m;
}
} // namespace

BOOST_AUTO_TEST_SUITE(pipeline)

BOOST_AUTO_TEST_CASE(zero_height_returns_the_input_exactly) {
  const L4::Tetrahedral_mesh_3 m = jittered_grid(10, 0.2);
  BOOST_TEST_REQUIRE(L4::check_tetrahedral_mesh(m).is_valid());
  for (L4::Flattening_weights w :
       {L4::Flattening_weights::COTANGENT, L4::Flattening_weights::SCALED_COTANGENT,
        L4::Flattening_weights::UNIFORM}) {
    L4::Magnification_result r = L4::magnify(m, L4::Sphere_lens_3({0.5, 0.5, 0.5}, 0.3),
                                             P::lens_height(0.0).flattening_weights(w));
    BOOST_TEST(r.flattening.iterations == 1);
    for (std::size_t i = 0; i < m.points.size(); ++i) {
      BOOST_TEST((r.points[i] - m.points[i]).norm() == 0.0);
      BOOST_TEST((r.texture[i] - m.texture[i]).norm() == 0.0);
    }
    BOOST_TEST(r.distortion.inverted_in_output == 0u);
    BOOST_TEST(r.distortion.all.distortion_max == 1.0, boost::test_tools::tolerance(1e-9));
  }
}

BOOST_AUTO_TEST_CASE(rigid_motion_of_a_flat_mesh_flattens_back) {
  // The 4D mesh is the flat mesh rotated into a tilted 3-flat of R^4 and translated; the
  // flattening (boundary fixed at the input) must give the input back.
  const L4::Tetrahedral_mesh_3 m = jittered_grid(8, 0.25);
  // a rotation mixing x and h by 25 degrees, and y and z by 10 degrees, plus a translation
  Eigen::Matrix4d Rot = Eigen::Matrix4d::Identity();
  const double a = 25 * M_PI / 180, b = 10 * M_PI / 180;
  Rot(0, 0) = std::cos(a);
  Rot(0, 3) = -std::sin(a);
  Rot(3, 0) = std::sin(a);
  Rot(3, 3) = std::cos(a);
  Eigen::Matrix4d Rot2 = Eigen::Matrix4d::Identity();
  Rot2(1, 1) = std::cos(b);
  Rot2(1, 2) = -std::sin(b);
  Rot2(2, 1) = std::sin(b);
  Rot2(2, 2) = std::cos(b);
  const Eigen::Matrix<double, 4, 3> Q = (Rot * Rot2).leftCols<3>();
  const std::vector<L4::Point_4> p4 = embed(m.points, Q, L4::Point_4(0.1, -0.2, 0.05, 0.3));
  L4::Flattening_result f = L4::flatten_4d_mesh(
      m, p4, P::convergence_threshold(1e-10).number_of_iterations(300).solver_tolerance(1e-12));
  double err = 0;
  for (std::size_t i = 0; i < m.points.size(); ++i)
    err = std::max(err, (f.points[i] - m.points[i]).norm());
  BOOST_TEST_MESSAGE("rigid motion: " << f.iterations << " iterations, max error " << err);
  BOOST_TEST(f.converged);
  BOOST_TEST(err < 1e-7);
  BOOST_TEST(f.energies.back() < 1e-12);
}

BOOST_AUTO_TEST_CASE(boundary_fixed_and_energy_never_increases) {
  const L4::Tetrahedral_mesh_3 m = L4::make_grid_tetrahedral_mesh({0, 0, 0}, {1, 1, 1}, 16, 16, 16);
  for (L4::Flattening_weights w :
       {L4::Flattening_weights::COTANGENT, L4::Flattening_weights::SCALED_COTANGENT}) {
    for (L4::Lens_profile prof : {L4::Lens_profile::SMOOTH_BUMP, L4::Lens_profile::SPHERICAL_CAP}) {
      L4::Magnification_result r = L4::magnify(
          m, L4::Sphere_lens_3({0.5, 0.45, 0.55}, 0.3),
          P::lens_height(0.3).lens_profile(prof).flattening_weights(w).convergence_threshold(1e-6));
      BOOST_TEST(r.flattening.energies.size() == std::size_t(r.flattening.iterations) + 1);
      for (std::size_t k = 1; k < r.flattening.energies.size(); ++k)
        BOOST_TEST(r.flattening.energies[k] <= r.flattening.energies[k - 1] * (1 + 1e-12) + 1e-15);
      for (std::size_t i = 0; i < m.points.size(); ++i)
        if (m.is_boundary[i]) {
          BOOST_TEST((r.points[i] - m.points[i]).norm() == 0.0);
          BOOST_TEST((r.texture[i] - m.texture[i]).norm() == 0.0);
        }
    }
  }
  // the paper's and uniform weights keep the boundary too
  for (L4::Flattening_weights w :
       {L4::Flattening_weights::PAPER, L4::Flattening_weights::UNIFORM}) {
    L4::Magnification_result r = L4::magnify(m, L4::Sphere_lens_3({0.5, 0.5, 0.5}, 0.3),
                                             P::lens_height(0.2).flattening_weights(w));
    for (std::size_t i = 0; i < m.points.size(); ++i)
      if (m.is_boundary[i]) BOOST_TEST((r.points[i] - m.points[i]).norm() == 0.0);
    BOOST_TEST(all_finite(r.points));
  }
}

BOOST_AUTO_TEST_CASE(texture_transfer_makes_the_magnification) {
  // 30^3 grid, r = 0.3, smooth bump: the transfer magnifies the centre, without it it shrinks.
  const L4::Sphere_lens_3 lens({0.5, 0.5, 0.5}, 0.3);
  L4::Magnification_result with =
      L4::magnify(grid30(), lens, P::lens_profile(L4::Lens_profile::SMOOTH_BUMP));
  L4::Magnification_result without = L4::magnify(
      grid30(), lens, P::lens_profile(L4::Lens_profile::SMOOTH_BUMP).texture_transfer(false));
  BOOST_TEST_MESSAGE("centre magnification with transfer " << with.centre_magnification()
                                                           << ", without "
                                                           << without.centre_magnification());
  BOOST_TEST(with.centre_magnification() > 1.5);
  BOOST_TEST(without.centre_magnification() < 1.0);
  for (const L4::Magnification_result* r : {&with, &without}) {
    BOOST_TEST(r->distortion.inverted_in_output == 0u);
    BOOST_TEST(r->distortion.inverted_in_texture == 0u);
    BOOST_TEST(all_finite(r->points));
    BOOST_TEST(all_finite(r->texture));
    for (double d : r->distortion.distortion)
      BOOST_TEST_REQUIRE(std::isfinite(d));
    for (double x : r->distortion.magnification)
      BOOST_TEST_REQUIRE(std::isfinite(x));
    for (double h : r->heights)
      BOOST_TEST_REQUIRE(std::isfinite(h));
    for (double e : r->flattening.energies)
      BOOST_TEST_REQUIRE(std::isfinite(e));
    BOOST_TEST(std::isfinite(r->distortion.max_context_displacement));
  }
  // the focus is magnified, the context is not (much)
  BOOST_TEST(with.distortion.lenses[0].focus.magnification_mean > 1.2);
  BOOST_TEST(with.distortion.context.magnification_mean < 1.02);
  BOOST_TEST(with.distortion.context.magnification_mean > 0.95);
}

BOOST_AUTO_TEST_CASE(bad_inputs_raise_their_error) {
  const L4::Tetrahedral_mesh_3 good = L4::make_grid_tetrahedral_mesh({0, 0, 0}, {1, 1, 1}, 6, 6, 6);
  const L4::Sphere_lens_3 lens({0.5, 0.5, 0.5}, 0.3);
  check_error([&] { L4::magnify(L4::Tetrahedral_mesh_3(), lens); }, L4::Error_code::EMPTY_MESH);
  {
    L4::Tetrahedral_mesh_3 m = good;
    std::swap(m.cells[10][1], m.cells[10][2]);
    check_error([&] { L4::magnify(m, lens); }, L4::Error_code::INVERTED_CELL);
  }
  {
    L4::Tetrahedral_mesh_3 m = good;
    const L4::Cell c = m.cells[40];
    m.points[c[3]] =
        m.points[c[0]] + 0.5 * (m.points[c[1]] - m.points[c[0]]); // degenerate (and more)
    check_error([&] { L4::magnify(m, lens); }, L4::Error_code::DEGENERATE_CELL);
  }
  {
    L4::Tetrahedral_mesh_3 m = good;
    m.points[50][2] = std::numeric_limits<double>::quiet_NaN();
    check_error([&] { L4::magnify(m, lens); }, L4::Error_code::NON_FINITE_INPUT);
  }
  {
    L4::Tetrahedral_mesh_3 m = good;
    m.is_boundary.assign(m.points.size(), 0);
    check_error([&] { L4::magnify(m, lens); }, L4::Error_code::NO_FIXED_VERTEX);
  }
  check_error([&] { L4::magnify(good, lens, P::lens_height(-0.5)); },
              L4::Error_code::INVALID_PARAMETER);
  check_error([&] { L4::magnify(good, lens, P::lens_height(std::nan(""))); },
              L4::Error_code::NON_FINITE_INPUT);
  check_error([&] { L4::magnify(good, L4::Lens_set_3()); }, L4::Error_code::INVALID_LENS);
  check_error([&] { L4::magnify(good, lens, P::convergence_threshold(0.0)); },
              L4::Error_code::INVALID_PARAMETER);
  check_error([&] { L4::magnify(good, lens, P::number_of_iterations(0)); },
              L4::Error_code::INVALID_PARAMETER);
  check_error([&] { L4::magnify(good, lens, P::solver_tolerance(2.0)); },
              L4::Error_code::INVALID_PARAMETER);
  // a solver that fails: see failing_solvers_say_so
}

BOOST_AUTO_TEST_CASE(closest_rotations_match_the_svd) {
  // Newton (single and 8 lanes at a time) against the SVD: stretched rotations at cell scale,
  // exact rotations, negative determinants and rank-deficient matrices (SVD fallback).
  std::mt19937 gen(7);
  std::uniform_real_distribution<double> u(-1, 1), s(0.3, 3.0);
  std::vector<Eigen::Matrix3d> S(203);
  for (std::size_t i = 0; i < S.size(); ++i) {
    Eigen::Matrix3d A;
    for (int k = 0; k < 9; ++k)
      A.data()[k] = u(gen);
    Eigen::Matrix3d Q = Eigen::HouseholderQR<Eigen::Matrix3d>(A).householderQ();
    if (Q.determinant() < 0) Q.col(0) = -Q.col(0);
    for (int k = 0; k < 9; ++k)
      A.data()[k] = u(gen);
    const Eigen::Matrix3d Q2 = Eigen::HouseholderQR<Eigen::Matrix3d>(A).householderQ();
    const Eigen::Vector3d d(s(gen), s(gen), s(gen));
    S[i] = 1e-6 * Q * d.asDiagonal() * Q2;
    if (i % 5 == 1) S[i] = 1e-6 * Q;        // exact rotation
    if (i % 7 == 2) S[i] = -S[i];           // det < 0
    if (i % 11 == 3) S[i].col(2).setZero(); // rank 2
    if (i % 13 == 4)                        // nearly singular (det > 0)
      S[i] = 1e-6 * Q * Eigen::Vector3d(1.0, 0.5, 1e-7).asDiagonal() * Q2;
  }
  S[0].setZero();
  std::vector<Eigen::Matrix3d> R(S.size()), R_generic(S.size());
  L4::internal::closest_rotations(S.data(), R.data(), S.size());
  // the lanes compiled for the baseline instruction set (closest_rotations may run the AVX
  // copy of the same code): bit for bit the same rotations
  L4::internal::closest_rotations_lanes(S.data(), R_generic.data(), S.size());
  double worst = 0, orth = 0;
  for (std::size_t i = 0; i < S.size(); ++i) {
    BOOST_TEST((R[i] - R_generic[i]).norm() == 0.0);
    BOOST_TEST((R[i] - L4::internal::closest_rotation(S[i])).norm() == 0.0);
    orth = std::max(orth, (R[i].transpose() * R[i] - Eigen::Matrix3d::Identity()).norm());
    BOOST_TEST(R[i].determinant() == 1.0, boost::test_tools::tolerance(1e-12));
    if (i == 0 || i % 11 == 3) continue; // not unique
    worst = std::max(worst, (R[i] - L4::internal::closest_rotation_svd(S[i])).norm());
  }
  BOOST_TEST_MESSAGE("closest rotations: max |R - R_svd| " << worst << ", max |R^T R - I| "
                                                           << orth);
  BOOST_TEST(worst < 1e-12);
  BOOST_TEST(orth < 1e-13);
  // perf (issue 9): the largest trace without the rotation (the flattening's last energy)
  double trace_error = 0;
  int found = 0;
  for (std::size_t i = 0; i < S.size(); ++i) {
    double t;
    if (!L4::internal::max_rotation_trace(S[i], t)) continue; // the caller uses R
    ++found;
    const double exact = L4::internal::closest_rotation_svd(S[i]).cwiseProduct(S[i]).sum();
    trace_error = std::max(trace_error, std::abs(t - exact) / std::max(S[i].norm(), 1e-300));
  }
  BOOST_TEST_MESSAGE("largest trace: max relative error " << trace_error << ", " << found << " of "
                                                          << S.size() << " found");
  BOOST_TEST(trace_error < 1e-12);
  BOOST_TEST(found > int(S.size()) * 3 / 4); // the det < 0 rotations (-Q) are not
}

BOOST_AUTO_TEST_CASE(block_cg_solvers_match_ldlt) {
  // The Jacobi and SSOR block CG against SimplicialLDLT on the lifted FEM system of an
  // irregular mesh (jittered grid, not only grids), from a cold and a warm start.
  const L4::Tetrahedral_mesh_3 m = jittered_grid(12, 0.25);
  const std::vector<double> h =
      L4::compute_lens_heights(m.points, L4::Sphere_lens_3({0.5, 0.5, 0.5}, 0.3),
                               P::lens_profile(L4::Lens_profile::CUT_GAUSSIAN).lens_height(0.3));
  const std::vector<L4::Point_4> p4 = L4::lift_to_4d(m.points, h);
  const L4::internal::Lifted_geometry g = L4::internal::compute_lifted_geometry(m.cells, p4);
  L4::internal::Dirichlet_laplacian lap(m.points.size(), m.cells,
                                        L4::internal::boundary_flags_or_compute(m));
  lap.set_weights(g.fem_weights);
  const Eigen::MatrixX3d B = lap.fixed_rhs(m.texture);
  Eigen::MatrixX3d ref = Eigen::MatrixX3d::Zero(B.rows(), 3);
  L4::internal::Sparse_system_solver(lap.matrix(), L4::Linear_solver::SIMPLICIAL_LDLT, true, 1e-8,
                                     "test")
      .solve(B, ref, nullptr);
  const double scale = ref.cwiseAbs().maxCoeff();
  for (L4::Linear_solver kind :
       {L4::Linear_solver::CONJUGATE_GRADIENT, L4::Linear_solver::CONJUGATE_GRADIENT_SSOR}) {
    L4::internal::Sparse_system_solver cg(lap.matrix(), kind, true, 1e-8, "test");
    Eigen::MatrixX3d cold = Eigen::MatrixX3d::Zero(B.rows(), 3), warm(B.rows(), 3);
    for (std::size_t i = 0; i < m.points.size(); ++i)
      warm.row(Eigen::Index(i)) = m.points[i].transpose();
    L4::Solve_statistics sc, sw;
    cg.solve(B, cold, &sc);
    cg.solve(B, warm, &sw);
    BOOST_TEST_MESSAGE(kind << ": " << sc.iterations << " iterations cold, " << sw.iterations
                            << " warm; max |x - x_ldlt| / max |x_ldlt| "
                            << (cold - ref).cwiseAbs().maxCoeff() / scale << ", "
                            << (warm - ref).cwiseAbs().maxCoeff() / scale);
    BOOST_TEST(sc.solver == kind);
    BOOST_TEST(sc.residual <= 1e-8);
    BOOST_TEST((cold - ref).cwiseAbs().maxCoeff() < 1e-6 * scale);
    BOOST_TEST((warm - ref).cwiseAbs().maxCoeff() < 1e-6 * scale);
    // the exact solution is returned unchanged
    Eigen::MatrixX3d again = cold;
    cg.solve(B, again, &sc);
    BOOST_TEST(sc.iterations == 0);
    BOOST_TEST((again - cold).norm() == 0.0);
  }
}

BOOST_AUTO_TEST_CASE(failing_solvers_say_so) {
  // CG refuses a non-positive diagonal, and detects an indefinite matrix with a positive one
  Eigen::SparseMatrix<double> A(3, 3);
  A.insert(0, 0) = 1.0;
  A.insert(1, 1) = -2.0;
  A.insert(2, 2) = 1.0;
  for (L4::Linear_solver kind :
       {L4::Linear_solver::CONJUGATE_GRADIENT, L4::Linear_solver::CONJUGATE_GRADIENT_SSOR})
    check_error([&] { L4::internal::Sparse_system_solver(A, kind, true, 1e-8, "test"); },
                L4::Error_code::SOLVER_FAILED);
  Eigen::SparseMatrix<double> K(2, 2); // [[1, 2], [2, 1]]: positive diagonal, indefinite
  K.insert(0, 0) = 1.0;
  K.insert(0, 1) = 2.0;
  K.insert(1, 0) = 2.0;
  K.insert(1, 1) = 1.0;
  Eigen::MatrixX3d B2(2, 3), X2 = Eigen::MatrixX3d::Zero(2, 3);
  B2 << 1, 0, 1, -1, 1, 2;
  for (L4::Linear_solver kind :
       {L4::Linear_solver::CONJUGATE_GRADIENT, L4::Linear_solver::CONJUGATE_GRADIENT_SSOR}) {
    L4::internal::Sparse_system_solver cg(K, kind, true, 1e-8, "test");
    check_error([&] { cg.solve(B2, X2, nullptr); }, L4::Error_code::SOLVER_FAILED);
  }
  // singular: the direct factorizations fail
  Eigen::SparseMatrix<double> Z(2, 2);
  Z.insert(0, 0) = 1.0;
  Z.insert(1, 1) = 0.0;
  check_error(
      [&] {
        L4::internal::Sparse_system_solver(Z, L4::Linear_solver::SIMPLICIAL_LDLT, false, 1e-8,
                                           "test");
      },
      L4::Error_code::SOLVER_FAILED);
  check_error(
      [&] {
        L4::internal::Sparse_system_solver(Z, L4::Linear_solver::SPARSE_LU, false, 1e-8, "test");
      },
      L4::Error_code::SOLVER_FAILED);
}

// perf (issue 9): the distortion's per-cell map is computed without Eigen's expressions, with
// the same operations in the same order: the values equal the Eigen expressions bit for bit;
// s1/s3 comes from the trigonometry-free extreme eigenvalues: within 1e-12 of the closed form,
// or else nearer the SVD's value than the closed form.
BOOST_AUTO_TEST_CASE(per_cell_distortion_equals_the_eigen_expressions_bit_for_bit) {
  // cells crushed in the texture (s1/s3 >= 1e6) only count as such
  auto folded_or_crushed = [](const L4::Distortion_report&, std::size_t, double dist) {
    return !(dist < 1e6);
  };
  double worst = 0;
  const L4::Tetrahedral_mesh_3 mesh =
      L4::make_grid_tetrahedral_mesh({0, 0, 0}, {1, 1, 1}, 12, 12, 12);
  L4::Lens_set_3 lenses;
  lenses.add(L4::Sphere_lens_3({0.45, 0.5, 0.5}, 0.3), 3.0); // strong: some cells fold
  const L4::Magnification_result r =
      L4::magnify(mesh, lenses, P::preserved_axis(L4::Preserved_axis::Y));
  const L4::Distortion_report& d = r.distortion;
  std::size_t compared = 0;
  for (std::size_t ci = 0; ci < mesh.cells.size(); ++ci) {
    const L4::Cell& c = mesh.cells[ci];
    const std::vector<L4::Point_3>&phi = r.texture, &out = r.points;
    Eigen::Matrix3d Dp, Do;
    Dp << phi[c[1]] - phi[c[0]], phi[c[2]] - phi[c[0]], phi[c[3]] - phi[c[0]];
    Do << out[c[1]] - out[c[0]], out[c[2]] - out[c[0]], out[c[3]] - out[c[0]];
    if (!(std::abs(Dp.determinant()) > 1e-14 * Dp.colwise().norm().prod())) continue;
    const Eigen::Matrix3d A = Do * Dp.inverse();
    Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig;
    eig.computeDirect(A.transpose() * A, Eigen::EigenvaluesOnly);
    const Eigen::Vector3d ev = eig.eigenvalues();
    const double dist = ev[0] > 0 ? std::sqrt(ev[2] / ev[0]) : std::numeric_limits<double>::max();
    // s1/s3: within 1e-12 of the closed form, or closer to the SVD's than the closed form
    const Eigen::Vector3d sv = Eigen::JacobiSVD<Eigen::Matrix3d>(A).singularValues();
    const double ref = sv[0] / sv[2];
    if (!folded_or_crushed(d, ci, dist)) {
      const double err = std::abs(d.distortion[ci] - ref), err_closed = std::abs(dist - ref);
      BOOST_TEST((std::abs(d.distortion[ci] - dist) <= 1e-12 * dist || err <= err_closed));
      worst = std::max(worst, std::abs(d.distortion[ci] - dist) / dist);
    }
    BOOST_TEST(d.magnification[ci] == std::cbrt(A.determinant()));
    const Eigen::Matrix2d B = (Eigen::Matrix2d() << A(2, 2), A(2, 0), A(0, 2), A(0, 0)).finished();
    const double q = std::hypot(0.5 * (B(0, 0) + B(1, 1)), 0.5 * (B(1, 0) - B(0, 1)));
    const double rr = std::hypot(0.5 * (B(0, 0) - B(1, 1)), 0.5 * (B(1, 0) + B(0, 1)));
    BOOST_TEST(d.in_plane_distortion[ci] == (q + rr) / std::abs(q - rr));
    ++compared;
  }
  BOOST_TEST_MESSAGE("s1/s3 against the closed form: worst relative difference " << worst);
  BOOST_TEST(compared > mesh.cells.size() / 2);
  BOOST_TEST(d.inverted_in_output + d.inverted_in_texture > 0); // the folded branch is taken
}

// perf (issue 9): the trigonometry-free extreme eigenvalues of A^T A against the singular
// values of A (Jacobi SVD) and against the closed form, on random maps, near-rotations (the
// context cells: three nearly equal eigenvalues), two nearly equal singular values (either the
// two largest or the two smallest), reflections (folded cells) and strong anisotropy. Where
// two eigenvalues are nearly equal (|r| >= 1 - 1e-3) it declines and the closed form is used,
// as in the distortion stage. s1/s3 per map: error against the SVD at most twice the closed
// form's + 1e-12; within 1e-12 of the closed form except on random maps (where the closed form
// loses up to 2.5e-7 on the small eigenvalue and this, through the determinant, 1e-8 at most).
BOOST_AUTO_TEST_CASE(extreme_eigenvalues_agree_with_the_svd_and_the_closed_form) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  auto rotation = [&] {
    Eigen::Quaterniond qn(u(rng), u(rng), u(rng), u(rng));
    return Eigen::Matrix3d(qn.normalized().toRotationMatrix());
  };
  double worst[6] = {0, 0, 0, 0, 0, 0}, worst_closed[6] = {0, 0, 0, 0, 0, 0};
  double worst_diff[6] = {0, 0, 0, 0, 0, 0};
  int solved[6] = {0, 0, 0, 0, 0, 0};
  for (int k = 0; k < 20000; ++k) {
    Eigen::Matrix3d A;
    const int kind = k % 6;
    if (kind == 0) {
      for (int i = 0; i < 9; ++i)
        A(i) = u(rng);
    } else {
      Eigen::Vector3d s;
      const double e = std::pow(10.0, -1.0 - 14.0 * (0.5 + 0.5 * u(rng))); // 1e-1 .. 1e-15
      if (kind == 1) s << 1.0 + e * u(rng), 1.0 + e * u(rng), 1.0 + e * u(rng);
      if (kind == 2) s << 2.0, 2.0 * (1.0 + e), 0.7;          // the two largest nearly equal
      if (kind == 3) s << 2.0, 0.7, 0.7 * (1.0 + e);          // the two smallest nearly equal
      if (kind == 4) s << 1.5 + u(rng), 1.0, -(1.2 + u(rng)); // a reflection (folded cell)
      if (kind == 5) s << 30.0 * (1.5 + u(rng)), 1.0, 0.05 * (1.5 + u(rng));
      A = rotation() * s.asDiagonal() * rotation();
    }
    const double scale = std::pow(10.0, 3.0 * u(rng));
    A *= scale;
    const Eigen::Matrix3d M = A.transpose() * A;
    const Eigen::Vector3d sv = Eigen::JacobiSVD<Eigen::Matrix3d>(A).singularValues();
    const double ref = sv[0] / sv[2];
    Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig;
    eig.computeDirect(M, Eigen::EigenvaluesOnly);
    const Eigen::Vector3d ev = eig.eigenvalues();
    double lo = ev[0], hi = ev[2]; // the closed form where it declines (two nearly equal)
    if (L4::internal::extreme_eigenvalues_3(M(0, 0), M(0, 1), M(0, 2), M(1, 1), M(1, 2), M(2, 2),
                                            std::pow(A.determinant(), 2), lo, hi))
      ++solved[kind];
    const double diff = std::abs(std::sqrt(hi / lo) - std::sqrt(ev[2] / ev[0])) / ref;
    worst_diff[kind] = std::max(worst_diff[kind], diff);
    const double closed = std::sqrt(ev[2] / ev[0]), mine = std::sqrt(hi / lo);
    const double err_closed = std::abs(closed - ref) / ref, err = std::abs(mine - ref) / ref;
    worst[kind] = std::max(worst[kind], err);
    worst_closed[kind] = std::max(worst_closed[kind], err_closed);
    BOOST_TEST(err <= 2.0 * err_closed + 1e-12);
    BOOST_TEST(std::abs(hi - sv[0] * sv[0]) <= 1e-7 * hi);
  }
  for (int kind = 0; kind < 6; ++kind) {
    BOOST_TEST_MESSAGE("extreme eigenvalues, kind "
                       << kind << ": worst s1/s3 error " << worst[kind] << ", closed form "
                       << worst_closed[kind] << ", between them " << worst_diff[kind] << ", solved "
                       << solved[kind]);
    BOOST_TEST(worst[kind] <= 2.0 * worst_closed[kind] + 1e-12);
  }
  BOOST_TEST(worst[1] <= 1e-12);
  BOOST_TEST(worst[4] <= 1e-12);
  for (int kind = 1; kind < 6; ++kind)
    BOOST_TEST(worst_diff[kind] <= 1e-12);
  BOOST_TEST(solved[0] + solved[1] + solved[4] > 9000); // most maps do not need the closed form
  // a multiple of a rotation: s1/s3 = 1 exactly
  const Eigen::Matrix3d R = 3.0 * rotation();
  const Eigen::Matrix3d M = R.transpose() * R;
  double lo, hi;
  L4::internal::extreme_eigenvalues_3(M(0, 0), M(0, 1), M(0, 2), M(1, 1), M(1, 2), M(2, 2), -1.0,
                                      lo, hi);
  BOOST_TEST(std::abs(std::sqrt(hi / lo) - 1.0) <= 1e-14);
  L4::internal::extreme_eigenvalues_3(4, 0, 0, 4, 0, 4, 64, lo, hi);
  BOOST_TEST((lo == 4.0 && hi == 4.0));
  L4::internal::extreme_eigenvalues_3(4, 0, 0, 1, 0, 9, 36, lo, hi); // diagonal
  BOOST_TEST(std::abs(lo - 1.0) <= 4e-15);
  BOOST_TEST(std::abs(hi - 9.0) <= 1e-14);
}

BOOST_AUTO_TEST_SUITE_END()
