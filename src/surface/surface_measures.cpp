// Copyright (c) 2026 CGAL_Lens4D developers.
// SPDX-License-Identifier: LGPL-3.0-or-later
//
// Measures of a deformed surface: per-triangle conformal distortion, the focus patch's area
// zoom, flips, self-intersections (CGAL PMP), displacement beyond the lens, landmark ratios.

#include <CGAL_Lens4D/surface_lens.h>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Polygon_mesh_processing/self_intersections.h>
#include <CGAL/Surface_mesh.h>

#include <Eigen/Dense>

#include <cmath>

namespace CGAL {
namespace Lens4D {

namespace {

typedef CGAL::Exact_predicates_inexact_constructions_kernel K;
typedef CGAL::Surface_mesh<K::Point_3> Cgal_mesh;

// Pairs of intersecting triangles, or -1 when the triangles do not make a valid face graph.
long count_self_intersections(const std::vector<Point_3>& points,
                              const std::vector<std::array<Index, 3>>& triangles) {
  Cgal_mesh m;
  std::vector<Cgal_mesh::Vertex_index> vh;
  vh.reserve(points.size());
  for (const Point_3& p : points)
    vh.push_back(m.add_vertex(K::Point_3(p[0], p[1], p[2])));
  for (const auto& t : triangles)
    if (m.add_face(vh[t[0]], vh[t[1]], vh[t[2]]) == Cgal_mesh::null_face()) return -1;
  std::vector<std::pair<Cgal_mesh::Face_index, Cgal_mesh::Face_index>> pairs;
  CGAL::Polygon_mesh_processing::self_intersections(m, std::back_inserter(pairs));
  return long(pairs.size());
}

// sigma1 / sigma2 of the affine map from triangle (a, b, c) to (A, B, C); 0 when degenerate.
double triangle_distortion(const Point_3& a, const Point_3& b, const Point_3& c, const Point_3& A,
                           const Point_3& B, const Point_3& C) {
  auto frame = [](const Point_3& p, const Point_3& q, const Point_3& r, Eigen::Matrix2d& E) {
    const Point_3 e1 = q - p, e2 = r - p;
    const double l = e1.norm();
    if (!(l > 0)) return false;
    const Point_3 u = e1 / l;
    const Point_3 n = e1.cross(e2);
    if (!(n.norm() > 0)) return false;
    const Point_3 w = n.normalized().cross(u);
    E << l, e2.dot(u), 0, e2.dot(w);
    return true;
  };
  Eigen::Matrix2d E, F;
  if (!frame(a, b, c, E) || !frame(A, B, C, F)) return 0;
  const Eigen::Matrix2d J = F * E.inverse();
  // singular values of a 2x2 matrix in closed form
  const double s = J.squaredNorm(), d = std::abs(J.determinant());
  const double root = std::sqrt(std::max(0.0, s * s - 4 * d * d));
  const double s1 = std::sqrt(0.5 * (s + root)), s2 = std::sqrt(std::max(0.0, 0.5 * (s - root)));
  return s2 > 0 ? s1 / s2 : 0;
}

Surface_landmarks landmarks(const Triangle_surface_3& s, const std::vector<Point_3>& after,
                            const std::vector<double>& d) {
  Surface_landmarks l;
  const auto box = bounding_box(s.points);
  const Point_3 e = box.second - box.first;
  int order[3] = {0, 1, 2};
  std::sort(order, order + 3, [&](int x, int y) { return e[x] > e[y]; });
  l.height_axis = order[0];
  l.width_axis = order[1];
  const double lo = box.first[l.height_axis], h = e[l.height_axis];
  bool any = false, any_band = false;
  for (std::size_t v = 0; v < s.points.size(); ++v) {
    if (d[v] < 1.0) continue;
    const Point_3& p = s.points[v];
    if (!any) {
      l.bottom = l.top = Index(v);
      any = true;
    }
    if (p[l.height_axis] < s.points[l.bottom][l.height_axis]) l.bottom = Index(v);
    if (p[l.height_axis] > s.points[l.top][l.height_axis]) l.top = Index(v);
    const double t = (p[l.height_axis] - lo) / h;
    if (t < 0.75 || t > 0.85) continue; // the shoulder band
    if (!any_band) {
      l.left = l.right = Index(v);
      any_band = true;
    }
    if (p[l.width_axis] < s.points[l.left][l.width_axis]) l.left = Index(v);
    if (p[l.width_axis] > s.points[l.right][l.width_axis]) l.right = Index(v);
  }
  if (!any || !any_band) return l;
  l.height_before = (s.points[l.top] - s.points[l.bottom]).norm();
  l.width_before = (s.points[l.right] - s.points[l.left]).norm();
  l.height_after = (after[l.top] - after[l.bottom]).norm();
  l.width_after = (after[l.right] - after[l.left]).norm();
  l.ratio_before = l.width_before > 0 ? l.height_before / l.width_before : 0;
  l.ratio_after = l.width_after > 0 ? l.height_after / l.width_after : 0;
  return l;
}

} // namespace

Surface_measures measure_surface_deformation(const Triangle_surface_3& s,
                                             const std::vector<Point_3>& after,
                                             const Lens_set_3& lenses, double focus_fraction) {
  if (after.size() != s.points.size())
    throw Error(Error_code::INVALID_PARAMETER,
                "measure_surface_deformation: " + std::to_string(after.size()) + " positions for " +
                    std::to_string(s.points.size()) + " vertices");
  Surface_measures m;
  const auto box = bounding_box(s.points);
  m.bbox_diagonal = (box.second - box.first).norm();
  std::vector<double> d(s.points.size());
  for (std::size_t v = 0; v < s.points.size(); ++v) {
    d[v] = lenses.normalized_distance(s.points[v]);
    if (d[v] >= 1.0)
      m.max_displacement_beyond_lens =
          std::max(m.max_displacement_beyond_lens, (after[v] - s.points[v]).norm());
  }
  m.triangle_distortion.resize(s.triangles.size());
  m.triangle_region.resize(s.triangles.size());
  double area_before = 0, area_after = 0, focus_sum = 0, context_sum = 0;
  std::size_t context_count = 0;
  for (std::size_t t = 0; t < s.triangles.size(); ++t) {
    const auto& f = s.triangles[t];
    const Point_3 &a = s.points[f[0]], &b = s.points[f[1]], &c = s.points[f[2]];
    const Point_3 &A = after[f[0]], &B = after[f[1]], &C = after[f[2]];
    const Point_3 n0 = (b - a).cross(c - a), n1 = (B - A).cross(C - A);
    const double dc = lenses.normalized_distance((a + b + c) / 3.0);
    const char region = dc < focus_fraction ? 0 : (dc < 1.0 ? 1 : 2);
    m.triangle_region[t] = region;
    const double sigma = triangle_distortion(a, b, c, A, B, C);
    m.triangle_distortion[t] = sigma;
    if (n0.norm() > 0 && n0.dot(n1) < 0) ++m.flipped_triangles;
    if (!(sigma > 0)) {
      if (n0.norm() > 0) ++m.degenerate_triangles;
      continue;
    }
    if (region == 0) {
      ++m.focus_triangles;
      area_before += 0.5 * n0.norm();
      area_after += 0.5 * n1.norm();
      focus_sum += sigma;
    } else if (region == 2) {
      ++context_count;
      context_sum += sigma;
      m.context_distortion_max = std::max(m.context_distortion_max, sigma);
    }
  }
  m.focus_area_zoom = area_before > 0 ? std::sqrt(area_after / area_before) : 0;
  m.focus_distortion_mean = m.focus_triangles ? focus_sum / double(m.focus_triangles) : 0;
  m.context_distortion_mean = context_count ? context_sum / double(context_count) : 0;
  m.self_intersections_before = count_self_intersections(s.points, s.triangles);
  m.self_intersections_after = count_self_intersections(after, s.triangles);
  m.landmarks = landmarks(s, after, d);
  return m;
}

} // namespace Lens4D
} // namespace CGAL
