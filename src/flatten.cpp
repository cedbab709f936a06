// Copyright (c) 2026 CGAL_Lens4D developers.
// SPDX-License-Identifier: LGPL-3.0-or-later

#include <CGAL_Lens4D/flatten_4d_mesh.h>
#include "internal/dirichlet.h"
#include "internal/polar_3.h"
#include "internal/sparse_solver.h"
#include "internal/workspace.h"

#include <Eigen/Dense>
#include <Eigen/SVD>

#include <algorithm>
#include <cmath>
#include <memory>

namespace CGAL {
namespace Lens4D {
namespace internal {

namespace {

// Inexact inner solves: the conjugate gradients of each global step stop once the residual is
// this factor times the one of their start (the previous iterate), or at the solver
// tolerance. The outer iterations stop at a move of the convergence threshold, so an exact
// solve of a step whose rotations are about to change is wasted work; as the outer loop
// converges the start residuals shrink, and with them the absolute accuracy asked of a solve.
// Direct solvers ignore the factor (exact solves).
// Warm starts (a previous solution as the initial guess): 0.1. A warm result agrees with the
// cold one to the convergence rule only (the outer iterations stop at another iterate).
// Measured on cold runs at 30^3 (reference lenses): max |x - x_exact| 8e-5 for a box of 1,
// below the 1.7e-4 of the rule, CG iterations 96 -> 48, outer iterations 5 -> 5 or 6.
const double inner_residual_reduction = 0.1;
// Cold runs (perf, issue 9 item 3; they solved exactly before): 0.05, which keeps the 5 outer
// iterations of exact solves on the bench_interactive lenses at 30^3 (0.1 needs 6 there):
// flattening CG iterations 75 -> 25-28, cold run instructions -25%; max |x - x_exact| 1.5e-4
// (exact inner solves: 1.2e-4, x_exact at a threshold of 1e-9); against the exact inner
// solves' results, centre zoom within 2e-5 relative, focus s1/s3 within 1.2e-4 (the two are
// 1.8e-4 and 2.2e-4 from x_exact's), context s1/s3 within 3e-5.
const double cold_inner_residual_reduction = 0.05;

typedef std::array<Point_3, 4> Copy;
typedef std::array<double, 6> Weights6;

// Paper's per-edge weight (1 + h_bar) * V_bar * k_uv, k_uv the string energy summed over cells.
std::vector<Weights6> paper_edge_weights(const Tetrahedral_mesh_3& mesh,
                                         const std::vector<Point_4>& p4) {
  const Eigen::Index n = Eigen::Index(p4.size());
  std::vector<Eigen::Triplet<double>> tk, tv, tc;
  tk.reserve(mesh.cells.size() * 6);
  tv.reserve(mesh.cells.size() * 6);
  tc.reserve(mesh.cells.size() * 6);
  std::vector<Weights6> k_cells(mesh.cells.size());
  for (std::size_t ci = 0; ci < mesh.cells.size(); ++ci) {
    const Cell& c = mesh.cells[ci];
    const std::array<Point_4, 4> p = {p4[c[0]], p4[c[1]], p4[c[2]], p4[c[3]]};
    const Weights6 k = cell_cotangent_weights_4(p, Laplacian_weights::PAPER_STRING);
    const double V = cell_volume_4(p);
    for (int e = 0; e < 6; ++e) {
      Index i = c[cell_edge_vertices[e][0]], j = c[cell_edge_vertices[e][1]];
      if (i > j) std::swap(i, j);
      tk.emplace_back(i, j, k[e]);
      tv.emplace_back(i, j, V);
      tc.emplace_back(i, j, 1.0);
    }
  }
  Eigen::SparseMatrix<double> K(n, n), Vs(n, n), C(n, n);
  K.setFromTriplets(tk.begin(), tk.end());
  Vs.setFromTriplets(tv.begin(), tv.end());
  C.setFromTriplets(tc.begin(), tc.end());
  for (std::size_t ci = 0; ci < mesh.cells.size(); ++ci) {
    const Cell& c = mesh.cells[ci];
    for (int e = 0; e < 6; ++e) {
      Index i = c[cell_edge_vertices[e][0]], j = c[cell_edge_vertices[e][1]];
      if (i > j) std::swap(i, j);
      const double h_bar = 0.5 * (p4[i][3] + p4[j][3]);
      const double v_bar = Vs.coeff(i, j) / C.coeff(i, j);
      k_cells[ci][e] = (1.0 + h_bar) * v_bar * K.coeff(i, j);
    }
  }
  return k_cells;
}

// The weights of every (cell, edge) for the chosen flattening weights: the FEM weights of the
// lifted geometry (COTANGENT) or a copy in `own` (the others).
const std::vector<Weights6>& flattening_edge_weights(const Tetrahedral_mesh_3& mesh,
                                                     const std::vector<Point_4>& p4,
                                                     const Lifted_geometry& geometry,
                                                     Flattening_weights kind,
                                                     std::vector<Weights6>& own) {
  const std::size_t nc = mesh.cells.size();
  switch (kind) {
  case Flattening_weights::COTANGENT:
    return geometry.fem_weights;
  case Flattening_weights::SCALED_COTANGENT:
    own = geometry.fem_weights;
    for (std::size_t ci = 0; ci < nc; ++ci) {
      const Cell& c = mesh.cells[ci];
      const double s = 1.0 + 0.25 * (p4[c[0]][3] + p4[c[1]][3] + p4[c[2]][3] + p4[c[3]][3]);
      if (!(s > 0))
        throw Error(Error_code::INVALID_PARAMETER,
                    "scaled cotangent flattening weights need heights > -1");
      for (double& x : own[ci])
        x *= s;
    }
    return own;
  case Flattening_weights::UNIFORM:
    own.assign(nc, Weights6{1, 1, 1, 1, 1, 1});
    return own;
  case Flattening_weights::PAPER:
    own = paper_edge_weights(mesh, p4);
    return own;
  }
  return geometry.fem_weights;
}

// G and sum_e w_e |f_e|^2 per cell for weights other than the FEM ones of `geometry` (and Gu,
// G for unit weights, when the local step is unweighted), from the isometric copies again.
void other_cell_vectors(const Tetrahedral_mesh_3& mesh, const std::vector<Point_4>& p4,
                        const std::vector<Weights6>& w, bool unit, std::vector<Cell_vectors>& G,
                        std::vector<double>& f_energy, std::vector<Cell_vectors>& Gu) {
  const std::size_t nc = mesh.cells.size();
  G.resize(nc);
  f_energy.resize(nc);
  Gu.resize(unit ? nc : 0);
  for (std::size_t ci = 0; ci < nc; ++ci) {
    const Cell& c = mesh.cells[ci];
    const Copy copy = isometric_copy_3({p4[c[0]], p4[c[1]], p4[c[2]], p4[c[3]]});
    copy_cell_vectors(copy, &w[ci], G[ci], f_energy[ci]);
    double unused;
    if (unit) copy_cell_vectors(copy, nullptr, Gu[ci], unused);
  }
}

// Initial guess: drop the fourth coordinate (paper Sec. 5), or (warm start, returns true) a
// previous solution; fixed vertices at the input.
// Slice mode (issue 13): the preserved column stays at rest (also in a warm start's guess),
// the global step does not solve it (the columns are independent) and the local step is
// unchanged: the closest rotation in 3D, with that constraint on X. Alternating the two
// minimises the energy over the constrained X. Rotations restricted to those about the axis
// (the copy's slice normal, its gradient of z, mapped onto the axis; a 2D polar step) were
// measured worse at every zoom (bench_compare --slice-only, 30^3, in-plane focus s1/s2 mean
// 1.299 against 1.254 at in-plane zoom 2, 1.754 against 1.564 at 3), so they are not used.
bool initial_positions(const Tetrahedral_mesh_3& mesh, const std::vector<Point_4>& p4,
                       const std::vector<char>& fixed, const std::vector<Point_3>* initial,
                       int axis, Eigen::MatrixX3d& X) {
  const std::size_t n = mesh.points.size();
  X.resize(Eigen::Index(n), 3);
  const bool warm = initial && initial->size() == n;
  for (std::size_t i = 0; i < n; ++i)
    X.row(Eigen::Index(i)) = (fixed[i] ? mesh.points[i]
                              : warm   ? (*initial)[i]
                                       : Point_3(p4[i].head<3>()))
                                 .transpose();
  if (axis >= 0)
    for (std::size_t i = 0; i < n; ++i)
      X(Eigen::Index(i), axis) = mesh.points[i][axis];
  return warm;
}

} // namespace

Flattening_result flatten_4d_mesh(const Tetrahedral_mesh_3& mesh, const std::vector<Point_4>& p4,
                                  const Options& o, const Lifted_geometry* geometry,
                                  Dirichlet_laplacian* laplacian,
                                  const std::vector<Point_3>* initial, Workspace* workspace) {
  const std::size_t n = mesh.points.size(), nc = mesh.cells.size();
  if (p4.size() != n)
    throw Error(Error_code::INVALID_MESH, "flattening: one 4D point per vertex needed");
  for (const Point_4& p : p4)
    if (!p.allFinite())
      throw Error(Error_code::NON_FINITE_INPUT, "flattening: a 4D point is not finite");
  std::unique_ptr<Dirichlet_laplacian> own_lap;
  if (!laplacian) {
    own_lap.reset(new Dirichlet_laplacian(n, mesh.cells, boundary_flags_or_compute(mesh)));
    laplacian = own_lap.get();
  }
  const std::vector<char>& fixed = laplacian->fixed();
  Lifted_geometry own_geo;
  if (!geometry) {
    own_geo = compute_lifted_geometry(mesh.cells, p4);
    geometry = &own_geo;
  }
  std::unique_ptr<Workspace> own_ws;
  if (!workspace) {
    own_ws.reset(new Workspace);
    workspace = own_ws.get();
  }
  Flatten_workspace& ws = workspace->flatten;

  const bool weighted_local = o.flattening_weights == Flattening_weights::COTANGENT ||
                              o.flattening_weights == Flattening_weights::SCALED_COTANGENT;
  std::vector<Weights6> own_w;
  const std::vector<Weights6>& w =
      flattening_edge_weights(mesh, p4, *geometry, o.flattening_weights, own_w);
  if (!laplacian->holds(w)) laplacian->set_weights(w); // the transfer's when they are the same
  laplacian->fixed_rhs(mesh.points, ws.fixed_rhs);
  ws.Br_fixed = ws.fixed_rhs;
  const bool spd = o.flattening_weights != Flattening_weights::PAPER;
  Sparse_system_solver solver(laplacian->matrix(), o.linear_solver, spd, o.solver_tolerance,
                              "flattening", /*symmetric=*/true, &workspace->solver);

  Eigen::MatrixX3d& X = ws.X;
  const int axis = int(o.preserved_axis);
  solver.set_relative_reduction(initial_positions(mesh, p4, fixed, initial, axis, X)
                                    ? inner_residual_reduction
                                    : cold_inner_residual_reduction);
  const auto bb = bounding_box(mesh.points);
  const double diag = (bb.second - bb.first).norm();
  if (!(diag > 0))
    throw Error(Error_code::DEGENERATE_CELL, "flattening: the mesh has a zero bounding box");

  // The cells' G (dirichlet.h) and sum_e w_e |f_e|^2: they do not change between iterations;
  // the lifted geometry holds them for the FEM weights.
  std::vector<Cell_vectors> own_g, Gu; // Gu: unit weights
  std::vector<double> own_fe;
  const bool fem = &w == &geometry->fem_weights;
  if (!fem || !weighted_local) other_cell_vectors(mesh, p4, w, !weighted_local, own_g, own_fe, Gu);
  const std::vector<Cell_vectors>& G = fem ? geometry->fem_g : own_g;
  const std::vector<double>& f_energy = fem ? geometry->fem_f_energy : own_fe;
  // Row-major copies for the per-cell loops (cache friendly); X, B stay column-major for the
  // solver.
  Rows_3& Xr = ws.Xr;
  Rows_3& Br = ws.Br;
  Xr = X;
  // Rotations and the energy E(X, R(X)) = sum_cells sum_e w_e |d_e - R f_e|^2, evaluated as
  // sum_e w_e |d_e|^2 - 2 tr(R^T sum_e w_e d_e f_e^T) + sum_e w_e |f_e|^2. With `rhs`, also the
  // right-hand side of the next global step, sum over the cells of R G_a at each free vertex a
  // (added cell by cell in their order, as a pass after the local step would): the rotations
  // are used as they are found and not kept.
  auto local_step = [&](bool rhs) {
    double energy = 0;
    constexpr std::size_t block = 64; // cells whose rotations are found together
    Eigen::Matrix3d Sw[block], Su[block], R[block];
    double dd[block];
    if (rhs) Br = ws.Br_fixed;
    for (std::size_t c0 = 0; c0 < nc; c0 += block) {
      const std::size_t m = std::min(block, nc - c0);
      for (std::size_t k = 0; k < m; ++k) {
        const std::size_t ci = c0 + k;
        const Cell& c = mesh.cells[ci];
        const Eigen::Vector3d x[4] = {
            Xr.row(Eigen::Index(c[0])).transpose(), Xr.row(Eigen::Index(c[1])).transpose(),
            Xr.row(Eigen::Index(c[2])).transpose(), Xr.row(Eigen::Index(c[3])).transpose()};
        const Cell_vectors& g = G[ci];
        Sw[k].noalias() = x[0] * g[0].transpose();
        for (int a = 1; a < 4; ++a)
          Sw[k].noalias() += x[a] * g[a].transpose();
        double e2 = 0;
        for (int e = 0; e < 6; ++e)
          e2 +=
              w[ci][e] * (x[cell_edge_vertices[e][0]] - x[cell_edge_vertices[e][1]]).squaredNorm();
        dd[k] = e2;
        if (!weighted_local) {
          Su[k].noalias() = x[0] * Gu[ci][0].transpose();
          for (int a = 1; a < 4; ++a)
            Su[k].noalias() += x[a] * Gu[ci][a].transpose();
        }
      }
      if (!rhs && weighted_local) { // the energy only: the largest trace, without rotations
        for (std::size_t k = 0; k < m; ++k) {
          double t;
          if (!max_rotation_trace(Sw[k], t)) t = closest_rotation(Sw[k]).cwiseProduct(Sw[k]).sum();
          energy += dd[k] - 2.0 * t + f_energy[c0 + k];
        }
        continue;
      }
      closest_rotations(weighted_local ? Sw : Su, R, m);
      for (std::size_t k = 0; k < m; ++k)
        energy += dd[k] - 2.0 * R[k].cwiseProduct(Sw[k]).sum() + f_energy[c0 + k];
      if (rhs)
        for (std::size_t k = 0; k < m; ++k) {
          const Cell& c = mesh.cells[c0 + k];
          for (int a = 0; a < 4; ++a)
            if (!fixed[c[a]]) Br.row(Eigen::Index(c[a])) += (R[k] * G[c0 + k][a]).transpose();
        }
    }
    return energy;
  };

  Flattening_result res;
  res.energies.push_back(local_step(true));
  for (int it = 0; it < o.number_of_iterations; ++it) {
    ws.B = Br;
    Eigen::MatrixX3d& Xn = ws.Xn;
    Xn = X;
    solver.solve(ws.B, Xn, &res.solve);
    if (axis >= 0) // slice mode: not solved, the rest coordinate (decoupled columns)
      for (std::size_t i = 0; i < n; ++i)
        Xn(Eigen::Index(i), axis) = mesh.points[i][axis];
    res.solver_iterations += res.solve.iterations;
    const double move = (Xn - X).rowwise().norm().maxCoeff() / diag;
    X.swap(Xn);
    Xr = X;
    ++res.iterations;
    res.moves.push_back(move);
    const bool last = move < o.convergence_threshold || it + 1 == o.number_of_iterations;
    res.energies.push_back(local_step(!last));
    if (move < o.convergence_threshold) {
      res.converged = true;
      break;
    }
  }
  if (&w == &own_w) laplacian->forget_weights(); // they are about to go
  if (!X.allFinite())
    throw Error(Error_code::SOLVER_FAILED, "flattening produced non-finite positions");
  res.points.resize(n);
  for (std::size_t i = 0; i < n; ++i)
    res.points[i] = X.row(Eigen::Index(i)).transpose();
  return res;
}

Flattening_result flatten_4d_mesh(const Tetrahedral_mesh_3& mesh, const std::vector<Point_4>& p4,
                                  const Options& o, const Lifted_geometry* geometry,
                                  Dirichlet_laplacian* laplacian,
                                  const std::vector<Point_3>* initial) {
  return flatten_4d_mesh(mesh, p4, o, geometry, laplacian, initial, nullptr);
}

} // namespace internal
} // namespace Lens4D
} // namespace CGAL
