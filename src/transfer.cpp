// Copyright (c) 2026 CGAL_Lens4D developers.
// SPDX-License-Identifier: LGPL-3.0-or-later

#include "internal/dirichlet.h"
#include "internal/sparse_solver.h"
#include "internal/workspace.h"
#include <CGAL_Lens4D/texture_transfer.h>

#include <memory>

namespace CGAL {
namespace Lens4D {
namespace internal {

// Warm starts: the conjugate gradients also stop once the residual is this factor times the
// one of the guess (the shifted previous texture). Measured at 30^3 (bench_interactive, 6
// moves): max |phi_warm - phi_cold| 1.1e-7 -> 8.9e-6 for a box of 1 (the warm positions are
// 2.1e-4 from the cold ones), transfer CG iterations 17 -> 12 per move; with 1e-2, 8 and 9e-5.
// Since the guesses follow strength changes (magnify.cpp, warm_guess: 1e-3 then gave 4.2e-6),
// 3e-3: the same 8.9e-6 as 1e-3 before, 12.2 -> 9.4 transfer CG iterations per move.
// Cold runs (no guess) solve to the tolerance only.
const double warm_residual_reduction = 3e-3;

namespace {

// Texture constraints (issue 13): the fixed flags of the outer boundary plus the constrained
// vertices, and the Dirichlet values (the rest texture, the prescribed phi where constrained).
std::vector<char> constrained_flags(const Tetrahedral_mesh_3& mesh, const Dirichlet_laplacian* lap,
                                    const Texture_constraints& c, std::vector<Point_3>& values) {
  const std::size_t n = mesh.points.size();
  if (c.values.size() != c.vertices.size())
    throw Error(Error_code::INVALID_PARAMETER,
                "texture transfer: one prescribed value per constrained vertex needed");
  std::vector<char> fixed = lap ? lap->fixed() : boundary_flags_or_compute(mesh);
  values = mesh.texture;
  for (std::size_t i = 0; i < c.vertices.size(); ++i) {
    const Index v = c.vertices[i];
    if (v >= n || !c.values[i].allFinite())
      throw Error(Error_code::INVALID_PARAMETER,
                  "texture transfer: a constrained vertex is not a vertex of the mesh or its "
                  "prescribed value is not finite");
    if (fixed[v]) continue; // the outer boundary keeps the rest texture; the first value wins
    fixed[v] = 1;
    values[v] = c.values[i];
  }
  return fixed;
}

std::vector<Point_3> transfer(const Tetrahedral_mesh_3& mesh, const std::vector<Point_4>& p4,
                              const Options& o, Solve_statistics* stats,
                              const Lifted_geometry* geometry, Dirichlet_laplacian* laplacian,
                              const std::vector<Point_3>* initial, Workspace* workspace,
                              const Texture_constraints* constraints) {
  const std::size_t n = mesh.points.size();
  if (p4.size() != n || mesh.texture.size() != n)
    throw Error(Error_code::INVALID_MESH,
                "texture transfer: one 4D point and one texture value per vertex needed");
  std::unique_ptr<Dirichlet_laplacian> own_lap;
  std::vector<Point_3> constrained_values; // the Dirichlet values with constraints
  const std::vector<Point_3>* values = &mesh.texture;
  if (constraints && !constraints->empty()) { // a system of its own, the shared one unchanged
    std::vector<char> fixed = constrained_flags(mesh, laplacian, *constraints, constrained_values);
    own_lap.reset(new Dirichlet_laplacian(n, mesh.cells, std::move(fixed)));
    laplacian = own_lap.get();
    values = &constrained_values;
  } else if (!laplacian) {
    own_lap.reset(new Dirichlet_laplacian(n, mesh.cells, boundary_flags_or_compute(mesh)));
    laplacian = own_lap.get();
  }
  std::vector<Cell_weights> weights;
  if (o.laplacian_weights == Laplacian_weights::FEM && geometry) {
    if (!laplacian->holds(geometry->fem_weights)) laplacian->set_weights(geometry->fem_weights);
  } else {
    weights.resize(mesh.cells.size());
    for (std::size_t ci = 0; ci < mesh.cells.size(); ++ci) {
      const Cell& c = mesh.cells[ci];
      weights[ci] =
          cell_cotangent_weights_4({p4[c[0]], p4[c[1]], p4[c[2]], p4[c[3]]}, o.laplacian_weights);
    }
    laplacian->set_weights(weights);
  }
  std::unique_ptr<Workspace> own_ws;
  if (!workspace) {
    own_ws.reset(new Workspace);
    workspace = own_ws.get();
  }
  Eigen::MatrixX3d& B = workspace->transfer_rhs;
  laplacian->fixed_rhs(*values, B);
  Sparse_system_solver solver(laplacian->matrix(), o.linear_solver,
                              o.laplacian_weights == Laplacian_weights::FEM, o.solver_tolerance,
                              "harmonic texture transfer", /*symmetric=*/true, &workspace->solver);
  Eigen::MatrixX3d& X = workspace->transfer_x;
  X.resize(Eigen::Index(n), 3);
  // Initial guess: the rest texture, or (warm start) a previous solution on the free vertices.
  const std::vector<char>& fixed = laplacian->fixed();
  const bool warm = initial && initial->size() == n;
  for (std::size_t i = 0; i < n; ++i)
    X.row(Eigen::Index(i)) = (warm && !fixed[i] ? (*initial)[i] : (*values)[i]).transpose();
  if (warm) solver.set_relative_reduction(warm_residual_reduction);
  solver.solve(B, X, stats);
  // Slice-preserving mode (issue 13): the preserved coordinate of phi is not the harmonic one
  // (on the lifted mesh z is not harmonic) but its rest value, exactly, so that each output
  // slice shows the same input slice; the columns are independent, the others are unchanged.
  if (o.preserved_axis != Preserved_axis::NONE) {
    const int a = int(o.preserved_axis);
    for (std::size_t i = 0; i < n; ++i)
      X(Eigen::Index(i), a) = mesh.texture[i][a];
  }
  if (!weights.empty()) laplacian->forget_weights(); // they are about to go
  std::vector<Point_3> phi(n);
  for (std::size_t i = 0; i < n; ++i)
    phi[i] = X.row(Eigen::Index(i)).transpose();
  return phi;
}

} // namespace

std::vector<Point_3>
harmonic_texture_transfer(const Tetrahedral_mesh_3& mesh, const std::vector<Point_4>& p4,
                          const Options& o, Solve_statistics* stats,
                          const Lifted_geometry* geometry, Dirichlet_laplacian* laplacian,
                          const std::vector<Point_3>* initial, Workspace* workspace) {
  return transfer(mesh, p4, o, stats, geometry, laplacian, initial, workspace, nullptr);
}

std::vector<Point_3>
harmonic_texture_transfer(const Tetrahedral_mesh_3& mesh, const std::vector<Point_4>& p4,
                          const Options& o, Solve_statistics* stats,
                          const Lifted_geometry* geometry, Dirichlet_laplacian* laplacian,
                          const std::vector<Point_3>* initial, Workspace* workspace,
                          const Texture_constraints& constraints) {
  return transfer(mesh, p4, o, stats, geometry, laplacian, initial, workspace, &constraints);
}

std::vector<Point_3> harmonic_texture_transfer(const Tetrahedral_mesh_3& mesh,
                                               const std::vector<Point_4>& p4, const Options& o,
                                               Solve_statistics* stats,
                                               const Lifted_geometry* geometry,
                                               Dirichlet_laplacian* laplacian,
                                               const std::vector<Point_3>* initial) {
  return harmonic_texture_transfer(mesh, p4, o, stats, geometry, laplacian, initial, nullptr);
}

} // namespace internal
} // namespace Lens4D
} // namespace CGAL
