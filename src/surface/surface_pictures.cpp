// Copyright (c) 2026 CGAL_Lens4D developers.
// SPDX-License-Identifier: LGPL-3.0-or-later

#include <CGAL_Lens4D/IO/surface_pictures.h>

#include <Eigen/Dense>

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>

namespace CGAL {
namespace Lens4D {

namespace {

struct Projector {
  Point_3 right, up, forward, centre;
  double scale;
  int size;
  Projector(const Surface_camera& c) : centre(c.centre), size(c.size) {
    forward = c.direction.normalized();
    right = forward.cross(c.up).normalized();
    up = right.cross(forward);
    scale = c.size / c.extent;
  }
  // pixel x, pixel y, depth (larger is farther)
  Point_3 operator()(const Point_3& p) const {
    const Point_3 d = p - centre;
    return Point_3(0.5 * size + scale * d.dot(right), 0.5 * size - scale * d.dot(up),
                   d.dot(forward));
  }
};

Rgb_colour shade(Rgb_colour c, double light) {
  auto f = [&](std::uint8_t v) { return std::uint8_t(std::min(255.0, v * light)); };
  return Rgb_colour{f(c.r), f(c.g), f(c.b)};
}

} // namespace

Rgb_image render_surface(const Triangle_surface_3& s, const std::vector<Point_3>& points_in,
                         const Surface_camera& camera, const std::vector<Rgb_colour>& colours,
                         const std::vector<char>& outline) {
  const std::vector<Point_3>& points = points_in.empty() ? s.points : points_in;
  if (points.size() != s.points.size() ||
      (!colours.empty() && colours.size() != s.triangles.size()) ||
      (!outline.empty() && outline.size() != s.triangles.size()))
    throw Error(Error_code::INVALID_PARAMETER, "render_surface: sizes do not match the surface");
  if (camera.size < 8 || camera.size > 8192 || !(camera.extent > 0) ||
      !(camera.direction.cross(camera.up).norm() > 0))
    throw Error(Error_code::INVALID_PARAMETER, "render_surface: bad camera");
  const Projector proj(camera);
  const int n = camera.size;
  Rgb_image image(n, n, Rgb_colour{0, 0, 0});
  std::vector<double> depth(std::size_t(n) * n, std::numeric_limits<double>::infinity());
  std::vector<Point_3> q(points.size());
  for (std::size_t v = 0; v < points.size(); ++v)
    q[v] = proj(points[v]);
  const Point_3 light = (-proj.forward + 0.5 * proj.up + 0.3 * proj.right).normalized();
  for (std::size_t t = 0; t < s.triangles.size(); ++t) {
    const auto& f = s.triangles[t];
    const Point_3 nrm = (points[f[1]] - points[f[0]]).cross(points[f[2]] - points[f[0]]);
    if (!(nrm.norm() > 0)) continue;
    const double lambert = 0.25 + 0.75 * std::abs(nrm.normalized().dot(light));
    const Rgb_colour base = colours.empty() ? Rgb_colour{205, 205, 205} : colours[t];
    const Rgb_colour c = shade(base, lambert);
    const Point_3 &a = q[f[0]], &b = q[f[1]], &d = q[f[2]];
    const double area = (b[0] - a[0]) * (d[1] - a[1]) - (b[1] - a[1]) * (d[0] - a[0]);
    if (area == 0) continue;
    const int x0 = std::max(0, int(std::floor(std::min({a[0], b[0], d[0]}))));
    const int x1 = std::min(n - 1, int(std::ceil(std::max({a[0], b[0], d[0]}))));
    const int y0 = std::max(0, int(std::floor(std::min({a[1], b[1], d[1]}))));
    const int y1 = std::min(n - 1, int(std::ceil(std::max({a[1], b[1], d[1]}))));
    for (int y = y0; y <= y1; ++y)
      for (int x = x0; x <= x1; ++x) {
        const double px = x, py = y; // pixel centres at integer coordinates
        const double w1 = ((px - a[0]) * (d[1] - a[1]) - (py - a[1]) * (d[0] - a[0])) / area;
        const double w2 = ((b[0] - a[0]) * (py - a[1]) - (b[1] - a[1]) * (px - a[0])) / area;
        const double w0 = 1 - w1 - w2;
        if (w0 < 0 || w1 < 0 || w2 < 0) continue;
        const double z = w0 * a[2] + w1 * b[2] + w2 * d[2];
        double& zb = depth[std::size_t(y) * n + x];
        if (z < zb) {
          zb = z;
          image.set_pixel(x, y, c);
        }
      }
  }
  if (outline.empty()) return image;
  // patch border edges: an edge of an outlined triangle whose other side is not outlined
  std::map<std::pair<Index, Index>, int> edge_count;
  for (std::size_t t = 0; t < s.triangles.size(); ++t)
    for (int k = 0; k < 3; ++k) {
      Index a = s.triangles[t][k], b = s.triangles[t][(k + 1) % 3];
      if (a > b) std::swap(a, b);
      edge_count[{a, b}] += outline[t] ? 1 : 1000;
    }
  const double bias = 0.01 * camera.extent;
  for (const auto& e : edge_count) {
    if (e.second != 1001 && e.second != 1) continue;
    const Point_3 a = q[e.first.first], b = q[e.first.second];
    const int steps = 1 + int(2 * std::max(std::abs(b[0] - a[0]), std::abs(b[1] - a[1])));
    for (int i = 0; i <= steps; ++i) {
      const Point_3 p = a + (b - a) * (double(i) / steps);
      for (int dy = -1; dy <= 1; ++dy)
        for (int dx = -1; dx <= 1; ++dx) {
          const int x = int(std::lround(p[0])) + dx, y = int(std::lround(p[1])) + dy;
          if (!image.contains(x, y) || (dx && dy)) continue;
          if (p[2] <= depth[std::size_t(y) * n + x] + bias)
            image.set_pixel(x, y, lens_border_colour);
        }
    }
  }
  return image;
}

Rgb_image surface_before_after(const Triangle_surface_3& s, const std::vector<Point_3>& after,
                               const std::vector<double>& triangle_distortion,
                               const std::vector<char>& outline, double distortion_max,
                               const Point_3& close_up_centre, double close_up_radius) {
  if (triangle_distortion.size() != s.triangles.size())
    throw Error(Error_code::INVALID_PARAMETER, "surface_before_after: one distortion per triangle");
  auto box = bounding_box(s.points);
  const auto box_after = bounding_box(after);
  box.first = box.first.cwiseMin(box_after.first);
  box.second = box.second.cwiseMax(box_after.second);
  const Point_3 e = bounding_box(s.points).second - bounding_box(s.points).first;
  int order[3] = {0, 1, 2};
  std::sort(order, order + 3, [&](int x, int y) { return e[x] > e[y]; });
  std::vector<Rgb_colour> heat(s.triangles.size());
  for (std::size_t t = 0; t < heat.size(); ++t)
    heat[t] = triangle_distortion[t] > 0
                  ? heat_colour((triangle_distortion[t] - 1) / (distortion_max - 1))
                  : invalid_value_colour;
  std::vector<Rgb_image> rows;
  const char* axis_name[3] = {"x", "y", "z"};
  for (int view = 0; view < (close_up_radius > 0 ? 3 : 2); ++view) {
    Surface_camera cam;
    cam.centre = 0.5 * (box.first + box.second);
    cam.extent = 1.08 * (box.second - box.first).maxCoeff();
    cam.up = Point_3::Unit(order[0]);
    cam.direction = -Point_3::Unit(order[std::min(view, 1) + 1]);
    if (view == 2) {
      cam.centre = close_up_centre;
      cam.extent = 3 * close_up_radius;
    }
    Rgb_image before = render_surface(s, s.points, cam, {}, outline);
    Rgb_image magnified = render_surface(s, after, cam, {}, outline);
    Rgb_image coloured = render_surface(s, after, cam, heat, outline);
    draw_label(before, 6, 6,
               std::string("before, along -") + axis_name[order[std::min(view, 1) + 1]] +
                   (view == 2 ? ", lens" : ""));
    draw_label(magnified, 6, 6, "after");
    draw_label(coloured, 6, 6, "sigma1/sigma2");
    rows.push_back(hconcat({before, magnified, coloured}, 4, Rgb_colour{60, 60, 60}));
  }
  return add_colour_bar(vconcat(rows, 4, Rgb_colour{60, 60, 60}), 1.0, distortion_max, "s1/s2");
}

} // namespace Lens4D
} // namespace CGAL
