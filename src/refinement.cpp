// Copyright (c) 2026 CGAL_Lens4D developers.
// SPDX-License-Identifier: LGPL-3.0-or-later
//
// Longest-edge bisection (Rivara's LEPP) of the cells whose lifted edges are stretched.

#include "internal/dirichlet.h"
#include "internal/stage_clock.h"

#include <CGAL_Lens4D/lens_heights.h>
#include <CGAL_Lens4D/refinement.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <sstream>
#include <unordered_map>
#include <utility>

namespace CGAL {
namespace Lens4D {
namespace internal {

namespace {

typedef std::uint64_t Edge_key;
Edge_key edge_key(Index a, Index b) {
  if (a > b) std::swap(a, b);
  return (Edge_key(a) << 32) | Edge_key(b);
}

// The six edges of a cell, as pairs of positions in it.
constexpr int kEdges[6][2] = {{0, 1}, {0, 2}, {0, 3}, {1, 2}, {1, 3}, {2, 3}};
const int kMaximumRounds = 64;
const double kShortestCurved =
    0.25; // edges shorter than this times their rest length: no curvature

struct Edge {
  Index a = 0, b = 0;
  double length = -1; // 4D
};

// Strict total order of edges: by 4D length, ties by the vertex pair (so that a longest-edge
// propagation path is deterministic and ends).
bool longer(const Edge& f, const Edge& e) {
  if (f.length != e.length) return f.length > e.length;
  return edge_key(f.a, f.b) > edge_key(e.a, e.b);
}

// The mesh being refined, with what the bisection needs: the vertices' cells, the edges' rest
// lengths, the heights and the lenses that give new vertices theirs.
class Refiner {
public:
  Refiner(Tetrahedral_mesh_3& m, std::vector<double>& h, std::vector<std::array<Index, 2>>& edges,
          const Lens_set_3& lenses, const Options& o)
      : m_(m), h_(h), edges_(edges), lenses_(lenses), o_(o), incident_(m.points.size()),
        kink_(profile_has_rim_kink(o.profile, o.shape)), ratio_(o.refinement_stretch_ratio),
        curvature_(o.refinement_curvature) {
    rest_.reserve(m.cells.size() * 2);
    for (std::size_t c = 0; c < m.cells.size(); ++c) {
      const Cell& t = m.cells[c];
      for (int k = 0; k < 4; ++k)
        incident_[t[k]].push_back(Index(c));
      for (const auto& e : kEdges)
        rest_.emplace(edge_key(t[e[0]], t[e[1]]), (m.points[t[e[0]]] - m.points[t[e[1]]]).norm());
    }
  }

  double length4(Index a, Index b) const {
    const double dh = h_[a] - h_[b];
    return std::sqrt((m_.points[a] - m_.points[b]).squaredNorm() + dh * dh);
  }
  double rest(Index a, Index b) const { return rest_.at(edge_key(a, b)); }
  double stretch(Index a, Index b) const { return length4(a, b) / rest(a, b); }

  // The lens's height at the midpoint of edge ab (kept: a bisection of ab gives it to the new
  // vertex, and the curvature criterion asks for it every round).
  double midpoint_height(Index a, Index b) {
    const auto it = mid_h_.find(edge_key(a, b));
    if (it != mid_h_.end()) return it->second;
    const Point_3 p = 0.5 * (m_.points[a] + m_.points[b]);
    const double h = compute_lens_heights({p}, lenses_, o_.profile, o_.lens_height, o_.shape)[0];
    mid_h_.emplace(edge_key(a, b), h);
    return h;
  }

  // Curvature of the lift along edge ab: the distance of the lifted midpoint from the lifted
  // chord, |h(m) - (h_a + h_b) / 2|, over the edge's 3D length (about h'' L / 8: the error of
  // the piecewise-linear lift's slope on the edge). Edges across a profile kink do not count:
  // their deviation is the kink's, which the kink rule keeps; nor do edges shorter than a
  // quarter of their rest length (the paper profile's cone tip at the centre, d = 0, is never
  // resolved: without this floor it was split until the cell cap, into degenerate cells).
  double curvature(Index a, Index b) {
    const double length = (m_.points[a] - m_.points[b]).norm();
    if (length < kShortestCurved * rest(a, b)) return 0; // a cusp or kink: never flat enough
    const double dev = std::abs(midpoint_height(a, b) - 0.5 * (h_[a] + h_[b]));
    if (dev == 0 || crosses_kink(a, b)) return 0;
    return dev / length;
  }

  // Whether cell c is marked: an edge stretched beyond the ratio R (when R > 0) or an edge
  // whose lift is curved beyond the curvature threshold (when it is > 0).
  bool marked(Index c) {
    if (ratio_ > 0 && cell_stretch(c) > ratio_) return true;
    if (!(curvature_ > 0)) return false;
    const Cell& t = m_.cells[c];
    for (const auto& e : kEdges)
      if (curvature(t[e[0]], t[e[1]]) > curvature_) return true;
    return false;
  }

  // Largest stretch of the cell's edges.
  double cell_stretch(Index c) const {
    const Cell& t = m_.cells[c];
    double s = 0;
    for (const auto& e : kEdges)
      s = std::max(s, stretch(t[e[0]], t[e[1]]));
    return s;
  }

  Edge longest_edge(Index c) const {
    const Cell& t = m_.cells[c];
    Edge best;
    for (const auto& e : kEdges) {
      const Edge f{t[e[0]], t[e[1]], length4(t[e[0]], t[e[1]])};
      if (best.length < 0 || longer(f, best)) best = f;
    }
    return best;
  }

  void cells_around(Index a, Index b, std::vector<Index>& out) const {
    out.clear();
    for (Index c : incident_[a]) {
      const Cell& t = m_.cells[c];
      if (t[0] == b || t[1] == b || t[2] == b || t[3] == b) out.push_back(c);
    }
  }

  // The terminal edge of the longest-edge propagation path of cell c: from its longest edge,
  // move to the longest edge of a cell around it while that one is longer.
  Edge terminal_edge(Index c) {
    Edge e = longest_edge(c);
    for (;;) { // ends: the order is strict and the mesh does not change meanwhile
      cells_around(e.a, e.b, around_);
      bool moved = false;
      for (Index n : around_) {
        const Edge f = longest_edge(n);
        if (longer(f, e)) {
          e = f;
          moved = true;
          break;
        }
      }
      if (!moved) return e;
    }
  }

  // Whether edge ab lies on a face of one cell only (its cells are in `around`).
  bool on_boundary_face(Index a, Index b, const std::vector<Index>& around) const {
    std::vector<std::pair<Index, int>> third; // opposite vertex of a face a b k, times seen
    for (Index c : around)
      for (Index k : m_.cells[c]) {
        if (k == a || k == b) continue;
        auto it = std::find_if(third.begin(), third.end(),
                               [k](const std::pair<Index, int>& x) { return x.first == k; });
        if (it == third.end())
          third.emplace_back(k, 1);
        else
          ++it->second;
      }
    for (const auto& x : third)
      if (x.second == 1) return true;
    return false;
  }

  // Bisects edge ab: a new vertex at its midpoint, every cell around it split in two.
  void bisect(Index a, Index b, const std::vector<Index>& around) {
    const Index v = Index(m_.points.size());
    const Point_3 p = 0.5 * (m_.points[a] + m_.points[b]);
    const bool boundary = m_.is_boundary[a] && m_.is_boundary[b] && on_boundary_face(a, b, around);
    m_.points.push_back(p);
    m_.texture.push_back(0.5 * (m_.texture[a] + m_.texture[b]));
    m_.is_boundary.push_back(boundary ? 1 : 0);
    h_.push_back(midpoint_height(a, b));
    mid_h_.erase(edge_key(a, b));
    incident_.emplace_back();
    edges_.push_back({a, b});
    const double l = rest(a, b);
    rest_.erase(edge_key(a, b));
    rest_[edge_key(a, v)] = l;
    rest_[edge_key(v, b)] = l;
    for (Index c : around) {
      Cell t = m_.cells[c];
      for (Index k : t)
        if (k != a && k != b) rest_[edge_key(v, k)] = 0.5 * (rest(a, k) + rest(b, k));
      // cell c keeps a (b replaced by v), the new cell keeps b (a replaced by v): each is half
      // of c, with its orientation
      Cell u = t;
      for (int k = 0; k < 4; ++k) {
        if (t[k] == b) t[k] = v;
        if (u[k] == a) u[k] = v;
      }
      const Index n = Index(m_.cells.size());
      m_.cells[c] = t;
      m_.cells.push_back(u);
      if (!m_.labels.empty()) m_.labels.push_back(m_.labels[c]);
      std::vector<Index>& ib = incident_[b];
      *std::find(ib.begin(), ib.end(), c) = n;
      for (Index k : u)
        if (k != b) incident_[k].push_back(n);
      incident_[v].push_back(c);
    }
  }

  // Whether segment ab meets the rim d = 1 of a lens whose profile's slope jumps there (its
  // ends or its midpoint on either side of the rim: the lift has a kink inside the edge).
  bool crosses_kink(Index a, Index b) const {
    if (!kink_) return false;
    const Point_3 m = 0.5 * (m_.points[a] + m_.points[b]);
    for (const auto& e : lenses_.entries()) {
      const bool ia = e.lens->normalized_distance(m_.points[a]) < 1;
      const bool ib = e.lens->normalized_distance(m_.points[b]) < 1;
      const bool im = e.lens->normalized_distance(m) < 1;
      if (ia != ib || ia != im) return true;
    }
    return false;
  }

  // One round: each marked cell (still marked when its turn comes) bisects the terminal edge
  // of its propagation path, unless that edge crosses a profile kink (the cell is left as it
  // is). False when the cap stopped it.
  bool round(const std::vector<Index>& cells, std::size_t cap, std::size_t& bisected) {
    for (Index c : cells) {
      if (!marked(c)) continue;
      const Edge e = terminal_edge(c);
      if (crosses_kink(e.a, e.b)) continue; // a kink is not resolved: its wall would fold
      cells_around(e.a, e.b, around_);
      if (m_.cells.size() + around_.size() > cap) return false;
      bisect(e.a, e.b, around_);
      ++bisected;
    }
    return true;
  }

  // The marked cells (`marked`); `largest`: the largest stretch of an edge.
  std::vector<Index> marked_cells(double* largest) {
    std::vector<Index> out;
    double s_max = 1;
    for (std::size_t c = 0; c < m_.cells.size(); ++c) {
      s_max = std::max(s_max, cell_stretch(Index(c)));
      if (marked(Index(c))) out.push_back(Index(c));
    }
    if (largest) *largest = s_max;
    return out;
  }

private:
  Tetrahedral_mesh_3& m_;
  std::vector<double>& h_;
  std::vector<std::array<Index, 2>>& edges_;
  const Lens_set_3& lenses_;
  const Options& o_;
  std::vector<std::vector<Index>> incident_;
  std::unordered_map<Edge_key, double> rest_;
  std::unordered_map<Edge_key, double> mid_h_; // lens height at an edge's midpoint
  std::vector<Index> around_;
  bool kink_;                // the profile's slope jumps at the rim (profile_has_rim_kink)
  double ratio_, curvature_; // the criteria (0: that one is off)
};

} // namespace

void validate_refinement_options(const Options& o) {
  const double r = o.refinement_stretch_ratio, k = o.refinement_curvature;
  if (!(k >= 0) || !std::isfinite(k)) {
    std::ostringstream s;
    s << "parameter refinement_curvature = " << k
      << " is invalid: it must be finite and >= 0 (a midpoint deviation over an edge length)";
    throw Error(std::isnan(k) ? Error_code::NON_FINITE_INPUT : Error_code::INVALID_PARAMETER,
                s.str());
  }
  if (r == 0 && k > 0) return; // the curvature criterion alone
  if (!(r > 1) || !std::isfinite(r)) {
    std::ostringstream s;
    s << "parameter refinement_stretch_ratio = " << r
      << " is invalid: it must be finite and > 1 (a 4D edge length over its rest length)";
    throw Error(std::isnan(r) ? Error_code::NON_FINITE_INPUT : Error_code::INVALID_PARAMETER,
                s.str());
  }
}

Refinement_result refine_stretched_cells(const Tetrahedral_mesh_3& mesh, const Lens_set_3& lenses,
                                         const Options& o) {
  const Time_point t0 = now();
  validate_refinement_options(o);
  require_valid_tetrahedral_mesh(mesh, /*check_conformity=*/false);
  Refinement_result r;
  r.mesh = mesh;
  if (!r.mesh.has_boundary_flags()) r.mesh.is_boundary = boundary_flags_or_compute(mesh);
  r.heights = compute_lens_heights(mesh.points, lenses, o.profile, o.lens_height, o.shape);
  Refinement_statistics& s = r.statistics;
  s.stretch_ratio = o.refinement_stretch_ratio;
  s.curvature = o.refinement_curvature;
  s.cells_before = mesh.cells.size();
  s.vertices_before = mesh.points.size();
  s.maximum_cells =
      o.refinement_maximum_cells > 0 ? o.refinement_maximum_cells : 4 * mesh.cells.size();
  Refiner refiner(r.mesh, r.heights, r.bisected_edges, lenses, o);
  std::vector<Index> marked = refiner.marked_cells(&s.largest_stretch_before);
  s.marked_cells = marked.size();
  while (!marked.empty()) {
    const std::size_t before = s.bisected_edges;
    if (s.rounds == kMaximumRounds || !refiner.round(marked, s.maximum_cells, s.bisected_edges)) {
      s.reached_cap = true;
      break;
    }
    if (s.bisected_edges == before) break; // every marked cell ends at a kink
    ++s.rounds;
    marked = refiner.marked_cells(nullptr);
  }
  s.stretched_cells_left = refiner.marked_cells(&s.largest_stretch_after).size();
  s.cells_after = r.mesh.cells.size();
  s.vertices_after = r.mesh.points.size();
  s.seconds = seconds_since(t0);
  return r;
}

} // namespace internal
} // namespace Lens4D
} // namespace CGAL
