// Copyright (c) 2026 CGAL_Lens4D developers.
// SPDX-License-Identifier: LGPL-3.0-or-later
//
// Closed surfaces of solid models: reading (CGAL::IO::read_polygon_soup) and the checks of
// `prepare_closed_surface()` (CGAL Polygon_mesh_processing).

#include <CGAL_Lens4D/solid_mesh.h>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/IO/polygon_soup_io.h>
#include <CGAL/Polygon_mesh_processing/measure.h>
#include <CGAL/Polygon_mesh_processing/self_intersections.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/boost/graph/helpers.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <map>
#include <unordered_map>

namespace CGAL {
namespace Lens4D {
namespace {

typedef CGAL::Exact_predicates_inexact_constructions_kernel K;
typedef CGAL::Surface_mesh<K::Point_3> Mesh;

Mesh to_surface_mesh(const Triangle_surface_3& s) {
  Mesh m;
  std::vector<Mesh::Vertex_index> v;
  v.reserve(s.points.size());
  for (const Point_3& p : s.points)
    v.push_back(m.add_vertex(K::Point_3(p[0], p[1], p[2])));
  for (const auto& t : s.triangles)
    if (m.add_face(v[t[0]], v[t[1]], v[t[2]]) == Mesh::null_face())
      throw Error(Error_code::SURFACE_NOT_MANIFOLD,
                  "closed surface: a triangle cannot be added to a manifold surface");
  return m;
}

std::string edge_name(Index a, Index b) {
  return "edge (" + std::to_string(a) + ", " + std::to_string(b) + ")";
}

// Edge counts (undirected) and directions: non-manifold, border and orientation checks.
void check_edges(const Triangle_surface_3& s) {
  std::map<std::pair<Index, Index>, std::array<int, 2>> edges; // (min, max) -> (forward, back)
  for (const auto& t : s.triangles)
    for (int k = 0; k < 3; ++k) {
      const Index a = t[k], b = t[(k + 1) % 3];
      auto& e = edges[{std::min(a, b), std::max(a, b)}];
      ++e[a < b ? 0 : 1];
    }
  for (const auto& e : edges)
    if (e.second[0] + e.second[1] > 2)
      throw Error(Error_code::SURFACE_NOT_MANIFOLD,
                  "closed surface: " + edge_name(e.first.first, e.first.second) + " belongs to " +
                      std::to_string(e.second[0] + e.second[1]) + " triangles (non-manifold edge)");
  for (const auto& e : edges)
    if (e.second[0] + e.second[1] == 1)
      throw Error(Error_code::SURFACE_NOT_CLOSED,
                  "closed surface: " + edge_name(e.first.first, e.first.second) +
                      " belongs to one triangle only (the surface has a hole or border)");
  for (const auto& e : edges)
    if (e.second[0] != 1)
      throw Error(Error_code::SURFACE_NOT_ORIENTED,
                  "closed surface: the two triangles of " +
                      edge_name(e.first.first, e.first.second) +
                      " run through it in the same direction (inconsistent orientation)");
}

// A vertex whose triangles form more than one fan (two cones meeting at a point).
void check_fans(const Triangle_surface_3& s) {
  std::vector<std::vector<std::pair<Index, Index>>> around(s.points.size());
  for (const auto& t : s.triangles)
    for (int k = 0; k < 3; ++k)
      around[t[k]].push_back({t[(k + 1) % 3], t[(k + 2) % 3]});
  for (std::size_t v = 0; v < around.size(); ++v) {
    const auto& fan = around[v];
    if (fan.empty()) continue;
    std::unordered_map<Index, Index> next; // closed edges: next[b] = c of triangle (v, b, c)
    for (const auto& bc : fan)
      next[bc.first] = bc.second;
    std::size_t steps = 0;
    Index x = fan[0].first;
    do {
      x = next.at(x);
      ++steps;
    } while (x != fan[0].first && steps <= fan.size());
    if (steps != fan.size())
      throw Error(Error_code::SURFACE_NOT_MANIFOLD,
                  "closed surface: vertex " + std::to_string(v) +
                      " is pinched (its triangles form more than one fan)");
  }
}

} // namespace

double enclosed_volume(const Triangle_surface_3& s) {
  return CGAL::to_double(CGAL::Polygon_mesh_processing::volume(to_surface_mesh(s)));
}

Closed_surface_report prepare_closed_surface(Triangle_surface_3& s) {
  Closed_surface_report r;
  if (s.points.empty() || s.triangles.empty())
    throw Error(Error_code::EMPTY_MESH, "closed surface: no triangle");
  for (const Point_3& p : s.points)
    if (!p.allFinite()) throw Error(Error_code::NON_FINITE_INPUT, "closed surface: NaN point");
  for (const auto& t : s.triangles) {
    for (Index i : t)
      if (i >= s.points.size())
        throw Error(Error_code::INVALID_MESH, "closed surface: vertex index out of range");
    if (t[0] == t[1] || t[1] == t[2] || t[0] == t[2])
      throw Error(Error_code::INVALID_MESH, "closed surface: a triangle repeats a vertex");
  }
  check_edges(s);
  check_fans(s);
  Mesh m = to_surface_mesh(s);
  if (!CGAL::is_closed(m))
    throw Error(Error_code::SURFACE_NOT_CLOSED, "closed surface: CGAL::is_closed is false");
  namespace PMP = CGAL::Polygon_mesh_processing;
  const auto box = bounding_box(s.points);
  const Point_3 ext = box.second - box.first;
  const double box_volume = ext[0] * ext[1] * ext[2];
  double volume = CGAL::to_double(PMP::volume(m));
  if (!(std::abs(volume) > 1e-9 * box_volume))
    throw Error(Error_code::SURFACE_ZERO_VOLUME,
                "closed surface: it encloses no volume (" + std::to_string(volume) +
                    " for a bounding box of " + std::to_string(box_volume) + ")");
  if (PMP::does_self_intersect(m))
    throw Error(Error_code::SURFACE_SELF_INTERSECTS,
                "closed surface: two of its triangles intersect (self-intersection)");
  if (volume < 0) {
    for (auto& t : s.triangles)
      std::swap(t[1], t[2]);
    volume = -volume;
    r.reoriented = true;
  }
  r.vertices = s.points.size();
  r.triangles = s.triangles.size();
  r.volume = volume;
  return r;
}

Triangle_surface_3 read_closed_surface(const std::string& path, Closed_surface_report* report) {
  if (!std::ifstream(path).good())
    throw Error(Error_code::IO_ERROR, "cannot open surface file '" + path + "'");
  std::vector<K::Point_3> pts;
  std::vector<std::vector<std::size_t>> polygons;
  bool ok = false;
  try {
    ok = CGAL::IO::read_polygon_soup(path, pts, polygons);
  } catch (const std::exception&) {
    ok = false;
  }
  if (!ok || pts.empty() || polygons.empty())
    throw Error(Error_code::MALFORMED_FILE,
                "'" + path + "' is not a readable surface (OFF, OBJ, PLY, STL) or has no face");
  Triangle_surface_3 s;
  std::size_t merged = 0, fans = 0;
  std::map<std::array<double, 3>, Index> unique;
  std::vector<Index> remap(pts.size());
  for (std::size_t i = 0; i < pts.size(); ++i) {
    const std::array<double, 3> key{{pts[i].x(), pts[i].y(), pts[i].z()}};
    auto it = unique.find(key);
    if (it == unique.end()) {
      it = unique.emplace(key, Index(s.points.size())).first;
      s.points.push_back(Point_3(key[0], key[1], key[2]));
    } else {
      ++merged;
    }
    remap[i] = it->second;
  }
  for (const auto& f : polygons) {
    if (f.size() < 3)
      throw Error(Error_code::MALFORMED_FILE, "'" + path + "': a face has fewer than 3 corners");
    for (std::size_t i : f)
      if (i >= pts.size())
        throw Error(Error_code::MALFORMED_FILE, "'" + path + "': vertex index out of range");
    if (f.size() > 3) ++fans;
    for (std::size_t k = 1; k + 1 < f.size(); ++k)
      s.triangles.push_back({{remap[f[0]], remap[f[k]], remap[f[k + 1]]}});
  }
  Closed_surface_report r = prepare_closed_surface(s);
  r.merged_points = merged;
  r.triangulated_polygons = fans;
  if (report) *report = r;
  return s;
}

} // namespace Lens4D
} // namespace CGAL
