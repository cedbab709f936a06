// Copyright (c) 2026 CGAL_Lens4D developers.
// SPDX-License-Identifier: LGPL-3.0-or-later

#include <CGAL_Lens4D/flatten_4d_mesh.h>
#include "internal/dirichlet.h"
#include "internal/polar_3.h"
#include "internal/sparse_solver.h"

#include <Eigen/Dense>
#include <Eigen/SVD>

#include <algorithm>
#include <cmath>
#include <memory>

namespace CGAL {
namespace Lens4D {
namespace internal {

namespace {

// Warm starts (a previous solution as the initial guess): the conjugate gradients of each
// global step stop once the residual is this factor times the one of their start (the previous
// iterate), or at the solver tolerance. A warm result agrees with the cold one to the
// convergence rule only (the outer iterations stop at another iterate), so the exact solve of
// a step whose rotations are about to change is wasted work there; cold runs keep exact
// solves (bit for bit the results of the one-call path, which agree across linear solvers to
// 1e-6). Measured on cold runs at 30^3 (reference lenses): max |x - x_exact| 8e-5 for a box of
// 1, below the 1.7e-4 of the rule, CG iterations 96 -> 48, outer iterations 5 -> 5 or 6.
const double inner_residual_reduction = 0.1;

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

} // namespace

Flattening_result flatten_4d_mesh(const Tetrahedral_mesh_3& mesh, const std::vector<Point_4>& p4,
                                  const Options& o, const Lifted_geometry* geometry,
                                  Dirichlet_laplacian* laplacian,
                                  const std::vector<Point_3>* initial) {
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
  const std::vector<Copy>& copies = geometry->copies;

  const bool weighted_local = o.flattening_weights == Flattening_weights::COTANGENT ||
                              o.flattening_weights == Flattening_weights::SCALED_COTANGENT;
  std::vector<Weights6> own_w;
  const std::vector<Weights6>& w =
      flattening_edge_weights(mesh, p4, *geometry, o.flattening_weights, own_w);
  if (!laplacian->holds(w)) laplacian->set_weights(w); // the transfer's when they are the same
  const Eigen::MatrixX3d fixed_rhs = laplacian->fixed_rhs(mesh.points);
  const bool spd = o.flattening_weights != Flattening_weights::PAPER;
  Sparse_system_solver solver(laplacian->matrix(), o.linear_solver, spd, o.solver_tolerance,
                              "flattening", /*symmetric=*/true);

  // Initial guess: drop the fourth coordinate (paper Sec. 5), or (warm start) a previous
  // solution; fixed vertices at the input.
  Eigen::MatrixX3d X(Eigen::Index(n), 3);
  const bool warm = initial && initial->size() == n;
  if (warm) solver.set_relative_reduction(inner_residual_reduction);
  for (std::size_t i = 0; i < n; ++i)
    X.row(Eigen::Index(i)) = (fixed[i] ? mesh.points[i]
                              : warm   ? (*initial)[i]
                                       : Point_3(p4[i].head<3>()))
                                 .transpose();
  // Slice mode (issue 13): the preserved column stays at rest (also in a warm start's guess),
  // the global step does not solve it (the columns are independent) and the local step is
  // unchanged: the closest rotation in 3D, with that constraint on X. Alternating the two
  // minimises the energy over the constrained X. Rotations restricted to those about the axis
  // (the copy's slice normal, its gradient of z, mapped onto the axis; a 2D polar step) were
  // measured worse at every zoom (bench_compare --slice-only, 30^3, in-plane focus s1/s2 mean
  // 1.299 against 1.254 at in-plane zoom 2, 1.754 against 1.564 at 3), so they are not used.
  const int axis = int(o.preserved_axis);
  if (axis >= 0)
    for (std::size_t i = 0; i < n; ++i)
      X(Eigen::Index(i), axis) = mesh.points[i][axis];
  const auto bb = bounding_box(mesh.points);
  const double diag = (bb.second - bb.first).norm();
  if (!(diag > 0))
    throw Error(Error_code::DEGENERATE_CELL, "flattening: the mesh has a zero bounding box");

  std::vector<Eigen::Matrix3d> R(nc);
  // Per cell and vertex a, G_a = sum over the cell's edges (a, b) of w_e f_e minus the same over
  // its edges (b, a), f_e the edge of the isometric copy: with d_e = x_a - x_b,
  // sum_e w_e d_e f_e^T = sum_a x_a G_a^T and the cell's part of the right-hand side at a is
  // R G_a. They do not change between iterations (nor does sum_e w_e |f_e|^2), so the local
  // step and the right-hand side read 4 vectors per cell instead of 6 edges.
  typedef std::array<Eigen::Vector3d, 4> Cell_vectors;
  std::vector<Cell_vectors> G(nc), Gu(weighted_local ? 0 : nc); // Gu: unit weights
  std::vector<double> f_energy(nc);
  for (std::size_t ci = 0; ci < nc; ++ci) {
    Cell_vectors& g = G[ci];
    for (Eigen::Vector3d& v : g)
      v.setZero();
    double fe = 0;
    for (int e = 0; e < 6; ++e) {
      const int a = cell_edge_vertices[e][0], b = cell_edge_vertices[e][1];
      const Eigen::Vector3d f = copies[ci][a] - copies[ci][b];
      g[a] += w[ci][e] * f;
      g[b] -= w[ci][e] * f;
      fe += w[ci][e] * f.squaredNorm();
      if (!weighted_local) {
        if (e == 0)
          for (Eigen::Vector3d& v : Gu[ci])
            v.setZero();
        Gu[ci][a] += f;
        Gu[ci][b] -= f;
      }
    }
    f_energy[ci] = fe;
  }
  // Row-major copies for the per-cell loops (cache friendly); X, B stay column-major for the
  // solver.
  typedef Eigen::Matrix<double, Eigen::Dynamic, 3, Eigen::RowMajor> Rows;
  Rows Xr = X, Br(Eigen::Index(n), 3);
  // Rotations and the energy E(X, R(X)) = sum_cells sum_e w_e |d_e - R f_e|^2, evaluated as
  // sum_e w_e |d_e|^2 - 2 tr(R^T sum_e w_e d_e f_e^T) + sum_e w_e |f_e|^2.
  auto local_step = [&]() {
    double energy = 0;
    constexpr std::size_t block = 64; // cells whose rotations are found together
    Eigen::Matrix3d Sw[block], Su[block];
    double dd[block];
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
      closest_rotations(weighted_local ? Sw : Su, &R[c0], m);
      for (std::size_t k = 0; k < m; ++k)
        energy += dd[k] - 2.0 * R[c0 + k].cwiseProduct(Sw[k]).sum() + f_energy[c0 + k];
    }
    return energy;
  };

  Flattening_result res;
  Eigen::MatrixX3d B(Eigen::Index(n), 3);
  res.energies.push_back(local_step());
  for (int it = 0; it < o.number_of_iterations; ++it) {
    Br = fixed_rhs;
    for (std::size_t ci = 0; ci < nc; ++ci) {
      const Cell& c = mesh.cells[ci];
      for (int a = 0; a < 4; ++a)
        if (!fixed[c[a]]) Br.row(Eigen::Index(c[a])) += (R[ci] * G[ci][a]).transpose();
    }
    B = Br;
    Eigen::MatrixX3d Xn = X;
    solver.solve(B, Xn, &res.solve);
    if (axis >= 0) // slice mode: not solved, the rest coordinate (decoupled columns)
      for (std::size_t i = 0; i < n; ++i)
        Xn(Eigen::Index(i), axis) = mesh.points[i][axis];
    res.solver_iterations += res.solve.iterations;
    const double move = (Xn - X).rowwise().norm().maxCoeff() / diag;
    X.swap(Xn);
    Xr = X;
    ++res.iterations;
    res.moves.push_back(move);
    res.energies.push_back(local_step());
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

} // namespace internal
} // namespace Lens4D
} // namespace CGAL
