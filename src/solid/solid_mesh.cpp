// Copyright (c) 2026 CGAL_Lens4D developers.
// SPDX-License-Identifier: LGPL-3.0-or-later
//
// The mesh source for closed surfaces: options, dispatch to TetGen or Mesh_3, conversion to a
// positively oriented `Tetrahedral_mesh_3` and its shape figures.

#include "solid_internal.h"

#include <Eigen/Dense>

#include <chrono>
#include <cmath>
#include <ostream>

namespace CGAL {
namespace Lens4D {

const char* mesher_name(Solid_mesher m) {
  switch (m) {
  case Solid_mesher::TETGEN:
    return "tetgen";
  case Solid_mesher::MESH_3:
    return "mesh3";
  }
  return "unknown";
}

Solid_mesher mesher_from_name(const std::string& name) {
  if (name == "tetgen") return Solid_mesher::TETGEN;
  if (name == "mesh3" || name == "mesh_3") return Solid_mesher::MESH_3;
  throw Error(Error_code::INVALID_PARAMETER, "unknown mesher '" + name + "' (tetgen, mesh3)");
}

double tetrahedral_mesh_volume(const Tetrahedral_mesh_3& m) {
  double v = 0;
  for (const Cell& c : m.cells)
    v += signed_volume(m.points[c[0]], m.points[c[1]], m.points[c[2]], m.points[c[3]]);
  return v;
}

Tetrahedral_mesh_quality tetrahedral_mesh_quality(const Tetrahedral_mesh_3& m) {
  Tetrahedral_mesh_quality q;
  q.min_dihedral_angle = 180;
  static const int edge[6][4] = {{0, 1, 2, 3}, {0, 2, 1, 3}, {0, 3, 1, 2},
                                 {1, 2, 0, 3}, {1, 3, 0, 2}, {2, 3, 0, 1}};
  double sum_ratio = 0;
  for (const Cell& c : m.cells) {
    const Point_3 p[4] = {m.points[c[0]], m.points[c[1]], m.points[c[2]], m.points[c[3]]};
    double shortest = 1e300;
    for (const auto& e : edge) {
      const Point_3 axis = (p[e[1]] - p[e[0]]).normalized();
      Point_3 u = p[e[2]] - p[e[0]], w = p[e[3]] - p[e[0]];
      u -= u.dot(axis) * axis;
      w -= w.dot(axis) * axis;
      const double a = std::atan2(u.cross(w).norm(), u.dot(w)) * 180.0 / M_PI;
      q.min_dihedral_angle = std::min(q.min_dihedral_angle, a);
      q.max_dihedral_angle = std::max(q.max_dihedral_angle, a);
      shortest = std::min(shortest, (p[e[1]] - p[e[0]]).norm());
    }
    Eigen::Matrix3d a;
    Eigen::Vector3d rhs;
    for (int k = 0; k < 3; ++k) {
      a.row(k) = (p[k + 1] - p[0]).transpose();
      rhs[k] = 0.5 * (p[k + 1] - p[0]).squaredNorm();
    }
    const double ratio = a.partialPivLu().solve(rhs).norm() / shortest;
    q.max_radius_edge_ratio = std::max(q.max_radius_edge_ratio, ratio);
    sum_ratio += ratio;
  }
  if (!m.cells.empty()) q.mean_radius_edge_ratio = sum_ratio / double(m.cells.size());
  return q;
}

long locate_in_mesh(const Tetrahedral_mesh_3& m, const Point_3& p) {
  for (std::size_t c = 0; c < m.cells.size(); ++c) {
    const Cell& k = m.cells[c];
    Eigen::Matrix3d a;
    for (int j = 0; j < 3; ++j)
      a.col(j) = m.points[k[j + 1]] - m.points[k[0]];
    const Eigen::Vector3d b = a.partialPivLu().solve(p - m.points[k[0]]);
    if (b.minCoeff() >= -1e-12 && b.sum() <= 1 + 1e-12) return long(c);
  }
  return -1;
}

void require_lenses_inside(const Tetrahedral_mesh_3& m, const Lens_set_3& lenses) {
  if (lenses.empty()) throw Error(Error_code::INVALID_LENS, "no lens");
  for (std::size_t i = 0; i < lenses.size(); ++i)
    if (locate_in_mesh(m, lenses[i].lens->centre()) < 0)
      throw Error(Error_code::INVALID_LENS, "lens " + std::to_string(i) + " (" +
                                                lenses[i].lens->description() +
                                                ") is centred outside the solid model");
}

namespace internal {
namespace {

// The volume of a regular tetrahedron of circumradius r: (4 r / sqrt 6)^3 / (6 sqrt 2).
const double regular_volume_factor = 64.0 / (36.0 * std::sqrt(12.0));

void require_positive_or_default(double v, const char* name) {
  if (!std::isfinite(v) || v == 0)
    throw Error(Error_code::INVALID_PARAMETER,
                std::string(name) + " must be > 0 (or negative for the default)");
}

Tetrahedral_mesh_3 to_tetrahedral_mesh(const Raw_tetrahedra& raw, std::size_t* flipped) {
  Tetrahedral_mesh_3 m;
  std::vector<Index> remap(raw.points.size(), Index(-1));
  for (Cell c : raw.cells) {
    for (Index& i : c) {
      if (i >= raw.points.size())
        throw Error(Error_code::MESHER_FAILED, "the mesher returned an index out of range");
      if (remap[i] == Index(-1)) {
        remap[i] = Index(m.points.size());
        m.points.push_back(raw.points[i]);
      }
      i = remap[i];
    }
    if (signed_volume(m.points[c[0]], m.points[c[1]], m.points[c[2]], m.points[c[3]]) < 0) {
      std::swap(c[2], c[3]);
      ++*flipped;
    }
    m.cells.push_back(c);
  }
  m.texture = m.points;
  m.is_boundary = compute_boundary_vertices(m);
  return m;
}

} // namespace

Solid_mesh_options read_solid_mesh_options_checked(Solid_mesh_options o) {
  if (!(std::isfinite(o.radius_edge_ratio) && o.radius_edge_ratio > 1))
    throw Error(Error_code::INVALID_PARAMETER, "mesh_cell_radius_edge_ratio must be > 1");
  require_positive_or_default(o.max_cell_volume, "mesh_max_cell_volume");
  require_positive_or_default(o.cell_size, "mesh_cell_size");
  require_positive_or_default(o.facet_size, "mesh_facet_size");
  require_positive_or_default(o.facet_distance, "mesh_facet_distance");
  if (!(o.facet_angle > 0 && o.facet_angle <= 30))
    throw Error(Error_code::INVALID_PARAMETER, "mesh_facet_angle must be in (0, 30] degrees");
  if (o.mesher == Solid_mesher::MESH_3 && o.keep_surface_vertices == 1)
    throw Error(Error_code::INVALID_PARAMETER,
                "keep_surface_vertices: Mesh_3 re-samples the surface; use the TETGEN mesher");
  return o;
}

Tetrahedral_mesh_3 make_solid_tetrahedral_mesh(const Triangle_surface_3& surface,
                                               const Solid_mesh_options& given,
                                               Solid_mesh_statistics* stats) {
  Triangle_surface_3 s = surface;
  const Closed_surface_report report = prepare_closed_surface(s);
  Solid_mesh_options o = given;
  const auto box = bounding_box(s.points);
  const double diagonal = (box.second - box.first).norm();
  if (o.cell_size <= 0)
    o.cell_size = o.max_cell_volume > 0 ? std::cbrt(o.max_cell_volume / regular_volume_factor)
                                        : diagonal / 12;
  if (o.max_cell_volume <= 0) o.max_cell_volume = regular_volume_factor * std::pow(o.cell_size, 3);
  if (o.facet_size <= 0) o.facet_size = o.cell_size;
  if (o.facet_distance <= 0) o.facet_distance = diagonal / 1000;
  if (o.keep_surface_vertices < 0) o.keep_surface_vertices = o.mesher == Solid_mesher::TETGEN;
  const auto t0 = std::chrono::steady_clock::now();
  Raw_tetrahedra raw;
  if (o.mesher == Solid_mesher::TETGEN) {
#ifdef CGAL_LENS4D_WITH_TETGEN
    raw = tetgen_tetrahedralize(s, o);
#else
    throw Error(Error_code::UNSUPPORTED_FORMAT,
                "this CGAL_Lens4D was built without TetGen (CMake CGAL_LENS4D_WITH_TETGEN=OFF)");
#endif
  } else {
    raw = mesh_3_tetrahedralize(s, o);
  }
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  std::size_t flipped = 0;
  Tetrahedral_mesh_3 m = to_tetrahedral_mesh(raw, &flipped);
  const Mesh_validity_report check = check_tetrahedral_mesh(m);
  if (!check.is_valid())
    throw Error(Error_code::MESHER_FAILED,
                std::string(mesher_name(o.mesher)) + " made an invalid mesh: " + check.to_string());
  Solid_mesh_statistics st;
  st.mesher = o.mesher;
  st.vertices = m.points.size();
  st.cells = m.cells.size();
  for (char b : m.is_boundary)
    st.boundary_vertices += b != 0;
  st.flipped_cells = flipped;
  st.surface_volume = report.volume;
  st.mesh_volume = tetrahedral_mesh_volume(m);
  st.quality = tetrahedral_mesh_quality(m);
  st.max_cell_volume = o.max_cell_volume;
  st.cell_size = o.cell_size;
  st.seconds = seconds;
  if (o.progress)
    *o.progress << mesher_name(o.mesher) << ": " << st.vertices << " vertices, " << st.cells
                << " cells (" << st.boundary_vertices << " on the surface), min dihedral "
                << st.quality.min_dihedral_angle << " deg, max radius-edge "
                << st.quality.max_radius_edge_ratio << ", " << seconds << " s\n";
  if (stats) *stats = st;
  return m;
}

} // namespace internal
} // namespace Lens4D
} // namespace CGAL
