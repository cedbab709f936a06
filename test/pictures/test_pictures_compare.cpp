// Copyright (c) 2026 CGAL_Lens4D developers.
// SPDX-License-Identifier: LGPL-3.0-or-later
//
// lens_comparison_figure() (compare.png of lens4d magnify --compare): the enlargement, the size
// of the layout, each view drawn where the layout puts it and equal to the renderer's picture,
// the shared colour bar, bad inputs.

#include "common/check_error.h"
#include "test_pictures_helpers.h"

using namespace lens4d_pictures_test;

namespace {

// A 64^3 gray ramp and a distortion field going from 1 to 2 along x.
struct Two_columns {
  Volume_3 a = synthetic_volume({{64, 64, 64}}, {{1.0, 1.0, 1.0}});
  Volume_3 b = a, da = a, db = a;
  Two_columns() {
    for (int k = 0; k < 64; ++k)
      for (int j = 0; j < 64; ++j)
        for (int i = 0; i < 64; ++i) {
          a(i, j, k) = i + j + k;
          b(i, j, k) = 200 - i;
          da(i, j, k) = 1 + i / 63.0;
          db(i, j, k) = 1.5;
        }
  }
  std::vector<Lens_comparison_column> columns() const {
    return {{"4D lens: zoom 2.00", &a, nullptr, &da}, {"lamar_cubic: zoom 2.00", &b, nullptr, &db}};
  }
};

bool same_block(const Rgb_image& big, const Rgb_image& small, int x0, int y0) {
  for (int y = 0; y < small.height; ++y)
    for (int x = 0; x < small.width; ++x)
      if (big.pixel(x0 + x, y0 + y) != small.pixel(x, y)) return false;
  return true;
}

} // namespace

BOOST_AUTO_TEST_SUITE(comparison_figure)

BOOST_AUTO_TEST_CASE(views_are_enlarged_to_a_readable_size) {
  BOOST_TEST(lens_comparison_scale(synthetic_volume({{64, 64, 64}}, {{1.0, 1.0, 1.0}})) == 4);
  // ch2's grid: the coronal view is 181 x 181, so twice
  BOOST_TEST(lens_comparison_scale(synthetic_volume({{181, 217, 181}}, {{1.0, 1.0, 1.0}})) == 2);
  BOOST_TEST(lens_comparison_scale(synthetic_volume({{300, 260, 256}}, {{1.0, 1.0, 1.0}})) == 1);
}

BOOST_AUTO_TEST_CASE(layout_size_views_and_colour_bar) {
  const Two_columns t;
  const std::array<int, 3> voxel{{20, 30, 40}};
  const Rgb_image f = lens_comparison_figure(t.columns(), voxel, {0.0, 189.0}, 1.0, 2.0);
  // per column three rows of two views (256 + 2 * 20 letter margin, under 24 pixels of title,
  // 4 apart), under a 32-pixel title; columns 12 apart; the bar; a 28-pixel legend; a 4-pixel
  // frame
  const int view = 256 + 40, column_width = 2 * view + 4;
  const int column_height = 32 + 4 + 3 * (24 + view) + 2 * 4;
  BOOST_TEST(f.width == 2 * column_width + 12 + colour_bar_width(1.0, 2.0, "s1/s3") + 8);
  BOOST_TEST(f.height == column_height + 4 + 28 + 8);
  // each view of each column where the layout puts it, equal to the renderer's picture
  for (int c = 0; c < 2; ++c)
    for (int axis = 0; axis < 3; ++axis) {
      const Volume_3& v = c == 0 ? t.a : t.b;
      const Volume_3& d = c == 0 ? t.da : t.db;
      const int x = 4 + c * (column_width + 12) + 20;
      const int y = 4 + 32 + 4 + axis * (24 + view + 4) + 24 + 20;
      BOOST_TEST_CONTEXT("column " << c << ", axis " << axis) {
        BOOST_TEST(
            same_block(f, scale_picture(render_slice(v, axis, voxel[axis], 0.0, 189.0), 4), x, y));
        BOOST_TEST(same_block(f,
                              scale_picture(render_heat_slice(d, axis, voxel[axis], 1.0, 2.0), 4),
                              x + view + 4, y));
      }
    }
  // one colour bar, right of the columns: a column of pixels runs from heat_colour(0) to (1)
  int bar_pixels = 0;
  bool low = false, high = false;
  for (int x = 4 + 2 * column_width + 12; x < f.width - 4; ++x)
    for (int y = 0; y < column_height; ++y) {
      const Rgb_colour p = f.pixel(x, 4 + y);
      low = low || p == heat_colour(0.0);
      high = high || p == heat_colour(1.0);
      bar_pixels += p == heat_colour(0.5);
    }
  BOOST_TEST(low);
  BOOST_TEST(high);
  BOOST_TEST(bar_pixels > 0);
}

BOOST_AUTO_TEST_CASE(bad_inputs_throw) {
  const Two_columns t;
  const std::array<int, 3> voxel{{20, 30, 40}};
  const Volume_3 other = synthetic_volume({{32, 64, 64}}, {{1.0, 1.0, 1.0}});
  const auto figure = [&](std::vector<Lens_comparison_column> c, std::array<int, 3> at) {
    return [c, at]() { lens_comparison_figure(c, at, {0.0, 1.0}, 1.0, 2.0); };
  };
  using lens4d_test::check_error;
  const Error_code bad = Error_code::INVALID_PARAMETER;
  check_error(figure({}, voxel), bad);
  check_error(figure({{"x", &t.a, nullptr, nullptr}}, voxel), bad);
  check_error(figure({{"x", nullptr, nullptr, &t.da}}, voxel), bad);
  check_error(figure({{"x", &t.a, nullptr, &t.da}, {"y", &other, nullptr, &t.db}}, voxel), bad);
  check_error(figure({{"x", &t.a, &other, &t.da}}, voxel), bad);
  check_error(figure(t.columns(), {{64, 0, 0}}), bad);
  check_error([&] { lens_comparison_figure(t.columns(), voxel, {1.0, 1.0}, 1.0, 2.0); }, bad);
  check_error([&] { lens_comparison_figure(t.columns(), voxel, {0.0, 1.0}, 2.0, 1.0); }, bad);
}

BOOST_AUTO_TEST_SUITE_END()
