// Copyright (c) 2026 CGAL_Lens4D developers.
// SPDX-License-Identifier: LGPL-3.0-or-later
//
// A pre-scan of NRRD headers (.nrrd, .nhdr) before Teem parses them (issue 14). Teem 1.11's
// error formatter overflows a stack buffer on an unparsable line of about 1000 characters, it
// allocates whatever `sizes` claims, and it opens any `data file` it is given. So: lines of at
// most 512 characters, known fields only, sizes checked against the budget and the file, and
// detached data files only inside the header's folder unless allow_external_data.

#include "volume_io_internal.h"

#include <teem/nrrd.h>

#include <algorithm>
#include <cerrno>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <set>

namespace CGAL {
namespace Lens4D {
namespace internal {

namespace {

namespace fs = std::filesystem;

constexpr std::size_t max_line = 512;
constexpr std::size_t max_lines = 65536;

const std::set<std::string>& known_fields() {
  static const std::set<std::string> fields = {"content",
                                               "number",
                                               "type",
                                               "block size",
                                               "blocksize",
                                               "dimension",
                                               "space",
                                               "space dimension",
                                               "sizes",
                                               "spacings",
                                               "thicknesses",
                                               "axis mins",
                                               "axismins",
                                               "axis maxs",
                                               "axismaxs",
                                               "centers",
                                               "centerings",
                                               "labels",
                                               "units",
                                               "min",
                                               "max",
                                               "old min",
                                               "oldmin",
                                               "old max",
                                               "oldmax",
                                               "endian",
                                               "encoding",
                                               "line skip",
                                               "lineskip",
                                               "byte skip",
                                               "byteskip",
                                               "sample units",
                                               "sampleunits",
                                               "space units",
                                               "space origin",
                                               "space directions",
                                               "measurement frame",
                                               "kinds",
                                               "data file",
                                               "datafile"};
  return fields;
}

struct Scanned_header {
  std::string type, encoding = "raw", data_file;
  std::vector<std::string> data_files; // LIST form
  std::vector<std::uint64_t> sizes;
  long long byte_skip = 0;
  int dimension = 0;
  std::uint64_t header_bytes = 0; // up to and including the blank line (attached data)
  bool data_pattern = false;      // "data file: name%d min max step"
};

std::string shown(const std::string& s) {
  return "'" + (s.size() > 40 ? s.substr(0, 40) + "..." : s) + "'";
}

bool parse_count(const std::string& text, std::uint64_t& out) {
  if (text.empty() || text.size() > 20) return false;
  for (char c : text)
    if (c < '0' || c > '9') return false;
  errno = 0;
  char* end = nullptr;
  const unsigned long long x = std::strtoull(text.c_str(), &end, 10);
  if (errno != 0 || *end != '\0') return false;
  out = x;
  return true;
}

std::vector<std::string> words(const std::string& s) {
  std::vector<std::string> w;
  std::size_t i = 0;
  while (i < s.size()) {
    while (i < s.size() && (s[i] == ' ' || s[i] == '\t'))
      ++i;
    std::size_t j = i;
    while (j < s.size() && s[j] != ' ' && s[j] != '\t')
      ++j;
    if (j > i) w.push_back(s.substr(i, j - i));
    i = j;
  }
  return w;
}

/// Records the value of one known field.
void take_field(Scanned_header& h, const std::string& field, const std::string& value,
                const std::string& path, std::size_t line) {
  const auto bad = [&](const std::string& what) {
    fail(Error_code::MALFORMED_FILE, "'" + path + "', line " + std::to_string(line) + ": " + what);
  };
  if (field == "type")
    h.type = value;
  else if (field == "encoding")
    h.encoding = value;
  else if (field == "dimension") {
    std::uint64_t d = 0;
    if (!parse_count(value, d) || d < 1 || d > NRRD_DIM_MAX)
      bad("dimension " + shown(value) + " is not a number from 1 to " +
          std::to_string(NRRD_DIM_MAX));
    h.dimension = int(d);
  } else if (field == "sizes") {
    h.sizes.clear();
    for (const std::string& w : words(value)) {
      std::uint64_t n = 0;
      if (!parse_count(w, n) || n < 1) bad("size " + shown(w) + " is not a whole number >= 1");
      h.sizes.push_back(n);
    }
  } else if (field == "byte skip" || field == "byteskip") {
    errno = 0;
    char* end = nullptr;
    h.byte_skip = std::strtoll(value.c_str(), &end, 10);
    if (errno != 0 || end == value.c_str() || *end != '\0' || h.byte_skip < -1)
      bad("byte skip " + shown(value) + " is not a whole number >= -1");
  } else if (field == "data file" || field == "datafile") {
    const std::vector<std::string> w = words(value);
    if (w.empty()) bad("empty data file");
    if (w[0] == "LIST")
      h.data_file = "LIST";
    else if (w.size() >= 4) {
      // Teem formats the name with sprintf: only one %d (optionally %0Nd) is allowed.
      const std::size_t percent = w[0].find('%');
      std::size_t k = percent + 1;
      while (percent != std::string::npos && k < w[0].size() && w[0][k] >= '0' && w[0][k] <= '9')
        ++k;
      if (percent == std::string::npos || k >= w[0].size() || w[0][k] != 'd' ||
          w[0].find('%', k) != std::string::npos)
        bad("the data file pattern " + shown(w[0]) + " is not a name with one %d");
      h.data_file = w[0];
      h.data_pattern = true;
    } else
      h.data_file = value;
  }
}

Scanned_header read_header_lines(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) fail(Error_code::IO_ERROR, "cannot open '" + path + "'");
  Scanned_header h;
  std::string line;
  std::size_t number = 0;
  bool in_list = false;
  std::set<std::string> seen; // fields given, without their spaces ("data file" = "datafile")
  while (std::getline(in, line)) {
    ++number;
    h.header_bytes += line.size() + 1;
    if (!line.empty() && line.back() == '\r') line.pop_back();
    if (line.size() > max_line)
      fail(Error_code::MALFORMED_FILE, "'" + path + "', line " + std::to_string(number) + ": " +
                                           std::to_string(line.size()) +
                                           " characters (a NRRD header line may have at most " +
                                           std::to_string(max_line) + ")");
    for (char c : line)
      if ((static_cast<unsigned char>(c) < 0x20 && c != '\t') || c == 0x7f)
        fail(Error_code::MALFORMED_FILE, "'" + path + "', line " + std::to_string(number) +
                                             ": a control character (a NRRD header is text)");
    if (number > max_lines)
      fail(Error_code::MALFORMED_FILE,
           "'" + path + "': more than " + std::to_string(max_lines) + " header lines");
    if (number == 1) {
      if (line.size() != 8 || line.compare(0, 7, "NRRD000") != 0 || line[7] < '1' || line[7] > '5')
        fail(Error_code::MALFORMED_FILE,
             "'" + path + "': not a NRRD file (the first line is not NRRD0001 to NRRD0005)");
      continue;
    }
    if (line.empty()) break; // the data follow
    if (in_list) {
      h.data_files.push_back(line);
      continue;
    }
    if (line[0] == '#') continue;
    if (line.find(":=") != std::string::npos) continue; // key/value pair
    const std::size_t colon = line.find(": ");
    const std::string field = colon == std::string::npos ? line : line.substr(0, colon);
    if (colon == std::string::npos || known_fields().count(field) == 0)
      fail(Error_code::MALFORMED_FILE, "'" + path + "', line " + std::to_string(number) +
                                           ": unknown NRRD field " + shown(field));
    // Teem refuses a field given twice ("already set"), and leaks its list of data file names
    // on that path when the field is the data file (found by fuzz_nrrd): refused here first.
    std::string canonical = field;
    canonical.erase(std::remove(canonical.begin(), canonical.end(), ' '), canonical.end());
    if (!seen.insert(canonical).second)
      fail(Error_code::MALFORMED_FILE, "'" + path + "', line " + std::to_string(number) +
                                           ": the NRRD field " + shown(field) + " is given twice");
    take_field(h, field, line.substr(colon + 2), path, number);
    in_list = h.data_file == "LIST";
  }
  if (number == 0) fail(Error_code::MALFORMED_FILE, "'" + path + "': empty file");
  return h;
}

/// `name` (relative to the folder of `path`) as a path; throws unless it lies inside that
/// folder or `allow_external`.
fs::path data_file_path(const std::string& name, const std::string& path, bool allow_external) {
  const fs::path folder = fs::absolute(fs::path(path)).parent_path();
  const fs::path file = fs::path(name).is_absolute() ? fs::path(name) : folder / name;
  if (allow_external) return file;
  std::error_code ec;
  const fs::path f = fs::weakly_canonical(file, ec);
  const fs::path d = fs::weakly_canonical(folder, ec);
  auto fi = f.begin();
  bool inside = !ec;
  for (auto di = d.begin(); inside && di != d.end(); ++di, ++fi)
    inside = fi != f.end() && *fi == *di;
  if (!inside || fi == f.end())
    fail(Error_code::UNSUPPORTED_FORMAT,
         "'" + path + "': the detached data file " + shown(name) +
             " is outside the header's folder '" + d.string() +
             "' (allow it with allow_external_data / --allow-external-data)");
  return file;
}

} // namespace

void scan_nrrd_header(const std::string& path, const Volume_read_limits& limits) {
  const Scanned_header h = read_header_lines(path);
  if (h.type.empty() || h.dimension == 0 || h.sizes.empty())
    fail(Error_code::MALFORMED_FILE,
         "'" + path + "': the NRRD header lacks the type, dimension or sizes field");
  if (h.sizes.size() != std::size_t(h.dimension))
    fail(Error_code::MALFORMED_FILE, "'" + path + "': " + std::to_string(h.sizes.size()) +
                                         " sizes for dimension " + std::to_string(h.dimension));
  const int type = airEnumVal(nrrdType, h.type.c_str());
  if (type == nrrdTypeUnknown || type == nrrdTypeBlock)
    fail(Error_code::UNSUPPORTED_FORMAT,
         "'" + path + "': NRRD type " + shown(h.type) +
             " is not supported (supported: uchar, short, ushort, int, float, double)");
  const int encoding = airEnumVal(nrrdEncodingType, h.encoding.c_str());
  if (encoding == nrrdEncodingTypeUnknown)
    fail(Error_code::UNSUPPORTED_FORMAT,
         "'" + path + "': unknown NRRD encoding " + shown(h.encoding));
  const std::uint64_t bytes = check_volume_size(h.sizes, nrrdTypeSize[type], h.type, limits, path);

  std::vector<fs::path> files;
  if (h.data_file == "LIST")
    for (const std::string& f : h.data_files) {
      files.push_back(data_file_path(f, path, limits.allow_external_data));
      std::error_code ec;
      if (!fs::is_regular_file(files.back(), ec))
        fail(Error_code::IO_ERROR,
             "'" + path + "': the detached data file " + shown(f) + " does not exist");
    }
  else if (h.data_pattern) // the folder of the pattern decides
    data_file_path((fs::path(h.data_file).parent_path() / "x").string(), path,
                   limits.allow_external_data);
  else if (!h.data_file.empty())
    files.push_back(data_file_path(h.data_file, path, limits.allow_external_data));
  if (h.data_file == "LIST" && files.empty())
    fail(Error_code::MALFORMED_FILE, "'" + path + "': 'data file: LIST' names no file");

  // Raw data of one file: the bytes must be there (hex and text need at least 2 per byte).
  std::uint64_t needed = 0;
  if (encoding == nrrdEncodingTypeRaw)
    needed = bytes;
  else if (encoding == nrrdEncodingTypeHex || encoding == nrrdEncodingTypeAscii)
    needed = bytes / nrrdTypeSize[type]; // at least one character per value
  if (needed == 0 || files.size() > 1 || h.data_pattern) return;
  if (files.empty())
    check_data_fits_file(needed, h.header_bytes + std::uint64_t(std::max(0LL, h.byte_skip)), path,
                         path);
  else {
    std::error_code ec;
    if (!fs::is_regular_file(files[0], ec))
      fail(Error_code::IO_ERROR,
           "'" + path + "': the detached data file '" + files[0].string() + "' does not exist");
    check_data_fits_file(needed, std::uint64_t(std::max(0LL, h.byte_skip)), files[0].string(),
                         path);
  }
}

} // namespace internal
} // namespace Lens4D
} // namespace CGAL
