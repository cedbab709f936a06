// Copyright (c) 2026 CGAL_Lens4D developers.
// SPDX-License-Identifier: LGPL-3.0-or-later
//
// Internal: a symmetric system with Dirichlet (fixed) vertices. Fixed rows become identity
// rows and fixed columns move to the right-hand side, so the matrix stays symmetric.

#ifndef CGAL_LENS4D_INTERNAL_DIRICHLET_H
#define CGAL_LENS4D_INTERNAL_DIRICHLET_H

#include <CGAL_Lens4D/Tetrahedral_mesh_3.h>

#include <Eigen/Sparse>

namespace CGAL {
namespace Lens4D {
namespace internal {

struct Dirichlet_system {
  Eigen::SparseMatrix<double> A;
  Eigen::MatrixX3d fixed_rhs; ///< -A_free,fixed x_fixed on free rows, x_fixed on fixed rows
};

/// `entries`: triplets of the full n x n matrix (duplicates summed).
Dirichlet_system make_dirichlet_system(std::size_t n, const std::vector<Eigen::Triplet<double>>& entries,
                                       const std::vector<char>& fixed, const std::vector<Point_3>& fixed_values);

/// The mesh's boundary flags (computed when absent); throws NO_FIXED_VERTEX when none is set.
std::vector<char> boundary_flags_or_compute(const Tetrahedral_mesh_3& mesh);

} // namespace internal
} // namespace Lens4D
} // namespace CGAL

#endif
