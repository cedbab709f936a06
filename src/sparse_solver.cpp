// Copyright (c) 2026 CGAL_Lens4D developers.
// SPDX-License-Identifier: LGPL-3.0-or-later

#include <CGAL_Lens4D/internal/sparse_solver.h>

#include <Eigen/SparseCholesky>
#include <Eigen/SparseLU>

#include <algorithm>
#include <cmath>
#include <vector>

namespace CGAL {
namespace Lens4D {
namespace internal {

typedef Eigen::SparseMatrix<double> SpMat;

namespace {
// Jacobi-preconditioned conjugate gradient on the three right-hand sides at once: each column
// runs its own recurrence, but the matrix is read once per iteration for all three. The
// vectors are stored interleaved (row i holds the three columns' entries of unknown i) and the
// matrix row by row (CSR), so that one iteration is three fused passes: q = A p with the dots
// p.q, then the x, r updates with |r|^2 and r.z, then p = z + beta p.
// A column is frozen once |b - Ax| <= tol |b| (from the start when the guess already is).
struct Csr {
  Eigen::Index n = 0;
  std::vector<int> outer, inner;
  std::vector<double> values;
  explicit Csr(const SpMat& A) {
    const Eigen::SparseMatrix<double, Eigen::RowMajor> R = A; // transposes the storage
    n = R.rows();
    outer.assign(R.outerIndexPtr(), R.outerIndexPtr() + n + 1);
    inner.assign(R.innerIndexPtr(), R.innerIndexPtr() + R.nonZeros());
    values.assign(R.valuePtr(), R.valuePtr() + R.nonZeros());
  }
  Csr() = default;
  // y = A x on interleaved 3-column vectors; returns the column dots of w and y in d
  void multiply(const double* x, double* y, const double* w, double d[3]) const {
    double d0 = 0, d1 = 0, d2 = 0;
    const int* o = outer.data();
    const int* idx = inner.data();
    const double* v = values.data();
    for (Eigen::Index i = 0; i < n; ++i) {
      double y0 = 0, y1 = 0, y2 = 0;
      for (int k = o[i]; k < o[i + 1]; ++k) {
        const double a = v[k];
        const double* xj = x + 3 * std::size_t(idx[k]);
        y0 += a * xj[0];
        y1 += a * xj[1];
        y2 += a * xj[2];
      }
      double* yi = y + 3 * i;
      yi[0] = y0;
      yi[1] = y1;
      yi[2] = y2;
      if (w) {
        const double* wi = w + 3 * i;
        d0 += wi[0] * y0;
        d1 += wi[1] * y1;
        d2 += wi[2] * y2;
      }
    }
    d[0] = d0;
    d[1] = d1;
    d[2] = d2;
  }
};

int block_pcg(const Csr& A, const Eigen::VectorXd& inv_diag, const Eigen::MatrixX3d& B,
              Eigen::MatrixX3d& Xc, double tol, int max_iterations, double* max_residual) {
  const std::size_t n = std::size_t(A.n);
  typedef Eigen::Matrix<double, Eigen::Dynamic, 3, Eigen::RowMajor> Rows;
  Rows X = Xc, R(A.n, 3), P(A.n, 3), Q(A.n, 3);
  const Rows Bm = B;
  double* x = X.data();
  double* r = R.data();
  double* p = P.data();
  double* q = Q.data();
  const double* b = Bm.data();
  const double* id = inv_diag.data();
  double dummy[3];
  A.multiply(x, q, nullptr, dummy);
  double bn[3] = {0, 0, 0}, rr[3] = {0, 0, 0}, rz[3] = {0, 0, 0}, limit[3];
  bool active[3];
  for (std::size_t i = 0; i < n; ++i)
    for (int c = 0; c < 3; ++c) {
      const std::size_t k = 3 * i + std::size_t(c);
      r[k] = b[k] - q[k];
      p[k] = id[i] * r[k];
      bn[c] += b[k] * b[k];
      rr[c] += r[k] * r[k];
      rz[c] += r[k] * p[k];
    }
  for (int c = 0; c < 3; ++c) {
    bn[c] = std::sqrt(bn[c]);
    limit[c] = tol * bn[c];
    active[c] = std::sqrt(rr[c]) > limit[c];
  }
  auto any = [&] { return active[0] || active[1] || active[2]; };
  int it = 0;
  for (; it < max_iterations && any(); ++it) {
    double pq[3], alpha[3] = {0, 0, 0};
    A.multiply(p, q, p, pq);
    bool indefinite = false;
    for (int c = 0; c < 3; ++c) {
      if (!active[c]) continue;
      if (!(pq[c] > 0)) indefinite = true; // not positive definite
      alpha[c] = rz[c] / pq[c];
    }
    if (indefinite) {
      it = max_iterations;
      break;
    }
    double rz_new[3] = {0, 0, 0};
    for (int c = 0; c < 3; ++c)
      rr[c] = 0;
    for (std::size_t i = 0; i < n; ++i) {
      const double d = id[i];
      for (int c = 0; c < 3; ++c) {
        const std::size_t k = 3 * i + std::size_t(c);
        x[k] += alpha[c] * p[k];
        r[k] -= alpha[c] * q[k];
        rr[c] += r[k] * r[k];
        rz_new[c] += d * r[k] * r[k];
      }
    }
    double beta[3] = {1, 1, 1};
    bool update = false;
    for (int c = 0; c < 3; ++c) {
      if (!active[c]) continue;
      if (std::sqrt(rr[c]) <= limit[c]) {
        active[c] = false;
        continue;
      }
      beta[c] = rz_new[c] / rz[c];
      rz[c] = rz_new[c];
      update = true;
    }
    if (!update) continue;
    for (std::size_t i = 0; i < n; ++i) {
      const double d = id[i];
      for (int c = 0; c < 3; ++c) {
        const std::size_t k = 3 * i + std::size_t(c);
        if (active[c]) p[k] = d * r[k] + beta[c] * p[k];
      }
    }
  }
  // the residuals of the frozen columns are the ones of their last update
  double worst = 0;
  for (int c = 0; c < 3; ++c) {
    double s = 0;
    for (std::size_t i = 0; i < n; ++i)
      s += r[3 * i + std::size_t(c)] * r[3 * i + std::size_t(c)];
    worst = std::max(worst, bn[c] > 0 ? std::sqrt(s) / bn[c] : 0.0);
  }
  *max_residual = worst;
  Xc = X;
  return any() ? -it : it;
}
} // namespace

struct Sparse_system_solver::Impl {
  const SpMat& A;
  Eigen::VectorXd inv_diag; // Jacobi preconditioner of the block CG
  Csr csr;                  // A row by row, for the block CG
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
    impl_->csr = Csr(A);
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

void Sparse_system_solver::solve(const Eigen::MatrixX3d& B, Eigen::MatrixX3d& X,
                                 Solve_statistics* stats) {
  Solve_statistics s;
  s.solver = kind_;
  if (kind_ == Linear_solver::CONJUGATE_GRADIENT) {
    const int max_it = int(std::max<Eigen::Index>(1000, 4 * impl_->A.rows()));
    double residual = 0;
    Eigen::MatrixX3d Xn = X;
    const int it = block_pcg(impl_->csr, impl_->inv_diag, B, Xn, tol_, max_it, &residual);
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
