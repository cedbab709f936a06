// Copyright (c) 2026 CGAL_Lens4D developers.
// SPDX-License-Identifier: LGPL-3.0-or-later
//
// Harmonic texture transfer on the lifted mesh (paper Sec. 4, "Texture transfer").

#ifndef CGAL_LENS4D_TEXTURE_TRANSFER_H
#define CGAL_LENS4D_TEXTURE_TRANSFER_H

#include <CGAL_Lens4D/Lens_3.h>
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

/// A lens (or anything) that also prescribes the texture phi on some vertices of the harmonic
/// transfer (issue 13, `Object_similarity_lens_3`): `magnify()` asks every lens of its set that
/// derives from this class, after the flattening (which does not depend on phi), for extra
/// Dirichlet vertices and their values; the transfer then fixes them as it fixes the outer
/// boundary. Without such a lens the transfer is unchanged (bit for bit). Such a lens sets its
/// own zoom: a `magnification` target does not search its strength (`magnify()`).
class Texture_constraint_3 {
public:
  virtual ~Texture_constraint_3() = default;
  /// Appends to `vertices` and `values` the vertices of `mesh` whose phi is prescribed and phi
  /// there, for the flattened positions `flattened` (one per vertex). Outer-boundary vertices
  /// are skipped by the transfer (their phi is the rest texture).
  virtual void texture_constraints(const Tetrahedral_mesh_3& mesh,
                                   const std::vector<Point_3>& flattened,
                                   std::vector<Index>& vertices,
                                   std::vector<Point_3>& values) const = 0;
};

/// True when the `magnification(m)` search of `magnify()` sets the strength of `lens`: every
/// lens but those that fix phi themselves (`Texture_constraint_3`, e.g.
/// `Object_similarity_lens_3`), whose zoom is their own.
inline bool is_zoom_searched(const Lens_3& lens) {
  return dynamic_cast<const Texture_constraint_3*>(&lens) == nullptr;
}

namespace internal {
struct Lifted_geometry;
class Dirichlet_laplacian;
/// Extra Dirichlet vertices of the harmonic transfer: phi(vertices[i]) = values[i] (the first
/// value wins for a vertex given twice; outer-boundary vertices keep the rest texture).
struct Texture_constraints {
  std::vector<Index> vertices;
  std::vector<Point_3> values;
  bool empty() const { return vertices.empty(); }
};
struct Workspace;
/// The transfer with extra Dirichlet vertices (an empty set: the transfer without them, bit for
/// bit). `laplacian`, when given, is the shared one of the mesh: its pattern is not changed (a
/// system with the extra fixed vertices is built for this solve).
std::vector<Point_3>
harmonic_texture_transfer(const Tetrahedral_mesh_3& mesh, const std::vector<Point_4>& points4,
                          const Options& o, Solve_statistics* stats,
                          const Lifted_geometry* geometry, Dirichlet_laplacian* laplacian,
                          const std::vector<Point_3>* initial, Workspace* workspace,
                          const Texture_constraints& constraints);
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
