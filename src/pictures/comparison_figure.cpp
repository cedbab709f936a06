// Copyright (c) 2026 CGAL_Lens4D developers.
// SPDX-License-Identifier: LGPL-3.0-or-later
//
// The side-by-side figure of `lens4d magnify --compare`: for each method a column of the three
// orthogonal slices and the three distortion heat maps, one shared colour bar.

#include "pictures_internal.h"

#include <algorithm>
#include <cmath>

namespace CGAL {
namespace Lens4D {

using namespace pictures_internal;

namespace {

constexpr int column_title_height = 32, column_gap = 12, legend_height = 28;
const char* const comparison_view_names[3] = {"sagittal", "coronal", "axial"};
const char* const comparison_index_names[3] = {"i", "j", "k"};

void check_column(const Lens_comparison_column& c, const std::array<int, 3>& dims,
                  const std::array<int, 3>& voxel) {
  const char* who = "lens_comparison_figure: ";
  if (c.volume == nullptr || (c.distortion == nullptr) == (c.distortion_views == nullptr))
    fail(Error_code::INVALID_PARAMETER,
         std::string(who) + "column '" + c.title + "' has no volume or not one distortion field");
  if (c.lens_field != nullptr && c.lens_field_views != nullptr)
    fail(Error_code::INVALID_PARAMETER,
         std::string(who) + "column '" + c.title + "' has its lens field twice");
  for (const Volume_3* v : {c.volume, c.distortion, c.lens_field})
    if (v != nullptr && v->dims != dims)
      fail(Error_code::INVALID_PARAMETER, std::string(who) + "a volume or field of column '" +
                                              c.title + "' has other dims than the first volume");
  for (const Field_views* f : {c.distortion_views, c.lens_field_views})
    check_field_views(f, *c.volume, &voxel, "lens_comparison_figure");
}

// The row of one view in a column: the gray slice with the lens curves, the heat map with the
// lens border, both enlarged `scale` times, lettered and titled.
Rgb_image view_row(const Lens_comparison_column& c, int axis, int index, int scale,
                   const std::pair<double, double>& window, double dmin, double dmax) {
  Rgb_image slice = render_slice(*c.volume, axis, index, window.first, window.second);
  Rgb_image heat = c.distortion_views != nullptr
                       ? render_heat_slice(*c.volume, *c.distortion_views, axis, dmin, dmax)
                       : render_heat_slice(*c.distortion, axis, index, dmin, dmax);
  const auto contour = [&](Rgb_image& image, double level, Rgb_colour colour) {
    if (c.lens_field_views != nullptr)
      draw_contour(image, *c.volume, *c.lens_field_views, axis, level, colour);
    else if (c.lens_field != nullptr)
      draw_contour(image, *c.lens_field, axis, index, level, colour);
  };
  contour(slice, 0.5, lens_half_colour);
  contour(slice, 1.0, lens_border_colour);
  contour(heat, 1.0, white);
  const Plane_mapping m = plane_mapping(*c.volume, axis);
  const Rgb_image a = with_direction_letters(scale_picture(slice, scale), m);
  const Rgb_image b = with_direction_letters(scale_picture(heat, scale), m);
  const int height = std::max(a.height, b.height);
  const std::string view = comparison_view_names[axis];
  return hconcat(
      {with_title(a, view + " " + comparison_index_names[axis] + "=" + std::to_string(index),
                  height),
       with_title(b, "s1/s3 " + view, height)},
      figure_gap, gap_colour);
}

// The three view rows of a column.
Rgb_image column_body(const Lens_comparison_column& c, const std::array<int, 3>& voxel, int scale,
                      const std::pair<double, double>& window, double dmin, double dmax) {
  std::vector<Rgb_image> rows;
  for (int axis = 0; axis < 3; ++axis)
    rows.push_back(view_row(c, axis, voxel[axis], scale, window, dmin, dmax));
  return vconcat(rows, figure_gap, gap_colour);
}

// A column: its title strip, letters `text_scale` times the font, over its body.
Rgb_image titled_column(const Lens_comparison_column& c, const Rgb_image& body, int text_scale) {
  Rgb_image strip(std::max(body.width, text_width(c.title, text_scale) + 16), column_title_height);
  draw_label(strip, (strip.width - text_width(c.title, text_scale)) / 2,
             (column_title_height - text_height(c.title, text_scale)) / 2, c.title, white,
             text_scale);
  return vconcat({strip, body}, figure_gap, gap_colour);
}

Rgb_image comparison_legend(int width) {
  Rgb_image strip(width, legend_height);
  const std::string border = "lens border: d = r", half = "d = r/2",
                    heat = "heat maps: s1/s3 of the cell shown, white: lens border";
  int x = 8;
  draw_label(strip, x, 6, border, lens_border_colour, 2);
  x += text_width(border, 2) + 24;
  draw_label(strip, x, 6, half, lens_half_colour, 2);
  x += text_width(half, 2) + 24;
  draw_label(strip, x, 6, heat, white, 2);
  return strip;
}

} // namespace

int lens_comparison_scale(const Volume_3& v) {
  int shortest_long_side = panel_maximum_pixels;
  for (int axis = 0; axis < 3; ++axis) {
    const std::array<int, 2> s = picture_size(v, axis);
    shortest_long_side = std::min(shortest_long_side, std::max(s[0], s[1]));
  }
  const int k = (panel_readable_pixels + shortest_long_side - 1) / shortest_long_side;
  return std::clamp(std::max(k, readable_scale(v)), 1, 64);
}

Rgb_image lens_comparison_figure(const std::vector<Lens_comparison_column>& columns,
                                 const std::array<int, 3>& voxel,
                                 const std::pair<double, double>& window, double distortion_min,
                                 double distortion_max) {
  if (columns.empty())
    fail(Error_code::INVALID_PARAMETER, "lens_comparison_figure: no column to draw");
  check_range(window.first, window.second, "lens_comparison_figure: the window");
  check_range(distortion_min, distortion_max, "lens_comparison_figure: the distortion range");
  if (columns[0].volume == nullptr)
    fail(Error_code::INVALID_PARAMETER, "lens_comparison_figure: the first column has no volume");
  const std::array<int, 3> dims = columns[0].volume->dims;
  for (int a = 0; a < 3; ++a)
    if (voxel[a] < 0 || voxel[a] >= dims[a])
      fail(Error_code::INVALID_PARAMETER,
           "lens_comparison_figure: voxel (" + std::to_string(voxel[0]) + ", " +
               std::to_string(voxel[1]) + ", " + std::to_string(voxel[2]) +
               ") is outside the volumes");
  for (const Lens_comparison_column& c : columns)
    check_column(c, dims, voxel);
  const int scale = lens_comparison_scale(*columns[0].volume);
  std::vector<Rgb_image> bodies;
  int text_scale = 3; // the column titles: larger letters when every one fits its column
  for (const Lens_comparison_column& c : columns) {
    bodies.push_back(column_body(c, voxel, scale, window, distortion_min, distortion_max));
    if (text_width(c.title, 3) + 16 > bodies.back().width) text_scale = 2;
  }
  std::vector<Rgb_image> blocks;
  for (std::size_t i = 0; i < columns.size(); ++i)
    blocks.push_back(titled_column(columns[i], bodies[i], text_scale));
  const Rgb_image with_bar = add_colour_bar(hconcat(blocks, column_gap, gap_colour), distortion_min,
                                            distortion_max, "s1/s3");
  const Rgb_image body =
      vconcat({with_bar, comparison_legend(with_bar.width)}, figure_gap, gap_colour);
  Rgb_image framed(body.width + 2 * figure_gap, body.height + 2 * figure_gap, gap_colour);
  blit(framed, body, figure_gap, figure_gap);
  return framed;
}

} // namespace Lens4D
} // namespace CGAL
