// Copyright (c) 2026 CGAL_Lens4D developers.
// SPDX-License-Identifier: LGPL-3.0-or-later
//
// Figures of the real brain MRI ch2.nii.gz (181 x 217 x 181, 1 mm, Debian package mricron-data)
// with a sphere lens field of radius 20 mm centred at voxel (90, 108, 90). They are written to
// <build>/test/pictures/output/ch2 for a human to look at; the test checks sizes, that the
// outline is a circle of 20 pixels around the lens centre, and that the PNG files read back.

#include "test_pictures_helpers.h"

using namespace lens4d_pictures_test;

namespace {

Volume_3 read_ch2() {
  BOOST_REQUIRE_MESSAGE(fs::exists(LENS4D_CH2_PATH),
                        LENS4D_CH2_PATH << " is missing: apt-get install mricron-data");
  return read_volume(LENS4D_CH2_PATH);
}

} // namespace

BOOST_AUTO_TEST_SUITE(ch2)

BOOST_AUTO_TEST_CASE(ch2_figures_with_a_sphere_lens) {
  const Volume_3 brain = read_ch2();
  BOOST_REQUIRE(brain.dims == (std::array<int, 3>{{181, 217, 181}}));
  BOOST_TEST_MESSAGE("ch2 voxel_to_world:\n" << brain.voxel_to_world);
  const std::array<int, 3> centre{{90, 108, 90}};
  const double radius_mm = 20.0;
  const Volume_3 lens = sphere_field(brain, Eigen::Vector3d(90, 108, 90), radius_mm);
  const auto window = percentile_window(brain);
  BOOST_TEST_MESSAGE("ch2 window: " << window.first << " .. " << window.second);
  BOOST_CHECK_LT(window.first, window.second);
  BOOST_CHECK_LE(window.second, 255.0);

  const std::string dir = scratch_dir("ch2");
  // The three views: sizes in millimetres, outline a 20-pixel circle around the lens centre.
  const int sizes[3][2] = {{217, 181}, {181, 181}, {181, 217}};
  for (int axis = 0; axis < 3; ++axis) {
    Rgb_image im = render_slice(brain, axis, centre[axis], window.first, window.second);
    BOOST_CHECK_EQUAL(im.width, sizes[axis][0]);
    BOOST_CHECK_EQUAL(im.height, sizes[axis][1]);
    draw_contour(im, lens, axis, centre[axis], 1.0, lens_border_colour);
    const auto xy = pixel_of_voxel(brain, axis, {{90.0, 108.0, 90.0}});
    const Radius_stats s =
        radius_stats(pixels_of_colour(im, lens_border_colour), xy[0], xy[1], radius_mm);
    BOOST_CHECK_SMALL(s.mean - radius_mm, 0.3);
    BOOST_CHECK_LE(s.max_deviation, 0.8);
    BOOST_CHECK_EQUAL(s.empty_sectors, 0);
  }

  const Rgb_image slices =
      orthogonal_slices_before_after(brain, brain, centre, &lens, &lens, window);
  // A projection is brighter than a slice: window up to the largest value.
  const Rgb_image mips =
      mip_before_after(brain, brain, &lens, &lens, {window.first, brain.value_range().second});
  // Two rows of three views (plus titles, a legend and gaps).
  BOOST_CHECK_GT(slices.width, 217 + 181 + 181);
  BOOST_CHECK_GT(slices.height, 2 * 217);
  BOOST_CHECK_GT(mips.width, 217 + 181 + 181);
  BOOST_CHECK_GT(pixels_of_colour(slices, lens_border_colour).size(), 6 * 100u);
  BOOST_CHECK_GT(pixels_of_colour(mips, lens_border_colour).size(), 6 * 100u);
  write_png(slices, dir + "/ch2_slices_before_after.png");
  write_png(mips, dir + "/ch2_mip_before_after.png");
  BOOST_CHECK(read_png_rgb(dir + "/ch2_slices_before_after.png").rgb == slices.rgb);

  // The lens region of the axial view, 4 times larger (nearest), for a close look at the outline
  // (level 1, yellow; level 0.5, cyan) and its centre (red pixel).
  {
    Rgb_image axial = render_slice(brain, 2, centre[2], window.first, window.second);
    draw_contour(axial, lens, 2, centre[2], 0.5, lens_half_colour);
    draw_contour(axial, lens, 2, centre[2], 1.0, lens_border_colour);
    const auto xy = pixel_of_voxel(brain, 2, {{90.0, 108.0, 90.0}});
    axial.set_pixel(int(std::lround(xy[0])), int(std::lround(xy[1])), Rgb_colour{255, 0, 0});
    write_png(crop_and_zoom(axial, int(xy[0]) - 30, int(xy[1]) - 30, 61, 61, 4),
              dir + "/ch2_axial_lens_zoom.png");
  }

  // A heat map of the lens field with its colour bar (NaN beyond 2 radii: "outside").
  Volume_3 field = lens;
  for (double& x : field.data)
    if (x > 2.0) x = std::nan("");
  std::vector<Rgb_image> views;
  for (int axis = 0; axis < 3; ++axis) {
    Rgb_image im = render_heat_slice(field, axis, centre[axis], 0.0, 2.0);
    draw_contour(im, lens, axis, centre[axis], 1.0, Rgb_colour{255, 255, 255});
    views.push_back(im);
  }
  const Rgb_image heat = add_colour_bar(hconcat(views, 4), 0.0, 2.0, "d / r");
  write_png(heat, dir + "/ch2_lens_field_heat.png");
  BOOST_CHECK(pixels_of_colour(heat, invalid_value_colour).size() > 1000u);
}

BOOST_AUTO_TEST_SUITE_END()
