// Copyright (c) 2026 CGAL_Lens4D developers.
// SPDX-License-Identifier: LGPL-3.0-or-later
//
// Harmonic texture transfer on the lifted mesh (paper Sec. 4, "Texture transfer").

#ifndef CGAL_LENS4D_TEXTURE_TRANSFER_H
#define CGAL_LENS4D_TEXTURE_TRANSFER_H

#include <CGAL_Lens4D/internal/options.h>
#include <CGAL_Lens4D/cotangent_weights_4.h>

/// \file
/// \ingroup PkgLens4DTransfer
/// \brief Harmonic texture transfer on the lifted mesh (paper Sec. 4, "Texture transfer").

namespace CGAL {
namespace Lens4D {
/// \addtogroup PkgLens4DTransfer
/// @{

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
/// \param mesh the mesh (cells, `texture`, optional `is_boundary`)
/// \param points4 one lifted position per vertex (`lift_to_4d()`)
/// \param np the named parameters below
/// \return the texture parameters phi, one per vertex, in the unit of `mesh.texture`
///
/// With `AUTOMATIC`, FEM weights are solved by warm-started SSOR-preconditioned CG (stopping
/// at 0.1 `solver_tolerance`), the paper's weights, whose system may be indefinite, by
/// SimplicialLDLT.
///
/// \cgalNamedParamsBegin
///   \np_laplacian_weights
///   \np_linear_solver
///   \np_solver_tolerance
///   \np_solve_statistics
///   \np_preserved_axis
/// \cgalNamedParamsEnd
/// \cgalThrows{NO_FIXED_VERTEX} when no vertex is on the boundary
/// \cgalThrows{SOLVER_FAILED} when the solver does not converge
/// \cgalThrows{DEGENERATE_CELL} for a flat 4D cell
template <typename NP = parameters::Default_named_parameters>
std::vector<Point_3> harmonic_texture_transfer(const Tetrahedral_mesh_3& mesh,
                                               const std::vector<Point_4>& points4,
                                               const NP& np = parameters::default_values()) {
  Solve_statistics* stats = parameters::choose_parameter(
      parameters::get_parameter(np, internal_np::solve_statistics), (Solve_statistics*)nullptr);
  return internal::harmonic_texture_transfer(mesh, points4, internal::read_options(np), stats);
}

/// @}
} // namespace Lens4D
} // namespace CGAL

#endif
