// Copyright (c) 2026 CGAL_Lens4D developers.
// SPDX-License-Identifier: LGPL-3.0-or-later
//
// Harmonic texture transfer on the lifted mesh (paper Sec. 4, "Texture transfer").

#ifndef CGAL_LENS4D_TEXTURE_TRANSFER_H
#define CGAL_LENS4D_TEXTURE_TRANSFER_H

#include <CGAL_Lens4D/internal/options.h>
#include <CGAL_Lens4D/cotangent_weights_4.h>

namespace CGAL {
namespace Lens4D {

/// What a sparse solve did.
struct Solve_statistics {
  Linear_solver solver = Linear_solver::AUTOMATIC; ///< the solver that ran
  int iterations = 0;    ///< CG iterations, summed over the 3 right-hand sides (0 for direct)
  double residual = 0.0; ///< largest relative residual |b - Ax| / |b| over the right-hand sides
};

namespace internal {
struct Lifted_geometry;
class Dirichlet_laplacian;
/// `geometry` and `laplacian`, when given, are the ones of this mesh and lift (shared with the
/// flattening by `magnify()`); otherwise they are computed here.
std::vector<Point_3> harmonic_texture_transfer(const Tetrahedral_mesh_3& mesh,
                                               const std::vector<Point_4>& points4,
                                               const Options& o, Solve_statistics* stats,
                                               const Lifted_geometry* geometry = nullptr,
                                               Dirichlet_laplacian* laplacian = nullptr,
                                               const std::vector<Point_3>* initial = nullptr);
} // namespace internal

/// Solves Delta phi = 0 on the 4D mesh (`points4`, the cells of `mesh`) with phi fixed to
/// `mesh.texture` on the outer-boundary vertices (`mesh.is_boundary`, computed when absent),
/// starting from phi = mesh.texture. Returns the new texture parameters, one per vertex.
///
/// Named parameters:
/// - `laplacian_weights(Laplacian_weights)`: default `FEM`.
/// - `linear_solver(Linear_solver)`: default `AUTOMATIC` (warm-started SSOR-preconditioned CG
///   for FEM weights, SimplicialLDLT for the paper's weights, whose system may be indefinite).
/// - `solver_tolerance(double)`: relative residual of CG (0.1 of it for SSOR), default 1e-8.
/// - `solve_statistics(Solve_statistics*)`: receives the solver's iterations and residual.
///
/// Throws `Error`: NO_FIXED_VERTEX when no vertex is on the boundary, SOLVER_FAILED when the
/// solver does not converge, DEGENERATE_CELL for a flat 4D cell.
template <typename NP = parameters::Default_named_parameters>
std::vector<Point_3> harmonic_texture_transfer(const Tetrahedral_mesh_3& mesh,
                                               const std::vector<Point_4>& points4,
                                               const NP& np = parameters::default_values()) {
  Solve_statistics* stats = parameters::choose_parameter(
      parameters::get_parameter(np, internal_np::solve_statistics), (Solve_statistics*)nullptr);
  return internal::harmonic_texture_transfer(mesh, points4, internal::read_options(np), stats);
}

} // namespace Lens4D
} // namespace CGAL

#endif
