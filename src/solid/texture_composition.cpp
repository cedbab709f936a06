// Copyright (c) 2026 CGAL_Lens4D developers.
// SPDX-License-Identifier: LGPL-3.0-or-later
//
// Texture coordinates read from a file, carried through a magnification: the model's own phi
// interpolated at the rest-space position each vertex shows (see compose_texture_coordinates).

#include "../internal/cell_locator.h"

#include <CGAL_Lens4D/Error.h>
#include <CGAL_Lens4D/solid_texture.h>

#include <cmath>
#include <limits>
#include <string>

namespace CGAL {
namespace Lens4D {
namespace {

bool finite(const Point_3& p) {
  return std::isfinite(p[0]) && std::isfinite(p[1]) && std::isfinite(p[2]);
}

void require_finite(const std::vector<Point_3>& v, const char* what) {
  for (std::size_t i = 0; i < v.size(); ++i)
    if (!finite(v[i]))
      throw Error(Error_code::INVALID_PARAMETER, std::string("compose_texture_coordinates: ") +
                                                     what + " of vertex " + std::to_string(i) +
                                                     " is not finite");
}

std::size_t nearest_vertex(const std::vector<Point_3>& points, const Point_3& q) {
  std::size_t best = 0;
  double d = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < points.size(); ++i) {
    const double e = (points[i] - q).squaredNorm();
    if (e < d) {
      d = e;
      best = i;
    }
  }
  return best;
}

} // namespace

std::vector<Point_3> compose_texture_coordinates(const Tetrahedral_mesh_3& rest,
                                                 const std::vector<Point_3>& phi,
                                                 const std::vector<Point_3>& psi,
                                                 Texture_composition_statistics* stats) {
  const std::size_t n = rest.points.size();
  if (phi.size() != n || psi.size() != n)
    throw Error(Error_code::INVALID_MESH, "compose_texture_coordinates: the mesh has " +
                                              std::to_string(n) + " vertices but phi has " +
                                              std::to_string(phi.size()) + " and psi " +
                                              std::to_string(psi.size()));
  if (rest.cells.empty())
    throw Error(Error_code::INVALID_MESH, "compose_texture_coordinates: the mesh has no cell");
  require_finite(phi, "phi");
  require_finite(psi, "psi");
  Texture_composition_statistics st;
  const internal::Cell_locator locator(rest.points, rest.cells);
  std::vector<Point_3> out(n);
  for (std::size_t i = 0; i < n; ++i) {
    if (psi[i] == rest.points[i]) {
      out[i] = phi[i];
      ++st.at_rest;
      continue;
    }
    std::array<double, 4> b;
    const long c = locator.locate(psi[i], b);
    if (c < 0) {
      out[i] = phi[nearest_vertex(rest.points, psi[i])];
      ++st.nearest;
      continue;
    }
    const Cell& k = rest.cells[std::size_t(c)];
    out[i] = b[0] * phi[k[0]] + b[1] * phi[k[1]] + b[2] * phi[k[2]] + b[3] * phi[k[3]];
    ++st.located;
  }
  if (stats) *stats = st;
  return out;
}

} // namespace Lens4D
} // namespace CGAL
