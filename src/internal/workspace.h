// Copyright (c) 2026 CGAL_Lens4D developers.
// SPDX-License-Identifier: LGPL-3.0-or-later
//
// Internal: the buffers of one run of the pipeline, kept by a precomputation between runs.
// Fresh memory costs a page fault per 4 KB page when first written (about 12 microseconds
// each in the virtual machines measured): before these were kept, a warm move at 30^3 wrote
// 8 700 fresh pages, 40% of its time (bench_interactive). Resizing a buffer to the size it
// already has allocates nothing.

#ifndef CGAL_LENS4D_SRC_INTERNAL_WORKSPACE_H
#define CGAL_LENS4D_SRC_INTERNAL_WORKSPACE_H

#include <CGAL_Lens4D/flatten_4d_mesh.h>

#include <Eigen/Core>

#include <vector>

namespace CGAL {
namespace Lens4D {
namespace internal {

typedef Eigen::Matrix<double, Eigen::Dynamic, 3, Eigen::RowMajor> Rows_3;

/// The block conjugate gradients' vectors (interleaved: row i holds the three columns'
/// entries of unknown i) and the preconditioner's diagonals.
struct Solver_workspace {
  Rows_3 x, r, rh, p, t, u, w, b;
  Eigen::MatrixX3d xn;
  Eigen::VectorXd inv_diag, diag;
  std::vector<double> wd, dt;
  std::vector<int> diagonal;
};

/// The flattening's iterates and right-hand sides.
struct Flatten_workspace {
  Eigen::MatrixX3d X, Xn, B, fixed_rhs;
  Rows_3 Xr, Br, Br_fixed;
};

struct Workspace {
  Solver_workspace solver; // shared by the transfer and the flattening (one solve at a time)
  Flatten_workspace flatten;
  Eigen::MatrixX3d transfer_rhs, transfer_x;
  std::vector<Point_4> p4;
  std::vector<Point_3> guess_points, guess_texture;
  std::size_t bytes() const {
    std::size_t b = 0;
    for (const Rows_3* m : {&solver.x, &solver.r, &solver.rh, &solver.p, &solver.t, &solver.u,
                            &solver.w, &solver.b, &flatten.Xr, &flatten.Br, &flatten.Br_fixed})
      b += std::size_t(m->size()) * sizeof(double);
    for (const Eigen::MatrixX3d* m : {&solver.xn, &flatten.X, &flatten.Xn, &flatten.B,
                                      &flatten.fixed_rhs, &transfer_rhs, &transfer_x})
      b += std::size_t(m->size()) * sizeof(double);
    b += std::size_t(solver.inv_diag.size() + solver.diag.size()) * sizeof(double) +
         (solver.wd.size() + solver.dt.size()) * sizeof(double) +
         solver.diagonal.size() * sizeof(int);
    return b + p4.size() * sizeof(Point_4) +
           (guess_points.size() + guess_texture.size()) * sizeof(Point_3);
  }
};

/// The stages with the buffers of `workspace` (the declarations without it use own ones).
std::vector<Point_3>
harmonic_texture_transfer(const Tetrahedral_mesh_3& mesh, const std::vector<Point_4>& points4,
                          const Options& o, Solve_statistics* stats,
                          const Lifted_geometry* geometry, Dirichlet_laplacian* laplacian,
                          const std::vector<Point_3>* initial, Workspace* workspace);
Flattening_result flatten_4d_mesh(const Tetrahedral_mesh_3& mesh,
                                  const std::vector<Point_4>& points4, const Options& o,
                                  const Lifted_geometry* geometry, Dirichlet_laplacian* laplacian,
                                  const std::vector<Point_3>* initial, Workspace* workspace);

} // namespace internal
} // namespace Lens4D
} // namespace CGAL

#endif
