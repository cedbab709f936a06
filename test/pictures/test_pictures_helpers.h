// Copyright (c) 2026 CGAL_Lens4D developers.
// SPDX-License-Identifier: LGPL-3.0-or-later
//
// Shared helpers of the pictures tests: synthetic volumes and fields, a PNG reader (libpng),
// pixel statistics, scratch directories.

#ifndef CGAL_LENS4D_TEST_PICTURES_HELPERS_H
#define CGAL_LENS4D_TEST_PICTURES_HELPERS_H

#include <CGAL_Lens4D/IO/pictures.h>
#include <CGAL_Lens4D/IO/volume_io.h>

#include <boost/test/unit_test.hpp>

#include <png.h>

#include <cmath>
#include <cstring>
#include <filesystem>
#include <string>
#include <vector>

namespace lens4d_pictures_test {

using namespace CGAL::Lens4D;
namespace fs = std::filesystem;

/// A fresh, empty directory for one test case: <build>/test/pictures/output/<name>.
inline std::string scratch_dir(const std::string& name) {
  const fs::path dir = fs::path(LENS4D_TEST_OUTPUT_DIR) / name;
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir.string();
}

/// The names of the entries of `dir`.
inline std::vector<std::string> directory_entries(const std::string& dir) {
  std::vector<std::string> names;
  for (const auto& e : fs::directory_iterator(dir))
    names.push_back(e.path().filename().string());
  return names;
}

/// An axis-aligned float32 volume, origin 0, filled with `value`.
inline Volume_3 synthetic_volume(const std::array<int, 3>& dims,
                                 const std::array<double, 3>& spacing, double value = 0.0) {
  return make_volume(dims, spacing, Eigen::Vector3d::Zero(), Voxel_type::FLOAT32, value);
}

/// The field |p - c| / radius on the grid of `v`, with `c` the world position of the continuous
/// voxel coordinates `centre`.
inline Volume_3 sphere_field(const Volume_3& v, const Eigen::Vector3d& centre, double radius) {
  Volume_3 f = v;
  f.type = Voxel_type::FLOAT32;
  f.is_label_image = false;
  f.nifti.reset();
  const Eigen::Vector3d c = v.world_of_voxel(centre[0], centre[1], centre[2]);
  for (int k = 0; k < v.dims[2]; ++k)
    for (int j = 0; j < v.dims[1]; ++j)
      for (int i = 0; i < v.dims[0]; ++i)
        f(i, j, k) = (v.world_of_voxel(i, j, k) - c).norm() / radius;
  return f;
}

/// Reads an 8-bit RGB PNG back with libpng's simplified API (converting if needed).
inline Rgb_image read_png_rgb(const std::string& path) {
  png_image image;
  std::memset(&image, 0, sizeof image);
  image.version = PNG_IMAGE_VERSION;
  BOOST_REQUIRE_MESSAGE(png_image_begin_read_from_file(&image, path.c_str()) != 0,
                        "cannot read " << path << ": " << image.message);
  image.format = PNG_FORMAT_RGB;
  Rgb_image out(int(image.width), int(image.height));
  const bool ok = png_image_finish_read(&image, nullptr, out.rgb.data(), 0, nullptr) != 0;
  BOOST_REQUIRE_MESSAGE(ok, "cannot decode " << path << ": " << image.message);
  png_image_free(&image);
  return out;
}

/// The pixels of `image` equal to `c`, as (x, y).
inline std::vector<std::array<int, 2>> pixels_of_colour(const Rgb_image& image, Rgb_colour c) {
  std::vector<std::array<int, 2>> out;
  for (int y = 0; y < image.height; ++y)
    for (int x = 0; x < image.width; ++x)
      if (image.pixel(x, y) == c) out.push_back({{x, y}});
  return out;
}

/// The pixels of `image` that are not black.
inline std::vector<std::array<int, 2>> non_black_pixels(const Rgb_image& image) {
  std::vector<std::array<int, 2>> out;
  for (int y = 0; y < image.height; ++y)
    for (int x = 0; x < image.width; ++x)
      if (image.pixel(x, y) != Rgb_colour{}) out.push_back({{x, y}});
  return out;
}

/// Statistics of the distances of `pixels` to the point (cx, cy).
struct Radius_stats {
  double mean = 0, max_deviation = 0;
  int empty_sectors = 0; // of 36 sectors of 10 degrees around the centre
};

inline Radius_stats radius_stats(const std::vector<std::array<int, 2>>& pixels, double cx,
                                 double cy, double expected) {
  Radius_stats s;
  std::vector<int> sectors(36, 0);
  for (const auto& p : pixels) {
    const double dx = p[0] - cx, dy = p[1] - cy, d = std::hypot(dx, dy);
    s.mean += d;
    s.max_deviation = std::max(s.max_deviation, std::abs(d - expected));
    const double angle = std::atan2(dy, dx) + M_PI; // [0, 2 pi]
    sectors[std::min(35, int(angle / (2 * M_PI) * 36))]++;
  }
  if (!pixels.empty()) s.mean /= double(pixels.size());
  for (int n : sectors)
    if (n == 0) ++s.empty_sectors;
  return s;
}

/// The w x h block of `image` at (x0, y0), each pixel repeated `factor` x `factor` times.
inline Rgb_image crop_and_zoom(const Rgb_image& image, int x0, int y0, int w, int h, int factor) {
  Rgb_image out(w * factor, h * factor);
  for (int y = 0; y < out.height; ++y)
    for (int x = 0; x < out.width; ++x) {
      const int sx = x0 + x / factor, sy = y0 + y / factor;
      if (image.contains(sx, sy)) out.set_pixel(x, y, image.pixel(sx, sy));
    }
  return out;
}

/// True if `e` has code `c` (for BOOST_CHECK_EXCEPTION).
struct has_code {
  Error_code c;
  explicit has_code(Error_code code) : c(code) {}
  bool operator()(const Error& e) const { return e.code() == c; }
};

} // namespace lens4d_pictures_test

#endif // CGAL_LENS4D_TEST_PICTURES_HELPERS_H
