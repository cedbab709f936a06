// Copyright (c) 2026 CGAL_Lens4D developers.
// SPDX-License-Identifier: LGPL-3.0-or-later
//
// Picture sizes for every input: bounded whatever the spacing ratio, small volumes enlarged to
// readable panels (CGAL's 64^3 skull_2.9.inr, Debian package libcgal-demo), titles that fit and
// direction letters outside the image.

#include "test_pictures_helpers.h"

using namespace lens4d_pictures_test;

namespace {

Volume_3 uniform_volume(std::array<int, 3> dims, std::array<double, 3> spacing, double value) {
  return make_volume(dims, spacing, Eigen::Vector3d::Zero(), Voxel_type::FLOAT32, value);
}

std::size_t count_colour(const Rgb_image& im, Rgb_colour c) {
  std::size_t n = 0;
  for (int y = 0; y < im.height; ++y)
    for (int x = 0; x < im.width; ++x)
      n += im.pixel(x, y) == c;
  return n;
}

} // namespace

BOOST_AUTO_TEST_SUITE(sizes)

BOOST_AUTO_TEST_CASE(picture_size_does_not_depend_on_the_spacing_ratio) {
  // issue 14: 1e-4 x 100 x 1 mm made a 10.8 GB picture
  const Volume_3 v = uniform_volume({{40, 30, 20}}, {{1e-4, 100.0, 1.0}}, 5.0);
  for (int axis = 0; axis < 3; ++axis) {
    const std::array<int, 2> s = picture_size(v, axis);
    BOOST_TEST_CONTEXT("axis " << axis) {
      BOOST_TEST(std::max(s[0], s[1]) <= panel_maximum_pixels);
      BOOST_TEST(std::min(s[0], s[1]) >= 1);
      const Rgb_image im = render_slice(v, axis, 3, 0.0, 10.0);
      BOOST_TEST(im.width == s[0]);
      BOOST_TEST(im.height == s[1]);
    }
  }
  const Rgb_image fig =
      orthogonal_slices_before_after(v, v, {{5, 5, 5}}, nullptr, nullptr, {0.0, 10.0});
  BOOST_TEST(fig.width <= 3 * (panel_maximum_pixels + 60) + 200);
  BOOST_TEST(fig.height <= 2 * (panel_maximum_pixels + 80) + 100);
  // a large isotropic grid is reduced too, keeping its aspect ratio
  const Volume_3 big = uniform_volume({{3000, 1500, 2}}, {{1.0, 1.0, 1.0}}, 5.0);
  const std::array<int, 2> s = picture_size(big, 2);
  BOOST_TEST(s[0] == panel_maximum_pixels);
  BOOST_TEST(s[1] == panel_maximum_pixels / 2);
  // ch2's grid keeps one pixel per voxel; an extreme grid is not enlarged
  const Volume_3 ch2_grid = uniform_volume({{181, 217, 181}}, {{1.0, 1.0, 1.0}}, 5.0);
  BOOST_TEST((picture_size(ch2_grid, 0) == std::array<int, 2>{{217, 181}}));
  BOOST_TEST(readable_scale(ch2_grid) == 1);
  BOOST_TEST(readable_scale(v) == 1);
  BOOST_TEST(readable_scale(uniform_volume({{64, 64, 64}}, {{1.0, 1.0, 1.0}}, 5.0)) == 4);
  const Rgb_image two = scale_picture(render_slice(ch2_grid, 2, 3, 0.0, 10.0), 2);
  BOOST_TEST(two.width == 362);
}

BOOST_AUTO_TEST_CASE(skull_panels_are_readable_with_letters_outside_the_image) {
  const std::string skull_path = LENS4D_SKULL_PATH;
  BOOST_REQUIRE_MESSAGE(fs::exists(skull_path),
                        skull_path << " is missing: apt-get install libcgal-demo (data.tar.gz)");
  const Volume_3 skull = read_volume(skull_path);
  BOOST_REQUIRE(skull.dims == (std::array<int, 3>{{64, 64, 64}}));
  const int f = readable_scale(skull);
  BOOST_TEST(f == 4);
  for (int axis = 0; axis < 3; ++axis) {
    const std::array<int, 2> s = picture_size(skull, axis);
    BOOST_TEST(f * std::max(s[0], s[1]) >= panel_readable_pixels);
  }
  const std::string dir = scratch_dir("skull");
  const auto window = percentile_window(skull);
  const std::array<int, 3> centre{{32, 32, 32}};
  write_png(orthogonal_slices_before_after(skull, skull, centre, nullptr, nullptr, window),
            dir + "/slices.png");
  write_png(mip_before_after(skull, skull, nullptr, nullptr, window), dir + "/mip.png");

  // On a uniform volume every image pixel has one gray: the images are whole (no letter and no
  // title over them) and each is 256 x 256.
  const Volume_3 u = uniform_volume({{64, 64, 64}}, skull.spacing, 1.0);
  const Rgb_image fig = orthogonal_slices_before_after(u, u, centre, nullptr, nullptr, {0.0, 2.0});
  const Rgb_colour gray = render_slice(u, 2, 32, 0.0, 2.0).pixel(0, 0);
  std::size_t image_pixels = 0;
  const std::size_t fu = std::size_t(readable_scale(u));
  for (int axis = 0; axis < 3; ++axis) {
    const std::array<int, 2> s = picture_size(u, axis);
    BOOST_TEST(fu * std::size_t(std::max(s[0], s[1])) >= std::size_t(panel_readable_pixels));
    image_pixels += 2 * fu * fu * std::size_t(s[0]) * std::size_t(s[1]); // before and after
  }
  BOOST_TEST(count_colour(fig, gray) == image_pixels);
  // the letters are drawn, and none touches the image
  const Rgb_colour letter{255, 120, 120};
  BOOST_TEST(count_colour(fig, letter) > 0u);
  for (int y = 1; y + 1 < fig.height; ++y)
    for (int x = 1; x + 1 < fig.width; ++x)
      if (fig.pixel(x, y) == letter)
        for (int dy = -1; dy <= 1; ++dy)
          for (int dx = -1; dx <= 1; ++dx)
            BOOST_TEST_REQUIRE((fig.pixel(x + dx, y + dy) != gray));
  // the widest title fits its panel
  BOOST_TEST(fig.width >= 3 * (text_width("sagittal i=32", 2) + 8));
}

BOOST_AUTO_TEST_CASE(a_title_wider_than_a_thin_volume_is_not_cut) {
  const Volume_3 thin = uniform_volume({{4, 300, 300}}, {{1.0, 1.0, 1.0}}, 1.0);
  const Rgb_image fig =
      orthogonal_slices_before_after(thin, thin, {{2, 150, 150}}, nullptr, nullptr, {0.0, 2.0});
  // the sagittal panel is 300 wide, the coronal and axial ones 4 pixels: their titles set the
  // width ("coronal j=150", "axial k=150")
  const int titles = text_width("coronal j=150", 2) + text_width("axial k=150", 2) + 16;
  BOOST_TEST(fig.width >= 300 + titles);
}

BOOST_AUTO_TEST_SUITE_END()
