// Copyright (c) 2026 CGAL_Lens4D developers.
// SPDX-License-Identifier: LGPL-3.0-or-later
//
// A field as the figures draw it (its slices through a voxel, its minima along the axes), and
// the pictures made from it.

#include "pictures_internal.h"

#include <limits>

namespace CGAL {
namespace Lens4D {

using namespace pictures_internal;

namespace {

// The size of view `axis` of a grid of `dims`: the product of the two other dims.
std::size_t view_size(const std::array<int, 3>& dims, int axis) {
  return std::size_t(dims[axis == 0 ? 1 : 0]) * std::size_t(dims[axis == 2 ? 1 : 2]);
}

void check_views(const Field_views& f, const Volume_3& grid, const char* who) {
  if (f.dims != grid.dims)
    fail(Error_code::INVALID_PARAMETER,
         std::string(who) + ": a field's views are not on the grid of their volume");
  for (int a = 0; a < 3; ++a)
    if (f.slices[std::size_t(a)].size() != view_size(f.dims, a))
      fail(Error_code::INVALID_PARAMETER, std::string(who) + ": a field's views are incomplete");
}

Plane plane_of(const std::vector<double>& values, const Plane_mapping& m) {
  Plane p;
  p.nu = m.nu;
  p.nv = m.nv;
  p.values = values;
  return p;
}

} // namespace

namespace pictures_internal {

Plane slice_plane(const Field_views& f, const Plane_mapping& m) {
  return plane_of(f.slices[std::size_t(m.axis)], m);
}

Plane minimum_plane(const Field_views& f, const Plane_mapping& m, const char* who) {
  if (f.minima[std::size_t(m.axis)].size() != view_size(f.dims, m.axis))
    fail(Error_code::INVALID_PARAMETER, std::string(who) + ": a field's views have no minima");
  return plane_of(f.minima[std::size_t(m.axis)], m);
}

void check_field_views(const Field_views* f, const Volume_3& grid, const std::array<int, 3>* voxel,
                       const char* who) {
  if (f == nullptr) return;
  check_views(*f, grid, who);
  if (voxel != nullptr && f->voxel != *voxel)
    fail(Error_code::INVALID_PARAMETER,
         std::string(who) + ": a field's views are not through the figure's voxel");
}

} // namespace pictures_internal

Field_views::Field_views(const std::array<int, 3>& d, const std::array<int, 3>& v, bool with_minima)
    : dims(d), voxel(v) {
  for (int a = 0; a < 3; ++a) {
    if (d[a] < 1) fail(Error_code::INVALID_PARAMETER, "Field_views: a dim is < 1");
    if (v[a] < 0 || v[a] >= d[a])
      fail(Error_code::INVALID_PARAMETER, "Field_views: the voxel is outside the grid");
  }
  const double nan = std::numeric_limits<double>::quiet_NaN();
  for (int a = 0; a < 3; ++a) {
    slices[std::size_t(a)].assign(view_size(d, a), nan);
    if (with_minima) minima[std::size_t(a)].assign(view_size(d, a), nan);
  }
}

void Field_views::merge(const Field_views& o) {
  if (o.dims != dims || o.voxel != voxel || o.minima[0].empty() != minima[0].empty())
    fail(Error_code::INVALID_PARAMETER, "Field_views::merge: the views differ in grid or kind");
  for (std::size_t a = 0; a < 3; ++a) {
    for (std::size_t p = 0; p < slices[a].size(); ++p)
      if (!std::isnan(o.slices[a][p])) slices[a][p] = o.slices[a][p];
    for (std::size_t p = 0; p < minima[a].size(); ++p)
      if (!std::isnan(o.minima[a][p])) fold(minima[a][p], o.minima[a][p]);
  }
}

Field_views field_views(const Volume_3& field, const std::array<int, 3>& voxel, bool with_minima) {
  Field_views f(field.dims, voxel, with_minima);
  for (int a = 0; a < 3; ++a) { // what the figures take from the volume
    const Plane_mapping m = plane_mapping(field, a);
    f.slices[std::size_t(a)] = extract_slice(field, m, voxel[std::size_t(a)]).values;
    if (with_minima) f.minima[std::size_t(a)] = project(field, m, false).values;
  }
  return f;
}

Rgb_image render_heat_slice(const Volume_3& grid, const Field_views& views, int axis, double vmin,
                            double vmax) {
  const Plane_mapping m = plane_mapping(grid, axis);
  check_range(vmin, vmax, "render_heat_slice: the range");
  check_views(views, grid, "render_heat_slice");
  return heat_picture(slice_plane(views, m), m, vmin, vmax);
}

void draw_contour(Rgb_image& image, const Volume_3& grid, const Field_views& views, int axis,
                  double level, Rgb_colour colour) {
  const Plane_mapping m = plane_mapping(grid, axis);
  check_views(views, grid, "draw_contour");
  contour_on_picture(image, slice_plane(views, m), m, level, colour);
}

} // namespace Lens4D
} // namespace CGAL
