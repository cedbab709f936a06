// Copyright (c) 2026 CGAL_Lens4D developers.
// SPDX-License-Identifier: LGPL-3.0-or-later
//
// Pictures that prove a magnification: gray slices and maximum intensity projections of a
// volume, lens outlines, heat maps of a scalar field with a colour bar, labels, side-by-side
// figures, written as PNG files (libpng). Only the standard library and the volume header are
// included here; libpng stays in the sources.
//
// Display conventions (all functions below share one mapping from voxels to pixels):
// - `axis` is the voxel axis perpendicular to the picture: 2 = axial (x to the right, y up),
//   1 = coronal (x to the right, z up), 0 = sagittal (y to the right, z up).
// - Pixels are square in millimetres: the pixel size is the smaller of the two in-plane voxel
//   spacings, the picture covers the whole slice (nu * su mm by nv * sv mm), values are sampled
//   bilinearly at the pixel centres (exactly at the voxel centres for isotropic voxels).
//   Whatever the grid, no side of a picture has more than `panel_maximum_pixels` (1024: the
//   pixel size grows instead, so that the picture size does not depend on the spacing ratio).
//   The figures (`orthogonal_slices_before_after()`, `mip_before_after()`) enlarge the views
//   of a small volume by `readable_scale()`: a 64^3 volume gives 256-pixel views, ch2 (181 x
//   217 x 181) keeps one pixel per voxel.
// - Row 0 is the top of the picture. Increasing world coordinates (Right, Anterior, Superior in
//   RAS+) point to the right and up: a voxel axis whose direction (column of `voxel_to_world`)
//   points mainly to a negative world direction is displayed reversed. So for a RAS volume the
//   brain is upright, the nose points to the right in sagittal pictures and the patient's right
//   is on the right of axial and coronal pictures (neurological convention).
// - Values that are not finite (NaN: "outside", "undefined") are drawn in a neutral gray.

#ifndef CGAL_LENS4D_IO_PICTURES_H
#define CGAL_LENS4D_IO_PICTURES_H

#include <CGAL_Lens4D/Error.h>
#include <CGAL_Lens4D/IO/volume_io.h>

#include <array>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <string>
#include <utility>
#include <vector>

/// \file
/// \ingroup PkgLens4DIO
/// \brief Pictures that prove a magnification: gray slices and maximum intensity projections of a
/// volume, lens outlines, heat maps of a scalar field with a colour bar, labels, side-by-side
/// figures, written as PNG files (libpng).

namespace CGAL {
namespace Lens4D {
/// \addtogroup PkgLens4DIO
/// @{

/// An 8-bit RGB colour.
struct Rgb_colour {
  std::uint8_t r = 0, g = 0, b = 0;
};

/// True if the three channels are equal.
inline bool operator==(const Rgb_colour& a, const Rgb_colour& b) {
  return a.r == b.r && a.g == b.g && a.b == b.b;
}
/// True if a channel differs.
inline bool operator!=(const Rgb_colour& a, const Rgb_colour& b) {
  return !(a == b);
}

/// The colour of values that are not finite (NaN) in every picture: neutral gray (128, 128, 128).
constexpr Rgb_colour invalid_value_colour{128, 128, 128};

/// An 8-bit RGB picture: `rgb` holds 3 * width * height bytes, rows from top to bottom, each
/// row from left to right, channels r, g, b.
struct Rgb_image {
  int width = 0;
  int height = 0;
  std::vector<std::uint8_t> rgb;

  /// An empty (0 x 0) picture.
  Rgb_image() = default;
  /// A `width` x `height` picture filled with `fill`. Throws `Error` (INVALID_PARAMETER) if a
  /// size is negative.
  Rgb_image(int width, int height, Rgb_colour fill = Rgb_colour{});

  /// True if (x, y) is a pixel of the picture.
  bool contains(int x, int y) const { return x >= 0 && y >= 0 && x < width && y < height; }
  /// The colour of pixel (x, y) (not checked).
  Rgb_colour pixel(int x, int y) const {
    const std::uint8_t* p = &rgb[3 * (std::size_t(y) * std::size_t(width) + std::size_t(x))];
    return Rgb_colour{p[0], p[1], p[2]};
  }
  /// Sets pixel (x, y) to `c` (not checked).
  void set_pixel(int x, int y, Rgb_colour c) {
    std::uint8_t* p = &rgb[3 * (std::size_t(y) * std::size_t(width) + std::size_t(x))];
    p[0] = c.r;
    p[1] = c.g;
    p[2] = c.b;
  }
};

/// Writes `image` to `path` as an 8-bit RGB PNG (libpng). The file is written completely or not
/// at all: the picture goes to a temporary file in the same directory, which is renamed onto
/// `path` once complete and removed on any failure.
/// Throws `Error` with INVALID_PARAMETER (empty picture, `rgb` of the wrong size) or IO_ERROR
/// (the directory does not exist, the file cannot be created, written or renamed; the message
/// names `path`).
void write_png(const Rgb_image& image, const std::string& path);

/// A display window (low, high) from the `lo` and `hi` quantiles (0 <= lo < hi <= 1) of the
/// finite values of `v`, robust to a few extreme voxels. If both quantiles are equal (a constant
/// volume) the window is (a - 0.5, a + 0.5). Throws `Error` (INVALID_PARAMETER) for bad
/// quantiles or a volume without any finite value.
std::pair<double, double> percentile_window(const Volume_3& v, double lo = 0.01, double hi = 0.995);

/// The largest number of pixels on the long side of a picture of a volume (see the conventions).
constexpr int panel_maximum_pixels = 1024;
/// Figures of a volume whose longest side has fewer pixels than this are enlarged...
constexpr int panel_enlarged_below = 200;
/// ... by the smallest integer factor that gives that side at least this many pixels.
constexpr int panel_readable_pixels = 256;

/// The integer factor by which the figures enlarge the pictures of `v`: 1 when the longest side
/// of `v` has at least `panel_enlarged_below` pixels in `picture_size()`, else the smallest
/// factor that gives it at least `panel_readable_pixels` (4 for a 64^3 volume). Throws `Error`
/// (INVALID_PARAMETER) for an empty or inconsistent volume.
int readable_scale(const Volume_3& v);

/// `image` enlarged `factor` times (each pixel a factor x factor block). Throws `Error`
/// (INVALID_PARAMETER) unless 1 <= factor <= 64.
Rgb_image scale_picture(const Rgb_image& image, int factor);

/// The size (width, height) in pixels of the pictures of `v` perpendicular to `axis` made by
/// `render_slice()`, `render_mip()` and `render_heat_slice()`.
/// Throws `Error` (INVALID_PARAMETER) if `axis` is not 0, 1 or 2 or the volume is empty.
std::array<int, 2> picture_size(const Volume_3& v, int axis);

/// The continuous pixel coordinates (x, y) (the centre of pixel (x, y) is at (x, y)) where the
/// continuous voxel coordinates `voxel` = (i, j, k) of `v` appear in a picture perpendicular to
/// `axis` (the coordinate along `axis` is ignored). Throws `Error` as `picture_size()`.
std::array<double, 2> pixel_of_voxel(const Volume_3& v, int axis,
                                     const std::array<double, 3>& voxel);

/// The gray picture of slice `index` of `v` perpendicular to `axis`: values mapped linearly
/// from [window_min, window_max] to black..white and clamped, NaN in `invalid_value_colour`.
/// Throws `Error` (INVALID_PARAMETER) if `axis` is not 0, 1 or 2, `index` is outside
/// [0, dims[axis]), `v.data` does not have dims[0] * dims[1] * dims[2] values, or the window is
/// not finite with window_min < window_max.
Rgb_image render_slice(const Volume_3& v, int axis, int index, double window_min,
                       double window_max);

/// The gray maximum intensity projection of `v` along `axis` (NaN voxels ignored, a ray of NaN
/// only is drawn in `invalid_value_colour`), with the orientation and window of
/// `render_slice()`. Throws `Error` as `render_slice()`.
Rgb_image render_mip(const Volume_3& v, int axis, double window_min, double window_max);

/// The colour of the perceptual (viridis-like, dark violet to yellow) colour map at t in [0, 1]
/// (clamped); `invalid_value_colour` for NaN.
Rgb_colour heat_colour(double t);

/// The heat-map picture of slice `index` of the scalar `field` perpendicular to `axis`:
/// `heat_colour((value - vmin) / (vmax - vmin))`, NaN voxels in `invalid_value_colour` (a pixel
/// is sampled bilinearly when its four voxels are finite, else from the nearest voxel).
/// Throws `Error` as `render_slice()` (with vmin, vmax as the window).
Rgb_image render_heat_slice(const Volume_3& field, int axis, int index, double vmin, double vmax);

/// Draws in `colour`, on `image` made by `render_slice()` (or `render_heat_slice()`) of slice
/// `index` perpendicular to `axis` of a volume on the grid of `field`, the curve where `field`
/// crosses `level`: of every pair of 4-adjacent pixels whose (bilinearly sampled, finite) values
/// lie on both sides of `level`, the one closer to `level` is set, giving a one-pixel line
/// within half a pixel of the true curve. Example: the lens border, with `field` the distance
/// to the lens centre divided by the radius and `level` = 1.
/// Throws `Error` (INVALID_PARAMETER) as `render_slice()`, for a non-finite `level`, or if
/// `image` does not have `picture_size(field, axis)`.
void draw_contour(Rgb_image& image, const Volume_3& field, int axis, int index, double level,
                  Rgb_colour colour);

/// Draws in `colour`, on `image` made by `render_slice()` (or `render_heat_slice()`) of slice
/// `index` perpendicular to `axis` of a volume on the grid of `labels`, the outline of the
/// object made of the voxels of `labels` whose value (rounded to the nearest integer) is one of
/// `label_ids`. Every pixel shows its nearest voxel of the slice; a pixel of the object is set
/// when one of its 4 neighbouring pixels in the picture is not of the object (the picture edge
/// is not a neighbour). So for square voxels in the slice (one pixel per voxel, a picture not
/// enlarged or reduced) exactly the
/// object voxels of the slice that have a non-object 4-neighbour in the slice are drawn, and
/// nothing is drawn on a slice without object voxels. Returns the number of pixels set.
/// Throws `Error` (INVALID_PARAMETER) as `render_slice()`, or if `image` does not have
/// `picture_size(labels, axis)`.
std::size_t draw_label_outline(Rgb_image& image, const Volume_3& labels, int axis, int index,
                               const std::vector<int>& label_ids, Rgb_colour colour);

/// As `draw_contour()` for a picture made by `render_mip()` of a volume on the grid of
/// `field`: draws the outline of the projection along `axis` of the region where `field` <
/// `level` (the contour of the minimum of `field` along each ray), e.g. the silhouette of the
/// lens. Throws `Error` as `draw_contour()`.
void draw_projected_contour(Rgb_image& image, const Volume_3& field, int axis, double level,
                            Rgb_colour colour);

/// The width in pixels of `text` drawn by `draw_label()` at `scale` (6 * scale per character
/// of the longest line, minus the trailing column); 0 for an empty text.
int text_width(const std::string& text, int scale = 2);

/// The height in pixels of `text` drawn by `draw_label()` at `scale`: 9 * scale per line minus
/// one blank row (8 * scale for one line, descenders included).
int text_height(const std::string& text, int scale = 2);

/// Draws `text` with the package's 5 x 7 bitmap font (digits, A-Z, a-z, space and
/// the signs . , - + / : = ( ) \% _ \< \> | ?; other characters as a hollow box; '\n' starts a new
/// line), each font pixel a `scale` x `scale` block, top-left corner at (x, y). Pixels outside the
/// picture are skipped. Throws `Error` (INVALID_PARAMETER) if `scale` < 1.
void draw_label(Rgb_image& image, int x, int y, const std::string& text,
                Rgb_colour colour = Rgb_colour{255, 255, 255}, int scale = 2);

/// The width of the panel that `add_colour_bar()` appends for these arguments.
int colour_bar_width(double vmin, double vmax, const std::string& title);

/// The smallest height of a picture returned by `add_colour_bar()` (128 pixels).
constexpr int colour_bar_minimum_height = 128;

/// `image` with a black panel of `colour_bar_width(vmin, vmax, title)` pixels appended on the
/// right: `title` at the top, a vertical bar of `heat_colour()` from vmin (bottom) to vmax (top)
/// and five evenly spaced tick labels from vmin to vmax, with one decimal more than the first
/// significant digit of the step between ticks, or up to three more if the ticks are then
/// exact (0.5 .. 2.5: "0.5" ... "2.5"; 1 .. 1.6: "1.00", "1.15", ...). The result is
/// max(image.height, colour_bar_minimum_height) pixels tall (a shorter `image` is padded with black
/// below). Throws `Error` (INVALID_PARAMETER) for an empty `image` or a range that is not finite
/// with vmin < vmax.
Rgb_image add_colour_bar(const Rgb_image& image, double vmin, double vmax,
                         const std::string& title);

/// The pictures side by side, left to right, `gap` pixels apart, each centred vertically; the
/// gaps and the padding are `background`. Throws `Error` (INVALID_PARAMETER) for an empty list,
/// an empty picture or a negative gap.
Rgb_image hconcat(const std::vector<Rgb_image>& images, int gap = 0,
                  Rgb_colour background = Rgb_colour{});

/// The pictures one above the other, top to bottom, `gap` pixels apart, each centred
/// horizontally. Throws `Error` as `hconcat()`.
Rgb_image vconcat(const std::vector<Rgb_image>& images, int gap = 0,
                  Rgb_colour background = Rgb_colour{});

/// The colour of the lens border (level 1 of a lens field) in the figures below: yellow.
constexpr Rgb_colour lens_border_colour{255, 215, 0};
/// The colour of the half-radius curve (level 0.5 of a lens field) in the figures: cyan.
constexpr Rgb_colour lens_half_colour{0, 200, 255};

/// A figure of two rows ("before", "after") and three columns: the sagittal, coronal and axial
/// slices of `before` and `after` through `voxel` (i, j, k), gray in `window` (low, high), each
/// under its title (never cut: the panel is widened to the title) and with the world direction
/// letters (R/L, A/P, S/I) in a black margin around it, outside the image. When a lens field is
/// given (a volume on the grid of its row's volume: distance to the lens divided by its radius, NaN
/// allowed), its level-1 curve (lens border, `lens_border_colour`) and level-0.5 curve
/// (`lens_half_colour`) are drawn, and a legend is added below. Throws `Error`
/// (INVALID_PARAMETER) if `voxel` is outside a volume or as `render_slice()`/`draw_contour()`.
Rgb_image orthogonal_slices_before_after(const Volume_3& before, const Volume_3& after,
                                         const std::array<int, 3>& voxel,
                                         const Volume_3* lens_field_before,
                                         const Volume_3* lens_field_after,
                                         const std::pair<double, double>& window);

/// An object of a label volume outlined in the figures (`draw_label_outline()`).
struct Object_outline {
  std::vector<int> label_ids; ///< the object's voxels: those with one of these values
  Rgb_colour colour;          ///< e.g. `object_outline_colour(i)`
  std::string name;           ///< the legend text, e.g. "label 37"
};

/// The colour of the i-th object outline of the figures, distinct from the lens colours and
/// from each other: magenta, green, orange, violet, red, blue, then again from magenta.
Rgb_colour object_outline_colour(std::size_t i);

/// `orthogonal_slices_before_after()` with, in addition, the outline of each of `objects`
/// (drawn over the lens curves): in the "before" row from `labels_before`, in the "after" row
/// from `labels_after` (e.g. the label volume resampled by nearest neighbour through the same
/// deformation as `after`), each on the grid of its row's volume; a null label volume draws no
/// outline in its row. The legend gets a line naming each object in its colour.
/// Throws `Error` (INVALID_PARAMETER) as `orthogonal_slices_before_after()`, or if a label
/// volume does not have the dims of its row's volume.
Rgb_image orthogonal_slices_before_after(
    const Volume_3& before, const Volume_3& after, const std::array<int, 3>& voxel,
    const Volume_3* lens_field_before, const Volume_3* lens_field_after,
    const std::pair<double, double>& window, const Volume_3* labels_before,
    const Volume_3* labels_after, const std::vector<Object_outline>& objects);

/// As `orthogonal_slices_before_after()` with maximum intensity projections along the three
/// axes, and the silhouettes of the lens (`draw_projected_contour()`, levels 1 and 0.5).
Rgb_image mip_before_after(const Volume_3& before, const Volume_3& after,
                           const Volume_3* lens_field_before, const Volume_3* lens_field_after,
                           const std::pair<double, double>& window);

// ---- a field as the figures draw it, without its volume (issue 10: the default run's time) ----

/// A scalar field on the grid of a volume as far as the figures draw it: its three slices
/// through one voxel and, when computed, its minimum along each axis (what
/// `draw_projected_contour()` projects). View `a` is perpendicular to voxel axis `a` and holds
/// the values at (u, v), u and v the two other axes in increasing order, u fastest (a = 0:
/// (j, k), a = 1: (i, k), a = 2: (i, j)). A slice value is NaN where the field is undefined, a
/// minimum NaN where its ray has no finite value. Made from a whole volume by `field_views()`,
/// or voxel by voxel with `add()` (e.g. `lens_distance_views()` and `deformed_field_views()`
/// of volume_resampling.h, which need no volume of the field): the same values either way.
struct Field_views {
  std::array<int, 3> dims{{0, 0, 0}};        ///< the grid
  std::array<int, 3> voxel{{0, 0, 0}};       ///< the voxel (i, j, k) the slices go through
  std::array<std::vector<double>, 3> slices; ///< slice a: dims[u] * dims[v] values
  std::array<std::vector<double>, 3> minima; ///< as the slices; empty when not computed

  Field_views() = default;
  /// NaN views of a field on `dims` through `voxel`, with minima when `with_minima`. Throws
  /// `Error` (INVALID_PARAMETER) when a dim is < 1 or `voxel` is outside the grid.
  Field_views(const std::array<int, 3>& dims, const std::array<int, 3>& voxel, bool with_minima);
  /// Records the value of voxel (i, j, k) (in the grid; each voxel at most once): in the slices
  /// it is on and, when finite, in the three minima (a value replaces a minimum only when
  /// smaller: the first of equal values stays).
  void add(int i, int j, int k, double value) {
    const std::size_t nx = std::size_t(dims[0]), ny = std::size_t(dims[1]);
    const std::size_t p0 = std::size_t(j) + ny * std::size_t(k),
                      p1 = std::size_t(i) + nx * std::size_t(k),
                      p2 = std::size_t(i) + nx * std::size_t(j);
    if (i == voxel[0]) slices[0][p0] = value;
    if (j == voxel[1]) slices[1][p1] = value;
    if (k == voxel[2]) slices[2][p2] = value;
    if (minima[0].empty() || !std::isfinite(value)) return;
    fold(minima[0][p0], value);
    fold(minima[1][p1], value);
    fold(minima[2][p2], value);
  }
  /// Adds the values recorded in `other` (same grid and voxel, made from voxels not recorded
  /// here, coming after them in the order of the minima). Throws `Error` (INVALID_PARAMETER)
  /// when the grids, voxels or minima differ.
  void merge(const Field_views& other);

private:
  static void fold(double& minimum, double value) {
    if (std::isnan(minimum) || value < minimum) minimum = value; // NaN: none yet
  }
};

/// The views of the whole field volume `field` through `voxel` (minima when `with_minima`),
/// equal to those the figures take from it. Throws `Error` as `render_slice()`.
Field_views field_views(const Volume_3& field, const std::array<int, 3>& voxel,
                        bool with_minima = true);

/// `render_heat_slice()` of the field of `views` on the grid of `grid`, slice through
/// `views.voxel` perpendicular to `axis`. Throws `Error` (INVALID_PARAMETER) as
/// `render_heat_slice()` or when `views` is not on the grid of `grid`.
Rgb_image render_heat_slice(const Volume_3& grid, const Field_views& views, int axis, double vmin,
                            double vmax);

/// `draw_contour()` of the field of `views` on a picture of `grid` (slice through `views.voxel`
/// perpendicular to `axis`). Throws `Error` as `draw_contour()` and `render_heat_slice()`.
void draw_contour(Rgb_image& image, const Volume_3& grid, const Field_views& views, int axis,
                  double level, Rgb_colour colour);

/// `orthogonal_slices_before_after()` with the lens fields given by their views (through
/// `voxel`; null: no lens curve in that row). Throws `Error` as the volume form, or
/// (INVALID_PARAMETER) when views are not on their row's grid or not through `voxel`.
Rgb_image orthogonal_slices_before_after_views(
    const Volume_3& before, const Volume_3& after, const std::array<int, 3>& voxel,
    const Field_views* lens_field_before, const Field_views* lens_field_after,
    const std::pair<double, double>& window, const Volume_3* labels_before,
    const Volume_3* labels_after, const std::vector<Object_outline>& objects);

/// `mip_before_after()` with the lens fields given by their views (which need minima).
/// Throws `Error` as the volume form, or (INVALID_PARAMETER) when views are not on their row's
/// grid or have no minima.
Rgb_image mip_before_after_views(const Volume_3& before, const Volume_3& after,
                                 const Field_views* lens_field_before,
                                 const Field_views* lens_field_after,
                                 const std::pair<double, double>& window);

// ---- side-by-side comparison of lenses (lens4d magnify --compare) ---------------------------

/// One method's column of `lens_comparison_figure()`: a magnified volume and what it shows.
struct Lens_comparison_column {
  std::string title;                    ///< e.g. "4D lens: zoom 2.31" (drawn above the column)
  const Volume_3* volume = nullptr;     ///< the magnified volume (required)
  const Volume_3* lens_field = nullptr; ///< lens distance of what each voxel shows, or null
  const Volume_3* distortion = nullptr; ///< s1/s3 of the cell at each voxel, NaN outside
  /// The lens field by its views through the figure's voxel, instead of `lens_field` (which
  /// must then be null), or null: the figure draws only those slices, so they are all it needs.
  const Field_views* lens_field_views = nullptr;
  /// The distortion by its views through the figure's voxel, instead of `distortion` (null).
  const Field_views* distortion_views = nullptr;
};

/// The integer factor by which `lens_comparison_figure()` enlarges the pictures of `v`: the
/// smallest one that gives each of the three views at least `panel_readable_pixels` on its
/// long side (2 for ch2, whose coronal view is 181 x 181; 4 for a 64^3 volume), and never less
/// than `readable_scale(v)`. Throws `Error` as `readable_scale()`.
int lens_comparison_scale(const Volume_3& v);

/// A figure comparing magnifications side by side: one column per entry of `columns`, left to
/// right, each under its title; in a column, one row per view (sagittal, coronal, axial through
/// `voxel`), each row the gray slice of the column's volume in `window` (with the level-0.5 and
/// level-1 curves of its lens field, as in `orthogonal_slices_before_after()`) and the heat map
/// of its distortion field from `distortion_min` to `distortion_max` (with the level-1 curve of
/// the lens field in white, as distortion.png of `lens4d magnify`). Every view is enlarged by
/// `lens_comparison_scale()` and has its title and direction letters outside the image; one
/// colour bar ("s1/s3") on the right serves every heat map; a legend line names the curves.
/// For n^3 voxels of 1 mm and two columns the figure is 2 (2 (P + 40) + 4) + 12 + B + 8 pixels
/// wide and 32 + 4 + 3 (P + 64) + 8 + 4 + 28 + 8 tall, P = n `lens_comparison_scale()` and B =
/// `colour_bar_width(distortion_min, distortion_max, "s1/s3")`, when the titles fit.
/// A field given by its views (`Lens_comparison_column::lens_field_views`,
/// `distortion_views`) draws the same pixels as its volume.
/// Throws `Error` (INVALID_PARAMETER) for an empty list, a null volume, no distortion field or
/// both forms of a field, fields or volumes of other dims than the first column's volume, views
/// not through `voxel`, `voxel` outside the volume, or as `render_slice()` and `add_colour_bar()`.
Rgb_image lens_comparison_figure(const std::vector<Lens_comparison_column>& columns,
                                 const std::array<int, 3>& voxel,
                                 const std::pair<double, double>& window, double distortion_min,
                                 double distortion_max);

/// \var Rgb_colour::r
/// Red, 0..255.
/// \var Rgb_colour::g
/// Green, 0..255.
/// \var Rgb_colour::b
/// Blue, 0..255.
/// \var Rgb_image::width
/// Pixels per row.
/// \var Rgb_image::height
/// Rows.
/// \var Rgb_image::rgb
/// Width * height * 3 bytes, row by row from the top, r g b.
/// @}
} // namespace Lens4D
} // namespace CGAL

#endif // CGAL_LENS4D_IO_PICTURES_H
