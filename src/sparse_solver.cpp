// Copyright (c) 2026 CGAL_Lens4D developers.
// SPDX-License-Identifier: LGPL-3.0-or-later

#include <CGAL_Lens4D/internal/sparse_solver.h>

#include <Eigen/IterativeLinearSolvers>
#include <Eigen/SparseCholesky>
#include <Eigen/SparseLU>

#include <cmath>

namespace CGAL {
namespace Lens4D {
namespace internal {

typedef Eigen::SparseMatrix<double> SpMat;

struct Sparse_system_solver::Impl {
  const SpMat& A;
  Eigen::ConjugateGradient<SpMat, Eigen::Lower | Eigen::Upper, Eigen::DiagonalPreconditioner<double>> cg;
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
    throw Error(Error_code::SOLVER_FAILED, std::string("the ") + what + " system: " + linear_solver_name(kind_) +
                                               " " + how);
  };
  switch (kind_) {
  case Linear_solver::CONJUGATE_GRADIENT:
    impl_->cg.setTolerance(tol);
    impl_->cg.setMaxIterations(std::max<Eigen::Index>(1000, 4 * A.rows()));
    impl_->cg.compute(A);
    if (impl_->cg.info() != Eigen::Success) fail("set-up failed");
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
  case Linear_solver::AUTOMATIC: break;
  }
}

Sparse_system_solver::~Sparse_system_solver() = default;

void Sparse_system_solver::solve(const Eigen::MatrixX3d& B, Eigen::MatrixX3d& X, Solve_statistics* stats) {
  Solve_statistics s;
  s.solver = kind_;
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
      x = impl_->cg.solveWithGuess(B.col(c), X.col(c));
      s.iterations += int(impl_->cg.iterations());
      if (impl_->cg.info() != Eigen::Success)
        throw Error(Error_code::SOLVER_FAILED,
                    std::string("the ") + what_ + " system: conjugate gradient did not converge in " +
                        std::to_string(impl_->cg.iterations()) + " iterations (relative residual " +
                        std::to_string(impl_->cg.error()) + "); is the matrix positive definite?");
      break;
    case Linear_solver::SIMPLICIAL_LDLT: x = impl_->ldlt.solve(B.col(c)); break;
    case Linear_solver::SPARSE_LU: x = impl_->lu.solve(B.col(c)); break;
    case Linear_solver::AUTOMATIC: break;
    }
    if (!x.allFinite())
      throw Error(Error_code::SOLVER_FAILED, std::string("the ") + what_ + " system: " + linear_solver_name(kind_) +
                                                 " returned non-finite values");
    const double r = (B.col(c) - impl_->A * x).norm() / (bn > 0 ? bn : 1.0);
    if (kind_ != Linear_solver::CONJUGATE_GRADIENT && !(r < 1e-6))
      throw Error(Error_code::SOLVER_FAILED, std::string("the ") + what_ + " system: " + linear_solver_name(kind_) +
                                                 " left a relative residual of " + std::to_string(r));
    s.residual = std::max(s.residual, r);
    X.col(c) = x;
  }
  if (stats) *stats = s;
}

} // namespace internal
} // namespace Lens4D
} // namespace CGAL
