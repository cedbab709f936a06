// Copyright (c) 2026 CGAL_Lens4D developers.
// SPDX-License-Identifier: LGPL-3.0-or-later
//
// Slices, projections, heat maps and contours of synthetic volumes: where a voxel lands in the
// picture (orientation, flips), the aspect ratio of anisotropic voxels, the radius of the contour
// of a distance field, the colours, the errors.

#include "test_pictures_helpers.h"

#include "../../src/pictures/pictures_internal.h" // render_mips(), the figures' one-pass MIPs

#include <limits>
#include <random>

using namespace lens4d_pictures_test;

namespace {

const Rgb_colour white{255, 255, 255};

// The intensity-weighted centroid (x, y) of a gray picture.
std::array<double, 2> gray_centroid(const Rgb_image& image) {
  double sx = 0, sy = 0, s = 0;
  for (int y = 0; y < image.height; ++y)
    for (int x = 0; x < image.width; ++x) {
      const double w = image.pixel(x, y).r;
      sx += w * x;
      sy += w * y;
      s += w;
    }
  BOOST_REQUIRE(s > 0);
  return {{sx / s, sy / s}};
}

} // namespace

BOOST_AUTO_TEST_SUITE(render)

// dims (5, 6, 7), 1 mm, RAS: voxel (1, 2, 3) is bright. Axial (k = 3): x = i, y = ny - 1 - j;
// coronal (j = 2): x = i, y = nz - 1 - k; sagittal (i = 1): x = j, y = nz - 1 - k.
BOOST_AUTO_TEST_CASE(bright_voxel_lands_at_the_expected_pixel) {
  Volume_3 v = synthetic_volume({{5, 6, 7}}, {{1, 1, 1}});
  v(1, 2, 3) = 100;
  struct Expected {
    int axis, index, width, height, x, y;
  };
  const Expected cases[] = {
      {2, 3, 5, 6, 1, 6 - 1 - 2}, {1, 2, 5, 7, 1, 7 - 1 - 3}, {0, 1, 6, 7, 2, 7 - 1 - 3}};
  for (const Expected& e : cases) {
    BOOST_TEST_CONTEXT("axis " << e.axis) {
      for (int mip = 0; mip < 2; ++mip) {
        const Rgb_image im =
            mip ? render_mip(v, e.axis, 0, 100) : render_slice(v, e.axis, e.index, 0, 100);
        BOOST_CHECK_EQUAL(im.width, e.width);
        BOOST_CHECK_EQUAL(im.height, e.height);
        const auto lit = non_black_pixels(im);
        BOOST_REQUIRE_EQUAL(lit.size(), 1u);
        BOOST_CHECK_EQUAL(lit[0][0], e.x);
        BOOST_CHECK_EQUAL(lit[0][1], e.y);
        BOOST_CHECK(im.pixel(e.x, e.y) == white);
      }
      const auto xy = pixel_of_voxel(v, e.axis, {{1, 2, 3}});
      BOOST_CHECK_SMALL(xy[0] - e.x, 1e-12);
      BOOST_CHECK_SMALL(xy[1] - e.y, 1e-12);
      const auto size = picture_size(v, e.axis);
      BOOST_CHECK_EQUAL(size[0], e.width);
      BOOST_CHECK_EQUAL(size[1], e.height);
    }
  }
  // Another slice does not show the voxel.
  BOOST_CHECK(non_black_pixels(render_slice(v, 2, 4, 0, 100)).empty());
}

// An LPS-like grid (x and y directions negative): right and anterior must still point to the
// right / up, so the i and j axes are displayed reversed.
BOOST_AUTO_TEST_CASE(negative_directions_are_displayed_reversed) {
  Volume_3 v = synthetic_volume({{5, 6, 7}}, {{1, 1, 1}});
  Eigen::Matrix4d m = Eigen::Matrix4d::Identity();
  m(0, 0) = -1;
  m(1, 1) = -1;
  v.set_voxel_to_world(m);
  v(1, 2, 3) = 100;
  // axial: x = nx - 1 - i = 3, y = j (anterior up) = 2.
  auto lit = non_black_pixels(render_slice(v, 2, 3, 0, 100));
  BOOST_REQUIRE_EQUAL(lit.size(), 1u);
  BOOST_CHECK_EQUAL(lit[0][0], 3);
  BOOST_CHECK_EQUAL(lit[0][1], 2);
  // sagittal: x = ny - 1 - j = 3, y = nz - 1 - k = 3.
  lit = non_black_pixels(render_slice(v, 0, 1, 0, 100));
  BOOST_REQUIRE_EQUAL(lit.size(), 1u);
  BOOST_CHECK_EQUAL(lit[0][0], 3);
  BOOST_CHECK_EQUAL(lit[0][1], 3);
  // coronal: x = 3, y = 3.
  lit = non_black_pixels(render_mip(v, 1, 0, 100));
  BOOST_REQUIRE_EQUAL(lit.size(), 1u);
  BOOST_CHECK_EQUAL(lit[0][0], 3);
  BOOST_CHECK_EQUAL(lit[0][1], 3);
}

// Voxels of 1 x 2 x 3 mm: pictures are square in millimetres (pixel = smaller in-plane spacing).
BOOST_AUTO_TEST_CASE(anisotropic_spacing_gives_the_right_aspect_ratio) {
  Volume_3 v = synthetic_volume({{40, 20, 10}}, {{1, 2, 3}});
  // axial: 40 mm x 40 mm at 1 mm; coronal: 40 mm x 30 mm at 1 mm; sagittal: 40 x 30 mm at 2 mm.
  const int expected[3][2] = {{20, 15}, {40, 30}, {40, 40}};
  for (int axis = 0; axis < 3; ++axis) {
    const Rgb_image im = render_slice(v, axis, 0, 0, 1);
    BOOST_CHECK_EQUAL(im.width, expected[axis][0]);
    BOOST_CHECK_EQUAL(im.height, expected[axis][1]);
  }
  // A bright voxel appears (bilinearly spread) centred where pixel_of_voxel says, which is its
  // position in millimetres.
  v(10, 5, 2) = 100;
  const Rgb_image axial = render_slice(v, 2, 2, 0, 100);
  const auto c = gray_centroid(axial);
  const auto xy = pixel_of_voxel(v, 2, {{10, 5, 2}});
  BOOST_CHECK_SMALL(xy[0] - 10.0, 1e-12);                     // x = 10 mm at 1 mm pixels
  BOOST_CHECK_SMALL(xy[1] - (39.0 - (5.5 * 2 - 0.5)), 1e-12); // y = 39 - 10.5
  BOOST_CHECK_SMALL(c[0] - xy[0], 0.05);
  BOOST_CHECK_SMALL(c[1] - xy[1], 0.05);
  const Rgb_image sagittal = render_slice(v, 0, 10, 0, 100);
  const auto cs = gray_centroid(sagittal);
  const auto xys = pixel_of_voxel(v, 0, {{10, 5, 2}});
  BOOST_CHECK_SMALL(cs[0] - xys[0], 0.1);
  BOOST_CHECK_SMALL(cs[1] - xys[1], 0.1);
  BOOST_CHECK_SMALL(xys[0] - 5.0, 1e-12); // j = 5 at 2 mm pixels of 2 mm
  BOOST_CHECK_SMALL(xys[1] - (14.0 - (2.5 * 1.5 - 0.5)), 1e-12);
}

// The level-1 contour of |p - c| / r is a circle of r / pixel_size pixels, in every view, also
// with anisotropic voxels, and of radius sqrt(r^2 - d^2) on a slice at distance d from c.
BOOST_AUTO_TEST_CASE(contour_of_a_sphere_is_a_circle_of_the_right_radius) {
  const Volume_3 v = synthetic_volume({{64, 48, 40}}, {{0.5, 0.75, 1.0}});
  const Eigen::Vector3d centre(30, 24, 20);
  const double r = 10.0;
  const Volume_3 field = sphere_field(v, centre, r);
  const Rgb_colour yellow{255, 255, 0};
  const double pixel_mm[3] = {0.75, 0.5, 0.5};
  for (int axis = 0; axis < 3; ++axis) {
    for (double offset_mm : {0.0, 6.0}) {
      BOOST_TEST_CONTEXT("axis " << axis << ", slice " << offset_mm << " mm from the centre") {
        const int index = int(centre[axis] + offset_mm / v.spacing[axis]);
        Rgb_image im = render_slice(v, axis, index, 0, 1);
        draw_contour(im, field, axis, index, 1.0, yellow);
        const auto xy = pixel_of_voxel(v, axis, {{centre[0], centre[1], centre[2]}});
        const double radius = std::sqrt(r * r - offset_mm * offset_mm) / pixel_mm[axis];
        const auto pixels = pixels_of_colour(im, yellow);
        BOOST_REQUIRE(pixels.size() > 20u);
        const Radius_stats s = radius_stats(pixels, xy[0], xy[1], radius);
        BOOST_TEST_MESSAGE("axis " << axis << ": " << pixels.size() << " pixels, radius " << s.mean
                                   << " (expected " << radius << "), max deviation "
                                   << s.max_deviation);
        BOOST_CHECK_SMALL(s.mean - radius, 0.3);
        BOOST_CHECK_LE(s.max_deviation, 0.8);
        BOOST_CHECK_EQUAL(s.empty_sectors, 0);
      }
    }
  }
  // Axial centre by hand: x = 30, y = 71 - (24.5 * 72 / 48 - 0.5) = 34.75.
  const auto xy = pixel_of_voxel(v, 2, {{30, 24, 20}});
  BOOST_CHECK_SMALL(xy[0] - 30.0, 1e-12);
  BOOST_CHECK_SMALL(xy[1] - 34.75, 1e-12);

  // The silhouette of the sphere in a projection is a circle of radius r.
  for (int axis = 0; axis < 3; ++axis) {
    Rgb_image im = render_mip(v, axis, 0, 1);
    draw_projected_contour(im, field, axis, 1.0, yellow);
    const auto xy2 = pixel_of_voxel(v, axis, {{centre[0], centre[1], centre[2]}});
    const Radius_stats s =
        radius_stats(pixels_of_colour(im, yellow), xy2[0], xy2[1], r / pixel_mm[axis]);
    BOOST_CHECK_SMALL(s.mean - r / pixel_mm[axis], 0.3);
    BOOST_CHECK_LE(s.max_deviation, 0.8);
    BOOST_CHECK_EQUAL(s.empty_sectors, 0);
  }
}

// A synthetic label slice: an L-shaped object of label 3 and a square of label 5 on label 1.
// The outline is drawn exactly on the object voxels with a non-object 4-neighbour in the slice.
BOOST_AUTO_TEST_CASE(label_outline_is_drawn_exactly_on_the_object_border) {
  Volume_3 labels = synthetic_volume({{12, 10, 3}}, {{1, 1, 1}}, 1.0);
  for (int j = 2; j <= 7; ++j)
    for (int i = 2; i <= 5; ++i)
      labels(i, j, 1) = (i >= 4 && j >= 5) ? 1.0 : 3.0; // an L: a 4 x 6 block minus a corner
  for (int j = 0; j <= 3; ++j)
    for (int i = 8; i <= 11; ++i)
      labels(i, j, 1) = 5.0; // touches the slice edge (i = 11, j = 0)
  const auto in = [&](int i, int j, int id) {
    return i >= 0 && j >= 0 && i < 12 && j < 10 && std::lround(labels(i, j, 1)) == id;
  };
  const Rgb_colour magenta{255, 0, 255};
  for (const std::vector<int>& ids : {std::vector<int>{3}, std::vector<int>{3, 5}}) {
    BOOST_TEST_CONTEXT("ids " << ids.size()) {
      Rgb_image im = render_slice(labels, 2, 1, 0, 10);
      const std::size_t drawn = draw_label_outline(im, labels, 2, 1, ids, magenta);
      std::size_t expected = 0;
      for (int j = 0; j < 10; ++j)
        for (int i = 0; i < 12; ++i) {
          const auto member = [&](int a, int b) {
            for (int id : ids)
              if (in(a, b, id)) return true;
            return false;
          };
          bool border = false;
          if (member(i, j)) {
            const int nb[4][2] = {{i - 1, j}, {i + 1, j}, {i, j - 1}, {i, j + 1}};
            for (const auto& n : nb)
              if (n[0] >= 0 && n[1] >= 0 && n[0] < 12 && n[1] < 10 && !member(n[0], n[1]))
                border = true;
          }
          expected += border;
          // axial: x = i, y = ny - 1 - j
          BOOST_TEST((im.pixel(i, 9 - j) == magenta) == border, "voxel " << i << "," << j);
        }
      BOOST_TEST(drawn == expected);
    }
  }
  // the L's inner voxels (3, 3)..(3, 6) and the notch corner: (3, 4) is inside, (4, 4) border
  {
    Rgb_image im = render_slice(labels, 2, 1, 0, 10);
    draw_label_outline(im, labels, 2, 1, {3}, magenta);
    BOOST_TEST((im.pixel(3, 9 - 4) != magenta));
    BOOST_TEST((im.pixel(4, 9 - 4) == magenta));
  }
  // nothing where there is no object: another slice, an absent id, an empty id list
  for (int k : {0, 2}) {
    Rgb_image im = render_slice(labels, 2, k, 0, 10);
    const Rgb_image before = im;
    BOOST_TEST(draw_label_outline(im, labels, 2, k, {3, 5}, magenta) == 0u);
    BOOST_TEST((im.rgb == before.rgb));
  }
  Rgb_image im = render_slice(labels, 2, 1, 0, 10);
  BOOST_TEST(draw_label_outline(im, labels, 2, 1, {7}, magenta) == 0u);
  BOOST_TEST(draw_label_outline(im, labels, 2, 1, {}, magenta) == 0u);
  BOOST_TEST(pixels_of_colour(im, magenta).empty());
  // the other views cut the object along a line: sagittal i = 3 shows j = 2..7 at k = 1 only,
  // a one-voxel-thick strip, all of it outline
  Rgb_image sag = render_slice(labels, 0, 3, 0, 10);
  BOOST_TEST(draw_label_outline(sag, labels, 0, 3, {3}, magenta) == 6u);
  // wrong picture size
  Rgb_image small(3, 3);
  BOOST_CHECK_EXCEPTION(draw_label_outline(small, labels, 2, 1, {3}, magenta), Error,
                        has_code(Error_code::INVALID_PARAMETER));
  BOOST_CHECK_EXCEPTION(draw_label_outline(im, labels, 2, 3, {3}, magenta), Error,
                        has_code(Error_code::INVALID_PARAMETER));
}

// Anisotropic voxels (2 mm along j): each voxel covers 2 pixel rows; the outline is drawn on the
// object pixels next to a non-object pixel, i.e. the outermost pixel rows of the object.
BOOST_AUTO_TEST_CASE(label_outline_on_anisotropic_voxels) {
  Volume_3 labels = synthetic_volume({{8, 6, 1}}, {{1, 2, 1}}, 0.0);
  for (int j = 1; j <= 4; ++j)
    for (int i = 2; i <= 5; ++i)
      labels(i, j, 0) = 9.0;
  Rgb_image im = render_slice(labels, 2, 0, 0, 10);
  BOOST_REQUIRE_EQUAL(im.height, 12);
  const std::size_t drawn = draw_label_outline(im, labels, 2, 0, {9}, Rgb_colour{0, 230, 0});
  // the object is 4 x 8 pixels: its border ring has 2 * 4 + 2 * 8 - 4 = 20 pixels
  BOOST_TEST(drawn == 20u);
  BOOST_TEST(pixels_of_colour(im, Rgb_colour{0, 230, 0}).size() == 20u);
}

BOOST_AUTO_TEST_CASE(contour_checks_the_grid_and_level) {
  const Volume_3 v = synthetic_volume({{8, 9, 10}}, {{1, 1, 1}});
  const Volume_3 other = synthetic_volume({{8, 12, 10}}, {{1, 1, 1}});
  Rgb_image im = render_slice(v, 2, 0, 0, 1);
  BOOST_CHECK_EXCEPTION(draw_contour(im, other, 2, 0, 1.0, white), Error,
                        has_code(Error_code::INVALID_PARAMETER));
  BOOST_CHECK_EXCEPTION(draw_contour(im, v, 2, 0, std::nan(""), white), Error,
                        has_code(Error_code::INVALID_PARAMETER));
  BOOST_CHECK_EXCEPTION(draw_contour(im, v, 2, 10, 1.0, white), Error,
                        has_code(Error_code::INVALID_PARAMETER));
  // A constant field has no contour.
  const Rgb_image before = im;
  draw_contour(im, v, 2, 0, 1.0, white);
  BOOST_CHECK(im.rgb == before.rgb);
}

BOOST_AUTO_TEST_CASE(gray_window_and_invalid_values) {
  Volume_3 v = synthetic_volume({{4, 1, 1}}, {{1, 1, 1}});
  v.data = {-5.0, 10.0, 15.0, std::nan("")};
  const Rgb_image im = render_slice(v, 1, 0, 10.0, 20.0);
  BOOST_REQUIRE_EQUAL(im.width, 4);
  BOOST_REQUIRE_EQUAL(im.height, 1);
  BOOST_CHECK(im.pixel(0, 0) == (Rgb_colour{0, 0, 0}));       // clamped below
  BOOST_CHECK(im.pixel(1, 0) == (Rgb_colour{0, 0, 0}));       // window low
  BOOST_CHECK(im.pixel(2, 0) == (Rgb_colour{128, 128, 128})); // middle
  BOOST_CHECK(im.pixel(3, 0) == invalid_value_colour);        // NaN
}

BOOST_AUTO_TEST_CASE(heat_map_colours) {
  // The ramp goes from dark to light (luminance increases) and is clamped.
  double previous = -1;
  for (int i = 0; i <= 100; ++i) {
    const Rgb_colour c = heat_colour(i / 100.0);
    const double luminance = 0.2126 * c.r + 0.7152 * c.g + 0.0722 * c.b;
    BOOST_CHECK_GT(luminance, previous);
    previous = luminance;
  }
  BOOST_CHECK(heat_colour(-3) == heat_colour(0));
  BOOST_CHECK(heat_colour(7) == heat_colour(1));
  BOOST_CHECK(heat_colour(std::nan("")) == invalid_value_colour);

  Volume_3 f = synthetic_volume({{3, 2, 1}}, {{1, 1, 1}});
  f.data = {0.0, 0.5, 1.0, std::nan(""), 2.0, -1.0};
  const Rgb_image im = render_heat_slice(f, 2, 0, 0.0, 1.0);
  // Row 0 is j = 1 (y up).
  BOOST_CHECK(im.pixel(0, 1) == heat_colour(0.0));
  BOOST_CHECK(im.pixel(1, 1) == heat_colour(0.5));
  BOOST_CHECK(im.pixel(2, 1) == heat_colour(1.0));
  BOOST_CHECK(im.pixel(0, 0) == invalid_value_colour);
  BOOST_CHECK(im.pixel(1, 0) == heat_colour(1.0));
  BOOST_CHECK(im.pixel(2, 0) == heat_colour(0.0));
}

BOOST_AUTO_TEST_CASE(percentile_window_is_robust) {
  Volume_3 v = synthetic_volume({{10, 10, 10}}, {{1, 1, 1}});
  for (std::size_t i = 0; i < v.data.size(); ++i)
    v.data[i] = double(i);
  v.data[0] = std::nan("");
  v.data[1] = 1e9; // one extreme voxel does not move the window
  const auto w = percentile_window(v, 0.0, 0.99);
  BOOST_CHECK_EQUAL(w.first, 2.0);
  BOOST_CHECK_CLOSE(w.second, 2.0 + 0.99 * 998.0, 1e-9);
  const Volume_3 constant = synthetic_volume({{3, 3, 3}}, {{1, 1, 1}}, 7.0);
  const auto wc = percentile_window(constant);
  BOOST_CHECK_EQUAL(wc.first, 6.5);
  BOOST_CHECK_EQUAL(wc.second, 7.5);
  BOOST_CHECK_EXCEPTION(percentile_window(v, 0.5, 0.5), Error,
                        has_code(Error_code::INVALID_PARAMETER));
  Volume_3 all_nan = constant;
  for (double& x : all_nan.data)
    x = std::nan("");
  BOOST_CHECK_EXCEPTION(percentile_window(all_nan), Error, has_code(Error_code::INVALID_PARAMETER));
}

BOOST_AUTO_TEST_CASE(bad_arguments_throw) {
  const Volume_3 v = synthetic_volume({{4, 5, 6}}, {{1, 1, 1}});
  const auto invalid = has_code(Error_code::INVALID_PARAMETER);
  BOOST_CHECK_EXCEPTION(render_slice(v, 3, 0, 0, 1), Error, invalid);
  BOOST_CHECK_EXCEPTION(render_slice(v, -1, 0, 0, 1), Error, invalid);
  BOOST_CHECK_EXCEPTION(render_slice(v, 2, 6, 0, 1), Error, invalid);
  BOOST_CHECK_EXCEPTION(render_slice(v, 2, -1, 0, 1), Error, invalid);
  BOOST_CHECK_EXCEPTION(render_slice(v, 2, 0, 1, 1), Error, invalid);
  BOOST_CHECK_EXCEPTION(render_slice(v, 2, 0, 0, std::nan("")), Error, invalid);
  BOOST_CHECK_EXCEPTION(render_mip(v, 2, 2, 1), Error, invalid);
  BOOST_CHECK_EXCEPTION(render_heat_slice(v, 0, 4, 0, 1), Error, invalid);
  Volume_3 broken = v;
  broken.data.pop_back();
  BOOST_CHECK_EXCEPTION(render_slice(broken, 2, 0, 0, 1), Error, invalid);
  BOOST_CHECK_EXCEPTION(picture_size(v, 5), Error, invalid);
}

// The figures' MIPs of the three axes from one pass (row maxima kept in a register, one
// comparison per fold) have the pixels of render_mip() of each axis (project()), on values with
// NaNs, infinities, -0 and +0 and ties.
BOOST_AUTO_TEST_CASE(one_pass_mips_equal_the_projections) {
  Volume_3 v = synthetic_volume({{9, 7, 5}}, {{1, 1.5, 2}});
  std::mt19937 rng(4);
  const double specials[] = {std::numeric_limits<double>::quiet_NaN(),
                             std::numeric_limits<double>::infinity(), -0.0, 0.0, 50.0};
  for (double& x : v.data)
    x = rng() % 4 == 0 ? specials[rng() % 5] : double(rng() % 100) - 20;
  const std::array<Rgb_image, 3> mips = CGAL::Lens4D::pictures_internal::render_mips(v, -5, 90);
  for (int axis = 0; axis < 3; ++axis) {
    const Rgb_image ref = render_mip(v, axis, -5, 90);
    BOOST_TEST(ref.rgb == mips[std::size_t(axis)].rgb, "axis " << axis);
  }
}

BOOST_AUTO_TEST_SUITE_END()
