// Copyright (c) 2026 CGAL_Lens4D developers.
// SPDX-License-Identifier: LGPL-3.0-or-later
//
// Colour bar, concatenation, labels and PNG files: sizes, placement, a pixel-exact round trip
// through libpng, atomic writing.

#include "test_pictures_helpers.h"

#include <fstream>
#include <iterator>

using namespace lens4d_pictures_test;

namespace {

const Rgb_colour white{255, 255, 255};

Rgb_image patterned_image(int w, int h) {
  Rgb_image im(w, h);
  unsigned state = 12345u;
  for (auto& byte : im.rgb) {
    state = state * 1103515245u + 12345u;
    byte = std::uint8_t(state >> 16);
  }
  return im;
}

bool same_block(const Rgb_image& big, const Rgb_image& small, int x0, int y0) {
  for (int y = 0; y < small.height; ++y)
    for (int x = 0; x < small.width; ++x)
      if (big.pixel(x0 + x, y0 + y) != small.pixel(x, y)) return false;
  return true;
}

std::string file_content(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
}

} // namespace

BOOST_AUTO_TEST_SUITE(layout)

BOOST_AUTO_TEST_CASE(colour_bar_is_appended_with_the_right_size) {
  const Rgb_image image = patterned_image(90, 60);
  const double vmin = 0.5, vmax = 2.5;
  const std::string title = "zoom";
  const Rgb_image out = add_colour_bar(image, vmin, vmax, title);
  const int panel = colour_bar_width(vmin, vmax, title);
  // The labels are "0.5" ... "2.5" (3 characters, 12 pixels each at scale 2), the title is
  // shorter: margin, bar, gap, label, margin.
  BOOST_CHECK_EQUAL(panel, 10 + 16 + 12 + text_width("0.5", 2) + 10);
  BOOST_CHECK_EQUAL(out.width, image.width + panel);
  BOOST_CHECK_EQUAL(out.height, colour_bar_minimum_height); // 60 < 128: padded
  BOOST_CHECK(same_block(out, image, 0, 0));
  // The bar: the panel column with the most ramp colours goes from heat_colour(0) at the bottom
  // to heat_colour(1) at the top, monotonically.
  int best_x = -1, best_count = 0;
  for (int x = image.width; x < out.width; ++x) {
    int count = 0;
    for (int y = 0; y < out.height; ++y) {
      const Rgb_colour c = out.pixel(x, y);
      if (c != Rgb_colour{} && c != white) ++count;
    }
    if (count > best_count) {
      best_count = count;
      best_x = x;
    }
  }
  BOOST_REQUIRE(best_x > image.width);
  BOOST_CHECK_GT(best_count, 60);
  std::vector<Rgb_colour> bar;
  for (int y = 0; y < out.height; ++y) {
    const Rgb_colour c = out.pixel(best_x, y);
    if (c != Rgb_colour{} && c != white) bar.push_back(c);
  }
  BOOST_CHECK(bar.front() == heat_colour(1.0));
  BOOST_CHECK(bar.back() == heat_colour(0.0));
  // Tick labels: white pixels right of the bar, in the top and bottom quarters.
  int white_top = 0, white_bottom = 0;
  for (int y = 0; y < out.height; ++y)
    for (int x = best_x + 16; x < out.width; ++x)
      if (out.pixel(x, y) == white) (y < out.height / 2 ? white_top : white_bottom)++;
  BOOST_CHECK_GT(white_top, 20);
  BOOST_CHECK_GT(white_bottom, 20);

  // A tall picture keeps its height; a long title widens the panel.
  const Rgb_image tall = patterned_image(30, 300);
  const std::string long_title = "conformal distortion";
  const Rgb_image out2 = add_colour_bar(tall, 1.0, 1.6, long_title);
  BOOST_CHECK_EQUAL(out2.height, 300);
  BOOST_CHECK_EQUAL(colour_bar_width(1.0, 1.6, long_title), text_width(long_title, 2) + 20);
  BOOST_CHECK_EQUAL(out2.width, 30 + colour_bar_width(1.0, 1.6, long_title));
  BOOST_CHECK_EXCEPTION(add_colour_bar(image, 1, 1, ""), Error,
                        has_code(Error_code::INVALID_PARAMETER));
  BOOST_CHECK_EXCEPTION(add_colour_bar(Rgb_image(), 0, 1, ""), Error,
                        has_code(Error_code::INVALID_PARAMETER));
}

BOOST_AUTO_TEST_CASE(concatenation_sizes_and_placement) {
  const Rgb_image a = patterned_image(10, 20), b = patterned_image(7, 12);
  const Rgb_colour grey{50, 60, 70};
  const Rgb_image h = hconcat({a, b}, 3, grey);
  BOOST_CHECK_EQUAL(h.width, 10 + 3 + 7);
  BOOST_CHECK_EQUAL(h.height, 20);
  BOOST_CHECK(same_block(h, a, 0, 0));
  BOOST_CHECK(same_block(h, b, 13, 4)); // centred: (20 - 12) / 2
  BOOST_CHECK(h.pixel(11, 0) == grey);
  BOOST_CHECK(h.pixel(15, 0) == grey);
  const Rgb_image v = vconcat({a, b}, 2, grey);
  BOOST_CHECK_EQUAL(v.width, 10);
  BOOST_CHECK_EQUAL(v.height, 20 + 2 + 12);
  BOOST_CHECK(same_block(v, a, 0, 0));
  BOOST_CHECK(same_block(v, b, 1, 22));
  BOOST_CHECK_EXCEPTION(hconcat({}, 0), Error, has_code(Error_code::INVALID_PARAMETER));
  BOOST_CHECK_EXCEPTION(vconcat({a}, -1), Error, has_code(Error_code::INVALID_PARAMETER));
  BOOST_CHECK_EXCEPTION(Rgb_image(-1, 3), Error, has_code(Error_code::INVALID_PARAMETER));
}

BOOST_AUTO_TEST_CASE(labels_stay_in_their_box) {
  BOOST_CHECK_EQUAL(text_width("", 2), 0);
  BOOST_CHECK_EQUAL(text_width("a", 1), 5);
  BOOST_CHECK_EQUAL(text_width("before", 2), (6 * 6 - 1) * 2);
  BOOST_CHECK_EQUAL(text_width("ab\nlonger", 1), 6 * 6 - 1);
  BOOST_CHECK_EQUAL(text_height("x", 2), 16);
  BOOST_CHECK_EQUAL(text_height("x\ny", 1), 17);
  const std::string text = "Lens 0.5-1.0 gjpqy AZ az %";
  const Rgb_image blank(400, 40);
  Rgb_image im = blank;
  draw_label(im, 5, 7, text, white, 2);
  const auto ink = pixels_of_colour(im, white);
  BOOST_CHECK_GT(ink.size(), 200u);
  for (const auto& p : ink) {
    BOOST_CHECK_GE(p[0], 5);
    BOOST_CHECK_LT(p[0], 5 + text_width(text, 2));
    BOOST_CHECK_GE(p[1], 7);
    BOOST_CHECK_LT(p[1], 7 + text_height(text, 2));
  }
  // Every character of the alphabet has ink, and distinct characters differ.
  const std::string alphabet =
      "0123456789.,-+/:=()%_<>|?ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz";
  std::vector<std::vector<std::uint8_t>> seen;
  for (char c : alphabet) {
    Rgb_image g(5, 8);
    draw_label(g, 0, 0, std::string(1, c), white, 1);
    BOOST_CHECK_MESSAGE(!pixels_of_colour(g, white).empty(), "no ink for '" << c << "'");
    for (const auto& other : seen)
      BOOST_CHECK_MESSAGE(other != g.rgb, "'" << c << "' looks like another character");
    seen.push_back(g.rgb);
  }
  // Exactly the rows of font_5x7.txt, in order and not mirrored: '1' and an unknown character
  // (a hollow box).
  const char* one_rows[] = {"..#..", ".##..", "..#..", "..#..", "..#..", "..#..", ".###.", "....."};
  const char* box_rows[] = {"#####", "#...#", "#...#", "#...#", "#...#", "#...#", "#####", "....."};
  for (const auto& [c, rows] : {std::pair<char, const char**>{'1', one_rows}, {'~', box_rows}}) {
    Rgb_image g(5, 8);
    draw_label(g, 0, 0, std::string(1, c), white, 1);
    for (int r = 0; r < 8; ++r)
      for (int col = 0; col < 5; ++col)
        BOOST_CHECK_MESSAGE((g.pixel(col, r) == white) == (rows[r][col] == '#'),
                            "'" << c << "' row " << r << " column " << col);
  }
  // Clipped at the border, no crash.
  draw_label(im, 395, 35, "WWW", white, 3);
  draw_label(im, -20, -5, "WWW", white, 3);
  BOOST_CHECK_EXCEPTION(draw_label(im, 0, 0, "x", white, 0), Error,
                        has_code(Error_code::INVALID_PARAMETER));
}

BOOST_AUTO_TEST_CASE(png_round_trip_is_pixel_exact) {
  const std::string dir = scratch_dir("png_round_trip");
  const std::string path = dir + "/pattern.png";
  const Rgb_image im = patterned_image(37, 23);
  write_png(im, path);
  const Rgb_image back = read_png_rgb(path);
  BOOST_CHECK_EQUAL(back.width, 37);
  BOOST_CHECK_EQUAL(back.height, 23);
  BOOST_CHECK(back.rgb == im.rgb);
  // Overwriting replaces the file; no temporary file is left behind.
  const Rgb_image im2 = patterned_image(5, 9);
  write_png(im2, path);
  BOOST_CHECK(read_png_rgb(path).rgb == im2.rgb);
  BOOST_CHECK_EQUAL(directory_entries(dir).size(), 1u);
}

BOOST_AUTO_TEST_CASE(png_write_failures_leave_no_file) {
  const std::string dir = scratch_dir("png_failures");
  const std::string missing = dir + "/no_such_directory/figure.png";
  try {
    write_png(patterned_image(4, 4), missing);
    BOOST_ERROR("writing into a missing directory did not throw");
  } catch (const Error& e) {
    BOOST_CHECK(e.code() == Error_code::IO_ERROR);
    BOOST_CHECK_MESSAGE(std::string(e.what()).find(missing) != std::string::npos,
                        "the message does not name the path: " << e.what());
  }
  BOOST_CHECK(!fs::exists(dir + "/no_such_directory"));
  BOOST_CHECK(directory_entries(dir).empty());
  // A directory as target.
  BOOST_CHECK_EXCEPTION(write_png(patterned_image(4, 4), dir), Error,
                        has_code(Error_code::IO_ERROR));
  // A bad picture does not touch an existing file.
  const std::string path = dir + "/kept.png";
  write_png(patterned_image(6, 6), path);
  const std::string content = file_content(path);
  Rgb_image bad = patterned_image(6, 6);
  bad.rgb.pop_back();
  BOOST_CHECK_EXCEPTION(write_png(bad, path), Error, has_code(Error_code::INVALID_PARAMETER));
  BOOST_CHECK_EXCEPTION(write_png(Rgb_image(), path), Error,
                        has_code(Error_code::INVALID_PARAMETER));
  BOOST_CHECK(file_content(path) == content);
  BOOST_CHECK_EQUAL(directory_entries(dir).size(), 1u);
}

// Object outlines in the before / after figure: drawn in the object's colour in the rows whose
// label volume is given, the after outline from the after labels, and a legend line added.
BOOST_AUTO_TEST_CASE(figure_outlines_objects_before_and_after) {
  const int n = 80;
  const Volume_3 gray = synthetic_volume({{n, n, n}}, {{1, 1, 1}}, 50.0);
  Volume_3 before = synthetic_volume({{n, n, n}}, {{1, 1, 1}}, 0.0), after = before;
  for (int k = 0; k < n; ++k)
    for (int j = 0; j < n; ++j)
      for (int i = 0; i < n; ++i) {
        const double r =
            std::sqrt((i - 40.0) * (i - 40.0) + (j - 40.0) * (j - 40.0) + (k - 40.0) * (k - 40.0));
        if (r <= 10) before(i, j, k) = 7;
        if (r <= 20) after(i, j, k) = 7; // the object grown twice
      }
  const std::vector<Object_outline> objects{{{7}, object_outline_colour(0), "label 7"}};
  const std::array<int, 3> centre{{40, 40, 40}};
  const Rgb_image plain =
      orthogonal_slices_before_after(gray, gray, centre, nullptr, nullptr, {0.0, 100.0});
  const Rgb_image both = orthogonal_slices_before_after(gray, gray, centre, nullptr, nullptr,
                                                        {0.0, 100.0}, &before, &after, objects);
  const Rgb_image top_only = orthogonal_slices_before_after(
      gray, gray, centre, nullptr, nullptr, {0.0, 100.0}, &before, nullptr, objects);
  BOOST_TEST(both.width == plain.width);
  BOOST_TEST(both.height > plain.height); // the legend line
  BOOST_TEST(pixels_of_colour(plain, object_outline_colour(0)).empty());
  // the outline pixels of each row, without the legend's text (below both rows)
  const auto count_rows = [](const Rgb_image& im, Rgb_colour c, int y0, int y1) {
    std::size_t n = 0;
    for (int y = y0; y < y1; ++y)
      for (int x = 0; x < im.width; ++x)
        n += im.pixel(x, y) == c;
    return n;
  };
  const int row = (plain.height - 4) / 2;
  const Rgb_colour c = object_outline_colour(0);
  const std::size_t top = count_rows(both, c, 0, row), bottom = count_rows(both, c, row, 2 * row);
  BOOST_TEST_MESSAGE("outline pixels: before " << top << ", after " << bottom);
  write_png(both, scratch_dir("outlines") + "/outlines_before_after.png");
  BOOST_TEST(top > 3 * 50u);              // three circles of radius 10 (about 56 pixels each)
  BOOST_TEST(bottom > 1.7 * double(top)); // radius 20: about twice as many
  BOOST_TEST(bottom < 2.3 * double(top));
  BOOST_TEST(count_rows(top_only, c, 0, row) == top);
  BOOST_TEST(count_rows(top_only, c, row, 2 * row) == 0u);
  BOOST_TEST(pixels_of_colour(top_only, c).size() > top); // the legend names the object
  // the colours differ from each other and from the lens curves
  for (std::size_t i = 0; i < 6; ++i) {
    BOOST_TEST((object_outline_colour(i) != lens_border_colour));
    BOOST_TEST((object_outline_colour(i) != lens_half_colour));
    for (std::size_t j = 0; j < i; ++j)
      BOOST_TEST((object_outline_colour(i) != object_outline_colour(j)));
  }
  const Volume_3 wrong = synthetic_volume({{n, n, n - 1}}, {{1, 1, 1}}, 0.0);
  BOOST_CHECK_EXCEPTION(orthogonal_slices_before_after(gray, gray, centre, nullptr, nullptr,
                                                       {0.0, 100.0}, &wrong, nullptr, objects),
                        Error, has_code(Error_code::INVALID_PARAMETER));
}

BOOST_AUTO_TEST_SUITE_END()
