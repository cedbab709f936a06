// Copyright (c) 2026 CGAL_Lens4D developers.
// SPDX-License-Identifier: LGPL-3.0-or-later
//
// The skeleton of an object: the mean curvature flow skeleton (skeleton.cpp), its pruning,
// centring in the cross-sections and extension of its ends to the surface.

#include "segmentation_common.h"
#include "segmentation_internal.h"

#include <CGAL_Lens4D/Skeleton_lens_3.h>

#include <Eigen/Dense>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <iomanip>
#include <limits>
#include <map>
#include <ostream>
#include <set>
#include <sstream>

namespace CGAL {
namespace Lens4D {

// ---- skeleton ----------------------------------------------------------------------------------

namespace {

// Nearest positive ray parameter of the ray o + t d (|d| = 1) hitting a triangle; inf if none.
double ray_hit(const Triangle_surface_3& s, const Point_3& o, const Point_3& d) {
  double best = std::numeric_limits<double>::infinity();
  for (const auto& t : s.triangles) {
    const Point_3 &a = s.points[t[0]], &b = s.points[t[1]], &c = s.points[t[2]];
    const Point_3 e1 = b - a, e2 = c - a, pv = d.cross(e2);
    const double det = e1.dot(pv);
    if (std::abs(det) < 1e-14 * e1.squaredNorm()) continue;
    const double inv = 1.0 / det;
    const Point_3 tv = o - a;
    const double u = tv.dot(pv) * inv;
    if (u < -1e-9 || u > 1 + 1e-9) continue;
    const Point_3 qv = tv.cross(e1);
    const double v = d.dot(qv) * inv;
    if (v < -1e-9 || u + v > 1 + 1e-9) continue;
    const double tt = e2.dot(qv) * inv;
    if (tt > 1e-9 && tt < best) best = tt;
  }
  return best;
}

// Squared distance from p to the triangle abc (Ericson, Real-Time Collision Detection, 5.1.5).
double triangle_d2(const Point_3& p, const Point_3& a, const Point_3& b, const Point_3& c) {
  const Point_3 ab = b - a, ac = c - a, ap = p - a;
  const double d1 = ab.dot(ap), d2 = ac.dot(ap);
  if (d1 <= 0 && d2 <= 0) return ap.squaredNorm();
  const Point_3 bp = p - b;
  const double d3 = ab.dot(bp), d4 = ac.dot(bp);
  if (d3 >= 0 && d4 <= d3) return bp.squaredNorm();
  const double vc = d1 * d4 - d3 * d2;
  if (vc <= 0 && d1 >= 0 && d3 <= 0) return (ap - (d1 / (d1 - d3)) * ab).squaredNorm();
  const Point_3 cp = p - c;
  const double d5 = ab.dot(cp), d6 = ac.dot(cp);
  if (d6 >= 0 && d5 <= d6) return cp.squaredNorm();
  const double vb = d5 * d2 - d1 * d6;
  if (vb <= 0 && d2 >= 0 && d6 <= 0) return (ap - (d2 / (d2 - d6)) * ac).squaredNorm();
  const double va = d3 * d6 - d5 * d4;
  if (va <= 0 && d4 - d3 >= 0 && d5 - d6 >= 0)
    return (bp - ((d4 - d3) / ((d4 - d3) + (d5 - d6))) * (c - b)).squaredNorm();
  const double den = 1.0 / (va + vb + vc);
  return (ap - (vb * den) * ab - (vc * den) * ac).squaredNorm();
}

// Distance from p to the surface.
double surface_distance(const Triangle_surface_3& s, const Point_3& p) {
  double best = std::numeric_limits<double>::infinity();
  for (const auto& t : s.triangles)
    best = std::min(best, triangle_d2(p, s.points[t[0]], s.points[t[1]], s.points[t[2]]));
  return std::sqrt(best);
}

// The centre of the cross-section of the object through p normal to n (|n| = 1): the area
// centroid of the smallest loop of the slice of `s` by that plane that surrounds p. False when
// no loop surrounds p.
bool cross_section_centre(const Triangle_surface_3& s, const Point_3& p, const Point_3& n,
                          Point_3& centre) {
  const Point_3 u = n.unitOrthogonal(), v = n.cross(u);
  std::vector<double> h(s.points.size());
  for (std::size_t i = 0; i < h.size(); ++i)
    h[i] = n.dot(s.points[i] - p);
  // slice nodes: the crossed edges (vertex pairs), 2D positions, two neighbours each
  std::map<std::pair<Index, Index>, int> node_of;
  std::vector<Eigen::Vector2d> xy;
  std::vector<std::array<int, 2>> adj;
  auto node = [&](Index a, Index b) {
    const auto key = std::make_pair(std::min(a, b), std::max(a, b));
    auto it = node_of.find(key);
    if (it != node_of.end()) return it->second;
    const double f = h[key.first] / (h[key.first] - h[key.second]);
    const Point_3 x = s.points[key.first] + f * (s.points[key.second] - s.points[key.first]) - p;
    xy.emplace_back(u.dot(x), v.dot(x));
    adj.push_back({{-1, -1}});
    node_of.emplace(key, int(xy.size()) - 1);
    return int(xy.size()) - 1;
  };
  auto link = [&](int a, int b) {
    for (int k : {a, b}) {
      const int o = k == a ? b : a;
      if (adj[k][0] < 0)
        adj[k][0] = o;
      else if (adj[k][1] < 0)
        adj[k][1] = o;
    }
  };
  for (const auto& t : s.triangles) {
    int c[2], m = 0;
    for (int k = 0; k < 3 && m < 2; ++k) {
      const Index a = t[k], b = t[(k + 1) % 3];
      if ((h[a] >= 0) != (h[b] >= 0)) c[m++] = node(a, b);
    }
    if (m == 2) link(c[0], c[1]);
  }
  std::vector<char> seen(xy.size(), 0);
  double best_area = std::numeric_limits<double>::infinity();
  Eigen::Vector2d best_c(0, 0);
  for (std::size_t start = 0; start < xy.size(); ++start) {
    if (seen[start]) continue;
    std::vector<int> loop;
    int prev = -1, cur = int(start);
    bool closed = false;
    while (cur >= 0 && !seen[cur]) {
      seen[cur] = 1;
      loop.push_back(cur);
      const int next = adj[cur][0] != prev ? adj[cur][0] : adj[cur][1];
      prev = cur;
      cur = next;
      closed = cur == int(start);
    }
    if (!closed || loop.size() < 3) continue;
    double a2 = 0, cx = 0, cy = 0;
    bool inside = false;
    for (std::size_t i = 0; i < loop.size(); ++i) {
      const Eigen::Vector2d &P = xy[loop[i]], &Q = xy[loop[(i + 1) % loop.size()]];
      const double cr = P[0] * Q[1] - Q[0] * P[1];
      a2 += cr;
      cx += (P[0] + Q[0]) * cr;
      cy += (P[1] + Q[1]) * cr;
      if ((P[1] > 0) != (Q[1] > 0) && P[0] + (0 - P[1]) * (Q[0] - P[0]) / (Q[1] - P[1]) > 0)
        inside = !inside;
    }
    if (!inside || !(std::abs(a2) > 0) || std::abs(a2) >= best_area) continue;
    best_area = std::abs(a2);
    best_c = Eigen::Vector2d(cx, cy) / (3.0 * a2);
  }
  if (!std::isfinite(best_area)) return false;
  centre = p + best_c[0] * u + best_c[1] * v;
  return true;
}

// The point at arclength `a` (clamped) from point i of `pl`, forward (dir = 1) or backward.
Point_3 point_along(const std::vector<Point_3>& pl, std::size_t i, double a, int dir) {
  Point_3 q = pl[i];
  for (std::size_t j = i; dir > 0 ? j + 1 < pl.size() : j > 0; j += dir) {
    const Point_3& b = pl[dir > 0 ? j + 1 : j - 1];
    const double l = (b - q).norm();
    if (l >= a) return q + (l > 0 ? a / l : 0.0) * (b - q);
    a -= l;
    q = b;
  }
  return q;
}

// Removes the flow's spurs: leaf branches (a polyline from a junction to a free end) shorter
// than the object's local radius at their junction, then joins the polylines that meet two by
// two. (The flow leaves such twigs near junctions, e.g. on a straight tube; extended to the
// surface along their own direction they would cross the object sideways.) Returns the number
// of branches removed.
std::size_t prune_spurs(std::vector<std::vector<Point_3>>& pls, const Triangle_surface_3& s) {
  typedef std::array<double, 3> Key;
  auto key = [](const Point_3& p) { return Key{{p[0], p[1], p[2]}}; };
  auto length = [](const std::vector<Point_3>& pl) {
    double l = 0;
    for (std::size_t i = 0; i + 1 < pl.size(); ++i)
      l += (pl[i + 1] - pl[i]).norm();
    return l;
  };
  std::size_t removed = 0;
  for (bool changed = true; changed;) {
    changed = false;
    std::map<Key, int> ends;
    for (const auto& pl : pls) {
      ++ends[key(pl.front())];
      ++ends[key(pl.back())];
    }
    // the spurs, shortest first; never the last polyline
    std::vector<std::pair<double, std::size_t>> spurs;
    for (std::size_t l = 0; l < pls.size(); ++l) {
      const int a = ends[key(pls[l].front())], b = ends[key(pls[l].back())];
      if (!((a == 1 && b >= 3) || (b == 1 && a >= 3))) continue;
      const Point_3& junction = a == 1 ? pls[l].back() : pls[l].front();
      const double len = length(pls[l]);
      if (len < surface_distance(s, junction)) spurs.emplace_back(len, l);
    }
    std::sort(spurs.begin(), spurs.end());
    std::vector<char> drop(pls.size(), 0);
    std::size_t left = pls.size();
    for (const auto& sp : spurs) {
      const auto& pl = pls[sp.second];
      const Key j = ends[key(pl.front())] == 1 ? key(pl.back()) : key(pl.front());
      if (left <= 1 || ends[j] < 3) continue; // the junction lost its other spurs already
      drop[sp.second] = 1;
      --ends[j];
      --left;
      ++removed;
      changed = true;
    }
    std::vector<std::vector<Point_3>> kept;
    for (std::size_t l = 0; l < pls.size(); ++l)
      if (!drop[l]) kept.push_back(std::move(pls[l]));
    pls.swap(kept);
    // join polylines meeting two by two at a point
    for (bool joined = true; joined;) {
      joined = false;
      std::map<Key, std::vector<std::size_t>> at;
      for (std::size_t l = 0; l < pls.size(); ++l) {
        at[key(pls[l].front())].push_back(l);
        if (key(pls[l].back()) != key(pls[l].front())) at[key(pls[l].back())].push_back(l);
      }
      for (const auto& e : at) {
        if (e.second.size() != 2 || e.second[0] == e.second[1]) continue;
        std::vector<Point_3> a = pls[e.second[0]], b = pls[e.second[1]];
        if (key(a.front()) == e.first) std::reverse(a.begin(), a.end());
        if (key(b.back()) == e.first) std::reverse(b.begin(), b.end());
        if (key(a.back()) != e.first || key(b.front()) != e.first) continue; // closed loops
        a.insert(a.end(), b.begin() + 1, b.end());
        pls[e.second[0]] = std::move(a);
        pls.erase(pls.begin() + std::ptrdiff_t(e.second[1]));
        joined = true;
        break;
      }
    }
  }
  return removed;
}

// Moves the skeleton onto the medial ridge: each point that is not a junction goes, within the
// plane normal to the local tangent (taken one local radius back and forth along the polyline),
// to the centre of the object's cross-section there, by at most its distance to the surface
// (it stays inside its own maximal ball); three rounds, each followed by one light smoothing of
// the interior points. Junctions (points shared by polylines) stay where the flow put them, so
// the polylines stay connected. Returns the largest displacement of a point.
double centre_polylines(std::vector<std::vector<Point_3>>& pls, const Triangle_surface_3& s) {
  auto key = [](const Point_3& p) { return std::array<double, 3>{{p[0], p[1], p[2]}}; };
  std::map<std::array<double, 3>, int> uses;
  for (const auto& pl : pls)
    for (const Point_3& p : pl)
      ++uses[key(p)];
  std::vector<std::vector<char>> fixed(pls.size());
  for (std::size_t l = 0; l < pls.size(); ++l) {
    fixed[l].assign(pls[l].size(), 0);
    for (std::size_t i = 0; i < pls[l].size(); ++i)
      fixed[l][i] = uses[key(pls[l][i])] > 1;
  }
  const std::vector<std::vector<Point_3>> original = pls;
  std::vector<std::vector<double>> radius0(pls.size()); // of the flow's points
  for (std::size_t l = 0; l < pls.size(); ++l)
    for (const Point_3& p : pls[l])
      radius0[l].push_back(surface_distance(s, p));
  for (int round = 0; round < 3; ++round) {
    std::vector<std::vector<Point_3>> next = pls;
    for (std::size_t l = 0; l < pls.size(); ++l) {
      const auto& pl = pls[l];
      if (pl.size() < 2) continue;
      for (std::size_t i = 0; i < pl.size(); ++i) {
        if (fixed[l][i]) continue;
        const double d = surface_distance(s, pl[i]);
        if (!(d > 0)) continue;
        Point_3 t = point_along(pl, i, d, 1) - point_along(pl, i, d, -1);
        if (!(t.norm() > 0)) continue;
        t.normalize();
        Point_3 c;
        if (!cross_section_centre(s, pl[i], t, c)) continue;
        Point_3 shift = c - pl[i];
        shift -= shift.dot(t) * t;
        const double m = shift.norm();
        if (m > d) shift *= d / m;
        // in all, a point stays within the maximal ball of the flow's point
        Point_3 q = pl[i] + shift;
        const Point_3 total = q - original[l][i];
        if (total.norm() > radius0[l][i])
          q = original[l][i] + (radius0[l][i] / total.norm()) * total;
        // towards the medial ridge: the distance to the surface must not decrease (it would at
        // a tip, where the cross-section is oblique); else half the move, else none
        for (int half = 0; half < 2; ++half, q = 0.5 * (pl[i] + q))
          if (surface_distance(s, q) >= d) {
            next[l][i] = q;
            break;
          }
      }
      // one light smoothing of the interior points (the ends follow the cross-section alone)
      for (std::size_t i = 1; i + 1 < pl.size(); ++i)
        if (!fixed[l][i]) pls[l][i] = 0.5 * next[l][i] + 0.25 * (next[l][i - 1] + next[l][i + 1]);
      for (std::size_t i : {std::size_t(0), pl.size() - 1})
        if (!fixed[l][i]) pls[l][i] = next[l][i];
    }
  }
  double moved = 0;
  for (std::size_t l = 0; l < pls.size(); ++l)
    for (std::size_t i = 0; i < pls[l].size(); ++i)
      moved = std::max(moved, (pls[l][i] - original[l][i]).norm());
  return moved;
}

// From the leaf end p, heading t (|t| = 1), object radius about r there: steps of r / 4, each
// new point re-centred in its cross-section (by at most half a step, so the heading turns
// gently and follows a bend), until the surface is less than 1.5 steps ahead; the points added,
// the last on the surface. Empty if the surface is not reached within 3 r.
std::vector<Point_3> track_to_surface(const Triangle_surface_3& s, Point_3 p, Point_3 t, double r) {
  std::vector<Point_3> path;
  const double h = 0.25 * r;
  if (!(h > 0)) return path;
  double travelled = 0;
  while (travelled <= 3.0 * r) {
    const double ahead = ray_hit(s, p, t);
    if (!std::isfinite(ahead)) break;
    if (ahead <= 1.5 * h) {
      path.push_back(p + ahead * t);
      return path;
    }
    Point_3 q = p + h * t, c;
    if (cross_section_centre(s, q, t, c)) {
      Point_3 shift = c - q;
      shift -= shift.dot(t) * t;
      if (shift.norm() > 0.5 * h) shift *= 0.5 * h / shift.norm();
      q += shift;
    }
    travelled += (q - p).norm();
    t = (q - p).normalized();
    p = q;
    path.push_back(q);
  }
  return {};
}

// Extends every leaf end of the polylines along its end tangent up to the surface (with
// `track`, following the object's cross-sections: track_to_surface()).
std::size_t extend_leaf_ends(std::vector<std::vector<Point_3>>& pls, const Triangle_surface_3& s,
                             bool track) {
  std::map<std::array<double, 3>, int> ends;
  auto key = [](const Point_3& p) { return std::array<double, 3>{{p[0], p[1], p[2]}}; };
  for (const auto& pl : pls) {
    ++ends[key(pl.front())];
    ++ends[key(pl.back())];
  }
  // interior points of other polylines are not ends: a leaf appears once as an end, nowhere else
  std::set<std::array<double, 3>> interior;
  for (const auto& pl : pls)
    for (std::size_t i = 1; i + 1 < pl.size(); ++i)
      interior.insert(key(pl[i]));
  std::size_t extended = 0;
  for (auto& pl : pls) {
    for (int side = 0; side < 2; ++side) {
      if (pl.size() < 2) break;
      const Point_3 end = side == 0 ? pl.front() : pl.back();
      if (ends[key(end)] != 1 || interior.count(key(end))) continue;
      // local radius: distance from the end to the nearest surface vertex (to the surface)
      double r = std::numeric_limits<double>::infinity();
      if (track)
        r = surface_distance(s, end);
      else
        for (const Point_3& q : s.points)
          r = std::min(r, (q - end).norm());
      double len = 0;
      for (std::size_t i = 0; i + 1 < pl.size(); ++i)
        len += (pl[i + 1] - pl[i]).norm();
      const double back = std::min(0.5 * len, std::max(track ? 0.5 * r : r, 1e-12));
      // the point at arclength `back` from the end
      Point_3 q = end;
      double acc = 0;
      for (std::size_t i = 0; i + 1 < pl.size(); ++i) {
        const Point_3 a = side == 0 ? pl[i] : pl[pl.size() - 1 - i];
        const Point_3 b = side == 0 ? pl[i + 1] : pl[pl.size() - 2 - i];
        const double l = (b - a).norm();
        if (acc + l >= back) {
          q = a + (l > 0 ? (back - acc) / l : 0.0) * (b - a);
          break;
        }
        acc += l;
        q = b;
      }
      Point_3 dir = end - q;
      if (!(dir.norm() > 0)) continue;
      dir.normalize();
      if (track) {
        std::vector<Point_3> path = track_to_surface(s, end, dir, r);
        if (!path.empty()) {
          if (side == 0)
            pl.insert(pl.begin(), path.rbegin(), path.rend());
          else
            pl.insert(pl.end(), path.begin(), path.end());
          ++extended;
          continue;
        }
      }
      const double t = ray_hit(s, end, dir);
      if (!std::isfinite(t) || t > 3.0 * r + 1e-9) continue;
      const Point_3 hit = end + t * dir;
      if (side == 0)
        pl.insert(pl.begin(), hit);
      else
        pl.push_back(hit);
      ++extended;
    }
  }
  return extended;
}

} // namespace

Skeleton_3 internal::compute_skeleton(const Triangle_surface_3& surface, bool extend_ends,
                                      Skeleton_statistics* stats, bool centre) {
  const auto t0 = std::chrono::steady_clock::now();
  check_closed_manifold_surface(surface);
  Skeleton_3 sk;
  std::size_t nv = 0, ne = 0;
  sk.polylines = internal::mcf_skeleton_polylines(surface, &nv, &ne);
  if (sk.number_of_segments() == 0)
    fail(Error_code::INVALID_LENS, "the mean curvature flow skeleton of the surface has no edge "
                                   "(the object is too thin or too small to skeletonize)");
  const std::size_t pruned = centre ? prune_spurs(sk.polylines, surface) : 0;
  const double moved = centre ? centre_polylines(sk.polylines, surface) : 0.0;
  std::size_t extended = extend_ends ? extend_leaf_ends(sk.polylines, surface, centre) : 0;
  // in the order of Skeleton_statistics's members
  if (stats) *stats = {nv, ne, sk.polylines.size(), extended, pruned, moved, seconds_since(t0)};
  return sk;
}

} // namespace Lens4D
} // namespace CGAL
