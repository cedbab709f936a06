// Copyright (c) 2026 CGAL_Lens4D developers.
// SPDX-License-Identifier: LGPL-3.0-or-later
//
// Slices, projections, heat maps, contours and the voxel-to-pixel mapping they share.

#include "pictures_internal.h"

#include <algorithm>
#include <cmath>
#include <iterator>
#include <limits>
#include <sstream>

namespace CGAL {
namespace Lens4D {

namespace pictures_internal {

void fail(Error_code code, const std::string& message) {
  throw Error(code, message);
}

void check_range(double lo, double hi, const char* what) {
  if (!(std::isfinite(lo) && std::isfinite(hi) && lo < hi)) {
    std::ostringstream os;
    os << "pictures: " << what << " (" << lo << ", " << hi << ") must be finite with low < high";
    fail(Error_code::INVALID_PARAMETER, os.str());
  }
}

namespace {

void check_volume_data(const Volume_3& v) {
  if (v.dims[0] < 1 || v.dims[1] < 1 || v.dims[2] < 1)
    fail(Error_code::INVALID_PARAMETER, "pictures: the volume has a dimension < 1");
  if (v.data.size() != v.number_of_voxels())
    fail(Error_code::INVALID_PARAMETER, "pictures: the volume has " +
                                            std::to_string(v.data.size()) + " values for " +
                                            std::to_string(v.number_of_voxels()) + " voxels");
  for (int a = 0; a < 3; ++a)
    if (!(std::isfinite(v.spacing[a]) && v.spacing[a] > 0))
      fail(Error_code::INVALID_PARAMETER, "pictures: the volume has a spacing that is not > 0");
}

// The pixel size (mm) of a view of a volume whose longest side is `longest` mm, for a view whose
// finest in-plane spacing is `finest`: `finest` (one pixel per voxel along the finer axis),
// unless the longest side would then have more than panel_maximum_pixels (the size must not
// depend on the spacing ratio: a 1e-4 x 100 mm grid would make gigapixel pictures).
double panel_pixel_size(double longest, double finest) {
  return longest / finest > panel_maximum_pixels ? longest / panel_maximum_pixels : finest;
}

double longest_side(const Volume_3& v) {
  double longest = 0;
  for (int a = 0; a < 3; ++a)
    longest = std::max(longest, v.dims[a] * v.spacing[a]);
  return longest;
}

// The world axis (0, 1, 2) a voxel axis mainly points to, and whether it points to its negative
// side.
void dominant_direction(const Volume_3& v, int voxel_axis, int& world_axis, bool& negative) {
  const Eigen::Vector3d d = v.voxel_to_world.block<3, 1>(0, voxel_axis);
  world_axis = 0;
  for (int a = 1; a < 3; ++a)
    if (std::abs(d[a]) > std::abs(d[world_axis])) world_axis = a;
  negative = d[world_axis] < 0;
}

} // namespace

void Plane_mapping::plane_of_pixel(int x, int y, double& u, double& v) const {
  const double ud = (x + 0.5) * nu / width - 0.5;
  const double vd = (height - 1 - y + 0.5) * nv / height - 0.5;
  u = flip_u ? (nu - 1) - ud : ud;
  v = flip_v ? (nv - 1) - vd : vd;
}

void Plane_mapping::pixel_of_plane(double u, double v, double& x, double& y) const {
  const double ud = flip_u ? (nu - 1) - u : u;
  const double vd = flip_v ? (nv - 1) - v : v;
  x = (ud + 0.5) * width / nu - 0.5;
  y = (height - 1) - ((vd + 0.5) * height / nv - 0.5);
}

Plane_mapping plane_mapping(const Volume_3& v, int axis) {
  if (axis < 0 || axis > 2)
    fail(Error_code::INVALID_PARAMETER,
         "pictures: axis " + std::to_string(axis) + " is not 0, 1 or 2");
  check_volume_data(v);
  Plane_mapping m;
  m.axis = axis;
  m.u_axis = axis == 0 ? 1 : 0;
  m.v_axis = axis == 2 ? 1 : 2;
  m.nu = v.dims[m.u_axis];
  m.nv = v.dims[m.v_axis];
  const double su = v.spacing[m.u_axis], sv = v.spacing[m.v_axis];
  // one scale for the three views of a volume: decided on its longest side
  const double pixel = panel_pixel_size(longest_side(v), std::min(su, sv));
  m.width = std::max(1, int(std::lround(m.nu * su / pixel)));
  m.height = std::max(1, int(std::lround(m.nv * sv / pixel)));
  static const char positive[] = "RAS", negative_letter[] = "LPI";
  int wu, wv;
  dominant_direction(v, m.u_axis, wu, m.flip_u);
  dominant_direction(v, m.v_axis, wv, m.flip_v);
  m.right = positive[wu];
  m.left = negative_letter[wu];
  m.up = positive[wv];
  m.down = negative_letter[wv];
  return m;
}

double Plane::sample(double u, double v) const {
  u = std::clamp(u, 0.0, double(nu - 1));
  v = std::clamp(v, 0.0, double(nv - 1));
  const int u0 = std::min(int(std::floor(u)), nu - 1), v0 = std::min(int(std::floor(v)), nv - 1);
  const int u1 = std::min(u0 + 1, nu - 1), v1 = std::min(v0 + 1, nv - 1);
  const double fu = u - u0, fv = v - v0;
  const double a = at(u0, v0), b = at(u1, v0), c = at(u0, v1), d = at(u1, v1);
  if (std::isfinite(a) && std::isfinite(b) && std::isfinite(c) && std::isfinite(d))
    return (1 - fv) * ((1 - fu) * a + fu * b) + fv * ((1 - fu) * c + fu * d);
  return at(fu < 0.5 ? u0 : u1, fv < 0.5 ? v0 : v1);
}

namespace {
int voxel_of(int axis, int a, int u_axis, int u, int v_axis, int v, int w) {
  // The coordinate along `axis` of the voxel at plane position (u, v) and depth w.
  return axis == a ? w : (u_axis == a ? u : (v_axis == a ? v : 0));
}
} // namespace

Plane extract_slice(const Volume_3& vol, const Plane_mapping& m, int index) {
  if (index < 0 || index >= vol.dims[m.axis])
    fail(Error_code::INVALID_PARAMETER, "pictures: slice index " + std::to_string(index) +
                                            " is outside [0, " + std::to_string(vol.dims[m.axis]) +
                                            ")");
  Plane p;
  p.nu = m.nu;
  p.nv = m.nv;
  p.values.resize(std::size_t(p.nu) * p.nv);
  for (int v = 0; v < p.nv; ++v)
    for (int u = 0; u < p.nu; ++u) {
      const int i = voxel_of(m.axis, 0, m.u_axis, u, m.v_axis, v, index);
      const int j = voxel_of(m.axis, 1, m.u_axis, u, m.v_axis, v, index);
      const int k = voxel_of(m.axis, 2, m.u_axis, u, m.v_axis, v, index);
      p.values[std::size_t(u) + std::size_t(p.nu) * v] = vol(i, j, k);
    }
  return p;
}

Plane project(const Volume_3& vol, const Plane_mapping& m, bool maximum) {
  Plane p;
  p.nu = m.nu;
  p.nv = m.nv;
  p.values.assign(std::size_t(p.nu) * p.nv, std::numeric_limits<double>::quiet_NaN());
  // Walk the volume in memory order and fold every voxel into its ray: ray (i, j, k) is at
  // i * si + j * sj + k * sk in the plane (the stride of the projected axis is 0).
  const std::size_t nu = std::size_t(p.nu);
  std::size_t stride[3] = {0, 0, 0};
  stride[m.u_axis] = 1;
  stride[m.v_axis] = nu;
  const double* value = vol.data.data();
  double* rays = p.values.data();
  const auto fold = [maximum](double x, double& out) {
    if (!std::isfinite(x)) return;
    if (std::isnan(out) || (maximum ? x > out : x < out)) out = x;
  };
  for (int k = 0; k < vol.dims[2]; ++k)
    for (int j = 0; j < vol.dims[1]; ++j) {
      double* row = rays + stride[1] * std::size_t(j) + stride[2] * std::size_t(k);
      if (stride[0] == 0) // one ray for the whole row
        for (int i = 0; i < vol.dims[0]; ++i)
          fold(*value++, *row);
      else
        for (int i = 0; i < vol.dims[0]; ++i)
          fold(*value++, row[i]);
    }
  return p;
}

namespace {
// Throws unless `image` has the size of the pictures along m.axis of the volume named `what`.
void require_picture_grid(const Rgb_image& image, const Plane_mapping& m, const std::string& what) {
  if (image.width == m.width && image.height == m.height) return;
  fail(Error_code::INVALID_PARAMETER,
       "pictures: the picture is " + std::to_string(image.width) + " x " +
           std::to_string(image.height) + " pixels but the " + what + "'s pictures along axis " +
           std::to_string(m.axis) + " are " + std::to_string(m.width) + " x " +
           std::to_string(m.height) + ": the " + what + " is not on the picture's grid");
}
} // namespace

std::vector<double> sample_pixels(const Plane& p, const Plane_mapping& m) {
  std::vector<double> out(std::size_t(m.width) * m.height);
  for (int y = 0; y < m.height; ++y)
    for (int x = 0; x < m.width; ++x) {
      double u, v;
      m.plane_of_pixel(x, y, u, v);
      out[std::size_t(x) + std::size_t(m.width) * y] = p.sample(u, v);
    }
  return out;
}

void contour_on_picture(Rgb_image& image, const Plane& p, const Plane_mapping& m, double level,
                        Rgb_colour colour) {
  if (!std::isfinite(level))
    fail(Error_code::INVALID_PARAMETER, "pictures: the contour level is not finite");
  require_picture_grid(image, m, "field");
  const std::vector<double> f = sample_pixels(p, m);
  std::vector<char> on(f.size(), 0);
  const auto mark = [&](std::size_t a, std::size_t b) {
    const double fa = f[a], fb = f[b];
    if (!std::isfinite(fa) || !std::isfinite(fb)) return;
    if ((fa < level) == (fb < level)) return;
    on[std::abs(fa - level) <= std::abs(fb - level) ? a : b] = 1;
  };
  const std::size_t w = std::size_t(m.width);
  for (int y = 0; y < m.height; ++y)
    for (int x = 0; x < m.width; ++x) {
      const std::size_t a = std::size_t(x) + w * y;
      if (x + 1 < m.width) mark(a, a + 1);
      if (y + 1 < m.height) mark(a, a + w);
    }
  for (int y = 0; y < m.height; ++y)
    for (int x = 0; x < m.width; ++x)
      if (on[std::size_t(x) + w * y]) image.set_pixel(x, y, colour);
}

} // namespace pictures_internal

using namespace pictures_internal;

namespace {

Rgb_image gray_picture(const Plane& p, const Plane_mapping& m, double lo, double hi) {
  const std::vector<double> values = sample_pixels(p, m);
  Rgb_image image(m.width, m.height);
  for (int y = 0; y < m.height; ++y)
    for (int x = 0; x < m.width; ++x) {
      const double value = values[std::size_t(x) + std::size_t(m.width) * y];
      if (!std::isfinite(value)) {
        image.set_pixel(x, y, invalid_value_colour);
        continue;
      }
      const double t = std::clamp((value - lo) / (hi - lo), 0.0, 1.0);
      const auto g = std::uint8_t(std::lround(255.0 * t));
      image.set_pixel(x, y, Rgb_colour{g, g, g});
    }
  return image;
}

struct Ramp_point {
  double t;
  double r, g, b;
};
// A perceptually ordered ramp close to matplotlib's viridis, from nine control points
// (monotone lightness, dark violet -> blue -> teal -> green -> yellow).
const Ramp_point ramp[] = {{0.000, 68, 1, 84},    {0.125, 71, 44, 123},  {0.250, 59, 82, 139},
                           {0.375, 44, 114, 142}, {0.500, 33, 145, 140}, {0.625, 39, 173, 129},
                           {0.750, 92, 200, 99},  {0.875, 170, 220, 50}, {1.000, 253, 231, 37}};

} // namespace

Rgb_image::Rgb_image(int w, int h, Rgb_colour fill) : width(w), height(h) {
  if (w < 0 || h < 0)
    fail(Error_code::INVALID_PARAMETER,
         "Rgb_image: negative size " + std::to_string(w) + " x " + std::to_string(h));
  rgb.resize(3 * std::size_t(w) * std::size_t(h));
  for (std::size_t i = 0; i < rgb.size(); i += 3) {
    rgb[i] = fill.r;
    rgb[i + 1] = fill.g;
    rgb[i + 2] = fill.b;
  }
}

namespace {

// percentile_window() by counting when every value is an integer of a range of at most 2^16
// (uint8 and int16 volumes such as ch2): the same order statistics as the sort below, without
// copying and partially sorting 7 M doubles. Returns false (nothing set) otherwise.
bool integer_percentile_window(const Volume_3& v, double lo, double hi,
                               std::pair<double, double>& window) {
  if (v.data.empty()) return false;
  double vmin = v.data[0], vmax = v.data[0];
  for (double x : v.data) {
    if (!(std::abs(x) < 1e9) || x != double((long long)x)) return false; // NaN, inf, fractions
    vmin = std::min(vmin, x);
    vmax = std::max(vmax, x);
  }
  if (vmax - vmin > 65535) return false;
  std::vector<std::size_t> count(std::size_t(vmax - vmin) + 1, 0);
  for (double x : v.data)
    ++count[std::size_t(x - vmin)];
  // the value of rank r (0-based) in sorted order
  const auto ranked = [&](std::size_t r) {
    std::size_t seen = 0;
    for (std::size_t b = 0; b < count.size(); ++b) {
      seen += count[b];
      if (r < seen) return vmin + double(b);
    }
    return vmax;
  };
  const std::size_t n = v.data.size();
  const auto quantile = [&](double q) {
    const double pos = q * double(n - 1);
    const std::size_t i = std::size_t(std::floor(pos));
    const double a = ranked(i);
    if (i + 1 >= n) return a;
    return a + (pos - double(i)) * (ranked(i + 1) - a);
  };
  const double a = quantile(lo), b = quantile(hi);
  window = a < b ? std::make_pair(a, b) : std::make_pair(a - 0.5, a + 0.5);
  return true;
}

} // namespace

std::pair<double, double> percentile_window(const Volume_3& v, double lo, double hi) {
  if (!(lo >= 0 && lo < hi && hi <= 1))
    fail(Error_code::INVALID_PARAMETER, "percentile_window: the quantiles must satisfy 0 <= lo "
                                        "< hi <= 1");
  std::pair<double, double> window;
  if (integer_percentile_window(v, lo, hi, window)) return window;
  std::vector<double> values;
  values.reserve(v.data.size());
  for (double x : v.data)
    if (std::isfinite(x)) values.push_back(x);
  if (values.empty())
    fail(Error_code::INVALID_PARAMETER, "percentile_window: the volume has no finite value");
  const auto quantile = [&](double q) {
    const double pos = q * double(values.size() - 1);
    const std::size_t i = std::size_t(std::floor(pos));
    std::nth_element(values.begin(), values.begin() + std::ptrdiff_t(i), values.end());
    const double a = values[i];
    if (i + 1 >= values.size()) return a;
    const double b = *std::min_element(values.begin() + std::ptrdiff_t(i) + 1, values.end());
    return a + (pos - double(i)) * (b - a);
  };
  const double a = quantile(lo), b = quantile(hi);
  if (!(a < b)) return {a - 0.5, a + 0.5};
  return {a, b};
}

int readable_scale(const Volume_3& v) {
  check_volume_data(v);
  double finest = v.spacing[0];
  for (int a = 1; a < 3; ++a)
    finest = std::min(finest, v.spacing[a]);
  const double n = longest_side(v) / panel_pixel_size(longest_side(v), finest);
  return n < panel_enlarged_below ? int(std::ceil(panel_readable_pixels / n)) : 1;
}

Rgb_image scale_picture(const Rgb_image& image, int factor) {
  if (factor < 1 || factor > 64)
    fail(Error_code::INVALID_PARAMETER,
         "scale_picture: the factor " + std::to_string(factor) + " is not in [1, 64]");
  if (factor == 1) return image;
  Rgb_image out(image.width * factor, image.height * factor);
  for (int y = 0; y < out.height; ++y)
    for (int x = 0; x < out.width; ++x)
      out.set_pixel(x, y, image.pixel(x / factor, y / factor));
  return out;
}

std::array<int, 2> picture_size(const Volume_3& v, int axis) {
  const Plane_mapping m = plane_mapping(v, axis);
  return {{m.width, m.height}};
}

std::array<double, 2> pixel_of_voxel(const Volume_3& v, int axis,
                                     const std::array<double, 3>& voxel) {
  const Plane_mapping m = plane_mapping(v, axis);
  std::array<double, 2> xy;
  m.pixel_of_plane(voxel[m.u_axis], voxel[m.v_axis], xy[0], xy[1]);
  return xy;
}

Rgb_image render_slice(const Volume_3& v, int axis, int index, double window_min,
                       double window_max) {
  const Plane_mapping m = plane_mapping(v, axis);
  check_range(window_min, window_max, "render_slice: the window");
  return gray_picture(extract_slice(v, m, index), m, window_min, window_max);
}

std::array<Rgb_image, 3> pictures_internal::render_mips(const Volume_3& v, double window_min,
                                                        double window_max) {
  check_range(window_min, window_max, "render_mip: the window");
  std::array<Plane_mapping, 3> m;
  std::array<Plane, 3> p;
  for (int a = 0; a < 3; ++a) {
    m[a] = plane_mapping(v, a);
    p[a].nu = m[a].nu;
    p[a].nv = m[a].nv;
    p[a].values.assign(std::size_t(p[a].nu) * p[a].nv, std::numeric_limits<double>::quiet_NaN());
  }
  // project()'s fold, in its (memory) order, into the three planes at once (for a finite x,
  // !(out >= x) is "out is NaN or x > out" in one comparison)
  const auto fold = [](double x, double& out) {
    if (!(out >= x)) out = x;
  };
  const std::size_t nx = std::size_t(v.dims[0]), ny = std::size_t(v.dims[1]);
  const double* value = v.data.data();
  for (std::size_t k = 0; k < std::size_t(v.dims[2]); ++k)
    for (std::size_t j = 0; j < ny; ++j) {
      double ray0 = std::numeric_limits<double>::quiet_NaN(); // the row is the whole ray
      double* row1 = p[1].values.data() + nx * k;
      double* row2 = p[2].values.data() + nx * j;
      for (std::size_t i = 0; i < nx; ++i) {
        const double x = *value++;
        if (!std::isfinite(x)) continue;
        fold(x, ray0);
        fold(x, row1[i]);
        fold(x, row2[i]);
      }
      p[0].values[j + ny * k] = ray0;
    }
  std::array<Rgb_image, 3> out;
  for (int a = 0; a < 3; ++a)
    out[a] = gray_picture(p[a], m[a], window_min, window_max);
  return out;
}

Rgb_image render_mip(const Volume_3& v, int axis, double window_min, double window_max) {
  const Plane_mapping m = plane_mapping(v, axis);
  check_range(window_min, window_max, "render_mip: the window");
  return gray_picture(project(v, m, true), m, window_min, window_max);
}

Rgb_colour heat_colour(double t) {
  if (std::isnan(t)) return invalid_value_colour;
  t = std::clamp(t, 0.0, 1.0);
  std::size_t i = 0;
  while (i + 2 < std::size(ramp) && t > ramp[i + 1].t)
    ++i;
  const Ramp_point &a = ramp[i], &b = ramp[i + 1];
  const double s = (t - a.t) / (b.t - a.t);
  const auto channel = [s](double x, double y) {
    return std::uint8_t(std::lround(std::clamp(x + s * (y - x), 0.0, 255.0)));
  };
  return Rgb_colour{channel(a.r, b.r), channel(a.g, b.g), channel(a.b, b.b)};
}

Rgb_image render_heat_slice(const Volume_3& field, int axis, int index, double vmin, double vmax) {
  const Plane_mapping m = plane_mapping(field, axis);
  check_range(vmin, vmax, "render_heat_slice: the range");
  return heat_picture(extract_slice(field, m, index), m, vmin, vmax);
}

Rgb_image pictures_internal::heat_picture(const Plane& p, const Plane_mapping& m, double vmin,
                                          double vmax) {
  const std::vector<double> values = sample_pixels(p, m);
  Rgb_image image(m.width, m.height);
  for (int y = 0; y < m.height; ++y)
    for (int x = 0; x < m.width; ++x) {
      const double value = values[std::size_t(x) + std::size_t(m.width) * y];
      image.set_pixel(x, y,
                      std::isfinite(value) ? heat_colour((value - vmin) / (vmax - vmin))
                                           : invalid_value_colour);
    }
  return image;
}

void draw_contour(Rgb_image& image, const Volume_3& field, int axis, int index, double level,
                  Rgb_colour colour) {
  const Plane_mapping m = plane_mapping(field, axis);
  contour_on_picture(image, extract_slice(field, m, index), m, level, colour);
}

std::size_t draw_label_outline(Rgb_image& image, const Volume_3& labels, int axis, int index,
                               const std::vector<int>& label_ids, Rgb_colour colour) {
  const Plane_mapping m = plane_mapping(labels, axis);
  const Plane p = extract_slice(labels, m, index);
  require_picture_grid(image, m, "label volume");
  // which voxels of the slice belong to the object
  std::vector<char> voxel_in(p.values.size(), 0);
  bool any = false;
  for (std::size_t i = 0; i < p.values.size(); ++i) {
    const double x = p.values[i];
    if (!std::isfinite(x)) continue;
    const double r = std::round(x);
    for (int id : label_ids)
      if (r == double(id)) {
        voxel_in[i] = 1;
        any = true;
        break;
      }
  }
  if (!any) return 0;
  // every pixel shows its nearest voxel
  const std::size_t w = std::size_t(m.width);
  std::vector<char> in(w * std::size_t(m.height), 0);
  for (int y = 0; y < m.height; ++y)
    for (int x = 0; x < m.width; ++x) {
      double u, v;
      m.plane_of_pixel(x, y, u, v);
      const int iu = std::clamp(int(std::lround(u)), 0, p.nu - 1);
      const int iv = std::clamp(int(std::lround(v)), 0, p.nv - 1);
      in[std::size_t(x) + w * y] = voxel_in[std::size_t(iu) + std::size_t(p.nu) * iv];
    }
  std::size_t drawn = 0;
  for (int y = 0; y < m.height; ++y)
    for (int x = 0; x < m.width; ++x) {
      const std::size_t a = std::size_t(x) + w * y;
      if (!in[a]) continue;
      const bool edge = (x > 0 && !in[a - 1]) || (x + 1 < m.width && !in[a + 1]) ||
                        (y > 0 && !in[a - w]) || (y + 1 < m.height && !in[a + w]);
      if (edge) {
        image.set_pixel(x, y, colour);
        ++drawn;
      }
    }
  return drawn;
}

void draw_projected_contour(Rgb_image& image, const Volume_3& field, int axis, double level,
                            Rgb_colour colour) {
  const Plane_mapping m = plane_mapping(field, axis);
  contour_on_picture(image, project(field, m, false), m, level, colour);
}

} // namespace Lens4D
} // namespace CGAL
