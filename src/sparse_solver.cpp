// Copyright (c) 2026 CGAL_Lens4D developers.
// SPDX-License-Identifier: LGPL-3.0-or-later

#include <CGAL_Lens4D/internal/sparse_solver.h>

#include <Eigen/SparseCholesky>
#include <Eigen/SparseLU>

#include <cmath>

namespace CGAL {
namespace Lens4D {
namespace internal {

typedef Eigen::SparseMatrix<double> SpMat;

struct Sparse_system_solver::Impl {
  const SpMat& A;
  Eigen::VectorXd inv_diag; // Jacobi preconditioner of the block CG
  Eigen::SimplicialLDLT<SpMat> ldlt;
  Eigen::SparseLU<SpMat> lu;
  explicit Impl(const SpMat& a) : A(a) {}
};

Sparse_system_solver::Sparse_system_solver(const SpMat& A, Linear_solver kind, bool spd, double tol,
                                           const char* what)
    : impl_(new Impl(A)), kind_(kind), tol_(tol), what_(what) {
  if (kind_ == Linear_solver::AUTOMATIC)
    kind_ = spd ? Linear_solver::CONJUGATE_GRADIENT : Linear_solver::SIMPLICIAL_LDLT;
  auto fail = [&](const char* how) {
    throw Error(Error_code::SOLVER_FAILED,
                std::string("the ") + what + " system: " + linear_solver_name(kind_) + " " + how);
  };
  switch (kind_) {
  case Linear_solver::CONJUGATE_GRADIENT:
    impl_->inv_diag = A.diagonal();
    for (Eigen::Index i = 0; i < A.rows(); ++i) {
      if (!(impl_->inv_diag[i] > 0))
        fail("needs a positive diagonal (the matrix is not positive definite)");
      impl_->inv_diag[i] = 1.0 / impl_->inv_diag[i];
    }
    break;
  case Linear_solver::SIMPLICIAL_LDLT:
    impl_->ldlt.compute(A);
    if (impl_->ldlt.info() != Eigen::Success) fail("factorization failed (matrix singular?)");
    break;
  case Linear_solver::SPARSE_LU:
    impl_->lu.analyzePattern(A);
    impl_->lu.factorize(A);
    if (impl_->lu.info() != Eigen::Success) fail("factorization failed (matrix singular?)");
    break;
  case Linear_solver::AUTOMATIC:
    break;
  }
}

Sparse_system_solver::~Sparse_system_solver() = default;

namespace {
// Jacobi-preconditioned conjugate gradient on the three right-hand sides at once: each column
// runs its own recurrence, but the sparse matrix is read once per iteration for all three.
// A column is frozen once |b - Ax| <= tol |b| (from the start when the guess already is).
int block_pcg(const SpMat& A, const Eigen::VectorXd& inv_diag, const Eigen::MatrixX3d& B,
              Eigen::MatrixX3d& X, double tol, int max_iterations, double* max_residual) {
  Eigen::MatrixX3d R = B - A * X;
  Eigen::Array3d bn, rz, limit;
  Eigen::Array<bool, 3, 1> active;
  for (int c = 0; c < 3; ++c) {
    bn[c] = B.col(c).norm();
    limit[c] = tol * bn[c];
    active[c] = R.col(c).norm() > limit[c];
  }
  Eigen::MatrixX3d Z = inv_diag.asDiagonal() * R, P = Z, Q(A.rows(), 3);
  for (int c = 0; c < 3; ++c)
    rz[c] = R.col(c).dot(Z.col(c));
  int it = 0;
  for (; it < max_iterations && active.any(); ++it) {
    Q.noalias() = A * P;
    for (int c = 0; c < 3; ++c) {
      if (!active[c]) continue;
      const double pq = P.col(c).dot(Q.col(c));
      if (!(pq > 0)) {
        it = max_iterations;
        break;
      } // not positive definite
      const double alpha = rz[c] / pq;
      X.col(c) += alpha * P.col(c);
      R.col(c) -= alpha * Q.col(c);
    }
    if (it >= max_iterations) break;
    Z = inv_diag.asDiagonal() * R;
    for (int c = 0; c < 3; ++c) {
      if (!active[c]) continue;
      if (R.col(c).norm() <= limit[c]) {
        active[c] = false;
        continue;
      }
      const double rz_new = R.col(c).dot(Z.col(c));
      P.col(c) = Z.col(c) + (rz_new / rz[c]) * P.col(c);
      rz[c] = rz_new;
    }
  }
  double worst = 0;
  for (int c = 0; c < 3; ++c)
    worst = std::max(worst, bn[c] > 0 ? R.col(c).norm() / bn[c] : 0.0);
  *max_residual = worst;
  return active.any() ? -it : it;
}
} // namespace

void Sparse_system_solver::solve(const Eigen::MatrixX3d& B, Eigen::MatrixX3d& X,
                                 Solve_statistics* stats) {
  Solve_statistics s;
  s.solver = kind_;
  if (kind_ == Linear_solver::CONJUGATE_GRADIENT) {
    const int max_it = int(std::max<Eigen::Index>(1000, 4 * impl_->A.rows()));
    double residual = 0;
    Eigen::MatrixX3d Xn = X;
    const int it = block_pcg(impl_->A, impl_->inv_diag, B, Xn, tol_, max_it, &residual);
    if (it < 0 || !Xn.allFinite())
      throw Error(Error_code::SOLVER_FAILED,
                  std::string("the ") + what_ + " system: conjugate gradient did not converge in " +
                      std::to_string(-it) + " iterations (relative residual " +
                      std::to_string(residual) +
                      "); is the matrix positive definite? Try linear_solver(SIMPLICIAL_LDLT)");
    X = Xn;
    s.iterations = it;
    s.residual = residual;
    if (stats) *stats = s;
    return;
  }
  for (int c = 0; c < 3; ++c) {
    const double bn = B.col(c).norm();
    const double r0 = (B.col(c) - impl_->A * X.col(c)).norm();
    if (r0 <= tol_ * bn || (bn == 0 && r0 == 0)) { // the guess is already a solution
      s.residual = std::max(s.residual, bn > 0 ? r0 / bn : 0.0);
      continue;
    }
    Eigen::VectorXd x;
    switch (kind_) {
    case Linear_solver::CONJUGATE_GRADIENT:
      break; // handled above
    case Linear_solver::SIMPLICIAL_LDLT:
      x = impl_->ldlt.solve(B.col(c));
      break;
    case Linear_solver::SPARSE_LU:
      x = impl_->lu.solve(B.col(c));
      break;
    case Linear_solver::AUTOMATIC:
      break;
    }
    if (!x.allFinite())
      throw Error(Error_code::SOLVER_FAILED, std::string("the ") + what_ +
                                                 " system: " + linear_solver_name(kind_) +
                                                 " returned non-finite values");
    const double r = (B.col(c) - impl_->A * x).norm() / (bn > 0 ? bn : 1.0);
    if (kind_ != Linear_solver::CONJUGATE_GRADIENT && !(r < 1e-6))
      throw Error(Error_code::SOLVER_FAILED,
                  std::string("the ") + what_ + " system: " + linear_solver_name(kind_) +
                      " left a relative residual of " + std::to_string(r));
    s.residual = std::max(s.residual, r);
    X.col(c) = x;
  }
  if (stats) *stats = s;
}

} // namespace internal
} // namespace Lens4D
} // namespace CGAL
