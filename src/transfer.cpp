// Copyright (c) 2026 CGAL_Lens4D developers.
// SPDX-License-Identifier: LGPL-3.0-or-later

#include <CGAL_Lens4D/internal/sparse_solver.h>
#include <CGAL_Lens4D/internal/dirichlet.h>
#include <CGAL_Lens4D/texture_transfer.h>

namespace CGAL {
namespace Lens4D {
namespace internal {

std::vector<char> boundary_flags_or_compute(const Tetrahedral_mesh_3& mesh) {
  std::vector<char> b = mesh.has_boundary_flags() ? mesh.is_boundary : compute_boundary_vertices(mesh);
  for (char f : b)
    if (f) return b;
  throw Error(Error_code::NO_FIXED_VERTEX,
              "the mesh has no outer-boundary vertex to fix: the harmonic and flattening systems would be singular");
}

Dirichlet_system make_dirichlet_system(std::size_t n, const std::vector<Eigen::Triplet<double>>& entries,
                                       const std::vector<char>& fixed, const std::vector<Point_3>& fixed_values) {
  Dirichlet_system s;
  s.fixed_rhs = Eigen::MatrixX3d::Zero(Eigen::Index(n), 3);
  std::vector<Eigen::Triplet<double>> t;
  t.reserve(entries.size());
  for (const auto& e : entries) {
    const Index i = Index(e.row()), j = Index(e.col());
    if (fixed[i]) continue;
    if (fixed[j]) s.fixed_rhs.row(i) -= e.value() * fixed_values[j].transpose();
    else t.push_back(e);
  }
  for (std::size_t i = 0; i < n; ++i)
    if (fixed[i]) {
      t.emplace_back(Eigen::Index(i), Eigen::Index(i), 1.0);
      s.fixed_rhs.row(Eigen::Index(i)) = fixed_values[i].transpose();
    }
  s.A.resize(Eigen::Index(n), Eigen::Index(n));
  s.A.setFromTriplets(t.begin(), t.end());
  return s;
}

std::vector<Point_3> harmonic_texture_transfer(const Tetrahedral_mesh_3& mesh, const std::vector<Point_4>& p4,
                                               const Options& o, Solve_statistics* stats) {
  const std::size_t n = mesh.points.size();
  if (p4.size() != n || mesh.texture.size() != n)
    throw Error(Error_code::INVALID_MESH, "texture transfer: one 4D point and one texture value per vertex needed");
  const std::vector<char> fixed = boundary_flags_or_compute(mesh);
  std::vector<Eigen::Triplet<double>> entries;
  entries.reserve(mesh.cells.size() * 16);
  for (const Cell& c : mesh.cells) {
    const std::array<Point_4, 4> p = {p4[c[0]], p4[c[1]], p4[c[2]], p4[c[3]]};
    const std::array<double, 6> w = cell_cotangent_weights_4(p, o.laplacian_weights);
    for (int e = 0; e < 6; ++e) {
      const Index i = c[cell_edge_vertices[e][0]], j = c[cell_edge_vertices[e][1]];
      entries.emplace_back(i, j, -w[e]);
      entries.emplace_back(j, i, -w[e]);
      entries.emplace_back(i, i, w[e]);
      entries.emplace_back(j, j, w[e]);
    }
  }
  Dirichlet_system sys = make_dirichlet_system(n, entries, fixed, mesh.texture);
  entries.clear();
  entries.shrink_to_fit();
  Sparse_system_solver solver(sys.A, o.linear_solver, o.laplacian_weights == Laplacian_weights::FEM,
                              o.solver_tolerance, "harmonic texture transfer");
  Eigen::MatrixX3d X(Eigen::Index(n), 3);
  for (std::size_t i = 0; i < n; ++i) X.row(Eigen::Index(i)) = mesh.texture[i].transpose();
  solver.solve(sys.fixed_rhs, X, stats);
  std::vector<Point_3> phi(n);
  for (std::size_t i = 0; i < n; ++i) phi[i] = X.row(Eigen::Index(i)).transpose();
  return phi;
}

} // namespace internal
} // namespace Lens4D
} // namespace CGAL
