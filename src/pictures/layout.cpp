// Copyright (c) 2026 CGAL_Lens4D developers.
// SPDX-License-Identifier: LGPL-3.0-or-later
//
// Putting pictures together: concatenation, the colour bar, the before / after figures.

#include "pictures_internal.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <optional>

namespace CGAL {
namespace Lens4D {

using namespace pictures_internal;

// ---- helpers shared with the other figures (pictures_internal.h) ----------------------------
namespace pictures_internal {

void blit(Rgb_image& dst, const Rgb_image& src, int x0, int y0) {
  for (int y = 0; y < src.height; ++y)
    for (int x = 0; x < src.width; ++x)
      if (dst.contains(x0 + x, y0 + y)) dst.set_pixel(x0 + x, y0 + y, src.pixel(x, y));
}

Rgb_image with_direction_letters(const Rgb_image& image, const Plane_mapping& m) {
  const Rgb_colour letter_colour{255, 120, 120};
  const int s = 2, w = text_width("A", s), h = 7 * s, e = letter_margin;
  Rgb_image out(image.width + 2 * e, image.height + 2 * e);
  blit(out, image, e, e);
  const int ym = e + (image.height - h) / 2, xm = e + (image.width - w) / 2;
  draw_label(out, (e - w) / 2, ym, std::string(1, m.left), letter_colour, s);
  draw_label(out, out.width - e + (e - w) / 2, ym, std::string(1, m.right), letter_colour, s);
  draw_label(out, xm, (e - h) / 2, std::string(1, m.up), letter_colour, s);
  draw_label(out, xm, out.height - e + (e - h) / 2, std::string(1, m.down), letter_colour, s);
  return out;
}

Rgb_image with_title(const Rgb_image& image, const std::string& title, int height) {
  const int width = std::max(image.width, text_width(title, 2) + 8);
  Rgb_image strip(width, title_strip_height);
  draw_label(strip, 4, (title_strip_height - 14) / 2, title, white, 2);
  Rgb_image box(width, std::max(height, image.height));
  blit(box, image, (width - image.width) / 2, (box.height - image.height) / 2);
  return vconcat({strip, box});
}

} // namespace pictures_internal

namespace {

void check_images(const std::vector<Rgb_image>& images, int gap, const char* who) {
  if (images.empty())
    fail(Error_code::INVALID_PARAMETER, std::string(who) + ": no picture to put together");
  if (gap < 0) fail(Error_code::INVALID_PARAMETER, std::string(who) + ": negative gap");
  for (const Rgb_image& im : images)
    if (im.width < 1 || im.height < 1 ||
        im.rgb.size() != 3 * std::size_t(im.width) * std::size_t(im.height))
      fail(Error_code::INVALID_PARAMETER, std::string(who) + ": an empty or inconsistent picture");
}

void fill_rectangle(Rgb_image& image, int x0, int y0, int w, int h, Rgb_colour c) {
  for (int y = y0; y < y0 + h; ++y)
    for (int x = x0; x < x0 + w; ++x)
      if (image.contains(x, y)) image.set_pixel(x, y, c);
}

// ---- colour bar layout ----------------------------------------------------------------------
constexpr int bar_margin = 10, bar_thickness = 16, tick_length = 4, label_offset = 12,
              bar_text_scale = 2, bar_ticks = 5;

std::vector<std::string> tick_labels(double vmin, double vmax) {
  const double step = (vmax - vmin) / (bar_ticks - 1);
  const auto value = [&](int i) { return i + 1 == bar_ticks ? vmax : vmin + i * step; };
  // Enough decimals to tell the ticks apart, more (up to 3) if the ticks are then exact.
  const int first = std::clamp(int(std::floor(-std::log10(step))) + 1, 0, 6);
  int decimals = first;
  const auto exact = [&](int d) {
    const double scale = std::pow(10.0, d);
    for (int i = 0; i < bar_ticks; ++i)
      if (std::abs(value(i) * scale - std::round(value(i) * scale)) > 1e-6 * step * scale)
        return false;
    return true;
  };
  while (decimals < first + 3 && decimals < 8 && !exact(decimals))
    ++decimals;
  if (!exact(decimals)) decimals = first;
  std::vector<std::string> labels;
  for (int i = 0; i < bar_ticks; ++i) {
    char buffer[64];
    std::snprintf(buffer, sizeof buffer, "%.*f", decimals, value(i));
    std::string s = buffer;
    // No "-0.00".
    if (s[0] == '-' && s.find_first_not_of("-0.") == std::string::npos) s.erase(0, 1);
    labels.push_back(s);
  }
  return labels;
}

int title_block_height(const std::string& title) {
  return title.empty() ? 0 : text_height(title, bar_text_scale) + 8;
}

// ---- figures --------------------------------------------------------------------------------
// The three views of a row under their titles, all as tall as the tallest.
std::vector<Rgb_image> titled_views(const std::vector<Rgb_image>& views,
                                    const std::vector<std::string>& titles) {
  int height = 0;
  for (const Rgb_image& v : views)
    height = std::max(height, v.height);
  std::vector<Rgb_image> out;
  for (std::size_t i = 0; i < views.size(); ++i)
    out.push_back(with_title(views[i], titles[i], height));
  return out;
}

const char* const view_names[3] = {"sagittal", "coronal", "axial"};
const char* const index_names[3] = {"i", "j", "k"};

// `panels` preceded by a black strip, as tall as the panels, with `label` in its middle.
Rgb_image labelled_row(const std::vector<Rgb_image>& panels, const std::string& label) {
  int height = 0;
  for (const Rgb_image& p : panels)
    height = std::max(height, p.height);
  const int w = std::max(text_width("before", 2), text_width("after", 2)) + 12;
  Rgb_image strip(w, height);
  draw_label(strip, 6, (height - text_height(label, 2)) / 2, label, white, 2);
  std::vector<Rgb_image> row{strip};
  row.insert(row.end(), panels.begin(), panels.end());
  return hconcat(row, figure_gap, gap_colour);
}

// The legend lines: the lens curves (if `lens`), the objects (if any), each 28 pixels tall.
Rgb_image legend(int width, bool lens, const std::vector<Object_outline>& objects) {
  const int line = 28;
  Rgb_image strip(std::max(width, 1), line * (int(lens) + int(!objects.empty())));
  int y = 6;
  if (lens) {
    const std::string border = "lens border: d = r", half = "d = r/2";
    draw_label(strip, 8, y, border, lens_border_colour, 2);
    draw_label(strip, 8 + text_width(border, 2) + 24, y, half, lens_half_colour, 2);
    y += line;
  }
  if (!objects.empty()) {
    const std::string title = "object outline:";
    draw_label(strip, 8, y, title, white, 2);
    int x = 8 + text_width(title, 2) + 12;
    for (const Object_outline& o : objects) {
      draw_label(strip, x, y, o.name, o.colour, 2);
      x += text_width(o.name, 2) + 24;
    }
  }
  return strip;
}

void check_field_grid(const Volume_3& volume, const Volume_3* field, const char* who) {
  if (field != nullptr && field->dims != volume.dims)
    fail(Error_code::INVALID_PARAMETER,
         std::string(who) + ": a lens field does not have the dims of its volume");
}

void check_voxel(const Volume_3& before, const Volume_3& after, const std::array<int, 3>& voxel) {
  for (const Volume_3* v : {&before, &after})
    for (int a = 0; a < 3; ++a)
      if (voxel[a] < 0 || voxel[a] >= v->dims[a])
        fail(Error_code::INVALID_PARAMETER, "orthogonal_slices_before_after: voxel (" +
                                                std::to_string(voxel[0]) + ", " +
                                                std::to_string(voxel[1]) + ", " +
                                                std::to_string(voxel[2]) + ") is outside a volume");
}

Rgb_image slice_row(const Volume_3& v, const Field_views* field, const std::array<int, 3>& voxel,
                    const std::pair<double, double>& window, const std::string& label,
                    const Volume_3* labels, const std::vector<Object_outline>& objects) {
  std::vector<Rgb_image> panels;
  std::vector<std::string> titles;
  for (int axis = 0; axis < 3; ++axis) {
    Rgb_image image = render_slice(v, axis, voxel[axis], window.first, window.second);
    if (field != nullptr) {
      const Plane_mapping m = plane_mapping(v, axis);
      const Plane slice = slice_plane(*field, m);
      contour_on_picture(image, slice, m, 0.5, lens_half_colour);
      contour_on_picture(image, slice, m, 1.0, lens_border_colour);
    }
    if (labels != nullptr)
      for (const Object_outline& o : objects)
        draw_label_outline(image, *labels, axis, voxel[axis], o.label_ids, o.colour);
    panels.push_back(
        with_direction_letters(scale_picture(image, readable_scale(v)), plane_mapping(v, axis)));
    titles.push_back(std::string(view_names[axis]) + " " + index_names[axis] + "=" +
                     std::to_string(voxel[axis]));
  }
  return labelled_row(titled_views(panels, titles), label);
}

Rgb_image mip_row(const Volume_3& v, const Field_views* field,
                  const std::pair<double, double>& window, const std::string& label) {
  std::vector<Rgb_image> panels;
  std::vector<std::string> titles;
  std::array<Rgb_image, 3> mips = render_mips(v, window.first, window.second);
  for (int axis = 0; axis < 3; ++axis) {
    Rgb_image& image = mips[std::size_t(axis)];
    if (field != nullptr) {
      const Plane_mapping m = plane_mapping(v, axis);
      const Plane lowest = minimum_plane(*field, m, "mip_before_after");
      contour_on_picture(image, lowest, m, 0.5, lens_half_colour);
      contour_on_picture(image, lowest, m, 1.0, lens_border_colour);
    }
    panels.push_back(
        with_direction_letters(scale_picture(image, readable_scale(v)), plane_mapping(v, axis)));
    titles.push_back(std::string("MIP ") + view_names[axis]);
  }
  return labelled_row(titled_views(panels, titles), label);
}

// The views of a lens field volume (null: none), after the checks of the volume forms.
std::optional<Field_views> views_of(const Volume_3* field, const Volume_3& v,
                                    const std::array<int, 3>& voxel, bool minima) {
  if (field == nullptr) return std::nullopt;
  for (int axis = 0; axis < 3; ++axis) // the field's pictures must be the volume's
    if (picture_size(*field, axis) != picture_size(v, axis))
      fail(Error_code::INVALID_PARAMETER,
           "pictures: a lens field's pictures along axis " + std::to_string(axis) +
               " do not have the size of its volume's: the field is not on the picture's grid");
  return field_views(*field, voxel, minima);
}

const Field_views* pointer(const std::optional<Field_views>& f) {
  return f ? &*f : nullptr;
}

Rgb_image two_rows(const Rgb_image& top, const Rgb_image& bottom, bool lens_legend,
                   const std::vector<Object_outline>& objects = {}) {
  std::vector<Rgb_image> rows{top, bottom};
  if (lens_legend || !objects.empty())
    rows.push_back(legend(std::max(top.width, bottom.width), lens_legend, objects));
  Rgb_image body = vconcat(rows, figure_gap, gap_colour);
  // A frame of the gap colour around the figure.
  Rgb_image framed(body.width + 2 * figure_gap, body.height + 2 * figure_gap, gap_colour);
  blit(framed, body, figure_gap, figure_gap);
  return framed;
}

} // namespace

Rgb_image hconcat(const std::vector<Rgb_image>& images, int gap, Rgb_colour background) {
  check_images(images, gap, "hconcat");
  int width = gap * int(images.size() - 1), height = 0;
  for (const Rgb_image& im : images) {
    width += im.width;
    height = std::max(height, im.height);
  }
  Rgb_image out(width, height, background);
  int x = 0;
  for (const Rgb_image& im : images) {
    blit(out, im, x, (height - im.height) / 2);
    x += im.width + gap;
  }
  return out;
}

Rgb_image vconcat(const std::vector<Rgb_image>& images, int gap, Rgb_colour background) {
  check_images(images, gap, "vconcat");
  int width = 0, height = gap * int(images.size() - 1);
  for (const Rgb_image& im : images) {
    height += im.height;
    width = std::max(width, im.width);
  }
  Rgb_image out(width, height, background);
  int y = 0;
  for (const Rgb_image& im : images) {
    blit(out, im, (width - im.width) / 2, y);
    y += im.height + gap;
  }
  return out;
}

int colour_bar_width(double vmin, double vmax, const std::string& title) {
  check_range(vmin, vmax, "colour bar: the range");
  int label_width = 0;
  for (const std::string& s : tick_labels(vmin, vmax))
    label_width = std::max(label_width, text_width(s, bar_text_scale));
  return std::max(bar_margin + bar_thickness + label_offset + label_width + bar_margin,
                  text_width(title, bar_text_scale) + 2 * bar_margin);
}

Rgb_image add_colour_bar(const Rgb_image& image, double vmin, double vmax,
                         const std::string& title) {
  check_images({image}, 0, "add_colour_bar");
  const int panel_width = colour_bar_width(vmin, vmax, title);
  const int height = std::max(image.height, colour_bar_minimum_height);
  Rgb_image out(image.width + panel_width, height);
  blit(out, image, 0, 0);
  const int x0 = image.width;
  if (!title.empty()) draw_label(out, x0 + bar_margin, bar_margin, title, white, bar_text_scale);
  const int half_text = 7 * bar_text_scale / 2; // half the height of a digit
  const int top = bar_margin + title_block_height(title) + half_text;
  const int bottom = height - 1 - bar_margin - half_text; // last row of the bar
  const int bar_x = x0 + bar_margin;
  for (int y = top; y <= bottom; ++y) {
    const Rgb_colour c = heat_colour(double(bottom - y) / double(std::max(1, bottom - top)));
    fill_rectangle(out, bar_x, y, bar_thickness, 1, c);
  }
  const std::vector<std::string> labels = tick_labels(vmin, vmax);
  for (int i = 0; i < bar_ticks; ++i) {
    const int y = bottom - int(std::lround(double(i) * (bottom - top) / (bar_ticks - 1)));
    fill_rectangle(out, bar_x + bar_thickness, y, tick_length, 1, white);
    draw_label(out, bar_x + bar_thickness + label_offset, y - half_text, labels[i], white,
               bar_text_scale);
  }
  return out;
}

Rgb_image orthogonal_slices_before_after(const Volume_3& before, const Volume_3& after,
                                         const std::array<int, 3>& voxel,
                                         const Volume_3* lens_field_before,
                                         const Volume_3* lens_field_after,
                                         const std::pair<double, double>& window) {
  return orthogonal_slices_before_after(before, after, voxel, lens_field_before, lens_field_after,
                                        window, nullptr, nullptr, {});
}

Rgb_image orthogonal_slices_before_after(
    const Volume_3& before, const Volume_3& after, const std::array<int, 3>& voxel,
    const Volume_3* lens_field_before, const Volume_3* lens_field_after,
    const std::pair<double, double>& window, const Volume_3* labels_before,
    const Volume_3* labels_after, const std::vector<Object_outline>& objects) {
  check_range(window.first, window.second, "orthogonal_slices_before_after: the window");
  check_voxel(before, after, voxel);
  check_field_grid(before, lens_field_before, "orthogonal_slices_before_after");
  check_field_grid(after, lens_field_after, "orthogonal_slices_before_after");
  const auto fb = views_of(lens_field_before, before, voxel, false),
             fa = views_of(lens_field_after, after, voxel, false);
  return orthogonal_slices_before_after_views(before, after, voxel, pointer(fb), pointer(fa),
                                              window, labels_before, labels_after, objects);
}

Rgb_image orthogonal_slices_before_after_views(
    const Volume_3& before, const Volume_3& after, const std::array<int, 3>& voxel,
    const Field_views* lens_field_before, const Field_views* lens_field_after,
    const std::pair<double, double>& window, const Volume_3* labels_before,
    const Volume_3* labels_after, const std::vector<Object_outline>& objects) {
  const char* who = "orthogonal_slices_before_after";
  check_range(window.first, window.second, "orthogonal_slices_before_after: the window");
  check_voxel(before, after, voxel);
  check_field_views(lens_field_before, before, &voxel, who);
  check_field_views(lens_field_after, after, &voxel, who);
  if ((labels_before != nullptr && labels_before->dims != before.dims) ||
      (labels_after != nullptr && labels_after->dims != after.dims))
    fail(Error_code::INVALID_PARAMETER,
         "orthogonal_slices_before_after: a label volume does not have the dims of its volume");
  const bool outlines = !objects.empty() && (labels_before != nullptr || labels_after != nullptr);
  return two_rows(
      slice_row(before, lens_field_before, voxel, window, "before", labels_before, objects),
      slice_row(after, lens_field_after, voxel, window, "after", labels_after, objects),
      lens_field_before != nullptr || lens_field_after != nullptr,
      outlines ? objects : std::vector<Object_outline>{});
}

Rgb_colour object_outline_colour(std::size_t i) {
  static const Rgb_colour palette[] = {{255, 0, 255},   {0, 230, 0},   {255, 140, 0},
                                       {170, 110, 255}, {255, 40, 40}, {40, 110, 255}};
  return palette[i % (sizeof palette / sizeof palette[0])];
}

Rgb_image mip_before_after(const Volume_3& before, const Volume_3& after,
                           const Volume_3* lens_field_before, const Volume_3* lens_field_after,
                           const std::pair<double, double>& window) {
  check_range(window.first, window.second, "mip_before_after: the window");
  check_field_grid(before, lens_field_before, "mip_before_after");
  check_field_grid(after, lens_field_after, "mip_before_after");
  const std::array<int, 3> corner{{0, 0, 0}};
  const auto fb = views_of(lens_field_before, before, corner, true),
             fa = views_of(lens_field_after, after, corner, true);
  return mip_before_after_views(before, after, pointer(fb), pointer(fa), window);
}

Rgb_image mip_before_after_views(const Volume_3& before, const Volume_3& after,
                                 const Field_views* lens_field_before,
                                 const Field_views* lens_field_after,
                                 const std::pair<double, double>& window) {
  check_range(window.first, window.second, "mip_before_after: the window");
  check_field_views(lens_field_before, before, nullptr, "mip_before_after");
  check_field_views(lens_field_after, after, nullptr, "mip_before_after");
  return two_rows(mip_row(before, lens_field_before, window, "before"),
                  mip_row(after, lens_field_after, window, "after"),
                  lens_field_before != nullptr || lens_field_after != nullptr);
}

} // namespace Lens4D
} // namespace CGAL
