// Copyright (c) 2026 CGAL_Lens4D developers.
// SPDX-License-Identifier: LGPL-3.0-or-later
//
// Flattening of a 4D tetrahedral mesh back to R^3 (paper Sec. 5, Algorithm 1).
//
// Every 4D cell gets an isometric 3D copy t^F. Starting from the projection (x, y, z), each
// iteration computes per cell the rotation R (det +1) closest to the cell's Jacobian, then
// solves the global sparse system minimising
//     E = sum_cells sum_edges w ||(v_m - v_n) - R (v_m^F - v_n^F)||^2
// with the outer-boundary vertices fixed at their input positions. The system matrix does not
// change between iterations and is set up (and, for direct solvers, factorized) once.
// Iterations stop when the largest vertex move divided by the bounding-box diagonal is below
// the convergence threshold, or after `number_of_iterations`.

#ifndef CGAL_LENS4D_FLATTEN_4D_MESH_H
#define CGAL_LENS4D_FLATTEN_4D_MESH_H

#include <CGAL_Lens4D/texture_transfer.h>

/// \file
/// \ingroup PkgLens4DFlattening
/// \brief Flattening of a 4D tetrahedral mesh back to R^3 (paper Sec. 5, Algorithm 1).

namespace CGAL {
namespace Lens4D {
/// \addtogroup PkgLens4DFlattening
/// @{

/// What `flatten_4d_mesh()` returns: the flattened positions and the iteration history.
struct Flattening_result {
  std::vector<Point_3> points; ///< flattened positions, one per vertex
  int iterations = 0;          ///< global solves done
  bool converged = false;      ///< the move criterion was met before the iteration limit
  /// energies[k] = E(X_k, R(X_k)) for k = 0 .. iterations (X_0: the projection). For the
  /// COTANGENT and SCALED_COTANGENT weights this sequence never increases.
  std::vector<double> energies;
  std::vector<double> moves; ///< largest move / bbox diagonal, per iteration
  Solve_statistics solve;    ///< statistics of the last solve
  int solver_iterations = 0; ///< CG iterations summed over every global solve (0 for direct)
};

namespace internal {
Flattening_result flatten_4d_mesh(const Tetrahedral_mesh_3& mesh,
                                  const std::vector<Point_4>& points4, const Options& o,
                                  const Lifted_geometry* geometry = nullptr,
                                  Dirichlet_laplacian* laplacian = nullptr,
                                  const std::vector<Point_3>* initial = nullptr);
}

/// Flattens `points4` (with the cells of `mesh`) to R^3; boundary vertices stay at `mesh.points`.
///
/// \param mesh the mesh (cells, `points`: the fixed boundary positions, optional `is_boundary`)
/// \param points4 one lifted position per vertex (`lift_to_4d()`)
/// \param np the named parameters below
/// \return the flattened positions (in the unit of `mesh.points`) and the iteration history
///
/// \cgalNamedParamsBegin
///   \np_flattening_weights
///   \np_convergence_threshold
///   \np_number_of_iterations
///   \np_linear_solver
///   \np_solver_tolerance
///   \np_preserved_axis
/// \cgalNamedParamsEnd
/// \cgalThrows{NO_FIXED_VERTEX} when no vertex is on the boundary
/// \cgalThrows{SOLVER_FAILED} when a global solve fails
/// \cgalThrows{DEGENERATE_CELL} for a flat 4D cell
/// \cgalThrows{INVALID_PARAMETER} for a threshold <= 0 or an iteration limit < 1
template <typename NP = parameters::Default_named_parameters>
Flattening_result flatten_4d_mesh(const Tetrahedral_mesh_3& mesh,
                                  const std::vector<Point_4>& points4,
                                  const NP& np = parameters::default_values()) {
  return internal::flatten_4d_mesh(mesh, points4, internal::read_options(np));
}

/// @}
} // namespace Lens4D
} // namespace CGAL

#endif
