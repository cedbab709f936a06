// Copyright (c) 2026 CGAL_Lens4D developers.
// SPDX-License-Identifier: LGPL-3.0-or-later
//
// Input checks of the segmentation area: surfaces, grids, option validation.

#include "segmentation_common.h"
#include "segmentation_internal.h"

#include <CGAL_Lens4D/IO/volume_io.h>
#include <CGAL_Lens4D/Skeleton_lens_3.h>
#include <CGAL_Lens4D/object_lenses_cost.h>

#include <Eigen/Dense>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <iomanip>
#include <limits>
#include <map>
#include <unordered_map>
#include <ostream>
#include <set>
#include <sstream>

namespace CGAL {
namespace Lens4D {

// ---- small public helpers --------------------------------------------------------------------

std::size_t Skeleton_3::number_of_vertices() const {
  std::set<std::array<double, 3>> pts;
  for (const auto& pl : polylines)
    for (const Point_3& p : pl)
      pts.insert({{p[0], p[1], p[2]}});
  return pts.size();
}

std::size_t Skeleton_3::number_of_segments() const {
  std::size_t n = 0;
  for (const auto& pl : polylines)
    n += pl.size() > 0 ? pl.size() - 1 : 0;
  return n;
}

void require_same_grid(const Volume_3& a, const Volume_3& b, const std::string& what) {
  if (!a.is_on_grid(b.dims, b.voxel_to_world)) {
    std::ostringstream s;
    s << what << ": the volumes are not on the same grid (" << a.dims[0] << "x" << a.dims[1] << "x"
      << a.dims[2] << " vs " << b.dims[0] << "x" << b.dims[1] << "x" << b.dims[2]
      << " voxels, or a different voxel-to-world matrix)";
    fail(Error_code::INVALID_PARAMETER, s.str());
  }
}

void check_closed_manifold_surface(const Triangle_surface_3& s) {
  if (s.points.empty() || s.triangles.size() < 4)
    fail(Error_code::INVALID_PARAMETER, "the surface is empty (fewer than 4 triangles)");
  for (std::size_t i = 0; i < s.points.size(); ++i)
    if (!s.points[i].allFinite())
      fail(Error_code::INVALID_PARAMETER, "surface point " + std::to_string(i) + " is not finite");
  // directed edges -> count; every undirected edge must be used once in each direction
  std::map<std::pair<Index, Index>, int> directed;
  for (std::size_t f = 0; f < s.triangles.size(); ++f) {
    const auto& t = s.triangles[f];
    for (int k = 0; k < 3; ++k) {
      if (t[k] >= s.points.size())
        fail(Error_code::INVALID_PARAMETER,
             "surface triangle " + std::to_string(f) + " has a vertex index out of range");
      if (t[k] == t[(k + 1) % 3])
        fail(Error_code::INVALID_PARAMETER,
             "surface triangle " + std::to_string(f) + " repeats a vertex");
    }
    for (int k = 0; k < 3; ++k)
      ++directed[{t[k], t[(k + 1) % 3]}];
  }
  for (const auto& e : directed) {
    const auto ab = e.first;
    auto it = directed.find({ab.second, ab.first});
    const int back = it == directed.end() ? 0 : it->second;
    std::ostringstream m;
    m << "the surface is not a closed, oriented 2-manifold: edge (" << ab.first << ", " << ab.second
      << ") is in ";
    if (e.second > 1 || back > 1)
      fail(Error_code::INVALID_PARAMETER,
           m.str() + std::to_string(e.second + back) + " triangles (non-manifold edge)");
    if (back == 0)
      fail(Error_code::INVALID_PARAMETER,
           m.str() + "one triangle only (open surface, a hole or a border)");
  }
  // one fan per vertex: the link edges (b -> c of each triangle at a) form one cycle
  std::vector<std::vector<std::pair<Index, Index>>> link(s.points.size());
  for (const auto& t : s.triangles)
    for (int k = 0; k < 3; ++k)
      link[t[k]].push_back({t[(k + 1) % 3], t[(k + 2) % 3]});
  for (std::size_t v = 0; v < link.size(); ++v) {
    const auto& L = link[v];
    if (L.empty()) continue; // isolated point: harmless
    std::map<Index, Index> next;
    for (const auto& e : L)
      next[e.first] = e.second;
    std::size_t steps = 0;
    Index c = L[0].first;
    do {
      auto it = next.find(c);
      if (it == next.end()) break;
      c = it->second;
      ++steps;
    } while (c != L[0].first && steps <= L.size());
    if (steps != L.size())
      fail(Error_code::INVALID_PARAMETER,
           "the surface is not a 2-manifold: vertex " + std::to_string(v) +
               " is pinched (its triangles form " +
               (steps < L.size() ? std::string("more than one fan") : std::string("no fan")) + ")");
  }
}

// ---- issue 14: the cost of the object lenses, before any is made -----------------------------

std::string check_object_lenses_cost(const Volume_3& labels, const std::vector<int>& ids,
                                     const Volume_read_limits& limits) {
  const std::uint64_t budget =
      limits.maximum_memory ? limits.maximum_memory : default_maximum_memory();
  const std::uint64_t voxels = labels.number_of_voxels();
  const std::uint64_t memory = std::uint64_t(ids.size()) * object_lens_bytes_per_voxel * voxels;
  if (memory / object_lens_bytes_per_voxel / std::max<std::uint64_t>(voxels, 1) != ids.size() ||
      memory > budget)
    throw Error(Error_code::INVALID_PARAMETER,
                "--lens-labels: " + std::to_string(ids.size()) + " object lenses need about " +
                    memory_size_string(memory) + ", " +
                    std::to_string(object_lens_bytes_per_voxel) + " bytes per voxel of the " +
                    std::to_string(voxels) + "-voxel grid each; the memory budget is " +
                    memory_size_string(budget) + " (give fewer labels or raise --max-memory)");
  // the faces between a voxel of an object and a voxel (or the outside) not of that object
  std::unordered_map<int, std::size_t> slot;
  for (int id : ids)
    slot.emplace(id, slot.size() + 1);
  std::vector<std::uint32_t> object(labels.data.size());
  for (std::size_t i = 0; i < object.size(); ++i) {
    const auto it = slot.find(int(std::lround(labels.data[i])));
    object[i] = it == slot.end() ? 0 : std::uint32_t(it->second);
  }
  std::size_t faces = 0;
  const int n[3] = {labels.dims[0], labels.dims[1], labels.dims[2]};
  const std::size_t step[3] = {1, std::size_t(n[0]), std::size_t(n[0]) * std::size_t(n[1])};
  for (int k = 0; k < n[2]; ++k)
    for (int j = 0; j < n[1]; ++j)
      for (int i = 0; i < n[0]; ++i) {
        const std::size_t x = labels.index(i, j, k);
        if (object[x] == 0) continue;
        const int c[3] = {i, j, k};
        for (int a = 0; a < 3; ++a) {
          faces += c[a] == 0 || object[x - step[a]] != object[x];
          faces += c[a] == n[a] - 1 || object[x + step[a]] != object[x];
        }
      }
  if (faces <= object_lenses_maximum_boundary_faces) return "";
  std::ostringstream s;
  s << "--lens-labels: " << ids.size() << " objects with " << faces
    << " boundary voxel faces in all; at most " << object_lenses_maximum_boundary_faces
    << " are meshed and skeletonized in one run (about 0.1 ms of processor time each): give "
       "fewer or smaller labels";
  return s.str();
}

namespace internal {

void Segmentation_options::validate() const {
  auto bad = [](const char* name, double v, const char* want) {
    std::ostringstream s;
    s << "named parameter " << name << " = " << v << ": must be " << want;
    throw Error(Error_code::INVALID_PARAMETER, s.str());
  };
  if (!(lens_margin >= 0) || !std::isfinite(lens_margin))
    bad("lens_margin", lens_margin, "finite and >= 0 (mm)");
  if (!(object_band_width > 0) || !std::isfinite(object_band_width))
    bad("object_band_width", object_band_width, "finite and > 0 (mm)");
  if (!(object_core_margin >= 0) || !std::isfinite(object_core_margin))
    bad("object_core_margin", object_core_margin, "finite and >= 0 (mm)");
  if (!(object_lens_scale > 1) || !std::isfinite(object_lens_scale))
    bad("object_lens_scale", object_lens_scale, "finite and > 1");
  for (double w : object_band_axis_weights)
    if (!(w > 0) || !std::isfinite(w)) bad("object_band_axis_weights", w, "finite and > 0");
  if (!(object_similarity_rings >= 0 && object_similarity_rings <= 16))
    bad("object_similarity_rings", object_similarity_rings, "in [0, 16]");
  if (!(object_lift_height_factor >= 0) || !std::isfinite(object_lift_height_factor))
    bad("object_lift_height_factor", object_lift_height_factor, "finite and >= 0");
  if (object_magnification != 0 &&
      (!(object_magnification > 1) || !std::isfinite(object_magnification)))
    bad("object_magnification", object_magnification, "0 (none) or finite and > 1");
  if (facet_angle != -1 && !(facet_angle > 0 && facet_angle <= 30))
    bad("mesh_facet_angle", facet_angle, "in (0, 30] degrees (or omitted)");
  for (auto p : {std::make_pair("mesh_facet_size", facet_size),
                 std::make_pair("mesh_facet_distance", facet_distance),
                 std::make_pair("mesh_cell_size", cell_size)})
    if (p.second != -1 && !(p.second > 0 && std::isfinite(p.second)))
      bad(p.first, p.second, "finite and > 0 mm (or omitted)");
  if (cell_radius_edge_ratio != -1 &&
      !(cell_radius_edge_ratio >= 2 && cell_radius_edge_ratio < 1e6))
    bad("mesh_cell_radius_edge_ratio", cell_radius_edge_ratio, ">= 2 (or omitted)");
}

} // namespace internal

} // namespace Lens4D
} // namespace CGAL
