// Copyright (c) 2026 CGAL_Lens4D developers.
// SPDX-License-Identifier: LGPL-3.0-or-later

#include <CGAL_Lens4D/Tetrahedral_mesh_3.h>
#include <CGAL_Lens4D/grid_tetrahedralization.h>
#include <CGAL_Lens4D/internal/kuhn_split.h>

#include <Eigen/Dense>

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>

namespace CGAL {
namespace Lens4D {

double signed_volume(const Point_3& a, const Point_3& b, const Point_3& c, const Point_3& d) {
  return (b - a).dot((c - a).cross(d - a)) / 6.0;
}

std::string Mesh_validity_report::to_string() const {
  if (is_valid()) return "valid";
  std::ostringstream s;
  const char* sep = "";
  auto item = [&](std::size_t n, const char* what) {
    if (n) {
      s << sep << n << ' ' << what;
      sep = ", ";
    }
  };
  if (!sizes_consistent) {
    s << "array sizes disagree";
    sep = ", ";
  }
  item(bad_indices, "cells with bad vertex indices");
  item(non_finite_points, "non-finite vertices");
  item(inverted_cells, "inverted cells");
  item(degenerate_cells, "degenerate cells");
  item(non_manifold_faces, "faces shared by 3+ cells");
  item(inconsistent_faces, "faces shared with the same orientation");
  return s.str();
}

namespace {

struct Face_entry {
  std::array<Index, 3> key; // sorted vertex indices
  bool parity;              // orientation of the face as seen from its cell, relative to key
  bool operator<(const Face_entry& o) const { return key < o.key; }
};

// Faces of a positively oriented cell (a,b,c,d) with outward orientation.
constexpr int kFaces[4][3] = {{1, 2, 3}, {0, 3, 2}, {0, 1, 3}, {0, 2, 1}};

std::vector<Face_entry> sorted_faces(const std::vector<Cell>& cells) {
  std::vector<Face_entry> faces;
  faces.reserve(cells.size() * 4);
  for (const Cell& c : cells) {
    for (const auto& f : kFaces) {
      std::array<Index, 3> v = {c[f[0]], c[f[1]], c[f[2]]};
      // parity of the permutation that sorts v
      bool parity = false;
      if (v[0] > v[1]) {
        std::swap(v[0], v[1]);
        parity = !parity;
      }
      if (v[1] > v[2]) {
        std::swap(v[1], v[2]);
        parity = !parity;
      }
      if (v[0] > v[1]) {
        std::swap(v[0], v[1]);
        parity = !parity;
      }
      faces.push_back({v, parity});
    }
  }
  std::sort(faces.begin(), faces.end());
  return faces;
}

bool finite(const Point_3& p) {
  return std::isfinite(p[0]) && std::isfinite(p[1]) && std::isfinite(p[2]);
}

} // namespace

std::pair<Point_3, Point_3> bounding_box(const std::vector<Point_3>& points) {
  Point_3 lo = Point_3::Constant(std::numeric_limits<double>::infinity());
  Point_3 hi = -lo;
  for (const Point_3& p : points) {
    lo = lo.cwiseMin(p);
    hi = hi.cwiseMax(p);
  }
  return {lo, hi};
}

Mesh_validity_report check_tetrahedral_mesh(const Tetrahedral_mesh_3& m, bool check_conformity) {
  Mesh_validity_report r;
  const std::size_t n = m.points.size();
  r.sizes_consistent = m.texture.size() == n &&
                       (m.labels.empty() || m.labels.size() == m.cells.size()) &&
                       (m.is_boundary.empty() || m.is_boundary.size() == n);
  for (std::size_t i = 0; i < n; ++i)
    if (!finite(m.points[i]) || (i < m.texture.size() && !finite(m.texture[i])))
      ++r.non_finite_points;

  // scale for the degeneracy test: mean edge length of the cells' first edges
  double mean_len = 0;
  std::size_t counted = 0;
  bool indices_ok = true;
  for (const Cell& c : m.cells) {
    bool bad = false;
    for (int i = 0; i < 4; ++i) {
      if (c[i] >= n) bad = true;
      for (int j = 0; j < i; ++j)
        if (c[i] == c[j]) bad = true;
    }
    if (bad) {
      ++r.bad_indices;
      indices_ok = false;
      continue;
    }
    for (const auto& e : {std::make_pair(0, 1), std::make_pair(2, 3)}) {
      double l = (m.points[c[e.first]] - m.points[c[e.second]]).norm();
      if (std::isfinite(l)) {
        mean_len += l;
        ++counted;
      }
    }
  }
  mean_len = counted ? mean_len / double(counted) : 0.0;
  const double vol_eps = 1e-12 * mean_len * mean_len * mean_len;
  for (const Cell& c : m.cells) {
    if (c[0] >= n || c[1] >= n || c[2] >= n || c[3] >= n) continue;
    double v = signed_volume(m.points[c[0]], m.points[c[1]], m.points[c[2]], m.points[c[3]]);
    if (!std::isfinite(v)) continue; // counted as non-finite points
    if (std::abs(v) <= vol_eps)
      ++r.degenerate_cells;
    else if (v < 0)
      ++r.inverted_cells;
  }
  if (check_conformity && indices_ok) {
    std::vector<Face_entry> faces = sorted_faces(m.cells);
    for (std::size_t i = 0; i < faces.size();) {
      std::size_t j = i + 1;
      while (j < faces.size() && faces[j].key == faces[i].key)
        ++j;
      const std::size_t k = j - i;
      if (k == 1)
        ++r.boundary_faces;
      else if (k == 2) {
        if (faces[i].parity == faces[i + 1].parity) ++r.inconsistent_faces;
      } else
        ++r.non_manifold_faces;
      i = j;
    }
  }
  return r;
}

void require_valid_tetrahedral_mesh(const Tetrahedral_mesh_3& m, bool check_conformity) {
  if (m.points.empty() || m.cells.empty())
    throw Error(Error_code::EMPTY_MESH, "the tetrahedral mesh is empty (" +
                                            std::to_string(m.points.size()) + " vertices, " +
                                            std::to_string(m.cells.size()) + " cells)");
  Mesh_validity_report r = check_tetrahedral_mesh(m, check_conformity);
  if (!r.sizes_consistent)
    throw Error(Error_code::INVALID_MESH,
                "mesh arrays disagree: texture, labels or boundary flags do not "
                "match the number of vertices/cells");
  if (r.bad_indices)
    throw Error(Error_code::INVALID_MESH,
                std::to_string(r.bad_indices) +
                    " cells have a vertex index out of range or repeated");
  if (r.non_finite_points)
    throw Error(Error_code::NON_FINITE_INPUT,
                std::to_string(r.non_finite_points) +
                    " vertices have a NaN or infinite position or texture");
  if (r.degenerate_cells)
    throw Error(Error_code::DEGENERATE_CELL,
                std::to_string(r.degenerate_cells) + " input cells are degenerate (zero volume)");
  if (r.inverted_cells)
    throw Error(Error_code::INVERTED_CELL, std::to_string(r.inverted_cells) +
                                               " input cells are inverted (negative orientation)");
  if (r.non_manifold_faces || r.inconsistent_faces)
    throw Error(Error_code::NON_CONFORMING_MESH, "the mesh is not conforming: " + r.to_string());
}

std::vector<char> compute_boundary_vertices(const Tetrahedral_mesh_3& m) {
  std::vector<char> b(m.points.size(), 0);
  std::vector<Face_entry> faces = sorted_faces(m.cells);
  for (std::size_t i = 0; i < faces.size();) {
    std::size_t j = i + 1;
    while (j < faces.size() && faces[j].key == faces[i].key)
      ++j;
    if (j - i == 1)
      for (Index v : faces[i].key)
        b[v] = 1;
    i = j;
  }
  return b;
}

Tetrahedral_mesh_3 make_grid_tetrahedral_mesh(const Point_3& lo, const Point_3& hi, int nx, int ny,
                                              int nz) {
  if (nx < 2 || ny < 2 || nz < 2)
    throw Error(Error_code::INVALID_PARAMETER,
                "grid resolution must be at least 2 vertices per axis, got " + std::to_string(nx) +
                    "x" + std::to_string(ny) + "x" + std::to_string(nz));
  if (!finite(lo) || !finite(hi) || !((hi - lo).minCoeff() > 0))
    throw Error(Error_code::INVALID_PARAMETER,
                "grid box must be finite with max > min on every axis");
  const double nv = double(nx) * ny * nz;
  if (nv * 6 > double(std::numeric_limits<Index>::max()))
    throw Error(Error_code::INVALID_PARAMETER, "grid too large for 32-bit indices");
  Tetrahedral_mesh_3 m;
  m.points.resize(std::size_t(nv));
  m.is_boundary.assign(std::size_t(nv), 0);
  const Point_3 step((hi[0] - lo[0]) / (nx - 1), (hi[1] - lo[1]) / (ny - 1),
                     (hi[2] - lo[2]) / (nz - 1));
  auto id = [&](int i, int j, int k) { return Index(i + nx * (j + ny * k)); };
  for (int k = 0; k < nz; ++k)
    for (int j = 0; j < ny; ++j)
      for (int i = 0; i < nx; ++i) {
        // exact end points (no accumulated rounding on the max faces)
        Point_3 p(i == nx - 1 ? hi[0] : lo[0] + i * step[0],
                  j == ny - 1 ? hi[1] : lo[1] + j * step[1],
                  k == nz - 1 ? hi[2] : lo[2] + k * step[2]);
        m.points[id(i, j, k)] = p;
        m.is_boundary[id(i, j, k)] =
            (i == 0 || j == 0 || k == 0 || i == nx - 1 || j == ny - 1 || k == nz - 1);
      }
  m.texture = m.points;
  // Kuhn subdivision of every cube (internal/kuhn_split.h)
  m.cells.reserve(std::size_t(nx - 1) * (ny - 1) * (nz - 1) * 6);
  for (int k = 0; k + 1 < nz; ++k)
    for (int j = 0; j + 1 < ny; ++j)
      for (int i = 0; i + 1 < nx; ++i) {
        Index corner[8];
        for (int b = 0; b < 8; ++b)
          corner[b] = id(i + (b & 1), j + ((b >> 1) & 1), k + ((b >> 2) & 1));
        internal::append_kuhn_cells(corner, m.cells);
      }
  return m;
}

} // namespace Lens4D
} // namespace CGAL
