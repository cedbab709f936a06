// Copyright (c) 2026 CGAL_Lens4D developers.
// SPDX-License-Identifier: LGPL-3.0-or-later

#include <CGAL_Lens4D/IO/surface_io.h>
#include <CGAL_Lens4D/internal/kuhn_split.h>
#include <CGAL_Lens4D/polycube_cover.h>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Side_of_triangle_mesh.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/intersections.h>

#include <Eigen/Dense>

#include <cmath>
#include <unordered_map>

namespace CGAL {
namespace Lens4D {

namespace {

typedef CGAL::Exact_predicates_inexact_constructions_kernel K;
typedef CGAL::Surface_mesh<K::Point_3> Cgal_mesh;

constexpr double max_grid_cubes = double(1 << 25); // beyond: an absurd resolution

struct Grid {
  Point_3 origin;
  double h = 0;
  std::array<int, 3> n{{0, 0, 0}};
  std::size_t id(int i, int j, int k) const {
    return std::size_t(i) + n[0] * (std::size_t(j) + std::size_t(n[1]) * k);
  }
  std::size_t size() const { return std::size_t(n[0]) * n[1] * n[2]; }
  bool inside(int i, int j, int k) const {
    return i >= 0 && j >= 0 && k >= 0 && i < n[0] && j < n[1] && k < n[2];
  }
  K::Iso_cuboid_3 box(int i, int j, int k, double eps) const {
    const Point_3 a = origin + h * Point_3(i, j, k) - Point_3::Constant(eps);
    const Point_3 b = origin + h * Point_3(i + 1, j + 1, k + 1) + Point_3::Constant(eps);
    return K::Iso_cuboid_3(K::Point_3(a[0], a[1], a[2]), K::Point_3(b[0], b[1], b[2]));
  }
};

Grid make_grid(const Triangle_surface_3& s, const internal::Cover_options& o) {
  check_triangle_surface(s);
  if (o.resolution < 1 || o.resolution > max_polycube_resolution)
    throw Error(Error_code::INVALID_PARAMETER, "polycube_resolution must be in [1, " +
                                                   std::to_string(max_polycube_resolution) +
                                                   "], got " + std::to_string(o.resolution));
  if (o.layers < 0 || o.layers > 64)
    throw Error(Error_code::INVALID_PARAMETER,
                "polycube_layers must be in [0, 64], got " + std::to_string(o.layers));
  const auto box = bounding_box(s.points);
  const Point_3 extent = box.second - box.first;
  Grid g;
  g.h = extent.maxCoeff() / o.resolution;
  const int margin = o.layers + 1;
  double cubes = 1;
  for (int a = 0; a < 3; ++a) {
    const int inner = std::max(1, int(std::ceil(extent[a] / g.h - 1e-9)));
    g.n[a] = inner + 2 * margin;
    cubes *= g.n[a];
    // centre the surface in the grid along each axis
    g.origin[a] = box.first[a] - 0.5 * (inner * g.h - extent[a]) - margin * g.h;
  }
  if (cubes > max_grid_cubes)
    throw Error(Error_code::INVALID_PARAMETER,
                "polycube grid of " + std::to_string(g.n[0]) + "x" + std::to_string(g.n[1]) + "x" +
                    std::to_string(g.n[2]) + " cubes is too large (more than 2^25 cubes)");
  return g;
}

// 1 for cubes that meet a triangle (closed boxes, slightly enlarged so that a vertex on a cube
// face counts for the cubes on both sides).
std::size_t mark_surface_cubes(const Triangle_surface_3& s, const Grid& g,
                               std::vector<char>& flag) {
  std::size_t count = 0;
  const double eps = 1e-9 * g.h;
  for (const auto& t : s.triangles) {
    Point_3 lo = s.points[t[0]].cwiseMin(s.points[t[1]]).cwiseMin(s.points[t[2]]);
    Point_3 hi = s.points[t[0]].cwiseMax(s.points[t[1]]).cwiseMax(s.points[t[2]]);
    int a[3], b[3];
    for (int d = 0; d < 3; ++d) {
      a[d] = std::max(0, int(std::floor((lo[d] - eps - g.origin[d]) / g.h)));
      b[d] = std::min(g.n[d] - 1, int(std::floor((hi[d] + eps - g.origin[d]) / g.h)));
    }
    const K::Triangle_3 tri(K::Point_3(s.points[t[0]][0], s.points[t[0]][1], s.points[t[0]][2]),
                            K::Point_3(s.points[t[1]][0], s.points[t[1]][1], s.points[t[1]][2]),
                            K::Point_3(s.points[t[2]][0], s.points[t[2]][1], s.points[t[2]][2]));
    const bool degenerate = tri.is_degenerate();
    for (int k = a[2]; k <= b[2]; ++k)
      for (int j = a[1]; j <= b[1]; ++j)
        for (int i = a[0]; i <= b[0]; ++i) {
          char& f = flag[g.id(i, j, k)];
          if (f) continue;
          const bool meets = degenerate ? true : CGAL::do_intersect(tri, g.box(i, j, k, eps));
          if (meets) {
            f = 1;
            ++count;
          }
        }
  }
  return count;
}

bool is_closed(const Triangle_surface_3& s) {
  try {
    check_closed_manifold_surface(s);
    return true;
  } catch (const Error&) {
    return false;
  }
}

std::size_t mark_inside_cubes(const Triangle_surface_3& s, const Grid& g, std::vector<char>& flag) {
  Cgal_mesh m;
  std::vector<Cgal_mesh::Vertex_index> vh;
  for (const Point_3& p : s.points)
    vh.push_back(m.add_vertex(K::Point_3(p[0], p[1], p[2])));
  for (const auto& t : s.triangles)
    m.add_face(vh[t[0]], vh[t[1]], vh[t[2]]);
  CGAL::Side_of_triangle_mesh<Cgal_mesh, K> side(m);
  std::size_t count = 0;
  for (int k = 0; k < g.n[2]; ++k)
    for (int j = 0; j < g.n[1]; ++j)
      for (int i = 0; i < g.n[0]; ++i) {
        char& f = flag[g.id(i, j, k)];
        if (f) continue;
        const Point_3 c = g.origin + g.h * Point_3(i + 0.5, j + 0.5, k + 0.5);
        if (side(K::Point_3(c[0], c[1], c[2])) == CGAL::ON_BOUNDED_SIDE) {
          f = 2;
          ++count;
        }
      }
  return count;
}

void dilate(const Grid& g, std::vector<char>& flag, int layers) {
  for (int l = 0; l < layers; ++l) {
    std::vector<char> next = flag;
    for (int k = 0; k < g.n[2]; ++k)
      for (int j = 0; j < g.n[1]; ++j)
        for (int i = 0; i < g.n[0]; ++i) {
          if (!flag[g.id(i, j, k)]) continue;
          for (int dk = -1; dk <= 1; ++dk)
            for (int dj = -1; dj <= 1; ++dj)
              for (int di = -1; di <= 1; ++di)
                if (g.inside(i + di, j + dj, k + dk) && !next[g.id(i + di, j + dj, k + dk)])
                  next[g.id(i + di, j + dj, k + dk)] = 3;
        }
    flag.swap(next);
  }
}

// Builds the Kuhn-split mesh of the flagged cubes and locates the surface's vertices.
Polycube_cover_3 build_cover(const Triangle_surface_3& s, const Grid& g,
                             const std::vector<char>& flag) {
  Polycube_cover_3 c;
  c.origin = g.origin;
  c.cube_size = g.h;
  c.grid = g.n;
  std::vector<Index> cube_of(g.size(), Index(-1));
  std::unordered_map<std::uint64_t, Index> vertex_of;
  const std::uint64_t nx = std::uint64_t(g.n[0]) + 1, ny = std::uint64_t(g.n[1]) + 1;
  for (int k = 0; k < g.n[2]; ++k)
    for (int j = 0; j < g.n[1]; ++j)
      for (int i = 0; i < g.n[0]; ++i) {
        if (!flag[g.id(i, j, k)]) continue;
        cube_of[g.id(i, j, k)] = Index(c.cubes.size());
        c.cubes.push_back({{i, j, k}});
        Index corner[8];
        for (int b = 0; b < 8; ++b) {
          const int ci = i + (b & 1), cj = j + ((b >> 1) & 1), ck = k + ((b >> 2) & 1);
          const std::uint64_t key = std::uint64_t(ci) + nx * (std::uint64_t(cj) + ny * ck);
          auto it = vertex_of.emplace(key, Index(c.mesh.points.size()));
          if (it.second) c.mesh.points.push_back(g.origin + g.h * Point_3(ci, cj, ck));
          corner[b] = it.first->second;
        }
        internal::append_kuhn_cells(corner, c.mesh.cells);
      }
  if (double(c.mesh.cells.size()) > 0.5 * double(std::numeric_limits<Index>::max()))
    throw Error(Error_code::INVALID_PARAMETER, "polycube cover too large for 32-bit indices");
  c.mesh.texture = c.mesh.points;
  c.mesh.is_boundary = compute_boundary_vertices(c.mesh);
  // locate the vertices: grid cube, then the Kuhn tetrahedron of the local coordinates
  c.vertex_cell.resize(s.points.size());
  c.vertex_barycentric.resize(s.points.size());
  for (std::size_t v = 0; v < s.points.size(); ++v) {
    const Point_3 q = (s.points[v] - g.origin) / g.h;
    int idx[3];
    for (int d = 0; d < 3; ++d)
      idx[d] = std::min(g.n[d] - 1, std::max(0, int(std::floor(q[d]))));
    Index cube = cube_of[g.id(idx[0], idx[1], idx[2])];
    for (int n = 0; n < 27 && cube == Index(-1); ++n) { // rounding at a cube face
      const int i = idx[0] + n % 3 - 1, j = idx[1] + (n / 3) % 3 - 1, k = idx[2] + n / 9 - 1;
      if (g.inside(i, j, k) && cube_of[g.id(i, j, k)] != Index(-1)) {
        cube = cube_of[g.id(i, j, k)];
        idx[0] = i, idx[1] = j, idx[2] = k;
      }
    }
    if (cube == Index(-1))
      throw Error(Error_code::INVALID_MESH, "surface vertex " + std::to_string(v) +
                                                " is in no cube of the cover (internal error)");
    double t[3];
    Point_3 on_cube;
    for (int d = 0; d < 3; ++d) {
      t[d] = std::min(1.0, std::max(0.0, q[d] - idx[d]));
      on_cube[d] = g.origin[d] + g.h * (idx[d] + t[d]);
    }
    double w[4];
    const int which = internal::locate_in_kuhn_cube(t, w);
    c.vertex_cell[v] = Index(6 * cube + which);
    c.vertex_barycentric[v] = {{w[0], w[1], w[2], w[3]}};
    c.max_vertex_cell_distance =
        std::max(c.max_vertex_cell_distance, (on_cube - s.points[v]).norm());
  }
  return c;
}

} // namespace

namespace internal {

Polycube_cover_3 make_polycube_cover(const Triangle_surface_3& s, const Cover_options& o) {
  const Grid g = make_grid(s, o);
  std::vector<char> flag(g.size(), 0);
  const std::size_t on_surface = mark_surface_cubes(s, g, flag);
  const bool closed = is_closed(s);
  const std::size_t inside = closed ? mark_inside_cubes(s, g, flag) : 0;
  dilate(g, flag, o.layers);
  Polycube_cover_3 c = build_cover(s, g, flag);
  c.surface_cubes = on_surface;
  c.inside_cubes = inside;
  c.closed_surface = closed;
  return c;
}

Polycube_cover_3 make_bounding_box_cover(const Triangle_surface_3& s, const Cover_options& o) {
  const Grid g = make_grid(s, o);
  std::vector<char> flag(g.size(), 0);
  const std::size_t on_surface = mark_surface_cubes(s, g, flag);
  // the box of the surface's cubes, dilated
  int lo[3] = {g.n[0], g.n[1], g.n[2]}, hi[3] = {-1, -1, -1};
  for (int k = 0; k < g.n[2]; ++k)
    for (int j = 0; j < g.n[1]; ++j)
      for (int i = 0; i < g.n[0]; ++i)
        if (flag[g.id(i, j, k)]) {
          const int ijk[3] = {i, j, k};
          for (int d = 0; d < 3; ++d) {
            lo[d] = std::min(lo[d], ijk[d] - o.layers);
            hi[d] = std::max(hi[d], ijk[d] + o.layers);
          }
        }
  for (int k = std::max(0, lo[2]); k <= std::min(g.n[2] - 1, hi[2]); ++k)
    for (int j = std::max(0, lo[1]); j <= std::min(g.n[1] - 1, hi[1]); ++j)
      for (int i = std::max(0, lo[0]); i <= std::min(g.n[0] - 1, hi[0]); ++i)
        if (!flag[g.id(i, j, k)]) flag[g.id(i, j, k)] = 3;
  Polycube_cover_3 c = build_cover(s, g, flag);
  c.surface_cubes = on_surface;
  return c;
}

} // namespace internal

Point_3 carried_position(const Polycube_cover_3& cover, const std::vector<Point_3>& points,
                         std::size_t v) {
  const Cell& c = cover.mesh.cells[cover.vertex_cell[v]];
  const auto& w = cover.vertex_barycentric[v];
  return w[0] * points[c[0]] + w[1] * points[c[1]] + w[2] * points[c[2]] + w[3] * points[c[3]];
}

} // namespace Lens4D
} // namespace CGAL
