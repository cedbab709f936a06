// Copyright (c) 2026 CGAL_Lens4D developers.
// SPDX-License-Identifier: LGPL-3.0-or-later
//
// PNG writing with libpng, through a temporary file renamed onto the target.

#include "pictures_internal.h"

#include <png.h>

#include <atomic>
#include <cerrno>
#include <csetjmp>
#include <cstdio>
#include <cstring>
#include <filesystem>

#include <unistd.h>

namespace CGAL {
namespace Lens4D {

using namespace pictures_internal;

namespace {

struct Png_error_state {
  char message[256];
};

void lens4d_png_error(png_structp png, png_const_charp message) {
  auto* state = static_cast<Png_error_state*>(png_get_error_ptr(png));
  std::snprintf(state->message, sizeof state->message, "%s", message);
  png_longjmp(png, 1);
}

void lens4d_png_warning(png_structp, png_const_charp) {}

// Encodes `image` into the open file `file`; false (and `state->message`) on failure. libpng
// reports errors by longjmp: no object with a destructor lives in this frame.
bool encode_png(std::FILE* file, const Rgb_image& image, Png_error_state* state) {
  png_structp png =
      png_create_write_struct(PNG_LIBPNG_VER_STRING, state, lens4d_png_error, lens4d_png_warning);
  if (png == nullptr) {
    std::snprintf(state->message, sizeof state->message, "cannot create the libpng writer");
    return false;
  }
  png_infop info = png_create_info_struct(png);
  if (info == nullptr) {
    png_destroy_write_struct(&png, nullptr);
    std::snprintf(state->message, sizeof state->message, "cannot create the libpng info");
    return false;
  }
  if (setjmp(png_jmpbuf(png))) {
    png_destroy_write_struct(&png, &info);
    return false;
  }
  png_init_io(png, file);
  png_set_IHDR(png, info, png_uint_32(image.width), png_uint_32(image.height), 8,
               PNG_COLOR_TYPE_RGB, PNG_INTERLACE_NONE, PNG_COMPRESSION_TYPE_DEFAULT,
               PNG_FILTER_TYPE_DEFAULT);
  // zlib level 1: the figures are a few hundred KB; level 6 (the default) spent most of the
  // encoding time for a few percent of size. The pixels are the same.
  png_set_compression_level(png, 1);
  // one row filter (Up) instead of libpng's adaptive choice among five per row, which cost more
  // than the deflate (a third of write_png's instructions on the default run's figures); the
  // figures (black backgrounds, flat panels) stay about as small
  png_set_filter(png, PNG_FILTER_TYPE_BASE, PNG_FILTER_UP);
  png_write_info(png, info);
  const std::size_t row_bytes = 3 * std::size_t(image.width);
  for (int y = 0; y < image.height; ++y)
    png_write_row(png, image.rgb.data() + row_bytes * std::size_t(y));
  png_write_end(png, nullptr);
  png_destroy_write_struct(&png, &info);
  return true;
}

} // namespace

void write_png(const Rgb_image& image, const std::string& path) {
  if (image.width < 1 || image.height < 1)
    fail(Error_code::INVALID_PARAMETER, "write_png: cannot write the empty picture '" + path +
                                            "' (" + std::to_string(image.width) + " x " +
                                            std::to_string(image.height) + ")");
  if (image.rgb.size() != 3 * std::size_t(image.width) * std::size_t(image.height))
    fail(Error_code::INVALID_PARAMETER, "write_png: the picture for '" + path + "' has " +
                                            std::to_string(image.rgb.size()) + " bytes for " +
                                            std::to_string(image.width) + " x " +
                                            std::to_string(image.height) + " RGB pixels");
  namespace fs = std::filesystem;
  const fs::path target(path);
  fs::path dir = target.parent_path();
  if (dir.empty()) dir = ".";
  std::error_code ec;
  if (target.filename().empty())
    fail(Error_code::IO_ERROR, "write_png: cannot write '" + path + "': no file name");
  if (!fs::is_directory(dir, ec))
    fail(Error_code::IO_ERROR,
         "write_png: cannot write '" + path + "': directory '" + dir.string() + "' does not exist");
  if (fs::is_directory(target, ec))
    fail(Error_code::IO_ERROR, "write_png: cannot write '" + path + "': it is a directory");

  // A new file next to the target ("x" = exclusive creation, so two writers never share one).
  static std::atomic<unsigned long> counter{0};
  std::string tmp;
  std::FILE* file = nullptr;
  for (int attempt = 0; attempt < 100 && file == nullptr; ++attempt) {
    tmp = (dir / ("." + target.filename().string() + ".tmp-" + std::to_string(::getpid()) + "-" +
                  std::to_string(counter++)))
              .string();
    file = std::fopen(tmp.c_str(), "wbx");
    if (file == nullptr && errno != EEXIST) break;
  }
  if (file == nullptr)
    fail(Error_code::IO_ERROR,
         "write_png: cannot create a file next to '" + path + "': " + std::strerror(errno));

  Png_error_state state{};
  bool ok = encode_png(file, image, &state);
  std::string why = state.message;
  if (ok && (std::fflush(file) != 0 || std::ferror(file) != 0)) {
    ok = false;
    why = std::strerror(errno);
  }
  if (std::fclose(file) != 0 && ok) {
    ok = false;
    why = std::strerror(errno);
  }
  if (ok && std::rename(tmp.c_str(), path.c_str()) != 0) {
    ok = false;
    why = std::string("cannot rename the temporary file: ") + std::strerror(errno);
  }
  if (!ok) {
    std::remove(tmp.c_str());
    fail(Error_code::IO_ERROR, "write_png: cannot write '" + path + "': " + why);
  }
}

} // namespace Lens4D
} // namespace CGAL
