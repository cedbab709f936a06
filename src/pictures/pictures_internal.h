// Copyright (c) 2026 CGAL_Lens4D developers.
// SPDX-License-Identifier: LGPL-3.0-or-later
//
// Private helpers of the pictures area: the one mapping from voxels to pixels shared by every
// rendering and contour function, 2D planes of values (slices, projections) and their sampling.

#ifndef CGAL_LENS4D_SRC_PICTURES_PICTURES_INTERNAL_H
#define CGAL_LENS4D_SRC_PICTURES_PICTURES_INTERNAL_H

#include <CGAL_Lens4D/IO/pictures.h>

#include <string>
#include <vector>

namespace CGAL {
namespace Lens4D {
namespace pictures_internal {

/// Throws `Error(code, message)`.
[[noreturn]] void fail(Error_code code, const std::string& message);

/// How the (u, v) plane perpendicular to a voxel axis is displayed.
struct Plane_mapping {
  int axis = 2;              ///< the voxel axis perpendicular to the picture
  int u_axis = 0;            ///< the voxel axis displayed horizontally
  int v_axis = 1;            ///< the voxel axis displayed vertically
  int nu = 1, nv = 1;        ///< number of voxels along u_axis and v_axis
  bool flip_u = false;       ///< u decreases to the right (its direction points to a negative world
                             ///< direction)
  bool flip_v = false;       ///< v decreases upwards
  int width = 1, height = 1; ///< picture size in pixels
  char right = 'R', left = 'L', up = 'S', down = 'I'; ///< world direction letters of the edges

  /// The continuous plane coordinates (u, v) of the centre of pixel (x, y).
  void plane_of_pixel(int x, int y, double& u, double& v) const;
  /// The continuous pixel coordinates of the plane coordinates (u, v).
  void pixel_of_plane(double u, double v, double& x, double& y) const;
};

/// The mapping of the pictures of `v` perpendicular to `axis`; throws INVALID_PARAMETER for a
/// bad axis or an empty or inconsistent volume.
Plane_mapping plane_mapping(const Volume_3& v, int axis);

/// A 2D array of values on the (u, v) plane of a mapping, u fastest.
struct Plane {
  int nu = 0, nv = 0;
  std::vector<double> values;
  double at(int u, int v) const { return values[std::size_t(u) + std::size_t(nu) * v]; }
  /// Bilinear at (u, v) (clamped to the plane) when the four voxels used are finite, else the
  /// nearest voxel (which may be NaN).
  double sample(double u, double v) const;
};

/// Slice `index` of `v` perpendicular to `m.axis`; throws INVALID_PARAMETER for a bad index.
Plane extract_slice(const Volume_3& v, const Plane_mapping& m, int index);

/// The maximum (or minimum) of the finite values of `v` along `m.axis`, NaN where there is none.
Plane project(const Volume_3& v, const Plane_mapping& m, bool maximum);

/// The plane sampled at the centre of every pixel of the mapping (width * height, row 0 top).
std::vector<double> sample_pixels(const Plane& p, const Plane_mapping& m);

/// Draws on `image` (of mapping m's size) the `level` curve of plane p (see draw_contour()).
void contour_on_picture(Rgb_image& image, const Plane& p, const Plane_mapping& m, double level,
                        Rgb_colour colour);

/// render_mip(v, axis, ...) for the three axes, from one pass over the volume.
std::array<Rgb_image, 3> render_mips(const Volume_3& v, double window_min, double window_max);

/// The heat-map picture of plane p (see render_heat_slice()).
Rgb_image heat_picture(const Plane& p, const Plane_mapping& m, double vmin, double vmax);

/// Slice m.axis of the views as a plane of mapping m (on the views' grid).
Plane slice_plane(const Field_views& f, const Plane_mapping& m);
/// The minimum along m.axis of the views as a plane; throws INVALID_PARAMETER (naming `who`)
/// when the views have no minima.
Plane minimum_plane(const Field_views& f, const Plane_mapping& m, const char* who);
/// Throws INVALID_PARAMETER (naming `who`) unless `f` is null or complete views on the grid of
/// `grid` (through `*voxel` when given).
void check_field_views(const Field_views* f, const Volume_3& grid, const std::array<int, 3>* voxel,
                       const char* who);

/// Throws INVALID_PARAMETER unless lo and hi are finite with lo < hi; `what` names them.
void check_range(double lo, double hi, const char* what);

// ---- figure layout (src/pictures/layout.cpp), shared by the figures --------------------------
const Rgb_colour white{255, 255, 255}, gap_colour{60, 60, 60};
/// Pixels between the parts of a figure, and its frame; the height of a view's title strip.
constexpr int figure_gap = 4, title_strip_height = 24;
/// The margin around each view that holds its direction letters (a letter is 14 pixels tall).
constexpr int letter_margin = 20;

/// Copies `src` into `dst` with its top-left corner at (x0, y0) (clipped).
void blit(Rgb_image& dst, const Rgb_image& src, int x0, int y0);

/// `image` in a black margin of letter_margin pixels, the world direction letters of mapping `m`
/// in the middle of each side: outside the image, never over it.
Rgb_image with_direction_letters(const Rgb_image& image, const Plane_mapping& m);

/// `image` centred in a black box `height` pixels tall under a title strip, both as wide as the
/// wider of the image and the title (a title is never cut).
Rgb_image with_title(const Rgb_image& image, const std::string& title, int height);

} // namespace pictures_internal
} // namespace Lens4D
} // namespace CGAL

#endif // CGAL_LENS4D_SRC_PICTURES_PICTURES_INTERNAL_H
