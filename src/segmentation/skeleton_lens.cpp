// Copyright (c) 2026 CGAL_Lens4D developers.
// SPDX-License-Identifier: LGPL-3.0-or-later
//
// The light part of the segmentation area (no Mesh_3, no skeletonization headers): input
// checks, the skeleton lens and its distance structure, Mesh_3 mesh set-up and conversion
// checks, the volume pipeline on a given mesh, and the zoom of a region.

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

namespace {

double seconds_since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

double mean_spacing(const Volume_3& v) {
  return std::cbrt(v.spacing[0] * v.spacing[1] * v.spacing[2]);
}

[[noreturn]] void fail(Error_code c, const std::string& s) {
  throw Error(c, s);
}

std::string str(const Point_3& p) {
  std::ostringstream s;
  s << std::setprecision(5) << "(" << p[0] << ", " << p[1] << ", " << p[2] << ")";
  return s.str();
}

} // namespace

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

double Region_magnification::linear() const {
  return std::cbrt(volume_ratio());
}

void require_same_grid(const Volume_3& a, const Volume_3& b, const std::string& what) {
  const double scale =
      a.voxel_to_world.topLeftCorner<3, 3>().norm() + a.voxel_to_world.col(3).head<3>().norm();
  if (a.dims != b.dims || (a.voxel_to_world - b.voxel_to_world).norm() > 1e-6 * (1.0 + scale)) {
    std::ostringstream s;
    s << what << ": the volumes are not on the same grid (" << a.dims[0] << "x" << a.dims[1] << "x"
      << a.dims[2] << " vs " << b.dims[0] << "x" << b.dims[1] << "x" << b.dims[2]
      << " voxels, or a different voxel-to-world matrix)";
    fail(Error_code::INVALID_PARAMETER, s.str());
  }
}

std::size_t count_label_voxels(const Volume_3& labels, const std::vector<int>& ids) {
  const std::set<int> want(ids.begin(), ids.end());
  std::size_t n = 0;
  for (double v : labels.data)
    n += want.count(int(std::lround(v))) != 0;
  return n;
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

namespace internal {

void Segmentation_options::validate() const {
  auto bad = [](const char* name, double v, const char* want) {
    std::ostringstream s;
    s << "named parameter " << name << " = " << v << ": must be " << want;
    throw Error(Error_code::INVALID_PARAMETER, s.str());
  };
  if (!(lens_margin >= 0) || !std::isfinite(lens_margin))
    bad("lens_margin", lens_margin, "finite and >= 0 (mm)");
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

// ---- the distance structure of the skeleton lens ---------------------------------------------

class Polyline_distance_3 {
public:
  Polyline_distance_3(const std::vector<std::vector<Point_3>>& polylines, double reach)
      : polylines_(polylines) {
    for (const auto& pl : polylines_)
      for (std::size_t i = 0; i + 1 < pl.size(); ++i) {
        Segment s;
        s.a = pl[i];
        s.d = pl[i + 1] - pl[i];
        const double l2 = s.d.squaredNorm();
        s.inv = l2 > 0 ? 1.0 / l2 : 0.0;
        segs_.push_back(s);
      }
    if (segs_.empty()) fail(Error_code::INVALID_LENS, "the skeleton has no segment");
    // chunks of consecutive segments with their bounding spheres
    const int chunk = 8;
    for (int b = 0; b < int(segs_.size()); b += chunk) {
      const int e = std::min<int>(int(segs_.size()), b + chunk);
      Point_3 lo = segs_[b].a, hi = lo;
      for (int i = b; i < e; ++i)
        for (const Point_3& q : {segs_[i].a, Point_3(segs_[i].a + segs_[i].d)}) {
          lo = lo.cwiseMin(q);
          hi = hi.cwiseMax(q);
        }
      Chunk c{0.5 * (lo + hi), 0, b, e};
      for (int i = b; i < e; ++i)
        c.r = std::max({c.r, (segs_[i].a - c.c).norm(), (segs_[i].a + segs_[i].d - c.c).norm()});
      chunks_.push_back(c);
    }
    // the grid: skeleton box grown by `reach`, cells holding their candidate segments
    Point_3 lo = segs_[0].a, hi = lo;
    for (const Segment& s : segs_) {
      lo = lo.cwiseMin(s.a).cwiseMin(s.a + s.d);
      hi = hi.cwiseMax(s.a).cwiseMax(s.a + s.d);
    }
    lo.array() -= reach;
    hi.array() += reach;
    const Point_3 ext = hi - lo;
    const double budget = std::min(262144.0, std::max(4096.0, 4e7 / double(segs_.size())));
    h_ = std::max(ext.maxCoeff() / 96.0, std::cbrt(ext.prod() / budget));
    if (!(h_ > 0)) h_ = 1.0;
    for (int a = 0; a < 3; ++a)
      n_[a] = std::max(1, int(std::ceil(ext[a] / h_)));
    lo_ = lo;
    const double r = 0.5 * std::sqrt(3.0) * h_;
    const std::size_t ncell = std::size_t(n_[0]) * n_[1] * n_[2];
    begin_.assign(ncell + 1, 0);
    std::vector<double> d2(segs_.size());
    for (int k = 0; k < n_[2]; ++k)
      for (int j = 0; j < n_[1]; ++j)
        for (int i = 0; i < n_[0]; ++i) {
          const Point_3 c = lo_ + h_ * Point_3(i + 0.5, j + 0.5, k + 0.5);
          double best = std::numeric_limits<double>::infinity();
          for (std::size_t s = 0; s < segs_.size(); ++s) {
            d2[s] = seg_d2(segs_[s], c);
            best = std::min(best, d2[s]);
          }
          const double lim = std::sqrt(best) + 2 * r;
          const double lim2 = lim * lim * (1 + 1e-12);
          for (std::size_t s = 0; s < segs_.size(); ++s)
            if (d2[s] <= lim2) cand_.push_back(int(s));
          begin_[cell(i, j, k) + 1] = cand_.size();
        }
  }

  const std::vector<std::vector<Point_3>>& polylines() const { return polylines_; }
  std::size_t number_of_segments() const { return segs_.size(); }

  /// Squared distance to the skeleton; `which` = nearest segment.
  double distance2(const Point_3& p, int* which = nullptr) const {
    double best = std::numeric_limits<double>::infinity();
    int w = 0;
    const Point_3 u = (p - lo_) / h_;
    if (u[0] >= 0 && u[1] >= 0 && u[2] >= 0 && u[0] < n_[0] && u[1] < n_[1] && u[2] < n_[2]) {
      const std::size_t c = cell(int(u[0]), int(u[1]), int(u[2]));
      for (std::size_t q = begin_[c]; q < begin_[c + 1]; ++q) {
        const double d = seg_d2(segs_[cand_[q]], p);
        if (d < best) {
          best = d;
          w = cand_[q];
        }
      }
    } else {
      // far from the skeleton: the chunk nearest by its sphere first, then the others that can
      // still be nearer
      std::size_t first = 0;
      double first_lb = std::numeric_limits<double>::infinity();
      for (std::size_t c = 0; c < chunks_.size(); ++c) {
        const double lb = (p - chunks_[c].c).norm() - chunks_[c].r;
        if (lb < first_lb) {
          first_lb = lb;
          first = c;
        }
      }
      auto scan = [&](const Chunk& ch) {
        for (int s = ch.begin; s < ch.end; ++s) {
          const double d = seg_d2(segs_[s], p);
          if (d < best) {
            best = d;
            w = s;
          }
        }
      };
      scan(chunks_[first]);
      for (std::size_t c = 0; c < chunks_.size(); ++c) {
        if (c == first) continue;
        const double lb = (p - chunks_[c].c).norm() - chunks_[c].r;
        if (lb <= 0 || lb * lb < best) scan(chunks_[c]);
      }
    }
    if (which) *which = w;
    return best;
  }

  Point_3 closest_point(const Point_3& p) const {
    int w = 0;
    distance2(p, &w);
    const Segment& s = segs_[w];
    const double t = std::min(1.0, std::max(0.0, (p - s.a).dot(s.d) * s.inv));
    return s.a + t * s.d;
  }

private:
  struct Segment {
    Point_3 a, d;
    double inv;
  };
  struct Chunk {
    Point_3 c;
    double r;
    int begin, end;
  };
  static double seg_d2(const Segment& s, const Point_3& p) {
    const Point_3 w = p - s.a;
    const double t = std::min(1.0, std::max(0.0, w.dot(s.d) * s.inv));
    return (w - t * s.d).squaredNorm();
  }
  std::size_t cell(int i, int j, int k) const {
    return std::size_t(i) + std::size_t(n_[0]) * (std::size_t(j) + std::size_t(n_[1]) * k);
  }

  std::vector<std::vector<Point_3>> polylines_;
  std::vector<Segment> segs_;
  std::vector<Chunk> chunks_;
  Point_3 lo_;
  double h_ = 1;
  int n_[3] = {1, 1, 1};
  std::vector<std::size_t> begin_;
  std::vector<int> cand_;
};

} // namespace internal

// ---- the skeleton lens -----------------------------------------------------------------------

Skeleton_lens_3::Skeleton_lens_3(const std::vector<std::vector<Point_3>>& polylines, double radius,
                                 const Point_3& centre_hint, const std::string& name)
    : dm_(radius), name_(name) {
  if (!(radius > 0) || !std::isfinite(radius)) {
    std::ostringstream s;
    s << "skeleton lens radius d_m must be finite and > 0, got " << radius;
    fail(Error_code::INVALID_LENS, s.str());
  }
  std::size_t segments = 0;
  for (const auto& pl : polylines) {
    for (const Point_3& p : pl)
      if (!p.allFinite()) fail(Error_code::INVALID_LENS, "a skeleton point is not finite");
    segments += pl.size() > 1 ? pl.size() - 1 : 0;
  }
  if (segments == 0)
    fail(Error_code::INVALID_LENS, "the skeleton is empty (no polyline with two points)");
  if (!centre_hint.allFinite()) fail(Error_code::INVALID_LENS, "the centre hint is not finite");
  index_ = std::make_shared<const internal::Polyline_distance_3>(polylines, 2.0 * radius);
  centre_ = index_->closest_point(centre_hint);
}

double Skeleton_lens_3::distance(const Point_3& p) const {
  return std::sqrt(index_->distance2(p));
}

Point_3 Skeleton_lens_3::closest_point(const Point_3& p) const {
  return index_->closest_point(p);
}

const std::vector<std::vector<Point_3>>& Skeleton_lens_3::polylines() const {
  return index_->polylines();
}

std::string Skeleton_lens_3::description() const {
  std::ostringstream s;
  s << "skeleton" << (name_.empty() ? "" : " " + name_) << ": " << index_->polylines().size()
    << " polylines, " << index_->number_of_segments() << " segments, d_m=" << dm_
    << " mm, centre=" << str(centre_);
  return s.str();
}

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

Skeleton_3 compute_skeleton(const Triangle_surface_3& surface, bool extend_ends,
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
  if (stats) {
    stats->vertices = nv;
    stats->edges = ne;
    stats->polylines = sk.polylines.size();
    stats->extended_ends = extended;
    stats->centring_shift = moved;
    stats->pruned_spurs = pruned;
    stats->seconds = seconds_since(t0);
  }
  return sk;
}

// ---- object boundary ---------------------------------------------------------------------------

namespace internal {

namespace {

struct Object_mask {
  std::vector<unsigned char> in; // per voxel of the volume
  std::array<int, 3> lo{{0, 0, 0}}, hi{{-1, -1, -1}};
  std::size_t count = 0;
  Point_3 centroid = Point_3::Zero();
};

Object_mask object_mask(const Volume_3& labels, const std::vector<int>& ids) {
  check_volume(labels);
  if (ids.empty()) fail(Error_code::INVALID_PARAMETER, "no label id given for the object");
  for (int a = 0; a < 3; ++a)
    if (labels.dims[a] < 2)
      fail(Error_code::INVALID_PARAMETER, "the label volume needs at least 2 voxels on each axis");
  const std::set<int> want(ids.begin(), ids.end());
  std::map<int, std::size_t> count;
  Object_mask m;
  m.in.assign(labels.number_of_voxels(), 0);
  m.lo = labels.dims;
  Eigen::Vector3d sum = Eigen::Vector3d::Zero();
  for (int k = 0; k < labels.dims[2]; ++k)
    for (int j = 0; j < labels.dims[1]; ++j)
      for (int i = 0; i < labels.dims[0]; ++i) {
        const std::size_t idx = labels.index(i, j, k);
        const int l = int(std::lround(labels.data[idx]));
        if (!want.count(l)) continue;
        ++count[l];
        m.in[idx] = 1;
        ++m.count;
        sum += Eigen::Vector3d(i, j, k);
        const int c[3] = {i, j, k};
        for (int a = 0; a < 3; ++a) {
          m.lo[a] = std::min(m.lo[a], c[a]);
          m.hi[a] = std::max(m.hi[a], c[a]);
        }
      }
  for (int id : want)
    if (!count.count(id)) {
      std::ostringstream s;
      s << "label " << id << " is absent from the label volume (" << labels.dims[0] << "x"
        << labels.dims[1] << "x" << labels.dims[2] << " voxels)";
      fail(Error_code::INVALID_PARAMETER, s.str());
    }
  sum /= double(m.count);
  m.centroid = labels.world_of_voxel(sum[0], sum[1], sum[2]);
  return m;
}

// The object must have a voxel whose 6 neighbours are in it (a core one voxel thick at least).
void require_thick(const Volume_3& labels, const Object_mask& m) {
  const int nx = labels.dims[0], ny = labels.dims[1], nz = labels.dims[2];
  for (int k = std::max(1, m.lo[2]); k <= std::min(nz - 2, m.hi[2]); ++k)
    for (int j = std::max(1, m.lo[1]); j <= std::min(ny - 2, m.hi[1]); ++j)
      for (int i = std::max(1, m.lo[0]); i <= std::min(nx - 2, m.hi[0]); ++i) {
        const std::size_t x = labels.index(i, j, k);
        if (m.in[x] && m.in[x - 1] && m.in[x + 1] && m.in[x - nx] && m.in[x + nx] &&
            m.in[x - std::size_t(nx) * ny] && m.in[x + std::size_t(nx) * ny])
          return;
      }
  std::ostringstream s;
  s << "the object (" << m.count
    << " voxels) is too thin to mesh and skeletonize: no voxel has its 6 neighbours in it";
  fail(Error_code::INVALID_LENS, s.str());
}

Triangle_surface_3 boundary_of_mask(const Volume_3& labels, const Object_mask& m,
                                    const Segmentation_options& o, Boundary_statistics* stats) {
  require_thick(labels, m);
  Binary_box box;
  const int pad = 2;
  for (int a = 0; a < 3; ++a) {
    box.lo[a] = m.lo[a] - pad;
    box.n[a] = m.hi[a] - m.lo[a] + 1 + 2 * pad;
  }
  box.mask.assign(std::size_t(box.n[0]) * box.n[1] * box.n[2], 0);
  for (int k = 0; k < box.n[2]; ++k)
    for (int j = 0; j < box.n[1]; ++j)
      for (int i = 0; i < box.n[0]; ++i) {
        const int I = i + box.lo[0], J = j + box.lo[1], K = k + box.lo[2];
        if (I < 0 || J < 0 || K < 0 || I >= labels.dims[0] || J >= labels.dims[1] ||
            K >= labels.dims[2])
          continue;
        box.mask[std::size_t(i) + std::size_t(box.n[0]) * (j + std::size_t(box.n[1]) * k)] =
            m.in[labels.index(I, J, K)];
      }
  const double s = mean_spacing(labels);
  Mesh_3_criteria c;
  c.facet_angle = o.facet_angle > 0 ? o.facet_angle : 25.0;
  c.facet_size = o.facet_size > 0 ? o.facet_size : 2.0 * s;
  c.facet_distance = o.facet_distance > 0 ? o.facet_distance : 0.5 * s;
  c.cell_size = 0;
  c.seed = o.random_seed;
  Boundary_statistics st;
  Triangle_surface_3 surface = mesh_binary_boundary(labels, box, c, &st);
  st.object_voxels = m.count;
  if (stats) *stats = st;
  return surface;
}

} // namespace

Triangle_surface_3 extract_object_boundary(const Volume_3& labels, const std::vector<int>& ids,
                                           const Segmentation_options& o,
                                           Boundary_statistics* stats) {
  const Object_mask m = object_mask(labels, ids);
  return boundary_of_mask(labels, m, o, stats);
}

namespace {

// Volume and centroid enclosed by a closed outward surface.
std::pair<double, Point_3> enclosed_volume(const Triangle_surface_3& s) {
  double v = 0;
  Point_3 c = Point_3::Zero();
  for (const auto& t : s.triangles) {
    const Point_3 &a = s.points[t[0]], &b = s.points[t[1]], &d = s.points[t[2]];
    const double vt = a.dot(b.cross(d)) / 6.0;
    v += vt;
    c += vt * (a + b + d) / 4.0;
  }
  return {v, std::abs(v) > 0 ? Point_3(c / v) : Point_3(c)};
}

Skeleton_lens_result finish_lens(Triangle_surface_3 surface, Skeleton_3 skeleton,
                                 Skeleton_lens_statistics st, const std::vector<Point_3>& voxels,
                                 const Segmentation_options& o,
                                 std::chrono::steady_clock::time_point t0,
                                 const std::string& name) {
  const auto t1 = std::chrono::steady_clock::now();
  // a first lens with a provisional radius gives the distances; d_m follows
  double bmax = 0;
  {
    const Skeleton_lens_3 probe(skeleton.polylines, 1.0, st.object_centroid);
    for (const Point_3& p : surface.points)
      bmax = std::max(bmax, probe.distance(p));
    for (const Point_3& p : voxels)
      st.max_voxel_distance = std::max(st.max_voxel_distance, probe.distance(p));
  }
  st.max_boundary_distance = bmax;
  st.margin = o.lens_margin;
  st.d_m = std::max(bmax, st.max_voxel_distance) + o.lens_margin;
  if (!(st.d_m > 0))
    fail(Error_code::INVALID_LENS, "the object has no extent around its skeleton (d_m = 0)");
  Skeleton_lens_3 lens(skeleton.polylines, st.d_m, st.object_centroid, name);
  st.lens_seconds = seconds_since(t1);
  st.total_seconds = seconds_since(t0);
  if (o.progress)
    *o.progress << "[lens4d] skeleton lens " << std::fixed << std::setprecision(3)
                << st.total_seconds << " s  surface " << st.boundary.vertices << " v / "
                << st.boundary.faces << " f (" << st.boundary.dropped_faces
                << " faces dropped), skeleton " << st.skeleton.vertices << " v / "
                << st.skeleton.polylines << " polylines, d_m " << st.d_m << " mm" << std::endl;
  return Skeleton_lens_result{std::move(lens), st, std::move(surface), std::move(skeleton)};
}

} // namespace

Skeleton_lens_result make_skeleton_lens(const Volume_3& labels, const std::vector<int>& ids,
                                        const Segmentation_options& o) {
  const auto t0 = std::chrono::steady_clock::now();
  const Object_mask m = object_mask(labels, ids);
  Skeleton_lens_statistics st;
  Triangle_surface_3 surface = boundary_of_mask(labels, m, o, &st.boundary);
  Skeleton_3 skeleton =
      compute_skeleton(surface, o.extend_skeleton, &st.skeleton, o.centre_skeleton);
  st.object_centroid = m.centroid;
  st.object_volume =
      double(m.count) * std::abs(labels.voxel_to_world.topLeftCorner<3, 3>().determinant());
  std::vector<Point_3> voxels;
  voxels.reserve(m.count);
  for (int k = m.lo[2]; k <= m.hi[2]; ++k)
    for (int j = m.lo[1]; j <= m.hi[1]; ++j)
      for (int i = m.lo[0]; i <= m.hi[0]; ++i)
        if (m.in[labels.index(i, j, k)]) voxels.push_back(labels.world_of_voxel(i, j, k));
  std::ostringstream name;
  name << "label";
  for (std::size_t i = 0; i < ids.size(); ++i)
    name << (i == 0 ? " " : ",") << ids[i];
  return finish_lens(std::move(surface), std::move(skeleton), st, voxels, o, t0, name.str());
}

Skeleton_lens_result make_skeleton_lens(const Triangle_surface_3& surface,
                                        const Segmentation_options& o) {
  const auto t0 = std::chrono::steady_clock::now();
  Skeleton_lens_statistics st;
  Skeleton_3 skeleton =
      compute_skeleton(surface, o.extend_skeleton, &st.skeleton, o.centre_skeleton);
  st.boundary.vertices = surface.points.size();
  st.boundary.faces = surface.triangles.size();
  st.boundary.components = 1;
  const auto vc = enclosed_volume(surface);
  st.object_volume = std::abs(vc.first);
  st.object_centroid = vc.second;
  return finish_lens(surface, std::move(skeleton), st, {}, o, t0, "surface");
}

// ---- Mesh_3 meshes of labelled volumes ---------------------------------------------------------

Labeled_tetrahedral_mesh make_labeled_tetrahedral_mesh(const Volume_3& labels,
                                                       const Segmentation_options& o) {
  check_volume(labels);
  for (int a = 0; a < 3; ++a)
    if (labels.dims[a] < 2)
      fail(Error_code::INVALID_PARAMETER, "the label volume needs at least 2 voxels on each axis");
  std::set<int> present;
  for (double v : labels.data) {
    const double r = std::round(v);
    if (std::abs(v - r) > 1e-6 || std::abs(r) > 1e9)
      fail(Error_code::INVALID_PARAMETER,
           "the label volume has a non-integer value; it is not a label image");
    present.insert(int(r));
  }
  present.erase(0);
  std::vector<int> keep;
  if (o.mesh_label_ids.empty())
    keep.assign(present.begin(), present.end());
  else {
    const std::set<int> want(o.mesh_label_ids.begin(), o.mesh_label_ids.end());
    for (int id : want) {
      if (id != 0 && !present.count(id))
        fail(Error_code::INVALID_PARAMETER,
             "label " + std::to_string(id) + " (mesh_label_ids) is absent from the label volume");
      if (id != 0) keep.push_back(id);
    }
  }
  if (keep.empty() && !o.mesh_background)
    fail(Error_code::INVALID_PARAMETER, "no label to mesh (the volume has only label 0 and "
                                        "mesh_background is false)");
  const int first = o.mesh_background ? 2 : 1;
  if (keep.size() + first > 65535)
    fail(Error_code::INVALID_PARAMETER, "too many labels to mesh (more than 65533)");
  std::map<int, std::uint16_t> to_index;
  std::vector<int> index_label(keep.size() + first, 0);
  for (std::size_t i = 0; i < keep.size(); ++i) {
    to_index[keep[i]] = std::uint16_t(i + first);
    index_label[i + first] = keep[i];
  }
  std::vector<std::uint16_t> index(labels.number_of_voxels());
  const std::uint16_t bg = o.mesh_background ? 1 : 0;
  for (std::size_t i = 0; i < index.size(); ++i) {
    auto it = to_index.find(int(std::lround(labels.data[i])));
    index[i] = it == to_index.end() ? bg : it->second;
  }
  const double s = mean_spacing(labels);
  Mesh_3_criteria c;
  c.facet_angle = o.facet_angle > 0 ? o.facet_angle : 30.0;
  c.facet_size = o.facet_size > 0 ? o.facet_size : 6.0 * s;
  c.facet_distance = o.facet_distance > 0 ? o.facet_distance : 1.5 * s;
  c.cell_size = o.cell_size > 0 ? o.cell_size : 12.0 * s;
  c.cell_radius_edge_ratio = o.cell_radius_edge_ratio > 0 ? o.cell_radius_edge_ratio : 3.0;
  c.seed = o.random_seed;
  Labeled_tetrahedral_mesh r;
  r.mesh = mesh_labeled_image(labels, index, index_label, c, &r.statistics);
  std::map<int, std::size_t> used;
  for (int l : r.mesh.labels)
    ++used[l];
  for (const auto& lc : used) {
    r.statistics.labels.push_back(lc.first);
    r.statistics.cells_per_label.push_back(lc.second);
  }
  r.statistics.criteria = Labeled_mesh_criteria{c.facet_angle, c.facet_size, c.facet_distance,
                                                c.cell_size, c.cell_radius_edge_ratio};
  // voxel centres covered by no cell
  const Deformation_3 id = make_deformation(labels, r.mesh, nullptr);
  const std::size_t covered = for_each_deformed_voxel(id, [](std::size_t, int, const Point_3&) {});
  r.statistics.outside_voxels = labels.number_of_voxels() - covered;
  if (o.progress)
    *o.progress << "[lens4d] mesh_3      " << std::fixed << std::setprecision(3)
                << r.statistics.seconds << " s  " << r.statistics.vertices << " vertices, "
                << r.statistics.cells << " cells, " << r.statistics.labels.size() << " labels, "
                << r.statistics.outside_voxels << " voxels in no cell" << std::endl;
  return r;
}

// ---- the volume pipeline on a given mesh -------------------------------------------------------

Volume_magnification magnify_volume_on_mesh(const Volume_3& volume, const Tetrahedral_mesh_3& mesh,
                                            const Lens_set_3& lenses, const Options& o) {
  check_volume(volume);
  if (lenses.empty()) fail(Error_code::INVALID_LENS, "magnify_volume_on_mesh: no lens given");
  for (const auto& e : lenses.entries()) {
    const Eigen::Vector3d u = volume.voxel_of_world(e.lens->centre());
    for (int a = 0; a < 3; ++a)
      if (!(u[a] >= -0.5 && u[a] <= volume.dims[a] - 0.5))
        fail(Error_code::INVALID_LENS,
             "the lens centre " + str(e.lens->centre()) + " mm lies outside the volume");
  }
  Volume_magnification r;
  r.mesh = mesh;
  r.result = magnify(mesh, lenses, o);
  r.deformation = make_deformation(volume, mesh, &r.result);
  r.output = resample_volume_keep_outside(volume, r.deformation, o.interpolation, &r.resampling);
  if (o.progress)
    *o.progress << "[lens4d] resample    " << std::fixed << std::setprecision(3)
                << r.resampling.seconds << " s (" << r.resampling.outside_voxels
                << " voxels in no cell keep their value)" << std::endl;
  return r;
}

} // namespace internal

Volume_3 resample_volume_keep_outside(const Volume_3& input, const Deformation_3& d,
                                      Interpolation interpolation, Resampling_statistics* stats) {
  std::vector<int> cell;
  Volume_3 out = resample_volume(input, d, interpolation, 0.0, stats, &cell);
  for (std::size_t i = 0; i < cell.size(); ++i)
    if (cell[i] < 0) out.data[i] = input.data[i];
  return out;
}

// ---- zoom of a region --------------------------------------------------------------------------

Region_magnification measure_region_magnification(const Deformation_3& d,
                                                  const std::function<bool(const Point_3&)>& inside,
                                                  int n) {
  if (n < 1) fail(Error_code::INVALID_PARAMETER, "samples_per_axis must be >= 1");
  if (d.cells.empty() || d.points.size() != d.texture.size())
    fail(Error_code::INVALID_MESH, "the deformation is empty or inconsistent");
  // n^3 cube samples mapped to the simplex by sorting coordinates (measure preserving)
  std::vector<std::array<double, 4>> bary;
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j)
      for (int k = 0; k < n; ++k) {
        double x[3] = {(i + 0.5) / n, (j + 0.5) / n, (k + 0.5) / n};
        std::sort(x, x + 3, std::greater<double>());
        bary.push_back({{1 - x[0], x[0] - x[1], x[1] - x[2], x[2]}});
      }
  Region_magnification r;
  for (const Cell& c : d.cells) {
    const Point_3 *t[4], *p[4];
    for (int k = 0; k < 4; ++k) {
      t[k] = &d.texture[c[k]];
      p[k] = &d.points[c[k]];
    }
    int in = 0;
    for (const auto& b : bary)
      in += inside(b[0] * *t[0] + b[1] * *t[1] + b[2] * *t[2] + b[3] * *t[3]);
    if (!in) continue;
    const double f = double(in) / double(bary.size());
    r.input_volume += f * std::abs(signed_volume(*t[0], *t[1], *t[2], *t[3]));
    r.output_volume += f * std::abs(signed_volume(*p[0], *p[1], *p[2], *p[3]));
    ++r.cells;
  }
  return r;
}

Region_magnification measure_object_magnification(const Deformation_3& d, const Volume_3& labels,
                                                  const std::vector<int>& ids, int n) {
  const std::set<int> want(ids.begin(), ids.end());
  std::vector<char> in(labels.data.size());
  for (std::size_t i = 0; i < in.size(); ++i)
    in[i] = want.count(int(std::lround(labels.data[i]))) != 0;
  const Eigen::Matrix4d W = labels.world_to_voxel();
  return measure_region_magnification(
      d,
      [&](const Point_3& p) {
        const Eigen::Vector3d u = (W * p.homogeneous()).head<3>();
        int q[3];
        for (int a = 0; a < 3; ++a) {
          q[a] = int(std::lround(u[a]));
          if (q[a] < 0 || q[a] >= labels.dims[a]) return false;
        }
        return in[labels.index(q[0], q[1], q[2])] != 0;
      },
      n);
}

bool Skeleton_lens_3::support_box(Point_3& lo, Point_3& hi) const {
  lo = Point_3::Constant(std::numeric_limits<double>::infinity());
  hi = -lo;
  for (const auto& line : polylines())
    for (const Point_3& p : line) {
      lo = lo.cwiseMin(p);
      hi = hi.cwiseMax(p);
    }
  if (!(lo[0] <= hi[0])) return false;
  lo -= Point_3::Constant(dm_);
  hi += Point_3::Constant(dm_);
  return true;
}

} // namespace Lens4D
} // namespace CGAL
