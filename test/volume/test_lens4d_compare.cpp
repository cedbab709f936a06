// lens4d magnify --compare: the 4D lens against the classical lenses at its measured zoom, on a
// 64^3 volume made here (its own ctest entry, volume_compare: the suite is disabled in `volume`).
#include "lens4d_program_support.h"

#include <CGAL_Lens4D/IO/pictures.h>
#include <CGAL_Lens4D/volume_lens.h>
#include <CGAL_Lens4D/volume_resampling.h>

#include <nlohmann/json.hpp>
#include <png.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstring>
#include <limits>
#include <vector>

using namespace volume_test;

namespace {

// A 64^3 float volume on a 1 mm grid with structure everywhere (so that a lens changes voxels
// wherever it moves them): smooth waves plus a bright ball off the centre.
const L4::Volume_3& small_volume() {
  static const L4::Volume_3 v = [] {
    L4::Volume_3 g = L4::make_volume({{64, 64, 64}}, {{1.0, 1.0, 1.0}}, Eigen::Vector3d(0, 0, 0),
                                     L4::Voxel_type::FLOAT32, 0.0);
    for (int k = 0; k < 64; ++k)
      for (int j = 0; j < 64; ++j)
        for (int i = 0; i < 64; ++i) {
          const bool ball = std::hypot(std::hypot(i - 36.0, j - 30.0), k - 33.0) < 4;
          g(i, j, k) = ball ? 400 : 100 + 40 * std::sin(i / 2.5) * std::cos(j / 3.5) + 2 * k;
        }
    L4::write_volume(g, "compare64.nii");
    return L4::read_volume("compare64.nii"); // the values as the program reads them (float32)
  }();
  return v;
}

// The size of a PNG file read completely by libpng (which checks every chunk); {-1, -1} if it is
// not a valid PNG.
std::array<int, 2> png_size(const std::string& path) {
  png_image image;
  std::memset(&image, 0, sizeof image);
  image.version = PNG_IMAGE_VERSION;
  if (!png_image_begin_read_from_file(&image, path.c_str())) return {{-1, -1}};
  image.format = PNG_FORMAT_RGB;
  std::vector<png_byte> pixels(PNG_IMAGE_SIZE(image));
  if (!png_image_finish_read(&image, nullptr, pixels.data(), 0, nullptr)) return {{-1, -1}};
  return {{int(image.width), int(image.height)}};
}

// The size of compare.png for a 64^3 volume (views enlarged 4 times: 256 pixels), from the layout
// that lens_comparison_figure() documents: per column, three rows of two views (each view in a
// 20-pixel letter margin under a 24-pixel title, 4 pixels apart) under a 32-pixel title; the
// columns 12 pixels apart; the colour bar; a 28-pixel legend; a 4-pixel frame.
std::array<int, 2> expected_figure_size(double bar_max) {
  const int view = 256 + 2 * 20, row_width = 2 * view + 4, row_height = 24 + view;
  const int column_height = 32 + 4 + 3 * row_height + 2 * 4;
  const int width = 2 * row_width + 12 + L4::colour_bar_width(1.0, bar_max, "s1/s3");
  return {{width + 2 * 4, column_height + 4 + 28 + 2 * 4}};
}

nlohmann::json report(const std::string& dir) {
  return nlohmann::json::parse(slurp(dir + "/report.json"));
}

/// The compare section of `dir`/report.json of a run on `in`: every classical lens matched to
/// the 4D lens's measured zoom within 2%, no inverted cell, every voxel beyond the lens equal to
/// the input (the report's count, and the best one's volume `magnified_BEST.ext` checked here),
/// the best is the lowest mean s1/s3 inside the lens, compare.png a valid PNG listed in the
/// outputs. Returns the report.
nlohmann::json check_comparison(const L4::Volume_3& in, const std::string& dir,
                                const std::string& ext) {
  const nlohmann::json rep = report(dir);
  BOOST_TEST_REQUIRE(rep.contains("compare"));
  const nlohmann::json& c = rep["compare"];
  const double zoom = rep["results"]["centre_magnification"].get<double>();
  BOOST_TEST(c["target_zoom"].get<double>() == zoom);
  BOOST_TEST_REQUIRE(c["methods"].size() == 4u);
  BOOST_TEST(c["methods"][0]["method"] == "4d");
  std::string best;
  double lowest = std::numeric_limits<double>::infinity();
  for (std::size_t i = 1; i < 4; ++i) {
    const nlohmann::json& m = c["methods"][i];
    BOOST_TEST_CONTEXT("method " << m["method"]) {
      BOOST_TEST_REQUIRE(m["status"] == "ok");
      const double z = m["centre_magnification"].get<double>();
      BOOST_TEST(std::abs(z / zoom - 1) <= 0.02, "zoom " << z << " for " << zoom);
      BOOST_TEST(m["voxels_beyond_lens"].get<std::size_t>() > in.data.size() / 2);
      BOOST_TEST(m["voxels_beyond_lens_changed"].get<std::size_t>() == 0u);
      BOOST_TEST(m["inverted_cells_output"].get<std::size_t>() == 0u);
      const double mean = m["lens_distortion_mean"].get<double>();
      BOOST_TEST(mean >= 1.0);
      if (mean < lowest) {
        lowest = mean;
        best = m["method"].get<std::string>();
      }
    }
  }
  BOOST_TEST(c["best"] == best);
  // every region of every method carries the keys of the report's regions (one writer,
  // region_json of IO/report.h: magnification_min and _max were missing here), and the 4D
  // method's regions are the report's own
  std::vector<std::string> keys;
  for (const auto& k : rep["results"]["focus"].items())
    keys.push_back(k.key());
  BOOST_TEST(keys.size() == 6u);
  for (const nlohmann::json& m : c["methods"])
    for (const char* region : {"focus", "transition", "context"})
      BOOST_TEST_CONTEXT(m["method"] << " " << region) {
        const nlohmann::json& g = m[region];
        std::vector<std::string> got;
        for (const auto& k : g.items())
          got.push_back(k.key());
        BOOST_TEST(got == keys, boost::test_tools::per_element());
        if (g.value("cells", 0) > 0) {
          BOOST_TEST(g["magnification_min"].get<double>() <= g["magnification_mean"].get<double>());
          BOOST_TEST(g["magnification_mean"].get<double>() <= g["magnification_max"].get<double>());
        }
        if (m["method"] == "4d") BOOST_TEST(g == rep["results"][region]);
      }
  BOOST_TEST(!c["criterion"].get<std::string>().empty());
  // the best classical lens's volume, checked here voxel by voxel
  const std::string best_file = "magnified_" + best + "." + ext;
  const auto& centre = rep["lens"]["centre_mm"];
  check_outside_kept(
      in, L4::read_volume(dir + "/" + best_file),
      Eigen::Vector3d(centre[0].get<double>(), centre[1].get<double>(), centre[2].get<double>()),
      c["beyond_lens_mm"].get<double>(), 500);
  BOOST_TEST(c["colour_bar_s1_s3"][0].get<double>() == 1.0);
  BOOST_TEST(png_size(dir + "/compare.png")[0] > 0, "compare.png is not a valid PNG");
  for (const std::string f : {"compare.png", best_file.c_str()})
    BOOST_TEST((std::find(rep["outputs"].begin(), rep["outputs"].end(), f) != rep["outputs"].end()),
               f << " is not in the report's outputs");
  return rep;
}

} // namespace

// disabled in the `volume` entry; the volume_compare entry runs it (--run_test=lens4d_compare)
BOOST_AUTO_TEST_SUITE(lens4d_compare, *boost::unit_test::disabled())

// One sphere lens at zoom 2 on the 64^3 volume: check_comparison(), compare.png of the layout's
// size, and the 4D outputs those of the same run without --compare.
BOOST_AUTO_TEST_CASE(the_classical_lenses_at_the_4d_zoom) {
  const std::string base = "magnify compare64.nii --magnification 2 --no-mesh -q ";
  small_volume();
  const Run r = run(base + "--compare -o compare_small");
  BOOST_TEST_REQUIRE(r.status == 0, r.err);
  const nlohmann::json rep = check_comparison(small_volume(), "compare_small", "nii");
  const double zoom = rep["results"]["centre_magnification"].get<double>();
  BOOST_TEST(std::abs(zoom / 2 - 1) <= 0.02, "4D zoom " << zoom);
  const std::array<int, 2> size = png_size("compare_small/compare.png");
  const std::array<int, 2> expected =
      expected_figure_size(rep["compare"]["colour_bar_s1_s3"][1].get<double>());
  BOOST_TEST(size[0] == expected[0]);
  BOOST_TEST(size[1] == expected[1]);
  // --compare adds; the 4D outputs stay those of the run without it
  const Run plain = run(base + "-o compare_plain");
  BOOST_TEST_REQUIRE(plain.status == 0, plain.err);
  for (const char* f : {"magnified.nii", "deformation.l4d", "slices.png", "distortion.png"})
    BOOST_TEST(
        (slurp(std::string("compare_small/") + f) == slurp(std::string("compare_plain/") + f)),
        f << " differs with --compare");
  BOOST_TEST(!report("compare_plain").contains("compare"));
  BOOST_TEST(!exists("compare_plain/compare.png"));
}

// The default ch2 run (lens height 30 mm) with --compare: check_comparison(), and the views of
// compare.png enlarged twice (ch2's 181-pixel views to 362): wider than the two columns of two
// 362-pixel views.
BOOST_AUTO_TEST_CASE(the_classical_lenses_at_the_4d_zoom_on_ch2) {
  const Run r = run("magnify --compare --no-mesh -q -o compare_ch2");
  BOOST_TEST_REQUIRE(r.status == 0, r.err);
  check_comparison(ch2(), "compare_ch2", "nii.gz");
  const std::array<int, 2> size = png_size("compare_ch2/compare.png");
  BOOST_TEST(size[0] > 4 * (362 + 40));
  BOOST_TEST(size[1] > 3 * (362 + 40));
}

// compare.png is drawn from the fields' slices alone (deformed_field_views without minima,
// computed at the voxels of the three slices only): its pixels are those of the figure drawn
// from the whole field volumes (deformed_lens_distance, cell_values_volume), and the slices are
// those of the views with minima (the pictures' full pass).
BOOST_AUTO_TEST_CASE(the_figure_from_slices_is_the_figure_from_volumes) {
  const L4::Volume_3& v = small_volume();
  L4::Lens_set_3 set;
  set.add(L4::Sphere_lens_3(v.world_of_voxel(30, 34, 31), 14.0));
  const L4::Volume_magnification m =
      L4::magnify_volume(v, set, L4::parameters::mesh_resolution(16).lens_height(10.0));
  const std::vector<double>& cd = m.deformation.cell_distortion;
  const std::array<int, 3> voxel = {{30, 34, 31}};
  const L4::Deformed_field_views slices =
      L4::deformed_field_views(v, m.deformation, set, cd, voxel, false);
  const L4::Deformed_field_views full = L4::deformed_field_views(v, m.deformation, set, cd, voxel);
  BOOST_TEST(slices.lens_distance.minima[0].empty());
  for (std::size_t a = 0; a < 3; ++a) {
    BOOST_TEST(slices.lens_distance.slices[a] == full.lens_distance.slices[a],
               boost::test_tools::per_element());
    BOOST_TEST(slices.cell_values.slices[a] == full.cell_values.slices[a],
               boost::test_tools::per_element());
  }
  const L4::Volume_3 lens = L4::deformed_lens_distance(v, m.deformation, set);
  const L4::Volume_3 dist = L4::cell_values_volume(v, m.deformation, cd);
  L4::Lens_comparison_column by_volumes, by_slices;
  by_volumes.title = by_slices.title = "4D lens";
  by_volumes.volume = by_slices.volume = &m.output;
  by_volumes.lens_field = &lens;
  by_volumes.distortion = &dist;
  by_slices.lens_field_views = &slices.lens_distance;
  by_slices.distortion_views = &slices.cell_values;
  const auto window = L4::percentile_window(v);
  const L4::Rgb_image a = L4::lens_comparison_figure({by_volumes, by_volumes}, voxel, window, 1, 2);
  const L4::Rgb_image b = L4::lens_comparison_figure({by_slices, by_slices}, voxel, window, 1, 2);
  BOOST_TEST(a.width == b.width);
  BOOST_TEST(a.height == b.height);
  BOOST_TEST((a.rgb == b.rgb), "the figures differ");
  // both forms of one field, or views through another voxel, are refused
  L4::Lens_comparison_column both = by_slices;
  both.distortion = &dist;
  BOOST_CHECK_THROW(L4::lens_comparison_figure({both}, voxel, window, 1, 2), L4::Error);
  BOOST_CHECK_THROW(L4::lens_comparison_figure({by_slices}, {{30, 34, 30}}, window, 1, 2),
                    L4::Error);
}

// --compare is a sphere lens of the 4D method on the grid: anything else is a usage error.
BOOST_AUTO_TEST_CASE(compare_with_another_method_or_lens_is_a_usage_error) {
  small_volume();
  expect_failure("magnify compare64.nii --compare --method lamar --magnification 2",
                 "compare_bad_method", "--compare runs every classical lens", 2);
  expect_failure("magnify compare64.nii --compare --lens-labels compare64.nii:400",
                 "compare_bad_labels", "--compare is for one sphere lens", 2);
  expect_failure("magnify compare64.nii --compare --mesh mesh3 --labels compare64.nii",
                 "compare_bad_mesh", "not with --mesh mesh3", 2);
}

BOOST_AUTO_TEST_SUITE_END()
