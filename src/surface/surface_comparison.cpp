// Copyright (c) 2026 CGAL_Lens4D developers.
// SPDX-License-Identifier: LGPL-3.0-or-later

#include <CGAL_Lens4D/surface_comparison.h>

#include <CGAL/Simple_cartesian.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/Surface_mesh_deformation.h>

#include <chrono>
#include <cmath>
#include <functional>

namespace CGAL {
namespace Lens4D {

namespace {

typedef CGAL::Simple_cartesian<double> K;
typedef CGAL::Surface_mesh<K::Point_3> Cgal_mesh;

// Secant search of a parameter t (identity at t = t0) for the area zoom `target`.
Surface_comparison_result search(const Triangle_surface_3& s, const Sphere_lens_3& lens,
                                 double target, double focus_fraction, double t0, double t1,
                                 const std::function<std::vector<Point_3>(double)>& deform) {
  const auto start = std::chrono::steady_clock::now();
  if (!(target >= 1 && std::isfinite(target)))
    throw Error(Error_code::INVALID_PARAMETER, "the focus zoom must be finite and >= 1");
  Surface_comparison_result r;
  double t_prev = t0, a_prev = 1.0, t = t1;
  for (int it = 0;; ++it) {
    r.points = deform(t);
    r.measures = measure_surface_deformation(s, r.points, lens, focus_fraction);
    r.parameter = t;
    r.evaluations = it + 1;
    const double a = r.measures.focus_area_zoom;
    if (std::abs(a / target - 1) <= 0.01) break;
    if (it == 11 || !(a != a_prev))
      throw Error(Error_code::MAGNIFICATION_OUT_OF_REACH,
                  "comparison method: focus area zoom " + std::to_string(target) +
                      " not reached (" + std::to_string(a) + ")");
    const double next = t + (t - t_prev) * (target - a) / (a - a_prev);
    t_prev = t;
    a_prev = a;
    t = std::max(t0 + 0.1 * (t - t0), std::min(next, t0 + 3 * (t - t0)));
  }
  r.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return r;
}

} // namespace

std::vector<Point_3> radial_fisheye(const Triangle_surface_3& s, const Sphere_lens_3& lens,
                                    double k) {
  if (!(k > -1) || !std::isfinite(k))
    throw Error(Error_code::INVALID_PARAMETER, "fisheye: k must be finite and > -1");
  std::vector<Point_3> out = s.points;
  const Point_3 c = lens.centre();
  for (Point_3& p : out) {
    const double d = lens.normalized_distance(p);
    if (d >= 1 || d == 0) continue;
    const double g = (k + 1) * d / (k * d + 1);
    p = c + (p - c) * (g / d);
  }
  return out;
}

Surface_comparison_result fisheye_at_focus_zoom(const Triangle_surface_3& s,
                                                const Sphere_lens_3& lens, double focus_zoom,
                                                double focus_fraction) {
  return search(s, lens, focus_zoom, focus_fraction, 0.0, focus_zoom - 1,
                [&](double k) { return radial_fisheye(s, lens, k); });
}

Surface_comparison_result arap_at_focus_zoom(const Triangle_surface_3& s, const Sphere_lens_3& lens,
                                             double focus_zoom, double focus_fraction,
                                             double free_ring) {
  Cgal_mesh m;
  std::vector<Cgal_mesh::Vertex_index> vh;
  for (const Point_3& p : s.points)
    vh.push_back(m.add_vertex(K::Point_3(p[0], p[1], p[2])));
  for (const auto& t : s.triangles)
    if (m.add_face(vh[t[0]], vh[t[1]], vh[t[2]]) == Cgal_mesh::null_face())
      throw Error(Error_code::INVALID_MESH,
                  "ARAP comparison: the surface is not a valid CGAL face graph (non-manifold)");
  typedef CGAL::Surface_mesh_deformation<Cgal_mesh, CGAL::Default, CGAL::Default, CGAL::SRE_ARAP>
      Deformation;
  Deformation deformation(m);
  std::vector<Cgal_mesh::Vertex_index> handles;
  for (std::size_t v = 0; v < s.points.size(); ++v) {
    const double d = lens.normalized_distance(s.points[v]);
    if (d < free_ring) deformation.insert_roi_vertex(vh[v]);
    if (d < focus_fraction) {
      deformation.insert_control_vertex(vh[v]);
      handles.push_back(vh[v]);
    }
  }
  if (handles.empty())
    throw Error(Error_code::INVALID_LENS, "ARAP comparison: no vertex in the focus patch");
  if (!deformation.preprocess())
    throw Error(Error_code::SOLVER_FAILED, "ARAP comparison: CGAL's preprocessing failed");
  deformation.set_iterations(10);
  const Point_3 c = lens.centre();
  return search(s, lens, focus_zoom, focus_fraction, 1.0, focus_zoom, [&](double z) {
    for (Cgal_mesh::Vertex_index v : handles) {
      const Point_3 q = c + z * (s.points[std::size_t(v)] - c);
      deformation.set_target_position(v, K::Point_3(q[0], q[1], q[2]));
    }
    deformation.deform();
    std::vector<Point_3> out(s.points.size());
    for (std::size_t v = 0; v < out.size(); ++v) {
      const K::Point_3& p = m.point(vh[v]);
      out[v] = Point_3(p.x(), p.y(), p.z());
    }
    return out;
  });
}

} // namespace Lens4D
} // namespace CGAL
