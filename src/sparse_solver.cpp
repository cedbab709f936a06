// Copyright (c) 2026 CGAL_Lens4D developers.
// SPDX-License-Identifier: LGPL-3.0-or-later

#include "internal/sparse_solver.h"

#include <Eigen/SparseCholesky>
#include <Eigen/SparseLU>

#include <algorithm>
#include <cmath>
#include <initializer_list>
#include <memory>
#include <vector>

namespace CGAL {
namespace Lens4D {
namespace internal {

typedef Eigen::SparseMatrix<double> SpMat;

// SSOR relaxation factor w of CONJUGATE_GRADIENT_SSOR (any 0 < w < 2 gives a positive definite
// preconditioner; bench_core measures the choice).
const double ssor_relaxation = 1.5;
// CONJUGATE_GRADIENT_SSOR stops at a relative residual of this factor times the tolerance: SSOR
// leaves a smoother residual than Jacobi, so a larger error for the same residual (30^3
// reference lens at 1e-8: max |x - x_LDLT| 2.4e-6 vs Jacobi's 0.9e-6). With the factor 0.1 its
// error is below Jacobi's at the same tolerance (0.4e-6; 20^3 0.06e-6 vs 0.43e-6) for two
// more iterations per solve (30^3: 20 + 9 instead of 18 + 7; Jacobi 63 + 27).
const double ssor_residual_factor = 0.1;

// The three sums of a sparse row times a 3-column block, one term at a time (in the caller's
// order, so every kernel adds in the order it always did).
struct Row_sum_3 {
  double s[3] = {0, 0, 0};
  void add(double a, const double* xj) {
    s[0] += a * xj[0];
    s[1] += a * xj[1];
    s[2] += a * xj[2];
  }
};

namespace {
// Preconditioned conjugate gradient on the three right-hand sides at once: each column runs its
// own recurrence, but the matrix is read once per iteration for all three. The vectors are
// stored interleaved (row i holds the three columns' entries of unknown i) and the matrix row
// by row (CSR). Jacobi (block_pcg): three fused passes per iteration, q = A p with the dots
// p.q, then the x, r updates with |r|^2 and r.z, then p = z + beta p. SSOR
// (block_pcg_eisenstat): a backward and a forward sweep over the two halves of the matrix, then
// the updates; about 3.5 times fewer iterations than Jacobi on the lens systems (30^3: 18 vs
// 63 for the transfer) for about twice the work per iteration.
// A column is frozen once |b - Ax| <= tol |b| (from the start when the guess already is).
struct Csr {
  Eigen::Index n = 0;
  const int* outer = nullptr; // row starts (n + 1), then column indices, values
  const int* inner = nullptr;
  const double* values = nullptr;
  std::vector<int> own_outer, own_inner; // when the rows are not A's own columns
  std::vector<double> own_values;
  std::vector<int>& diagonal; // position of each row's diagonal entry in `inner`
  /// `symmetric`: A equals its transpose, pattern and values (a Dirichlet matrix): its
  /// columns are its rows and are read in place. `diagonal_storage`: where `diagonal` lives.
  Csr(const SpMat& A, bool symmetric, std::vector<int>& diagonal_storage)
      : diagonal(diagonal_storage) {
    n = A.rows();
    if (symmetric && A.isCompressed()) {
      outer = A.outerIndexPtr();
      inner = A.innerIndexPtr();
      values = A.valuePtr();
    } else {
      const Eigen::SparseMatrix<double, Eigen::RowMajor> R = A; // transposes the storage
      own_outer.assign(R.outerIndexPtr(), R.outerIndexPtr() + n + 1);
      own_inner.assign(R.innerIndexPtr(), R.innerIndexPtr() + R.nonZeros());
      own_values.assign(R.valuePtr(), R.valuePtr() + R.nonZeros());
      outer = own_outer.data();
      inner = own_inner.data();
      values = own_values.data();
    }
    diagonal.resize(std::size_t(n));
    for (Eigen::Index i = 0; i < n; ++i) { // rows are sorted; -1: no stored diagonal
      const int* b = inner + outer[std::size_t(i)];
      const int* e = inner + outer[std::size_t(i) + 1];
      const int* d = std::lower_bound(b, e, int(i));
      diagonal[std::size_t(i)] = (d != e && *d == int(i)) ? int(d - inner) : -1;
    }
  }
  Csr(const Csr&) = delete; // the pointers may refer to its own storage
  Csr& operator=(const Csr&) = delete;
  // y = A x on interleaved 3-column vectors; returns the column dots of w and y in d
  void multiply(const double* x, double* y, const double* w, double d[3]) const {
    double d0 = 0, d1 = 0, d2 = 0;
    const int* o = outer;
    const int* idx = inner;
    const double* v = values;
    for (Eigen::Index i = 0; i < n; ++i) {
      Row_sum_3 yr;
      for (int k = o[i]; k < o[i + 1]; ++k)
        yr.add(v[k], x + 3 * std::size_t(idx[k]));
      double* yi = y + 3 * i;
      yi[0] = yr.s[0];
      yi[1] = yr.s[1];
      yi[2] = yr.s[2];
      if (w) {
        const double* wi = w + 3 * i;
        d0 += wi[0] * yr.s[0];
        d1 += wi[1] * yr.s[1];
        d2 += wi[2] * yr.s[2];
      }
    }
    d[0] = d0;
    d[1] = d1;
    d[2] = d2;
  }
};

// The scalar side of three CG recurrences run together (one per column): the stopping
// limits, step sizes, freezing of converged columns and the next direction coefficients.
struct Column_recurrences {
  double bn[3], limit[3], rz[3];
  bool active[3];
  /// From the sums of b^2, r^2 and r.z of the start; a column also stops once its residual
  /// is `reduction` times its first one.
  Column_recurrences(const double bb[3], const double rr[3], const double rz0[3], double tol,
                     double reduction) {
    for (int c = 0; c < 3; ++c) {
      bn[c] = std::sqrt(bb[c]);
      limit[c] = std::max(tol * bn[c], reduction * std::sqrt(rr[c]));
      rz[c] = rz0[c];
      active[c] = std::sqrt(rr[c]) > limit[c];
    }
  }
  bool any() const { return active[0] || active[1] || active[2]; }
  /// alpha = r.z / p.Ap of the active columns; false when some p.Ap <= 0 (A is not positive
  /// definite).
  /// Also starts the new sums: rr and rz_new are zeroed.
  bool step_sizes(const double pq[3], double alpha[3], double rr[3], double rz_new[3]) const {
    bool ok = true;
    for (int c = 0; c < 3; ++c) {
      rr[c] = rz_new[c] = 0;
      alpha[c] = 0;
      if (!active[c]) continue;
      if (!(pq[c] > 0)) ok = false;
      alpha[c] = rz[c] / pq[c];
    }
    return ok;
  }
  /// Freezes the columns with |r| <= tol |b| (rr: their r^2), beta = r.z new / old for the
  /// others; false when some new r.z <= 0 (the preconditioner is not positive definite).
  /// `*update`: some column is still active.
  bool directions(const double rr[3], const double rz_new[3], double beta[3], bool* update) {
    bool ok = true;
    *update = false;
    for (int c = 0; c < 3; ++c) {
      beta[c] = 0;
      if (!active[c]) continue;
      if (std::sqrt(rr[c]) <= limit[c]) {
        active[c] = false;
        continue;
      }
      if (!(rz_new[c] > 0)) ok = false;
      beta[c] = rz_new[c] / rz[c];
      rz[c] = rz_new[c];
      *update = true;
    }
    return ok;
  }
};

// One CG update of the three columns: x += alpha d, r -= alpha Ad, rr = |r|^2 and rz_new the
// sums of z_term(i, c, k) (the preconditioned r.z, which may update its own vectors first).
template <typename Z_term>
inline void block_update(std::size_t n, const double alpha[3], double* x, const double* d,
                         double* r, const double* ad, double rr[3], double rz_new[3],
                         const Z_term& z_term) {
  for (std::size_t i = 0; i < n; ++i)
    for (int c = 0; c < 3; ++c) {
      const std::size_t k = 3 * i + std::size_t(c);
      x[k] += alpha[c] * d[k];
      r[k] -= alpha[c] * ad[k];
      rr[c] += r[k] * r[k];
      rz_new[c] += z_term(i, c, k);
    }
}

// The kernels' start: x = Xc, b = B, and the vectors they use sized like them.
inline void start_workspace(Solver_workspace& ws, const Eigen::MatrixX3d& Xc,
                            const Eigen::MatrixX3d& B, std::initializer_list<Rows_3*> vectors) {
  ws.x = Xc;
  ws.b = B;
  for (Rows_3* v : vectors)
    v->resize(Xc.rows(), 3);
}

// Jacobi: z = r / d, fused into the update pass.
int block_pcg(const Csr& A, const Eigen::VectorXd& inv_diag, const Eigen::MatrixX3d& B,
              Eigen::MatrixX3d& Xc, double tol, double reduction, int max_iterations,
              double* max_residual, Solver_workspace& ws) {
  const std::size_t n = std::size_t(A.n);
  start_workspace(ws, Xc, B, {&ws.r, &ws.p, &ws.t});
  double *x = ws.x.data(), *r = ws.r.data(), *p = ws.p.data(), *q = ws.t.data();
  const double* b = ws.b.data();
  const double* id = inv_diag.data();
  double dummy[3];
  A.multiply(x, q, nullptr, dummy);
  double bb[3] = {0, 0, 0}, rr[3] = {0, 0, 0}, rz0[3] = {0, 0, 0};
  for (std::size_t i = 0; i < n; ++i)
    for (int c = 0; c < 3; ++c) {
      const std::size_t k = 3 * i + std::size_t(c);
      r[k] = b[k] - q[k];
      p[k] = id[i] * r[k];
      bb[c] += b[k] * b[k];
      rr[c] += r[k] * r[k];
      rz0[c] += r[k] * p[k];
    }
  Column_recurrences cg(bb, rr, rz0, tol, reduction);
  int it = 0;
  for (; it < max_iterations && cg.any(); ++it) {
    double pq[3], alpha[3], rz_new[3];
    A.multiply(p, q, p, pq);
    if (!cg.step_sizes(pq, alpha, rr, rz_new)) {
      it = max_iterations; // a breakdown: not converged
      break;
    }
    block_update(n, alpha, x, p, r, q, rr, rz_new,
                 [&](std::size_t i, int, std::size_t k) { return id[i] * r[k] * r[k]; });
    double beta[3];
    bool update;
    if (!cg.directions(rr, rz_new, beta, &update)) {
      it = max_iterations;
      break;
    }
    if (!update) continue;
    for (std::size_t i = 0; i < n; ++i) {
      const double d = id[i];
      for (int c = 0; c < 3; ++c) {
        const std::size_t k = 3 * i + std::size_t(c);
        if (cg.active[c]) p[k] = d * r[k] + beta[c] * p[k];
      }
    }
  }
  // the residuals of the frozen columns are the ones of their last update
  double worst = 0;
  for (int c = 0; c < 3; ++c) {
    double s = 0;
    for (std::size_t i = 0; i < n; ++i)
      s += r[3 * i + std::size_t(c)] * r[3 * i + std::size_t(c)];
    worst = std::max(worst, cg.bn[c] > 0 ? std::sqrt(s) / cg.bn[c] : 0.0);
  }
  *max_residual = worst;
  Xc = ws.x;
  return cg.any() ? -it : it;
}

// SSOR-preconditioned CG with Eisenstat's trick: the same iterates as block_pcg with the SSOR
// preconditioner (in exact arithmetic), for one pass over the matrix per iteration instead of
// two. With E = D/w + L (A = L + D + L^T), CG runs on E^-1 A E^-T with the preconditioner D/w:
// for a direction p, t = E^-T p (backward sweep) and u = E^-1 (p + (D - 2D/w) t) (forward
// sweep) give E^-1 A E^-T p = t + u, and A t = L t + p + (D - D/w) t; the forward sweep also
// sums L t. So x (x += alpha t) and the true residual r = b - A x (r -= alpha A t, the stopping
// test) are updated along with the transformed residual.
// `wd`: w / d_i, `dtl`: d_i / w.
int block_pcg_eisenstat(const Csr& A, const Eigen::VectorXd& diag, const double* wd,
                        const double* dtl, const Eigen::MatrixX3d& B, Eigen::MatrixX3d& Xc,
                        double tol, double reduction, int max_iterations, double* max_residual,
                        Solver_workspace& ws) {
  const std::size_t n = std::size_t(A.n);
  start_workspace(ws, Xc, B, {&ws.r, &ws.rh, &ws.p, &ws.t, &ws.u, &ws.w});
  double* x = ws.x.data();
  double* r = ws.r.data();
  double* rh = ws.rh.data();
  double* p = ws.p.data();
  double* t = ws.t.data();
  double* u = ws.u.data();
  double* w = ws.w.data();
  const double* b = ws.b.data();
  const double* dg = diag.data();
  const int* o = A.outer;
  const int* dp = A.diagonal.data();
  const int* idx = A.inner;
  const double* v = A.values;
  double dummy[3];
  A.multiply(x, w, nullptr, dummy);
  double bb[3] = {0, 0, 0}, rr[3] = {0, 0, 0}, rz0[3] = {0, 0, 0};
  for (std::size_t i = 0; i < n; ++i) {
    for (int c = 0; c < 3; ++c) {
      const std::size_t k = 3 * i + std::size_t(c);
      r[k] = b[k] - w[k];
      bb[c] += b[k] * b[k];
      rr[c] += r[k] * r[k];
    }
    // rh = E^-1 r, p = (D/w) rh
    double s0 = r[3 * i], s1 = r[3 * i + 1], s2 = r[3 * i + 2];
    for (int k = o[i]; k < dp[i]; ++k) {
      const double a = v[k];
      const double* hj = rh + 3 * std::size_t(idx[k]);
      s0 -= a * hj[0];
      s1 -= a * hj[1];
      s2 -= a * hj[2];
    }
    const double dt = dtl[i]; // d / w
    rh[3 * i] = s0 * wd[i];
    rh[3 * i + 1] = s1 * wd[i];
    rh[3 * i + 2] = s2 * wd[i];
    for (int c = 0; c < 3; ++c) {
      const std::size_t k = 3 * i + std::size_t(c);
      p[k] = dt * rh[k];
      rz0[c] += rh[k] * p[k];
    }
  }
  Column_recurrences cg(bb, rr, rz0, tol, reduction);
  int it = 0;
  // The new direction p = (D/w) rh + beta p of the last iteration is formed row by row in the
  // backward sweep of the next one (which reads p at its own row only): one pass less.
  bool pending = false;
  double beta[3] = {0, 0, 0};
  for (; it < max_iterations && cg.any(); ++it) {
    // t = E^-T p
    for (std::size_t i = n; i-- > 0;) {
      double* pi = p + 3 * i;
      if (pending) {
        const double dt = dtl[i];
        for (int c = 0; c < 3; ++c)
          if (cg.active[c]) pi[c] = dt * rh[3 * i + std::size_t(c)] + beta[c] * pi[c];
      }
      Row_sum_3 sr;
      for (int k = o[i + 1] - 1; k > dp[i]; --k) // descending: row i + 1 comes last
        sr.add(v[k], t + 3 * std::size_t(idx[k]));
      double* ti = t + 3 * i;
      ti[0] = (pi[0] - sr.s[0]) * wd[i];
      ti[1] = (pi[1] - sr.s[1]) * wd[i];
      ti[2] = (pi[2] - sr.s[2]) * wd[i];
    }
    // u = E^-1 (p + (D - 2D/w) t), w = A t = L t + p + (D - D/w) t, p.(t + u)
    double pq[3] = {0, 0, 0};
    for (std::size_t i = 0; i < n; ++i) {
      double s0 = 0, s1 = 0, s2 = 0, l0 = 0, l1 = 0, l2 = 0;
      for (int k = o[i]; k < dp[i]; ++k) {
        const double a = v[k];
        const double* uj = u + 3 * std::size_t(idx[k]);
        const double* tj = t + 3 * std::size_t(idx[k]);
        s0 += a * uj[0];
        s1 += a * uj[1];
        s2 += a * uj[2];
        l0 += a * tj[0];
        l1 += a * tj[1];
        l2 += a * tj[2];
      }
      const double d = dg[i], dt = dtl[i];
      const double k2 = d - 2.0 * dt, k1 = d - dt;
      const double* pi = p + 3 * i;
      const double* ti = t + 3 * i;
      double* ui = u + 3 * i;
      double* wi = w + 3 * i;
      ui[0] = (pi[0] + k2 * ti[0] - s0) * wd[i];
      ui[1] = (pi[1] + k2 * ti[1] - s1) * wd[i];
      ui[2] = (pi[2] + k2 * ti[2] - s2) * wd[i];
      wi[0] = l0 + pi[0] + k1 * ti[0];
      wi[1] = l1 + pi[1] + k1 * ti[1];
      wi[2] = l2 + pi[2] + k1 * ti[2];
      pq[0] += pi[0] * (ti[0] + ui[0]);
      pq[1] += pi[1] * (ti[1] + ui[1]);
      pq[2] += pi[2] * (ti[2] + ui[2]);
    }
    double alpha[3], rz_new[3];
    if (!cg.step_sizes(pq, alpha, rr, rz_new)) {
      it = max_iterations;
      break;
    }
    block_update(n, alpha, x, t, r, w, rr, rz_new, [&](std::size_t i, int c, std::size_t k) {
      rh[k] -= alpha[c] * (t[k] + u[k]);
      return dtl[i] * rh[k] * rh[k];
    });
    bool update;
    if (!cg.directions(rr, rz_new, beta, &update)) {
      it = max_iterations;
      break;
    }
    pending = update;
  }
  double worst = 0;
  for (int c = 0; c < 3; ++c)
    worst = std::max(worst, cg.bn[c] > 0 ? std::sqrt(rr[c]) / cg.bn[c] : 0.0);
  *max_residual = worst;
  Xc = ws.x;
  return cg.any() ? -it : it;
}
} // namespace

// The block CG's vectors and diagonals (inv_diag: Jacobi preconditioner; wd = w / d_i and
// dt = d_i / w, d = diag: CONJUGATE_GRADIENT_SSOR) are in the workspace.
struct Sparse_system_solver::Impl {
  const SpMat& A;
  Solver_workspace own;
  Solver_workspace& ws;
  std::unique_ptr<Csr> csr; // A row by row, for the block CG
  Eigen::SimplicialLDLT<SpMat> ldlt;
  Eigen::SparseLU<SpMat> lu;
  Impl(const SpMat& a, Solver_workspace* w) : A(a), ws(w ? *w : own) {}
};

Sparse_system_solver::Sparse_system_solver(const SpMat& A, Linear_solver kind, bool spd, double tol,
                                           const char* what, bool symmetric,
                                           Solver_workspace* workspace)
    : impl_(new Impl(A, workspace)), kind_(kind), tol_(tol), what_(what) {
  if (kind_ == Linear_solver::AUTOMATIC)
    kind_ = spd ? Linear_solver::CONJUGATE_GRADIENT_SSOR : Linear_solver::SIMPLICIAL_LDLT;
  auto fail = [&](const char* how) {
    throw Error(Error_code::SOLVER_FAILED,
                std::string("the ") + what + " system: " + linear_solver_name(kind_) + " " + how);
  };
  switch (kind_) {
  case Linear_solver::CONJUGATE_GRADIENT:
  case Linear_solver::CONJUGATE_GRADIENT_SSOR: {
    Solver_workspace& ws = impl_->ws;
    ws.inv_diag = A.diagonal();
    for (Eigen::Index i = 0; i < A.rows(); ++i) {
      if (!(ws.inv_diag[i] > 0))
        fail("needs a positive diagonal (the matrix is not positive definite)");
      ws.inv_diag[i] = 1.0 / ws.inv_diag[i];
    }
    impl_->csr.reset(new Csr(A, symmetric, ws.diagonal));
    if (kind_ == Linear_solver::CONJUGATE_GRADIENT_SSOR) {
      ws.diag = A.diagonal();
      ws.wd.resize(std::size_t(A.rows()));
      ws.dt.resize(std::size_t(A.rows()));
      for (Eigen::Index i = 0; i < A.rows(); ++i) {
        ws.wd[std::size_t(i)] = ssor_relaxation / ws.diag[i];
        ws.dt[std::size_t(i)] = ws.diag[i] / ssor_relaxation;
      }
    }
    break;
  }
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
  if (kind_ == Linear_solver::CONJUGATE_GRADIENT ||
      kind_ == Linear_solver::CONJUGATE_GRADIENT_SSOR) {
    const int max_it = int(std::max<Eigen::Index>(1000, 4 * impl_->A.rows()));
    double residual = 0;
    Solver_workspace& ws = impl_->ws;
    Eigen::MatrixX3d& Xn = ws.xn;
    Xn = X;
    const int it =
        kind_ == Linear_solver::CONJUGATE_GRADIENT_SSOR
            ? block_pcg_eisenstat(*impl_->csr, ws.diag, ws.wd.data(), ws.dt.data(), B, Xn,
                                  ssor_residual_factor * tol_, reduction_, max_it, &residual, ws)
            : block_pcg(*impl_->csr, ws.inv_diag, B, Xn, tol_, reduction_, max_it, &residual, ws);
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
    case Linear_solver::CONJUGATE_GRADIENT_SSOR:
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
    if (!(r < 1e-6))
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
