// Copyright (c) 2026 CGAL_Lens4D developers.
// SPDX-License-Identifier: LGPL-3.0-or-later
//
// Cotangent weights of a tetrahedral mesh embedded in R^4 (paper Sec. 4, Eq. 2-4).
//
// Local edge e of a cell (v0, v1, v2, v3) is, for e = 0..5: (0,1) (0,2) (0,3) (1,2) (1,3) (2,3);
// its opposite edge is (2,3) (1,3) (1,2) (0,3) (0,2) (0,1).
//
// For edge ij with opposite edge kl, put e = p_l - p_k, a = p_i - p_k, b = p_j - p_k. Lagrange's
// identity gives (e^a).(e^b) = (e.e)(a.b) - (e.a)(e.b) and |e^a^b| = sqrt(Gram det) = 6V in any
// dimension, so with theta the interior dihedral angle at kl:
//   FEM weight      w_ij = (1/6) |kl| cot(theta) = (e^a).(e^b) / (6 |e^a^b|)
//   paper's weight  k_ij =        cot(theta)     = (e^a).(e^b) / (|e| |e^a^b|)
// The FEM weights are those of the P1 stiffness matrix K (K_ij = -w_ij, rows sum to zero); they
// reproduce linear functions exactly on flat meshes. The paper's string energy does not.

#ifndef CGAL_LENS4D_COTANGENT_WEIGHTS_4_H
#define CGAL_LENS4D_COTANGENT_WEIGHTS_4_H

#include <CGAL_Lens4D/Tetrahedral_mesh_3.h>
#include <CGAL_Lens4D/options_enums.h>

#include <Eigen/Sparse>

/// \file
/// \ingroup PkgLens4DWeights
/// \brief Cotangent weights of a tetrahedral mesh embedded in R^4 (paper Sec. 4, Eq. 2-4).

namespace CGAL {
namespace Lens4D {
/// \addtogroup PkgLens4DWeights
/// @{

/// Local vertex pairs of the six edges of a cell, in the order documented above.
constexpr int cell_edge_vertices[6][2] = {{0, 1}, {0, 2}, {0, 3}, {1, 2}, {1, 3}, {2, 3}};

/// The six weights of one cell in R^4 (FEM or the paper's), by Lagrange's identity.
/// Throws `Error` (DEGENERATE_CELL) when the cell has zero 3-volume.
std::array<double, 6> cell_cotangent_weights_4(const std::array<Point_4, 4>& p,
                                               Laplacian_weights kind);

/// 3-volume of a tetrahedron in R^4: sqrt(Gram det of its edges) / 6.
double cell_volume_4(const std::array<Point_4, 4>& p);

/// An isometric copy of a tetrahedron of R^4 in R^3, positively oriented: q0 = 0, q1 on the
/// x axis, q2 in the xy plane, by Gram-Schmidt on the edges from p0.
/// Throws `Error` (DEGENERATE_CELL) for a flat cell.
std::array<Point_3, 4> isometric_copy_3(const std::array<Point_4, 4>& p);

/// The same six FEM weights computed on the isometric 3D copy from the gradients of the
/// barycentric coordinates (K = V G G^T): a second computation, used to cross-check.
std::array<double, 6> fem_weights_from_copy(const std::array<Point_3, 4>& q);

/// The global stiffness (Laplacian) matrix n x n: K_ij = -sum of the cells' w_ij, K_ii = -sum_j
/// K_ij. Positive semi-definite for FEM weights. Symmetric in every case.
Eigen::SparseMatrix<double> cotangent_laplacian_4(const std::vector<Point_4>& points,
                                                  const std::vector<Cell>& cells,
                                                  Laplacian_weights kind);

/// Points of R^3 embedded in R^4 with h = 0.
std::vector<Point_4> embed_flat_4d(const std::vector<Point_3>& points);

/// @}
} // namespace Lens4D
} // namespace CGAL

#endif
