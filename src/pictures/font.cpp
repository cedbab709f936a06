// Copyright (c) 2026 CGAL_Lens4D developers.
// SPDX-License-Identifier: LGPL-3.0-or-later
//
// The package's own 5 x 7 bitmap font (with one descender row, so 5 x 8 cells), drawn for the
// labels of the figures. Each glyph is 8 rows of 5 columns, '#' = ink; capitals and digits use
// rows 0..6, descenders of g j p q y , reach row 7. Advance: 6 columns; line height: 9 rows.

#include "pictures_internal.h"

#include <algorithm>
#include <array>
#include <sstream>
#include <string>

namespace CGAL {
namespace Lens4D {

namespace {

// The glyphs are data: src/pictures/font_5x7.txt, made into a string at build time
// (src/pictures/CMakeLists.txt).
#include "font_5x7.inc"

constexpr int glyph_columns = 5, glyph_rows = 8, advance = 6, line_height = 9;

// One glyph: a bit mask per row, bit `col` = ink in column col.
using Glyph = std::array<unsigned char, glyph_rows>;

struct Font {
  std::array<Glyph, 256> glyphs{};
  std::array<bool, 256> known{};
  Glyph unknown{};
};

Font parse_font() {
  Font f;
  std::istringstream in(font_5x7_text);
  std::string line;
  while (std::getline(in, line)) {
    if (line.empty() || line[0] == '#') continue;
    std::istringstream words(line);
    std::string name, row;
    words >> name;
    Glyph g{};
    for (int r = 0; r < glyph_rows && words >> row; ++r)
      for (int col = 0; col < glyph_columns && col < int(row.size()); ++col)
        if (row[std::size_t(col)] == '#') g[std::size_t(r)] |= (unsigned char)(1u << col);
    if (name == "unknown")
      f.unknown = g;
    else {
      const unsigned char c = name == "space" ? ' ' : (unsigned char)name[0];
      f.glyphs[c] = g;
      f.known[c] = true;
    }
  }
  return f;
}

const Glyph& glyph_of(char c) {
  static const Font font = parse_font();
  const unsigned char u = (unsigned char)c;
  return font.known[u] ? font.glyphs[u] : font.unknown;
}

} // namespace

int text_width(const std::string& text, int scale) {
  std::size_t longest = 0, current = 0;
  for (char c : text) {
    if (c == '\n') {
      current = 0;
      continue;
    }
    longest = std::max(longest, ++current);
  }
  return longest == 0 ? 0 : int(longest * advance - 1) * scale;
}

int text_height(const std::string& text, int scale) {
  if (text.empty()) return 0;
  const int lines = 1 + int(std::count(text.begin(), text.end(), '\n'));
  return (lines * line_height - 1) * scale;
}

void draw_label(Rgb_image& image, int x, int y, const std::string& text, Rgb_colour colour,
                int scale) {
  if (scale < 1)
    pictures_internal::fail(Error_code::INVALID_PARAMETER,
                            "draw_label: scale " + std::to_string(scale) + " is < 1");
  int cx = x, cy = y;
  for (char c : text) {
    if (c == '\n') {
      cx = x;
      cy += line_height * scale;
      continue;
    }
    const Glyph& g = glyph_of(c);
    for (int r = 0; r < glyph_rows; ++r) {
      for (int col = 0; col < glyph_columns; ++col) {
        if (!(g[std::size_t(r)] & (1u << col))) continue;
        for (int dy = 0; dy < scale; ++dy)
          for (int dx = 0; dx < scale; ++dx) {
            const int px = cx + col * scale + dx, py = cy + r * scale + dy;
            if (image.contains(px, py)) image.set_pixel(px, py, colour);
          }
      }
    }
    cx += advance * scale;
  }
}

} // namespace Lens4D
} // namespace CGAL
