// Copyright (c) 2026 CGAL_Lens4D developers.
// SPDX-License-Identifier: LGPL-3.0-or-later
//
// Internal: one sparse symmetric system A X = B with three right-hand sides, set up once and
// solved many times (the flattening matrix does not change between iterations).

#ifndef CGAL_LENS4D_INTERNAL_SPARSE_SOLVER_H
#define CGAL_LENS4D_INTERNAL_SPARSE_SOLVER_H

#include <CGAL_Lens4D/texture_transfer.h>
#include "workspace.h"

#include <Eigen/Sparse>

#include <memory>

namespace CGAL {
namespace Lens4D {
namespace internal {

class Sparse_system_solver {
public:
  /// `positive_definite`: what AUTOMATIC may assume of A; `symmetric`: A equals its
  /// transpose (pattern and values), so the conjugate gradients read it in place (A must
  /// then outlive the solver and not change). `workspace`: the conjugate gradients' buffers
  /// (own ones when null; it must outlive the solver). Throws SOLVER_FAILED when a
  /// factorization fails.
  Sparse_system_solver(const Eigen::SparseMatrix<double>& A, Linear_solver kind,
                       bool positive_definite, double tolerance, const char* what,
                       bool symmetric = false, Solver_workspace* workspace = nullptr);
  ~Sparse_system_solver();
  /// Solves A X = B; X holds the initial guess on entry. When the guess already meets the
  /// tolerance it is returned unchanged (so exact inputs stay exact). Throws SOLVER_FAILED.
  void solve(const Eigen::MatrixX3d& B, Eigen::MatrixX3d& X, Solve_statistics* stats);
  Linear_solver kind() const { return kind_; }
  /// The conjugate gradients also stop once the residual is `r` times the initial guess's
  /// (0, the default: only the tolerance); for the inexact inner solves of an outer iteration.
  void set_relative_reduction(double r) { reduction_ = r; }

private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
  Linear_solver kind_;
  double tol_;
  double reduction_ = 0;
  const char* what_;
};

} // namespace internal
} // namespace Lens4D
} // namespace CGAL

#endif
