// Copyright (c) 2026 CGAL_Lens4D developers.
// SPDX-License-Identifier: LGPL-3.0-or-later

#include <CGAL_Lens4D/cotangent_weights_4.h>
#include "internal/dirichlet.h"
#include "internal/fresh_buffer.h"

#include <algorithm>

namespace CGAL {
namespace Lens4D {
namespace internal {

std::vector<char> boundary_flags_or_compute(const Tetrahedral_mesh_3& mesh) {
  std::vector<char> b =
      mesh.has_boundary_flags() ? mesh.is_boundary : compute_boundary_vertices(mesh);
  for (char f : b)
    if (f) return b;
  throw Error(Error_code::NO_FIXED_VERTEX, "the mesh has no outer-boundary vertex to fix: the "
                                           "harmonic and flattening systems would be singular");
}

Dirichlet_laplacian::Dirichlet_laplacian(std::size_t n, const std::vector<Cell>& cells,
                                         std::vector<char> fixed)
    : cells_(cells), fixed_(std::move(fixed)) {
  // Column segments of the symmetric pattern: the vertex itself and its edge neighbours, from
  // the vertex -> cell incidence, without duplicates (marker per vertex), sorted.
  std::vector<int> first(n + 1, 0);
  for (const Cell& c : cells)
    for (Index v : c)
      ++first[v + 1];
  for (std::size_t i = 0; i < n; ++i)
    first[i + 1] += first[i];
  std::vector<int> incident(static_cast<std::size_t>(first[n]));
  {
    std::vector<int> fill(first.begin(), first.end() - 1);
    for (std::size_t ci = 0; ci < cells.size(); ++ci)
      for (Index v : cells[ci])
        incident[std::size_t(fill[v]++)] = int(ci);
  }
  std::vector<int> outer(n + 1, 0);
  std::vector<int> inner;
  inner.reserve(cells.size() * 2 + n);
  std::vector<Index> mark(n, Index(-1));
  for (std::size_t i = 0; i < n; ++i) {
    const std::size_t begin = inner.size();
    inner.push_back(int(i));
    mark[i] = Index(i);
    for (int k = first[i]; k < first[i + 1]; ++k)
      for (Index v : cells[std::size_t(incident[std::size_t(k)])])
        if (mark[v] != Index(i)) {
          mark[v] = Index(i);
          inner.push_back(int(v));
        }
    std::sort(inner.begin() + std::ptrdiff_t(begin), inner.end());
    outer[i + 1] = int(inner.size());
  }
  for (std::size_t ci = 0; ci < cells.size(); ++ci) {
    int f = 0;
    for (Index v : cells[ci])
      f += fixed_[v] ? 1 : 0;
    if (f > 0 && f < 4) mixed_cells_.push_back(ci);
  }
  A_.resize(Eigen::Index(n), Eigen::Index(n));
  A_.resizeNonZeros(Eigen::Index(inner.size()));
  std::copy(inner.begin(), inner.end(), A_.innerIndexPtr());
  std::copy(outer.begin(), outer.end(), A_.outerIndexPtr());
  std::fill(A_.valuePtr(), A_.valuePtr() + inner.size(), 0.0);
  // Value positions per cell: column by column, the positions of the column's rows scattered
  // into `where`, then read for the cells around the column's vertex (no searches).
  reserve_fresh(slot_, cells.size()); // 9 MB at 30^3: on huge pages (fresh_buffer.h)
  slot_.resize(cells.size());
  std::vector<int> where(n, -1);
  for (std::size_t i = 0; i < n; ++i) {
    for (int k = outer[i]; k < outer[i + 1]; ++k)
      where[std::size_t(inner[std::size_t(k)])] = k;
    for (int k = first[i]; k < first[i + 1]; ++k) {
      const std::size_t ci = std::size_t(incident[std::size_t(k)]);
      const Cell& c = cells[ci];
      for (int e = 0; e < 6; ++e) {
        const int va = cell_edge_vertices[e][0], vb = cell_edge_vertices[e][1];
        if (c[va] == Index(i)) slot_[ci][2 * e + 1] = where[c[vb]]; // column i, row j
        if (c[vb] == Index(i)) slot_[ci][2 * e] = where[c[va]];     // column j, row i
      }
      for (int v = 0; v < 4; ++v)
        if (c[v] == Index(i)) slot_[ci][12 + v] = where[i];
    }
  }
}

void Dirichlet_laplacian::set_weights(const std::vector<Cell_weights>& w) {
  w_ = &w;
  double* v = A_.valuePtr();
  std::fill(v, v + A_.nonZeros(), 0.0);
  for (std::size_t ci = 0; ci < cells_.size(); ++ci) {
    const Cell& c = cells_[ci];
    const auto& s = slot_[ci];
    for (int e = 0; e < 6; ++e) {
      const int a = cell_edge_vertices[e][0], b = cell_edge_vertices[e][1];
      const Index i = c[a], j = c[b];
      const double x = w[ci][e];
      if (!fixed_[i]) {
        v[s[12 + a]] += x;
        if (!fixed_[j]) v[s[2 * e]] -= x; // row i, column j
      }
      if (!fixed_[j]) {
        v[s[12 + b]] += x;
        if (!fixed_[i]) v[s[2 * e + 1]] -= x;
      }
    }
  }
  for (Eigen::Index i = 0; i < A_.rows(); ++i)
    if (fixed_[std::size_t(i)]) A_.coeffRef(i, i) = 1.0;
}

Eigen::MatrixX3d Dirichlet_laplacian::fixed_rhs(const std::vector<Point_3>& values) const {
  Eigen::MatrixX3d r;
  fixed_rhs(values, r);
  return r;
}

void Dirichlet_laplacian::fixed_rhs(const std::vector<Point_3>& values, Eigen::MatrixX3d& r) const {
  r.setZero(A_.rows(), 3);
  for (std::size_t ci : mixed_cells_) { // the others add nothing
    const Cell& c = cells_[ci];
    for (int e = 0; e < 6; ++e) {
      const Index i = c[cell_edge_vertices[e][0]], j = c[cell_edge_vertices[e][1]];
      const double x = (*w_)[ci][e];
      if (!fixed_[i] && fixed_[j]) r.row(Eigen::Index(i)) += x * values[j].transpose();
      if (!fixed_[j] && fixed_[i]) r.row(Eigen::Index(j)) += x * values[i].transpose();
    }
  }
  for (std::size_t i = 0; i < fixed_.size(); ++i)
    if (fixed_[i]) r.row(Eigen::Index(i)) = values[i].transpose();
}

Lifted_geometry compute_lifted_geometry(const std::vector<Cell>& cells,
                                        const std::vector<Point_4>& p4) {
  Lifted_geometry g; // 22 MB at 30^3, written once: on huge pages (fresh_buffer.h)
  reserve_fresh(g.fem_weights, cells.size());
  reserve_fresh(g.fem_g, cells.size());
  reserve_fresh(g.fem_f_energy, cells.size());
  g.fem_weights.resize(cells.size());
  g.fem_g.resize(cells.size());
  g.fem_f_energy.resize(cells.size());
  for (std::size_t ci = 0; ci < cells.size(); ++ci)
    update_lifted_cell(cells[ci], p4, g, ci);
  return g;
}

void update_lifted_cell(const Cell& c, const std::vector<Point_4>& p4, Lifted_geometry& g,
                        std::size_t ci) {
  const std::array<Point_3, 4> copy = isometric_copy_3({p4[c[0]], p4[c[1]], p4[c[2]], p4[c[3]]});
  g.fem_weights[ci] = fem_weights_from_copy(copy);
  copy_cell_vectors(copy, &g.fem_weights[ci], g.fem_g[ci], g.fem_f_energy[ci]);
}

void copy_cell_vectors(const std::array<Point_3, 4>& copy, const Cell_weights* w, Cell_vectors& g,
                       double& f_energy) {
  for (Eigen::Vector3d& v : g)
    v.setZero();
  double fe = 0;
  for (int e = 0; e < 6; ++e) {
    const int a = cell_edge_vertices[e][0], b = cell_edge_vertices[e][1];
    const Eigen::Vector3d f = copy[a] - copy[b];
    if (w) {
      g[a] += (*w)[e] * f;
      g[b] -= (*w)[e] * f;
      fe += (*w)[e] * f.squaredNorm();
    } else {
      g[a] += f;
      g[b] -= f;
      fe += f.squaredNorm();
    }
  }
  f_energy = fe;
}

} // namespace internal
} // namespace Lens4D
} // namespace CGAL
