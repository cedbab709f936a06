// Copyright (c) 2026 CGAL_Lens4D developers.
// SPDX-License-Identifier: LGPL-3.0-or-later
//
// .vtu writing: the file is decoded back here (a minimal XML scan, a base64 decoder and an
// ASCII parser) and compared with the input; invalid fields are rejected; writing is fast.

#include "test_mesh_io_helpers.h"

#include <CGAL_Lens4D/IO/mesh_io.h>

#include <cctype>
#include <charconv>
#include <cstdint>
#include <cstring>
#include <iostream>
#include <limits>
#include <map>

using namespace lens4d_mesh_io_test;

namespace {

/// One <DataArray> of the file, its values converted to double (exact for the test sizes).
struct Decoded_array {
  std::map<std::string, std::string> attributes;
  std::vector<double> values;
  std::string attribute(const std::string& key) const {
    const auto it = attributes.find(key);
    return it == attributes.end() ? std::string() : it->second;
  }
};

/// The attributes of the start tag that begins at `text[begin]` (after the tag name).
std::map<std::string, std::string> parse_attributes(const std::string& tag) {
  std::map<std::string, std::string> attributes;
  std::size_t pos = 0;
  for (;;) {
    const std::size_t eq = tag.find("=\"", pos);
    if (eq == std::string::npos) break;
    std::size_t key_begin = tag.rfind(' ', eq);
    key_begin = key_begin == std::string::npos ? 0 : key_begin + 1;
    const std::size_t end = tag.find('"', eq + 2);
    BOOST_REQUIRE(end != std::string::npos);
    attributes[tag.substr(key_begin, eq - key_begin)] = tag.substr(eq + 2, end - eq - 2);
    pos = end + 1;
  }
  return attributes;
}

std::vector<unsigned char> base64_decode(const std::string& text) {
  static const std::string alphabet =
      "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  std::vector<unsigned char> bytes;
  std::uint32_t acc = 0;
  int bits = 0, padding = 0;
  std::size_t symbols = 0;
  for (const char c : text) {
    if (c == ' ' || c == '\n' || c == '\r' || c == '\t') continue;
    ++symbols;
    if (c == '=') {
      ++padding;
      continue;
    }
    BOOST_REQUIRE_MESSAGE(padding == 0, "base64 data after the padding");
    const std::size_t v = alphabet.find(c);
    BOOST_REQUIRE_MESSAGE(v != std::string::npos, "not a base64 character: " << int(c));
    acc = (acc << 6) | std::uint32_t(v);
    bits += 6;
    if (bits >= 8) {
      bits -= 8;
      bytes.push_back(static_cast<unsigned char>((acc >> bits) & 0xff));
    }
  }
  BOOST_REQUIRE_MESSAGE(symbols % 4 == 0, "base64 length " << symbols << " is not a multiple of 4");
  BOOST_REQUIRE(padding <= 2);
  return bytes;
}

template <class T>
void append_values(const unsigned char* p, std::size_t bytes, std::vector<double>& out) {
  BOOST_REQUIRE_EQUAL(bytes % sizeof(T), 0u);
  for (std::size_t i = 0; i < bytes; i += sizeof(T)) {
    T v;
    std::memcpy(&v, p + i, sizeof(T));
    out.push_back(static_cast<double>(v));
  }
}

Decoded_array decode_array(const std::string& tag, const std::string& content) {
  Decoded_array a;
  a.attributes = parse_attributes(tag);
  const std::string type = a.attribute("type"), format = a.attribute("format");
  if (format == "binary") {
    const std::vector<unsigned char> bytes = base64_decode(content);
    BOOST_REQUIRE(bytes.size() >= 8u);
    std::uint64_t header;
    std::memcpy(&header, bytes.data(), 8); // header_type="UInt64", machine byte order
    BOOST_REQUIRE_EQUAL(header, bytes.size() - 8);
    const unsigned char* p = bytes.data() + 8;
    if (type == "Float64")
      append_values<double>(p, header, a.values);
    else if (type == "Int32")
      append_values<std::int32_t>(p, header, a.values);
    else if (type == "Int64")
      append_values<std::int64_t>(p, header, a.values);
    else if (type == "UInt8")
      append_values<std::uint8_t>(p, header, a.values);
    else
      BOOST_FAIL("unexpected DataArray type " << type);
  } else {
    BOOST_REQUIRE_EQUAL(format, "ascii");
    const char* p = content.data();
    const char* end = p + content.size();
    while (p < end) {
      while (p < end && std::isspace(static_cast<unsigned char>(*p)))
        ++p;
      if (p == end) break;
      double v;
      const auto r = std::from_chars(p, end, v);
      BOOST_REQUIRE_MESSAGE(r.ec == std::errc(),
                            "bad ASCII number near '"
                                << std::string(p, std::min<std::size_t>(20, end - p)) << "'");
      a.values.push_back(v);
      p = r.ptr;
    }
  }
  return a;
}

/// The arrays of the element `<section>` ... `</section>` (empty when the element is absent).
std::vector<Decoded_array> arrays_in(const std::string& text, const std::string& section) {
  std::vector<Decoded_array> arrays;
  const std::size_t begin = text.find("<" + section + ">");
  if (begin == std::string::npos) return arrays;
  const std::size_t end = text.find("</" + section + ">", begin);
  BOOST_REQUIRE(end != std::string::npos);
  std::size_t pos = begin;
  for (;;) {
    const std::size_t tag = text.find("<DataArray", pos);
    if (tag == std::string::npos || tag > end) break;
    const std::size_t tag_end = text.find('>', tag);
    const std::size_t close = text.find("</DataArray>", tag_end);
    BOOST_REQUIRE(tag_end != std::string::npos && close != std::string::npos && close < end);
    arrays.push_back(decode_array(text.substr(tag + 10, tag_end - tag - 10),
                                  text.substr(tag_end + 1, close - tag_end - 1)));
    pos = close;
  }
  return arrays;
}

/// Exact comparison that treats two NaNs as equal.
bool same_values(const std::vector<double>& a, const std::vector<double>& b) {
  if (a.size() != b.size()) return false;
  for (std::size_t i = 0; i < a.size(); ++i)
    if (!(a[i] == b[i] || (std::isnan(a[i]) && std::isnan(b[i])))) return false;
  return true;
}

std::vector<double> flat_points(const Tetrahedral_mesh_3& m) {
  std::vector<double> v;
  for (const Point_3& p : m.points)
    v.insert(v.end(), {p[0], p[1], p[2]});
  return v;
}

struct Fields {
  std::vector<Vtu_field> point, cell;
};

Fields example_fields(const Tetrahedral_mesh_3& m) {
  Fields f;
  Vtu_field scalar{"distortion", 1, {}}, vector{"displacement", 3, {}}, volume{"volume", 1, {}};
  for (std::size_t i = 0; i < m.points.size(); ++i) {
    scalar.values.push_back(1.0 / 3.0 + double(i));
    vector.values.insert(vector.values.end(), {std::sin(double(i)), -1e-300, 1e300 * double(i)});
  }
  for (std::size_t c = 0; c < m.cells.size(); ++c)
    volume.values.push_back(c == 2 ? std::numeric_limits<double>::quiet_NaN() : 0.1 * double(c));
  f.point = {scalar, vector};
  f.cell = {volume};
  return f;
}

/// Writes `m` with `fields` and checks every array decoded back from the file.
void check_written_content(const Tetrahedral_mesh_3& m, const Fields& fields, Vtu_encoding enc,
                           const std::string& path) {
  write_vtu(m, path, fields.point, fields.cell, enc);
  const std::string text = read_text(path);

  BOOST_TEST(text.rfind("<?xml version=\"1.0\"?>\n<VTKFile type=\"UnstructuredGrid\"", 0) == 0u);
  BOOST_TEST(text.find("header_type=\"UInt64\"") != std::string::npos);
  BOOST_TEST(text.find("byte_order=\"LittleEndian\"") != std::string::npos);
  BOOST_TEST(text.find("<Piece NumberOfPoints=\"" + std::to_string(m.points.size()) +
                       "\" NumberOfCells=\"" + std::to_string(m.cells.size()) + "\">") !=
             std::string::npos);
  BOOST_TEST(text.substr(text.size() - 11) == "</VTKFile>\n");

  const std::vector<Decoded_array> points = arrays_in(text, "Points");
  BOOST_REQUIRE_EQUAL(points.size(), 1u);
  BOOST_TEST(points[0].attribute("type") == "Float64");
  BOOST_TEST(points[0].attribute("NumberOfComponents") == "3");
  BOOST_TEST(same_values(points[0].values, flat_points(m)));

  const std::vector<Decoded_array> cells = arrays_in(text, "Cells");
  BOOST_REQUIRE_EQUAL(cells.size(), 3u);
  BOOST_TEST(cells[0].attribute("Name") == "connectivity");
  BOOST_TEST(cells[0].attribute("type") == "Int32");
  std::vector<double> connectivity, offsets, types;
  for (std::size_t c = 0; c < m.cells.size(); ++c) {
    for (const Index v : m.cells[c])
      connectivity.push_back(double(v));
    offsets.push_back(4.0 * double(c + 1));
    types.push_back(10.0);
  }
  BOOST_TEST(same_values(cells[0].values, connectivity));
  BOOST_TEST(cells[1].attribute("Name") == "offsets");
  BOOST_TEST(same_values(cells[1].values, offsets));
  BOOST_TEST(cells[2].attribute("Name") == "types");
  BOOST_TEST(cells[2].attribute("type") == "UInt8");
  BOOST_TEST(same_values(cells[2].values, types));

  const std::vector<Decoded_array> pd = arrays_in(text, "PointData");
  BOOST_REQUIRE_EQUAL(pd.size(), fields.point.size());
  for (std::size_t k = 0; k < pd.size(); ++k) {
    BOOST_TEST(pd[k].attribute("Name") == fields.point[k].name);
    BOOST_TEST(pd[k].attribute("type") == "Float64");
    BOOST_TEST(pd[k].attribute("NumberOfComponents") == std::to_string(fields.point[k].components));
    BOOST_TEST(same_values(pd[k].values, fields.point[k].values));
  }

  const std::vector<Decoded_array> cd = arrays_in(text, "CellData");
  const std::size_t first = m.has_labels() ? 1 : 0;
  BOOST_REQUIRE_EQUAL(cd.size(), fields.cell.size() + first);
  if (m.has_labels()) {
    BOOST_TEST(cd[0].attribute("Name") == "label");
    BOOST_TEST(cd[0].attribute("type") == "Int32");
    BOOST_TEST(same_values(cd[0].values, std::vector<double>(m.labels.begin(), m.labels.end())));
  }
  for (std::size_t k = 0; k < fields.cell.size(); ++k) {
    BOOST_TEST(cd[first + k].attribute("Name") == fields.cell[k].name);
    BOOST_TEST(same_values(cd[first + k].values, fields.cell[k].values));
  }
}

} // namespace

BOOST_AUTO_TEST_SUITE(vtu)

BOOST_AUTO_TEST_CASE(base64_decoder_of_the_test_is_right) {
  const std::vector<unsigned char> a = base64_decode("TWFu\nTWE="), b = base64_decode("TQ==");
  BOOST_TEST(std::string(a.begin(), a.end()) == "ManMa");
  BOOST_TEST(std::string(b.begin(), b.end()) == "M");
}

BOOST_AUTO_TEST_CASE(binary_content_decodes_to_the_input) {
  const std::string dir = scratch_dir("vtu_binary");
  const Tetrahedral_mesh_3 m = labelled_mesh();
  check_written_content(m, example_fields(m), Vtu_encoding::BINARY, dir + "/m.vtu");
  BOOST_TEST(entries(dir) == std::vector<std::string>{"m.vtu"});
  // Every array length (header + data) leaves 0, 1 or 2 padding bytes: decoded above; the
  // mesh sizes exercise all three remainders modulo 3.
  const Tetrahedral_mesh_3 m2 = make_grid_tetrahedral_mesh({0, 0, 0}, {1, 1, 1}, 2, 2, 3);
  check_written_content(m2, example_fields(m2), Vtu_encoding::BINARY, dir + "/m2.vtu");
  const Tetrahedral_mesh_3 m3 = make_grid_tetrahedral_mesh({0, 0, 0}, {1, 1, 1}, 2, 3, 3);
  check_written_content(m3, {}, Vtu_encoding::BINARY, dir + "/m3.vtu");
}

BOOST_AUTO_TEST_CASE(ascii_content_parses_to_the_input) {
  const std::string dir = scratch_dir("vtu_ascii");
  const Tetrahedral_mesh_3 m = labelled_mesh();
  check_written_content(m, example_fields(m), Vtu_encoding::ASCII, dir + "/m.vtu");
}

BOOST_AUTO_TEST_CASE(no_labels_and_no_fields_gives_no_data_sections) {
  const std::string dir = scratch_dir("vtu_plain");
  const Tetrahedral_mesh_3 m = make_grid_tetrahedral_mesh({0, 0, 0}, {1, 1, 1}, 3, 2, 2);
  check_written_content(m, {}, Vtu_encoding::BINARY, dir + "/m.vtu");
  const std::string text = read_text(dir + "/m.vtu");
  BOOST_TEST(text.find("<PointData") == std::string::npos);
  BOOST_TEST(text.find("<CellData") == std::string::npos);
}

BOOST_AUTO_TEST_CASE(field_names_are_escaped) {
  const std::string dir = scratch_dir("vtu_escape");
  const Tetrahedral_mesh_3 m = make_grid_tetrahedral_mesh({0, 0, 0}, {1, 1, 1}, 2, 2, 2);
  Vtu_field f{"a<b & \"c\"", 1, std::vector<double>(m.points.size(), 1.0)};
  write_vtu(m, dir + "/m.vtu", {f}, {});
  BOOST_TEST(read_text(dir + "/m.vtu").find("Name=\"a&lt;b &amp; &quot;c&quot;\"") !=
             std::string::npos);
}

BOOST_AUTO_TEST_CASE(wrong_fields_are_rejected_before_any_file_is_made) {
  const std::string dir = scratch_dir("vtu_bad_fields");
  const std::string path = dir + "/m.vtu";
  const Tetrahedral_mesh_3 m = labelled_mesh();
  const std::size_t n = m.points.size(), c = m.cells.size();
  const Error_code bad = Error_code::INVALID_PARAMETER;
  BOOST_CHECK_EXCEPTION(write_vtu(m, path, {{"s", 1, std::vector<double>(n - 1)}}, {}), Error,
                        Has_code(bad, "point field 's' has " + std::to_string(n - 1) +
                                          " values, expected " + std::to_string(n)));
  BOOST_CHECK_EXCEPTION(write_vtu(m, path, {{"v", 3, std::vector<double>(n)}}, {}), Error,
                        Has_code(bad, "expected " + std::to_string(3 * n)));
  BOOST_CHECK_EXCEPTION(write_vtu(m, path, {}, {{"q", 1, std::vector<double>(n)}}), Error,
                        Has_code(bad, "cell field 'q'"));
  BOOST_CHECK_EXCEPTION(write_vtu(m, path, {}, {{"q", 2, std::vector<double>(c)}}), Error,
                        Has_code(bad, "expected " + std::to_string(2 * c)));
  BOOST_CHECK_EXCEPTION(write_vtu(m, path, {{"z", 0, {}}}, {}), Error,
                        Has_code(bad, "0 components"));
  BOOST_CHECK_EXCEPTION(write_vtu(m, path, {{"", 1, std::vector<double>(n)}}, {}), Error,
                        Has_code(bad, "empty name"));
  BOOST_CHECK_EXCEPTION(
      write_vtu(m, path, {{"d", 1, std::vector<double>(n)}, {"d", 1, std::vector<double>(n)}}, {}),
      Error, Has_code(bad, "twice"));
  BOOST_CHECK_EXCEPTION(write_vtu(m, path, {}, {{"label", 1, std::vector<double>(c)}}), Error,
                        Has_code(bad, "labels"));
  BOOST_TEST(entries(dir).empty());

  // The same name for a point and a cell field is fine, and "label" is free without labels.
  Tetrahedral_mesh_3 unlabelled = m;
  unlabelled.labels.clear();
  write_vtu(unlabelled, path, {{"label", 1, std::vector<double>(n)}},
            {{"label", 1, std::vector<double>(c)}});
  BOOST_TEST(entries(dir) == std::vector<std::string>{"m.vtu"});
}

BOOST_AUTO_TEST_CASE(invalid_mesh_and_missing_directory) {
  const std::string dir = scratch_dir("vtu_errors");
  Tetrahedral_mesh_3 m = labelled_mesh();
  const std::string missing = dir + "/missing/m.vtu";
  BOOST_CHECK_EXCEPTION(write_vtu(m, missing), Error, Has_code(Error_code::IO_ERROR, missing));
  BOOST_TEST(entries(dir).empty());
  m.cells[0][0] = 1000;
  BOOST_CHECK_EXCEPTION(write_vtu(m, dir + "/m.vtu"), Error,
                        Has_code(Error_code::INVALID_MESH, "vertex 1000"));
  BOOST_TEST(entries(dir).empty());
}

BOOST_AUTO_TEST_CASE(a_large_grid_round_trips) {
  // 1.5 M cells: the writers handle large meshes (their speed is measured in bench/, not here)
  const std::string dir = scratch_dir("vtu_large");
  const Tetrahedral_mesh_3 m = make_grid_tetrahedral_mesh({0, 0, 0}, {1, 1, 1}, 64, 64, 64);
  BOOST_TEST_REQUIRE(m.cells.size() > 1500000u);
  write_vtu(m, dir + "/grid64.vtu", {}, {});
  write_medit_mesh(m, dir + "/grid64.mesh");
  const Tetrahedral_mesh_3 r = read_medit_mesh(dir + "/grid64.mesh");
  BOOST_TEST(fs::file_size(dir + "/grid64.vtu") > 1000000u);
  BOOST_TEST((r.cells == m.cells));
  fs::remove_all(dir); // ~90 MB
}

BOOST_AUTO_TEST_SUITE_END()
