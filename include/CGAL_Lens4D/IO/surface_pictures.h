// Copyright (c) 2026 CGAL_Lens4D developers.
// SPDX-License-Identifier: LGPL-3.0-or-later
//
// Headless pictures of triangle surfaces: an orthographic z-buffer rendering with two-sided
// Lambert shading, an optional colour per triangle and an outlined patch.

#ifndef CGAL_LENS4D_IO_SURFACE_PICTURES_H
#define CGAL_LENS4D_IO_SURFACE_PICTURES_H

#include <CGAL_Lens4D/IO/pictures.h>
#include <CGAL_Lens4D/Triangle_surface_3.h>

/// \file
/// \ingroup PkgLens4DIO
/// \brief Headless pictures of triangle surfaces: an orthographic z-buffer rendering with two-sided
/// Lambert shading, an optional colour per triangle and an outlined patch.

namespace CGAL {
namespace Lens4D {
/// \addtogroup PkgLens4DIO
/// @{

/// An orthographic camera: the picture shows the square of side `extent` (world units) centred
/// on `centre` perpendicular to `direction` (from the eye into the scene), `up` upwards.
struct Surface_camera {
  Point_3 centre = Point_3::Zero();
  Point_3 direction = Point_3(0, 0, -1);
  Point_3 up = Point_3(0, 1, 0);
  double extent = 1;
  int size = 360; ///< picture width and height in pixels
};

/// Renders the triangles of `s` at `points` (one per vertex; `s.points` when empty). Triangle t
/// is drawn in `colours[t]` (light gray when `colours` is empty), shaded by |n . light|, on a
/// black background. The edges between a triangle with `outline[t]` != 0 and one without (or
/// the surface border) are drawn in `lens_border_colour` where visible.
/// Throws `Error` (INVALID_PARAMETER) for sizes that do not match or a bad camera.
Rgb_image render_surface(const Triangle_surface_3& s, const std::vector<Point_3>& points,
                         const Surface_camera& camera, const std::vector<Rgb_colour>& colours = {},
                         const std::vector<char>& outline = {});

/// The figure of a surface magnification: rows = two views of the whole surface (along the
/// second and the third longest axis of the input's bounding box, the longest axis up) and,
/// when `close_up_radius` > 0, the second view again on the square of side 3 * close_up_radius
/// around `close_up_centre`; columns = before, after, after coloured by `triangle_distortion`
/// (sigma1/sigma2, heat map on [1, distortion_max], with a colour bar). The focus patch
/// (`outline`) is outlined; the columns of a row use the same camera.
Rgb_image surface_before_after(const Triangle_surface_3& s, const std::vector<Point_3>& after,
                               const std::vector<double>& triangle_distortion,
                               const std::vector<char>& outline, double distortion_max = 2.0,
                               const Point_3& close_up_centre = Point_3::Zero(),
                               double close_up_radius = 0);


/// \var Surface_camera::centre
/// The point at the centre of the picture (world units).
/// \var Surface_camera::direction
/// The viewing direction (towards the scene).
/// \var Surface_camera::up
/// The up direction of the picture.
/// \var Surface_camera::extent
/// The world length shown across the picture's larger side.
/// @}
} // namespace Lens4D
} // namespace CGAL

#endif
