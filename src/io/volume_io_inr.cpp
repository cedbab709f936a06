// Copyright (c) 2026 CGAL_Lens4D developers.
// SPDX-License-Identifier: LGPL-3.0-or-later
//
// INR (.inr, .inr.gz) through CGAL ImageIO and CGAL::Image_3.
//
// Writing: with zlib, CGAL's `_writeImage()` / `writeInrimage()` open every file with gzopen(),
// so even a file named .inr comes out gzip-compressed (CGAL 5.5, DESIGN.md 4). We therefore open
// the file ourselves with gzopen(path, "wbT") -- zlib's transparent (uncompressed) mode -- or
// "wb" for .inr.gz, and then let CGAL write the header and the data with its own
// `_writeInrimageHeader()` / `_writeInrimageData()`; gzclose()'s status is checked.

#include "volume_io_internal.h"

#include <CGAL/Image_3.h>
#include <CGAL/ImageIO/inr.h>

#include <zlib.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <sstream>
#include <string>
#include <vector>

#ifndef CGAL_USE_ZLIB
#error "CGAL_Lens4D volume I/O needs CGAL ImageIO with zlib (link CGAL::CGAL_ImageIO)"
#endif

namespace CGAL {
namespace Lens4D {
namespace internal {

namespace {

bool voxel_type_of_image(const _image& im, Voxel_type& type) {
  if (im.wordKind == WK_FLOAT) {
    if (im.wdim == 4)
      type = Voxel_type::FLOAT32;
    else if (im.wdim == 8)
      type = Voxel_type::FLOAT64;
    else
      return false;
    return true;
  }
  if (im.wordKind != WK_FIXED) return false;
  if (im.sign == SGN_UNSIGNED && im.wdim == 1)
    type = Voxel_type::UINT8;
  else if (im.sign == SGN_UNSIGNED && im.wdim == 2)
    type = Voxel_type::UINT16;
  else if (im.sign == SGN_SIGNED && im.wdim == 2)
    type = Voxel_type::INT16;
  else if (im.sign == SGN_SIGNED && im.wdim == 4)
    type = Voxel_type::INT32;
  else
    return false;
  return true;
}

/// The first 64 KiB of an INR file cut into the "lines" CGAL 5.5's readInrimageHeader() reads:
/// its fgetns() takes at most 256 bytes or up to a newline (gzgets), keeps them up to the first
/// NUL and drops a final newline.
std::vector<std::string> inr_header_lines(const std::string& text) {
  std::vector<std::string> out;
  std::size_t i = 0;
  while (i < text.size()) {
    std::size_t j = i;
    while (j < text.size() && j - i < 256 && text[j] != '\n')
      ++j;
    if (j < text.size() && j - i < 256) ++j; // the newline belongs to this line
    std::string line = text.substr(i, j - i);
    line.resize(std::strlen(line.c_str()));
    if (!line.empty() && line.back() == '\n') line.pop_back();
    out.push_back(line);
    i = j;
  }
  return out;
}

/// The number of key lines (after the magic line) CGAL reads, and whether it then reaches the
/// "##}" end: keys until a line that starts with '#' or is empty; '#' user lines, each continued
/// while a piece is 256 bytes long; then any lines up to one that starts with "##}".
std::size_t inr_key_lines(const std::vector<std::string>& lines, bool& complete) {
  std::size_t k = 1;
  while (k < lines.size() && !lines[k].empty() && lines[k][0] != '#')
    ++k;
  const std::size_t keys = k - 1;
  while (k < lines.size() && lines[k][0] == '#' && lines[k].compare(0, 3, "##}") != 0) {
    while (k < lines.size() && lines[k].size() == 256)
      ++k; // the next piece continues this user line
    ++k;
  }
  while (k < lines.size() && lines[k].compare(0, 3, "##}") != 0)
    ++k;
  complete = k < lines.size();
  return keys;
}

/// Checks the header of the INR file `path` as CGAL's readInrimageHeader() will read it, before
/// it does: CGAL 5.5 leaks its list of '#' user lines when it refuses the header after them
/// (found by fuzz_inr twice: a missing CPU, then a TYPE placed after a '#' line, where CGAL no
/// longer reads keys), and a header without its "##}" end is read to the end of the file. So
/// the keys are those of the lines before the first line that starts with '#' or is empty, as
/// CGAL reads them, and they must make a header CGAL accepts. Throws MALFORMED_FILE naming the
/// first problem.
void scan_inr_header(const std::string& path) {
  auto bad = [&](const std::string& what) {
    fail(Error_code::MALFORMED_FILE, "'" + path + "': INR header: " + what);
  };
  std::string text(std::size_t(1) << 16, '\0');
  gzFile f = ::gzopen(path.c_str(), "rb");
  const int got = f == nullptr ? -1 : ::gzread(f, &text[0], unsigned(text.size()));
  if (f != nullptr) ::gzclose(f);
  text.resize(std::size_t(std::max(got, 0)));
  const std::vector<std::string> lines = inr_header_lines(text);
  bool complete = false;
  const std::size_t keys = inr_key_lines(lines, complete);
  if (!complete) bad("no '##}' end in its first 64 KiB");
  long long dims[4] = {1, 1, 1, 1};
  bool type = false, cpu = false;
  const char* const dim_keys[4] = {"XDIM=", "YDIM=", "ZDIM=", "VDIM="};
  bool seen_dims[3] = {false, false, false};
  for (std::size_t k = 1; k <= keys; ++k) {
    const std::string& line = lines[k];
    for (int a = 0; a < 4; ++a)
      if (line.rfind(dim_keys[a], 0) == 0) {
        char* stop = nullptr;
        dims[a] = std::strtoll(line.c_str() + 5, &stop, 10);
        if (stop == line.c_str() + 5 || dims[a] < 1)
          bad("'" + line.substr(0, 40) + "' is not a positive size");
        if (a < 3) seen_dims[a] = true;
      }
    if (line.size() >= 3 &&
        (line.rfind("VX=", 0) == 0 || line.rfind("VY=", 0) == 0 || line.rfind("VZ=", 0) == 0) &&
        !(std::strtod(line.c_str() + 3, nullptr) > 0.0))
      bad("'" + line.substr(0, 40) + "' is not a positive voxel size");
    // CGAL compares prefixes: "TYPE=float..." is float
    if (line.rfind("TYPE=", 0) == 0)
      type = line.compare(5, 5, "float") == 0 || line.compare(5, 12, "signed fixed") == 0 ||
             line.compare(5, 14, "unsigned fixed") == 0;
    if (line.rfind("CPU=", 0) == 0)
      cpu = line.compare(4, 4, "decm") == 0 || line.compare(4, 5, "alpha") == 0 ||
            line.compare(4, 2, "pc") == 0 || line.compare(4, 3, "sun") == 0 ||
            line.compare(4, 3, "sgi") == 0;
  }
  if (!seen_dims[0] || !seen_dims[1] || !seen_dims[2])
    bad("XDIM, YDIM and ZDIM are required before the first '#' line");
  if (!type) bad("no valid TYPE (float, unsigned fixed or signed fixed) before the first '#' line");
  if (!cpu) bad("no valid CPU (decm, alpha, pc, sun or sgi) before the first '#' line");
}

} // namespace

Volume_3 read_inr(const std::string& path, const Volume_read_limits& limits) {
  require_readable_file(path);
  // CGAL ImageIO picks the format by the first bytes, not the extension: an ASCII PGM ("P2")
  // named .inr sends it into a loop that never ends (found by fuzz_inr). Only INR goes in.
  char magic[12] = {};
  gzFile f = ::gzopen(path.c_str(), "rb");
  const bool inr = f != nullptr && ::gzread(f, magic, sizeof(magic)) == int(sizeof(magic)) &&
                   std::memcmp(magic, "#INRIMAGE-4#", sizeof(magic)) == 0;
  if (f != nullptr) ::gzclose(f);
  if (!inr)
    fail(Error_code::MALFORMED_FILE, "'" + path + "': not an INR image (no #INRIMAGE-4# header)");
  scan_inr_header(path);
  int error = 0;
  Stderr_capture capture;
  _image* header = ::_readImageHeaderAndGetError(path.c_str(), &error);
  if (header == nullptr)
    fail(Error_code::MALFORMED_FILE,
         with_library_text("'" + path +
                               "': not a readable INR image (bad header, zero or negative "
                               "voxel size, or a format CGAL ImageIO does not know)",
                           capture));
  CGAL::Image_3 image(header); // owns the descriptor, its data and its open file from here on
  _image* im = image.image();
  if (im->vdim != 1)
    fail(Error_code::UNSUPPORTED_FORMAT, "'" + path + "': " + std::to_string(im->vdim) +
                                             " components per voxel (vector image); only "
                                             "scalar volumes are supported");
  Volume_3 v;
  if (!voxel_type_of_image(*im, v.type))
    fail(Error_code::UNSUPPORTED_FORMAT,
         "'" + path + "': voxel type of " + std::to_string(im->wdim) +
             " bytes is not supported (supported: uint8, int16, uint16, int32, float32, "
             "float64)");
  const std::uint64_t bytes =
      check_volume_size({std::uint64_t(im->xdim), std::uint64_t(im->ydim), std::uint64_t(im->zdim)},
                        v.type, limits, path);
  // An uncompressed INR file is a header of 256 * k bytes followed by the data.
  if (!is_gzip_file(path)) check_data_fits_file(bytes, 256, path, path);
  v.dims = {{int(im->xdim), int(im->ydim), int(im->zdim)}};
  if (!(im->vx > 0.0 && im->vy > 0.0 && im->vz > 0.0))
    fail(Error_code::MALFORMED_FILE, "'" + path + "': voxel size is not positive");
  set_geometry_read(v,
                    axis_aligned_voxel_to_world({{im->vx, im->vy, im->vz}},
                                                Eigen::Vector3d(im->tx, im->ty, im->tz)),
                    path);
  if (im->data == nullptr && ::_readImageData(im) < 0)
    fail(Error_code::MALFORMED_FILE,
         with_library_text("'" + path + "': truncated or corrupt INR data (expected " +
                               std::to_string(bytes) + " bytes after the header)",
                           capture));
  capture.text();
  if (im->data == nullptr) fail(Error_code::MALFORMED_FILE, "'" + path + "': no image data");
  ::ImageIO_close(im);
  v.data = decode_values(im->data, v.type, v.number_of_voxels());
  return v;
}

void write_inr(const Volume_3& v, const std::string& path, bool compressed,
               Out_of_range_policy policy) {
  const Eigen::Matrix4d& m = v.voxel_to_world;
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c) {
      const bool off = r != c && std::abs(m(r, c)) > 1e-9 * v.spacing[c];
      const bool flip = r == c && !(m(r, c) > 0.0);
      if (off || flip)
        fail(Error_code::UNSUPPORTED_FORMAT,
             "cannot write '" + path +
                 "' as INR: the volume is rotated or flipped "
                 "(voxel_to_world is not diagonal with positive spacing) "
                 "and INR stores no orientation; write .nii or .nrrd");
    }
  WORD_KIND kind = WK_FIXED;
  SIGN sign = SGN_UNSIGNED;
  switch (v.type) {
  case Voxel_type::UINT8:
  case Voxel_type::UINT16:
    break;
  case Voxel_type::INT16:
  case Voxel_type::INT32:
    sign = SGN_SIGNED;
    break;
  case Voxel_type::FLOAT32:
  case Voxel_type::FLOAT64:
    kind = WK_FLOAT;
    sign = SGN_UNKNOWN;
    break;
  }
  const std::vector<unsigned char> bytes = encode_values(v, policy);
  const std::size_t w = voxel_type_size(v.type);
  _image* created = ::_createImage(v.dims[0], v.dims[1], v.dims[2], 1, v.spacing[0], v.spacing[1],
                                   v.spacing[2], w, kind, sign);
  if (created == nullptr) fail(Error_code::IO_ERROR, "cannot allocate the INR image");
  CGAL::Image_3 image(created);
  _image* im = image.image();
  if (im->data == nullptr) fail(Error_code::IO_ERROR, "cannot allocate the INR image data");
  std::memcpy(im->data, bytes.data(), bytes.size());
  im->tx = float(m(0, 3));
  im->ty = float(m(1, 3));
  im->tz = float(m(2, 3));

  im->fd = ::gzopen(path.c_str(), compressed ? "wb" : "wbT");
  if (im->fd == nullptr)
    fail(Error_code::IO_ERROR, "cannot create '" + path + "': " + std::strerror(errno));
  im->openMode = compressed ? OM_GZ : OM_FILE;
  const bool written = ::_writeInrimageHeader(im, END_UNKNOWN) >= 0 && ::_writeInrimageData(im);
  const int closed = ::ImageIO_close(im); // gzclose(): flushes and reports write errors
  if (!written || closed != Z_OK)
    fail(Error_code::IO_ERROR, "cannot write the INR file '" + path + "'");
}

} // namespace internal
} // namespace Lens4D
} // namespace CGAL
