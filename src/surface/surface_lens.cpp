// Copyright (c) 2026 CGAL_Lens4D developers.
// SPDX-License-Identifier: LGPL-3.0-or-later
//
// The lens on a surface: the support mesh of the cover, the core's magnification on it, the
// surface carried through the texture -> output map, the focus-zoom search.

#include <CGAL_Lens4D/IO/surface_io.h>
#include <CGAL_Lens4D/surface_lens.h>

#include <Eigen/Dense>

#include <chrono>
#include <cmath>

namespace CGAL {
namespace Lens4D {

namespace {

double seconds_since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

// The cover cells with a vertex at normalized distance < support; `cell_map[c]` is the support
// cell of cover cell c (or -1).
void restrict_cover(const Polycube_cover_3& cover, const Lens_set_3& lenses, double support,
                    Surface_magnification_result& r, std::vector<Index>& cell_map) {
  const Tetrahedral_mesh_3& m = cover.mesh;
  std::vector<char> near(m.points.size());
  for (std::size_t v = 0; v < m.points.size(); ++v)
    near[v] = lenses.normalized_distance(m.points[v]) < support;
  std::vector<Index> vertex_map(m.points.size(), Index(-1));
  cell_map.assign(m.cells.size(), Index(-1));
  Tetrahedral_mesh_3& sub = r.support_mesh;
  for (std::size_t c = 0; c < m.cells.size(); ++c) {
    const Cell& cell = m.cells[c];
    if (!(near[cell[0]] || near[cell[1]] || near[cell[2]] || near[cell[3]])) continue;
    Cell out;
    for (int k = 0; k < 4; ++k) {
      Index& v = vertex_map[cell[k]];
      if (v == Index(-1)) {
        v = Index(sub.points.size());
        sub.points.push_back(m.points[cell[k]]);
        r.support_vertex.push_back(cell[k]);
      }
      out[k] = v;
    }
    cell_map[c] = Index(sub.cells.size());
    sub.cells.push_back(out);
  }
  if (sub.cells.empty())
    throw Error(Error_code::INVALID_LENS, "the lens does not reach the surface's cover");
  sub.texture = sub.points;
  sub.is_boundary = compute_boundary_vertices(sub);
}

// Barycentric coordinates of p in the tetrahedron (a, b, c, d).
std::array<double, 4> barycentric(const Point_3& p, const Point_3& a, const Point_3& b,
                                  const Point_3& c, const Point_3& d) {
  Eigen::Matrix3d M;
  M.col(0) = b - a;
  M.col(1) = c - a;
  M.col(2) = d - a;
  const Eigen::Vector3d x = M.partialPivLu().solve(p - a);
  return {{1.0 - x.sum(), x[0], x[1], x[2]}};
}

// Moves the carried surface vertices: each is located in the texture mesh of the support (cells
// binned on the cover's grid by their texture bounding boxes) and mapped to the output.
void carry(const Triangle_surface_3& s, const Polycube_cover_3& cover,
           const std::vector<Index>& cell_map, Surface_magnification_result& r) {
  const std::vector<Cell>& cells = r.support_mesh.cells;
  const std::vector<Point_3>& phi = r.cover.texture;
  const std::vector<Point_3>& out = r.cover.points;
  // the bins: the cubes of the cover's grid over the texture's bounding box only
  const auto box = bounding_box(phi);
  std::array<int, 3> n, first;
  for (int d = 0; d < 3; ++d) {
    first[d] = int(std::floor((box.first[d] - cover.origin[d]) / cover.cube_size));
    n[d] = int(std::floor((box.second[d] - cover.origin[d]) / cover.cube_size)) - first[d] + 1;
  }
  auto bin_of = [&](const Point_3& p, int d) {
    const int i = int(std::floor((p[d] - cover.origin[d]) / cover.cube_size)) - first[d];
    return std::min(n[d] - 1, std::max(0, i));
  };
  std::vector<std::vector<Index>> bins(std::size_t(n[0]) * n[1] * n[2]);
  auto bin_id = [&](int i, int j, int k) {
    return std::size_t(i) + n[0] * (std::size_t(j) + std::size_t(n[1]) * k);
  };
  for (std::size_t c = 0; c < cells.size(); ++c) {
    Point_3 lo = phi[cells[c][0]], hi = lo;
    for (int k = 1; k < 4; ++k) {
      lo = lo.cwiseMin(phi[cells[c][k]]);
      hi = hi.cwiseMax(phi[cells[c][k]]);
    }
    for (int k = bin_of(lo, 2); k <= bin_of(hi, 2); ++k)
      for (int j = bin_of(lo, 1); j <= bin_of(hi, 1); ++j)
        for (int i = bin_of(lo, 0); i <= bin_of(hi, 0); ++i)
          bins[bin_id(i, j, k)].push_back(Index(c));
  }
  r.carried.assign(s.points.size(), 0);
  for (std::size_t v = 0; v < s.points.size(); ++v) {
    if (cell_map[cover.vertex_cell[v]] == Index(-1)) continue; // beyond the support: unmoved
    r.carried[v] = 1;
    const Point_3& p = s.points[v];
    double best = -std::numeric_limits<double>::infinity();
    std::array<double, 4> best_w{{0, 0, 0, 0}};
    Index best_c = cell_map[cover.vertex_cell[v]];
    for (Index c : bins[bin_id(bin_of(p, 0), bin_of(p, 1), bin_of(p, 2))]) {
      const Cell& t = cells[c];
      const auto w = barycentric(p, phi[t[0]], phi[t[1]], phi[t[2]], phi[t[3]]);
      const double worst = std::min(std::min(w[0], w[1]), std::min(w[2], w[3]));
      if (std::isfinite(worst) && worst > best) {
        best = worst;
        best_w = w;
        best_c = c;
        if (worst >= 0) break;
      }
    }
    if (!(best >= -1e-9)) ++r.outside_texture_cells;
    if (!(best > -std::numeric_limits<double>::infinity())) { // no candidate: the cover's cell
      const auto& w = cover.vertex_barycentric[v];
      best_w = {{w[0], w[1], w[2], w[3]}};
    }
    const Cell& t = cells[best_c];
    r.points[v] = best_w[0] * out[t[0]] + best_w[1] * out[t[1]] + best_w[2] * out[t[2]] +
                  best_w[3] * out[t[3]];
  }
}

} // namespace

Sphere_lens_3 surface_vertex_lens(const Triangle_surface_3& s, std::size_t vertex, double radius) {
  if (vertex >= s.points.size())
    throw Error(Error_code::INVALID_PARAMETER, "lens centre vertex " + std::to_string(vertex) +
                                                   " is out of range (the surface has " +
                                                   std::to_string(s.points.size()) + " vertices)");
  return Sphere_lens_3(s.points[vertex], radius);
}

Sphere_lens_3 top_of_surface_lens(const Triangle_surface_3& s, double top_fraction,
                                  double radius_fraction) {
  check_triangle_surface(s);
  if (!(top_fraction > 0 && top_fraction <= 1) || !(radius_fraction > 0))
    throw Error(Error_code::INVALID_PARAMETER, "top_of_surface_lens: bad fractions");
  const auto box = bounding_box(s.points);
  int axis = 0;
  (box.second - box.first).maxCoeff(&axis);
  const double h = box.second[axis] - box.first[axis];
  Point_3 sum = Point_3::Zero();
  std::size_t n = 0;
  for (const Point_3& p : s.points)
    if (p[axis] >= box.second[axis] - top_fraction * h) {
      sum += p;
      ++n;
    }
  return Sphere_lens_3(sum / double(n), radius_fraction * h);
}

namespace internal {

Surface_magnification_result magnify_surface(const Triangle_surface_3& s,
                                             const Polycube_cover_3& cover,
                                             const Lens_set_3& lenses,
                                             const Surface_lens_options& o,
                                             const Core_magnifier& core) {
  const auto t0 = std::chrono::steady_clock::now();
  check_triangle_surface(s);
  if (lenses.empty()) throw Error(Error_code::INVALID_LENS, "no lens given for the surface");
  if (cover.vertex_cell.size() != s.points.size() || cover.mesh.cells.empty())
    throw Error(Error_code::INVALID_PARAMETER, "the cover was not made for this surface (" +
                                                   std::to_string(cover.vertex_cell.size()) +
                                                   " located vertices for " +
                                                   std::to_string(s.points.size()) + ")");
  if (!(o.lens_support >= 1.0) || !std::isfinite(o.lens_support))
    throw Error(Error_code::INVALID_PARAMETER, "lens_support must be finite and >= 1 (lens radii)");
  if (!(o.focus_fraction > 0 && o.focus_fraction <= 1))
    throw Error(Error_code::INVALID_PARAMETER, "focus_fraction must be in (0, 1]");
  if (!(o.focus_zoom == 0 || (o.focus_zoom >= 1 && std::isfinite(o.focus_zoom))))
    throw Error(Error_code::INVALID_PARAMETER, "focus_zoom must be >= 1 (or 0: off)");
  Surface_magnification_result r;
  std::vector<Index> cell_map;
  restrict_cover(cover, lenses, o.lens_support, r, cell_map);
  r.times.restrict = seconds_since(t0);

  auto run = [&](double target) {
    auto t1 = std::chrono::steady_clock::now();
    r.cover = core(r.support_mesh, lenses, target);
    r.times.magnify += seconds_since(t1);
    t1 = std::chrono::steady_clock::now();
    r.points = s.points;
    r.outside_texture_cells = 0;
    carry(s, cover, cell_map, r);
    r.times.carry += seconds_since(t1);
    t1 = std::chrono::steady_clock::now();
    r.measures = measure_surface_deformation(s, r.points, lenses, o.focus_fraction);
    r.times.measure += seconds_since(t1);
    ++r.zoom_evaluations;
    r.core_magnification = target;
  };
  if (o.focus_zoom == 0) {
    run(0);
  } else {
    // secant on the core's target -> the area zoom (first step through the identity, 1 -> 1)
    double m_prev = 1.0, a_prev = 1.0, m = o.focus_zoom;
    for (int it = 0;; ++it) {
      run(m);
      const double a = r.measures.focus_area_zoom;
      if (std::getenv("LENS4D_DEBUG")) std::fprintf(stderr, "target %g -> area %g\n", m, a);
      if (std::abs(a / o.focus_zoom - 1) <= o.zoom_tolerance) break;
      if (it == 9 || !(a > a_prev))
        throw Error(Error_code::MAGNIFICATION_OUT_OF_REACH,
                    "focus area zoom " + std::to_string(o.focus_zoom) + " not reached (" +
                        std::to_string(a) + " at the core's centre zoom " + std::to_string(m) +
                        ", after " + std::to_string(it + 1) + " runs)");
      const double next = m + (m - m_prev) * (o.focus_zoom - a) / (a - a_prev);
      m_prev = m;
      a_prev = a;
      m = std::min(next, 1.0 + 3.0 * (m - 1.0)); // at most three times the step
    }
  }
  r.times.total = seconds_since(t0);
  return r;
}

} // namespace internal
} // namespace Lens4D
} // namespace CGAL
