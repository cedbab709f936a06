// Copyright (c) 2026 CGAL_Lens4D developers.
// SPDX-License-Identifier: LGPL-3.0-or-later
//
// Internal: the symmetric edge-weighted system sum_cells sum_edges w_ce (x_i - x_j)^2 with
// Dirichlet (fixed) vertices, on a sparsity pattern built once per mesh and refilled for any
// weights. Fixed rows become identity rows and fixed columns move to the right-hand side,
// so the matrix stays symmetric (and positive definite when the cell energies are).

#ifndef CGAL_LENS4D_INTERNAL_DIRICHLET_H
#define CGAL_LENS4D_INTERNAL_DIRICHLET_H

#include <CGAL_Lens4D/Tetrahedral_mesh_3.h>

#include <Eigen/Sparse>

#include <array>

namespace CGAL {
namespace Lens4D {
namespace internal {

typedef std::array<double, 6>
    Cell_weights; ///< one weight per local edge (cotangent_weights_4.h order)

class Dirichlet_laplacian {
public:
  /// Builds the pattern of the vertex graph of `cells` (O(cells)).
  Dirichlet_laplacian(std::size_t n, const std::vector<Cell>& cells, std::vector<char> fixed);
  /// Fills the matrix: A_ij = -sum w (i != j, both free), A_ii = sum w (free), A_ii = 1 (fixed).
  void set_weights(const std::vector<Cell_weights>& w);
  /// True when the matrix was last filled with `w` (the same vector, not changed since:
  /// callers that change it call `forget_weights`).
  bool holds(const std::vector<Cell_weights>& w) const { return w_ == &w; }
  void forget_weights() { w_ = nullptr; }
  const Eigen::SparseMatrix<double>& matrix() const { return A_; }
  const std::vector<char>& fixed() const { return fixed_; }
  /// Right-hand side of the fixed part for the last weights: values on fixed rows,
  /// sum w x_fixed on free rows next to fixed vertices, 0 elsewhere.
  Eigen::MatrixX3d fixed_rhs(const std::vector<Point_3>& values) const;
  /// The same into `r` (resized; no allocation when it has the size already).
  void fixed_rhs(const std::vector<Point_3>& values, Eigen::MatrixX3d& r) const;

private:
  const std::vector<Cell>& cells_;
  std::vector<char> fixed_;
  Eigen::SparseMatrix<double> A_;
  std::vector<std::array<int, 16>>
      slot_; // per cell: value index of (i,j),(j,i) per edge, then 4 diagonals
  const std::vector<Cell_weights>* w_ = nullptr;
  std::vector<std::size_t> mixed_cells_; // cells with a fixed and a free vertex (fixed_rhs)
};

/// The mesh's boundary flags (computed when absent); throws NO_FIXED_VERTEX when none is set.
std::vector<char> boundary_flags_or_compute(const Tetrahedral_mesh_3& mesh);

/// Per cell and vertex a, G_a = sum over the cell's edges (a, b) of w_e f_e minus the same
/// over its edges (b, a), f_e the edge of the isometric copy t^F and w_e its weight: with
/// d_e = x_a - x_b, sum_e w_e d_e f_e^T = sum_a x_a G_a^T, and the cell's part of the
/// flattening's right-hand side at a is R G_a (the local step and the right-hand side read 4
/// vectors per cell instead of 6 edges).
typedef std::array<Eigen::Vector3d, 4> Cell_vectors;

/// G of `copy` for the weights `w` (unit weights when null), and sum_e w_e |f_e|^2.
void copy_cell_vectors(const std::array<Point_3, 4>& copy, const Cell_weights* w, Cell_vectors& g,
                       double& f_energy);

/// Per-cell geometry of the lifted mesh that the transfer and the flattening share. The
/// isometric copies are not kept (isometric_copy_3 recomputes them, bit for bit): only what
/// the stages read.
struct Lifted_geometry {
  std::vector<Cell_weights> fem_weights; ///< FEM cotangent weights (from the copies)
  std::vector<Cell_vectors> fem_g;       ///< G of the copies for the FEM weights
  std::vector<double> fem_f_energy;      ///< sum_e w_e |f_e|^2 for the FEM weights
  std::size_t size() const { return fem_weights.size(); }
};

/// Throws DEGENERATE_CELL for a flat 4D cell.
Lifted_geometry compute_lifted_geometry(const std::vector<Cell>& cells,
                                        const std::vector<Point_4>& p4);
/// Recomputes the copy and weights of cell `ci` (`c`) of `g` (sized) from `p4`.
void update_lifted_cell(const Cell& c, const std::vector<Point_4>& p4, Lifted_geometry& g,
                        std::size_t ci);

} // namespace internal
} // namespace Lens4D
} // namespace CGAL

#endif
