// Copyright (c) 2026 CGAL_Lens4D developers.
// SPDX-License-Identifier: LGPL-3.0-or-later
//
// Pre-scan of surface files before OpenMesh 9 reads them (issue 14). OpenMesh trusts what a
// file says: the PLY header reader crashes on a property before any element and loops for ever
// once one of its stream reads fails (a missing end_header, a version or count that is not a
// number); the OFF and PLY readers reserve the counts of the header and loop over the vertex
// count each face claims (an unsigned read of "-1" is 2^32 - 1) even after the stream has
// failed; a token their float or integer reads stop in the middle of shifts every later value;
// the importer compares every pair of a face's vertices; an OBJ "mtllib" opens any path. Each
// is refused here with a one-line error naming the file. No mesh is built: OpenMesh reads the
// file afterwards.

#include "surface_scan.h"

#include <CGAL_Lens4D/Error.h>

#include <sys/stat.h>

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <cfloat>
#include <climits>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <sstream>
#include <vector>

namespace CGAL {
namespace Lens4D {
namespace internal {

namespace {

/// The largest face read: OpenMesh's importer compares every pair of a face's vertices, and a
/// face of 65535 (a binary PLY list) takes seconds; no surface of this program needs more.
constexpr long long kMaxFaceVertices = 1024;

[[noreturn]] void malformed(const std::string& path, const std::string& what) {
  throw Error(Error_code::MALFORMED_FILE, "surface file '" + path + "': " + what);
}

std::string shown(const std::string& word) {
  std::string s = word.substr(0, 40);
  for (char& c : s)
    if (!std::isprint(static_cast<unsigned char>(c))) c = '?';
  return s;
}

std::uint64_t file_bytes(const std::string& path) {
  struct stat st;
  if (::stat(path.c_str(), &st) != 0 || !S_ISREG(st.st_mode))
    throw Error(Error_code::IO_ERROR, "surface file '" + path + "' is not a readable file");
  return std::uint64_t(st.st_size);
}

std::vector<std::string> words_of(const std::string& line) {
  std::istringstream in(line);
  std::vector<std::string> words;
  std::string w;
  while (in >> w)
    words.push_back(w);
  return words;
}

/// A count of a header: a whole number in [0, 2^31).
std::uint64_t header_count(const std::string& path, const std::string& word, const char* what) {
  char* end = nullptr;
  errno = 0;
  const unsigned long long n = std::strtoull(word.c_str(), &end, 10);
  // the whole word must be digits: c_str() stops at an embedded NUL ("\0\0eces" read as 0
  // by strtoull; fuzz_surface_ply)
  if (word.empty() || word[0] == '-' || end == word.c_str() || end != word.c_str() + word.size() ||
      errno != 0 || n >= (1ull << 31))
    malformed(path, std::string("bad ") + what + " '" + shown(word) + "'");
  return n;
}

/// An integer token as a stream reads it whole: [+-]digits, in [lo, hi].
bool integer_token(const std::string& t, long long lo, long long hi, long long* value) {
  std::size_t i = (!t.empty() && (t[0] == '-' || t[0] == '+')) ? 1 : 0;
  if (i == t.size() || t.size() > 20) return false;
  for (std::size_t k = i; k < t.size(); ++k)
    if (!std::isdigit(static_cast<unsigned char>(t[k]))) return false;
  errno = 0;
  const long long v = std::strtoll(t.c_str(), nullptr, 10);
  if (errno != 0 || v < lo || v > hi) return false;
  *value = v;
  return true;
}

/// A number token that a stream's float read takes whole: decimal (no hex, no "inf"; "nan"
/// and a float overflow stop the stream), within float range.
bool float_token(const std::string& t) {
  if (t.empty() || t.find_first_not_of("0123456789.eE+-") != std::string::npos) return false;
  char* end = nullptr;
  const double v = std::strtod(t.c_str(), &end);
  return end == t.c_str() + t.size() && std::isfinite(v) && std::abs(v) <= FLT_MAX;
}

/// A face's vertex count as OpenMesh reads it (an unsigned read: "-1" is 2^32 - 1), checked.
long long face_size(const std::string& path, const std::string& where, const std::string& token,
                    std::uint64_t vertices) {
  long long n = 0;
  if (!integer_token(token, 0, LLONG_MAX, &n))
    malformed(path, where + ": '" + shown(token) + "' is not a vertex count");
  if (n < 3 || n > kMaxFaceVertices || std::uint64_t(n) > vertices)
    malformed(path, where + " claims " + std::to_string(n) + " vertices (3 to " +
                        std::to_string(std::min<std::uint64_t>(kMaxFaceVertices, vertices)) +
                        " are read; the file has " + std::to_string(vertices) + ")");
  return n;
}

void check_index(const std::string& path, const std::string& where, const std::string& token,
                 std::uint64_t vertices) {
  long long k = 0;
  if (!integer_token(token, 0, LLONG_MAX, &k) || std::uint64_t(k) >= vertices)
    malformed(path, where + ": vertex index '" + shown(token) + "' is not one of the file's " +
                        std::to_string(vertices) + " vertices");
}

// ---- PLY --------------------------------------------------------------------------------

struct Ply_type {
  std::uint64_t size = 0;
  bool is_float = false, is_signed = false;
};

Ply_type ply_type(const std::string& path, const std::string& name) {
  static const char* const names[] = {"char",  "uchar",   "int8",   "uint8",  "short", "ushort",
                                      "int16", "uint16",  "int",    "uint",   "int32", "uint32",
                                      "float", "float32", "double", "float64"};
  static const int sizes[] = {1, 1, 1, 1, 2, 2, 2, 2, 4, 4, 4, 4, 4, 4, 8, 8};
  for (int i = 0; i < 16; ++i)
    if (name == names[i]) {
      Ply_type t;
      t.size = std::uint64_t(sizes[i]);
      t.is_float = i >= 12;
      t.is_signed = i >= 12 || name[0] != 'u';
      return t;
    }
  malformed(path, "unknown PLY property type '" + shown(name) + "'");
}

struct Ply_property {
  std::string name;
  Ply_type type; ///< the value, or a list's entries
  bool list = false;
  Ply_type count; ///< a list's count
};

struct Ply_element {
  std::string name;
  std::uint64_t count = 0;
  std::vector<Ply_property> properties;
};

struct Ply_header {
  bool ascii = true, big_endian = false;
  std::uint64_t bytes = 0; ///< the header, end_header's line included
  std::vector<Ply_element> elements;
};

void ply_element_line(const std::string& path, const std::vector<std::string>& w, Ply_header& h) {
  if (w.size() != 3) malformed(path, "a PLY element line is 'element NAME COUNT'");
  // OpenMesh prints "unsupported element type" for any other element and its header loop
  // never ends (fuzz_surface_ply, element "vert3xp")
  if (w[1] != "vertex" && w[1] != "face")
    malformed(path, "PLY element '" + shown(w[1]) + "' is not read (only vertex and face)");
  for (const Ply_element& e : h.elements)
    if (e.name == w[1]) malformed(path, "two PLY '" + w[1] + "' elements");
  if (w[1] == "face" && h.elements.empty())
    malformed(path, "the PLY face element comes before the vertex element");
  Ply_element e;
  e.name = w[1];
  e.count = header_count(path, w[2], "PLY element count");
  h.elements.push_back(e);
}

void ply_property_line(const std::string& path, const std::vector<std::string>& w, Ply_header& h) {
  // OpenMesh adds the property to elements_.back() of an empty vector (a crash in can_u_read;
  // fuzz_surface_ply)
  if (h.elements.empty()) malformed(path, "a PLY property before any element");
  Ply_element& e = h.elements.back();
  Ply_property p;
  if (w.size() > 1 && w[1] == "list") {
    if (w.size() != 5) malformed(path, "a PLY list property is 'property list COUNT ENTRY NAME'");
    // OpenMesh trusts the count: 8 or 16 bits bound it (and OpenMesh reads no other type)
    if (w[2] != "uchar" && w[2] != "uint8" && w[2] != "uint16")
      malformed(path, "a PLY list count of type '" + shown(w[2]) +
                          "' is not read: use uchar, uint8 or uint16");
    p.list = true;
    p.count = ply_type(path, w[2]);
    p.type = ply_type(path, w[3]);
    p.name = w[4];
    // any other list is read by OpenMesh as one value (the rest shifts every later value)
    if (e.name != "face" || (p.name != "vertex_indices" && p.name != "vertex_index"))
      malformed(path, "PLY list property '" + shown(p.name) + "' of element '" + e.name +
                          "' is not read (only the face's vertex_indices)");
    if (p.type.is_float) malformed(path, "the PLY vertex indices are of a float type");
    for (const Ply_property& q : e.properties)
      if (q.list) malformed(path, "two vertex index lists in the PLY face element");
  } else {
    if (w.size() != 3) malformed(path, "a PLY property line is 'property TYPE NAME'");
    p.type = ply_type(path, w[1]);
    p.name = w[2];
  }
  e.properties.push_back(p);
}

/// OpenMesh finds binary data at 12 (14 with CRLF) bytes after the end of the last word
/// before "end_header": that holds only if end_header is alone on the line right after it.
void check_binary_layout(const std::string& path, const std::string& previous,
                         const std::string& end_line) {
  const bool crlf = !end_line.empty() && end_line.back() == '\r';
  if (previous.empty() || (crlf && previous.back() != '\r'))
    malformed(path,
              "binary PLY: the line before end_header must end like end_header's (LF or CRLF)");
  std::string p = previous;
  if (crlf && !p.empty() && p.back() == '\r') p.pop_back();
  const std::vector<std::string> w = words_of(p);
  if (end_line != (crlf ? "end_header\r" : "end_header") || p.empty() ||
      std::isspace(static_cast<unsigned char>(p.back())) || w.empty() || w[0] == "comment")
    malformed(path, "a binary PLY header must end with 'end_header' alone on the line right "
                    "after its last element or property line (OpenMesh finds the data by it)");
}

void check_ply_elements(const std::string& path, const Ply_header& h) {
  for (const Ply_element& e : h.elements) {
    if (e.count > 0 && e.properties.empty())
      malformed(path, "PLY element '" + e.name + "' has no property");
    int xyz[3] = {0, 0, 0}, lists = 0;
    for (const Ply_property& p : e.properties) {
      for (int a = 0; a < 3; ++a)
        xyz[a] += p.name == std::string(1, char('x' + a));
      lists += p.list;
    }
    if (e.name == "vertex" && (xyz[0] != 1 || xyz[1] != 1 || xyz[2] != 1))
      malformed(path, "the PLY vertex element needs the properties x, y and z once each");
    if (e.name == "face" && e.count > 0 && lists != 1)
      malformed(path, "the PLY face element has no vertex_indices list");
  }
}

Ply_header read_ply_header(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::string line, previous;
  Ply_header h;
  const std::uint64_t max_header = 1 << 16;
  bool ended = false;
  for (int number = 1; !ended && h.bytes < max_header && std::getline(in, line); ++number) {
    h.bytes += line.size() + 1;
    const std::vector<std::string> w = words_of(line);
    if (number == 1) {
      if (w.size() != 1 || (w[0] != "ply" && w[0] != "PLY"))
        malformed(path, "a PLY file starts with the line 'ply'");
    } else if (number == 2) {
      // OpenMesh reads the three words after "ply" as format, type and version, whatever
      // they are; a version that is not a number stops the stream ("$.0"; fuzz_surface_ply)
      if (w.size() != 3 || w[0] != "format" || w[2] != "1.0" ||
          (w[1] != "ascii" && w[1] != "binary_little_endian" && w[1] != "binary_big_endian"))
        malformed(path, "the second line of a PLY file must be 'format ascii 1.0' (or "
                        "binary_little_endian, binary_big_endian), not '" +
                            shown(line) + "'");
      h.ascii = w[1] == "ascii";
      h.big_endian = w[1] == "binary_big_endian";
    } else if (w.empty() || w[0] == "comment") {
    } else if (w[0] == "obj_info") { // OpenMesh reads the words after it as keywords
      for (const std::string& x : w)
        if (x == "element" || x == "property" || x == "end_header" || x == "comment")
          malformed(path, "a PLY obj_info line holds the keyword '" + x + "'");
    } else if (w[0] == "element") {
      ply_element_line(path, w, h);
    } else if (w[0] == "property") {
      ply_property_line(path, w, h);
    } else if (w[0] == "end_header") {
      if (w.size() != 1) malformed(path, "words after end_header on its line");
      if (!h.ascii) check_binary_layout(path, previous, line);
      ended = true;
    } else {
      malformed(path, "unknown PLY header keyword '" + shown(w[0]) + "'");
    }
    previous = line;
  }
  if (!ended)
    malformed(path, "no 'end_header' line in the PLY header (first " +
                        std::to_string(std::min(h.bytes, max_header)) + " bytes)");
  check_ply_elements(path, h);
  return h;
}

/// The bytes an element takes at least: binary sizes (a list of 3 entries), or 2 characters
/// per value in ASCII.
std::uint64_t ply_minimal_bytes(const Ply_header& h) {
  std::uint64_t needed = 0;
  for (const Ply_element& e : h.elements) {
    std::uint64_t each = 0;
    for (const Ply_property& p : e.properties)
      each += h.ascii ? (p.list ? 8 : 2) : p.list ? p.count.size + 3 * p.type.size : p.type.size;
    needed += e.count * each;
  }
  return needed;
}

void scan_ply_ascii(const std::string& path, const Ply_header& h) {
  std::ifstream in(path, std::ios::binary);
  in.seekg(std::streamoff(h.bytes));
  std::string t;
  std::uint64_t vertices = 0;
  for (const Ply_element& e : h.elements) {
    for (std::uint64_t i = 0; i < e.count; ++i) {
      const std::string where = "PLY " + e.name + " " + std::to_string(i);
      for (const Ply_property& p : e.properties) {
        if (!(in >> t))
          malformed(path, "the data ends at " + where + " of " + std::to_string(e.count));
        long long n = 0;
        if (!p.list) { // OpenMesh reads each value whole with its type, or as one word
          if (p.type.is_float ? !float_token(t) : !integer_token(t, INT_MIN, INT_MAX, &n))
            malformed(path, where + ": '" + shown(t) + "' is not a " +
                                (p.type.is_float ? "finite number" : "32-bit integer") +
                                " (property " + shown(p.name) + ")");
          continue;
        }
        n = face_size(path, where, t, vertices);
        for (long long k = 0; k < n; ++k) {
          if (!(in >> t)) malformed(path, "the data ends in " + where);
          check_index(path, where, t, vertices);
        }
      }
    }
    if (e.name == "vertex") vertices = e.count;
  }
}

/// An integer of `type` from `bytes` in the file's byte order.
long long ply_integer(const Ply_type& type, const unsigned char* bytes, bool big_endian) {
  std::uint64_t u = 0;
  for (std::uint64_t i = 0; i < type.size; ++i)
    u |= std::uint64_t(bytes[big_endian ? type.size - 1 - i : i]) << (8 * i);
  const int bits = int(8 * type.size);
  if (type.is_signed && bits < 64 && (u >> (bits - 1)) != 0) return (long long)u - (1ll << bits);
  return (long long)u;
}

void scan_ply_binary(const std::string& path, const Ply_header& h) {
  std::ifstream in(path, std::ios::binary);
  std::uint64_t position = h.bytes, vertices = 0;
  std::vector<unsigned char> b(8 * kMaxFaceVertices);
  auto read = [&](std::uint64_t n, const std::string& where) {
    if (!in.read(reinterpret_cast<char*>(b.data()), std::streamsize(n)))
      malformed(path, "the data ends in " + where);
  };
  for (const Ply_element& e : h.elements) {
    std::uint64_t fixed = 0;
    for (const Ply_property& p : e.properties)
      fixed += p.list ? 0 : p.type.size;
    if (e.name == "vertex") { // no lists: a fixed size each
      position += e.count * fixed;
      vertices = e.count;
      continue;
    }
    in.seekg(std::streamoff(position));
    for (std::uint64_t i = 0; i < e.count; ++i) {
      const std::string where = "PLY face " + std::to_string(i);
      for (const Ply_property& p : e.properties) {
        if (!p.list) {
          read(p.type.size, where);
          continue;
        }
        read(p.count.size, where);
        const long long n = ply_integer(p.count, b.data(), h.big_endian);
        face_size(path, where, std::to_string(n), vertices);
        read(std::uint64_t(n) * p.type.size, where);
        for (long long k = 0; k < n; ++k) {
          const long long index = ply_integer(p.type, b.data() + k * p.type.size, h.big_endian);
          if (index < 0 || std::uint64_t(index) >= vertices)
            malformed(path, where + ": vertex index " + std::to_string(index) +
                                " is not one of the file's " + std::to_string(vertices) +
                                " vertices");
        }
      }
    }
  }
}

void scan_ply(const std::string& path, std::uint64_t bytes) {
  const Ply_header h = read_ply_header(path);
  const std::uint64_t needed = ply_minimal_bytes(h);
  const std::uint64_t body = bytes - std::min(bytes, h.bytes);
  if (needed > body)
    malformed(path, "the PLY header claims elements of at least " + std::to_string(needed) +
                        " bytes, more than the " + std::to_string(body) + " bytes after it");
  if (h.ascii)
    scan_ply_ascii(path, h);
  else
    scan_ply_binary(path, h);
}

// ---- OFF --------------------------------------------------------------------------------

// OpenMesh reads the OFF body word by word: 3 (6 with normals) numbers and the rest of the
// line per vertex, then per face a count, that many indices and (COFF) the rest of the line.
void scan_off(const std::string& path, std::uint64_t bytes) {
  std::ifstream in(path, std::ios::binary);
  std::string head;
  std::getline(in, head);
  if (head.find("BINARY") != std::string::npos)
    throw Error(Error_code::UNSUPPORTED_FORMAT,
                "surface file '" + path +
                    "': binary OFF is not read (its face sizes cannot be checked); use ASCII "
                    "OFF or PLY");
  const std::size_t off = head.find("OFF");
  if (off == std::string::npos) malformed(path, "the first line of an OFF file names OFF");
  const bool normals = head.find('N') < off, colours = head.find('C') < off;
  std::string w[3];
  in >> w[0] >> w[1] >> w[2];
  const std::uint64_t nv = header_count(path, w[0], "OFF vertex count");
  const std::uint64_t nf = header_count(path, w[1], "OFF face count");
  header_count(path, w[2], "OFF edge count"); // a failed read stops OpenMesh's stream
  if (nv * 6 + nf * 8 > bytes)                // "x y z\n" and "3 a b c\n" at least
    malformed(path, "the header claims " + std::to_string(nv) + " vertices and " +
                        std::to_string(nf) + " faces, more than its " + std::to_string(bytes) +
                        " bytes can hold");
  std::string token, rest;
  std::getline(in, rest); // the rest of the counts' line is not read as a vertex
  if (words_of(rest).size() > 0) malformed(path, "words after the OFF counts on their line");
  for (std::uint64_t i = 0; i < nv; ++i) {
    for (int k = 0; k < (normals ? 6 : 3); ++k)
      if (!(in >> token) || !float_token(token))
        malformed(path, "OFF vertex " + std::to_string(i) + ": '" + shown(token) +
                            "' is not a finite number");
    std::getline(in, rest);
  }
  for (std::uint64_t f = 0; f < nf; ++f) {
    const std::string where = "OFF face " + std::to_string(f);
    if (!(in >> token)) malformed(path, "truncated at face " + std::to_string(f));
    const long long k = face_size(path, where, token, nv);
    for (long long j = 0; j < k; ++j) {
      if (!(in >> token)) malformed(path, "truncated at face " + std::to_string(f));
      check_index(path, where, token, nv);
    }
    if (colours) std::getline(in, rest);
  }
}

// ---- OBJ --------------------------------------------------------------------------------

// OpenMesh sets the normal, colour and texture of a face's vertex by the index the file
// gives, unchecked (an index past the vertices asserted in fuzz_surface_obj, and is a write out
// of bounds without assertions): every face index must name a vertex of the file.
void scan_obj_face(const std::string& path, const std::string& line, std::uint64_t line_number,
                   long long seen, long long total) {
  std::istringstream words(line);
  std::string word;
  words >> word; // "f"
  long long count = 0;
  while (words >> word) {
    const std::string first = word.substr(0, word.find('/'));
    char* end = nullptr;
    errno = 0;
    long long k = std::strtoll(first.c_str(), &end, 10);
    if (first.empty() || *end != '\0' || errno != 0)
      malformed(path, "line " + std::to_string(line_number) + ": face vertex '" + shown(word) +
                          "' is not a vertex index");
    if (k < 0) k = seen + k + 1; // relative to the vertices before the face
    if (k < 1 || k > total)
      malformed(path, "line " + std::to_string(line_number) + ": face vertex " + first +
                          " is not one of the file's " + std::to_string(total) + " vertices");
    if (++count > kMaxFaceVertices)
      malformed(path, "line " + std::to_string(line_number) + ": a face of more than " +
                          std::to_string(kMaxFaceVertices) + " vertices is not read");
  }
}

void scan_obj(const std::string& path) {
  const std::size_t slash = path.find_last_of('/');
  const std::string folder = slash == std::string::npos ? "" : path.substr(0, slash + 1);
  // The vertices OpenMesh's first pass reads ("v x y z", in single precision): a "v" line it
  // would skip (a coordinate past the float range, or not three numbers) is refused, so that
  // the face indices below are checked against the vertices OpenMesh really makes (a float
  // overflow made it set the texture of a vertex it never made: fuzz_surface_obj).
  long long total = 0;
  {
    std::ifstream in(path, std::ios::binary);
    std::string line, key;
    for (std::uint64_t number = 1; std::getline(in, line); ++number) {
      line.erase(0, line.find_first_not_of(" \t\r"));
      // OpenMesh skips a line that still starts with white space (a form feed, ...) after
      // trimming blanks, where a stream read would skip it: "\fv 0 0 0" is no vertex to it
      if (!line.empty() && std::isspace(static_cast<unsigned char>(line[0]))) continue;
      std::istringstream words(line);
      float x, y, z;
      if (!(words >> key) || key != "v") continue;
      if (!(words >> x >> y >> z))
        malformed(path, "line " + std::to_string(number) +
                            ": a vertex that is not three single-precision numbers");
      ++total;
    }
  }
  std::ifstream in(path, std::ios::binary);
  std::string line;
  long long seen = 0;
  for (std::uint64_t number = 1; std::getline(in, line); ++number) {
    line.erase(0, line.find_first_not_of(" \t\r")); // OpenMesh trims the line first
    if (!line.empty() && std::isspace(static_cast<unsigned char>(line[0]))) continue; // as above
    std::istringstream words(line);
    std::string key;
    words >> key;
    if (key == "v") ++seen;
    if (key == "f") scan_obj_face(path, line, number, seen, total);
    if (key != "mtllib") continue;
    std::string name = line.substr(6);
    name.erase(0, name.find_first_not_of(" \t"));
    while (!name.empty() && std::isspace((unsigned char)name.back()))
      name.pop_back();
    struct stat st;
    if (::stat((folder + name).c_str(), &st) == 0 && !S_ISREG(st.st_mode))
      malformed(path, "its material library '" + shown(name) + "' is not a regular file");
  }
}

// OpenMesh's OFF reader reads "nan" as a failed number and goes on with garbage; look for
// non-finite coordinates in the text of ASCII OFF and OBJ files so that they are named as such.
void reject_non_finite_text(const std::string& path) {
  std::ifstream in(path);
  std::string word;
  while (in >> word) {
    std::string w = word;
    std::transform(w.begin(), w.end(), w.begin(), [](unsigned char c) { return std::tolower(c); });
    if (w == "nan" || w == "-nan" || w == "+nan" || w == "inf" || w == "-inf" || w == "+inf" ||
        w == "infinity" || w == "-infinity")
      throw Error(Error_code::NON_FINITE_INPUT,
                  "surface file '" + path + "' has a non-finite coordinate ('" + word + "')");
  }
}

} // namespace

void prescan_surface_file(const std::string& path, const std::string& format) {
  const std::uint64_t bytes = file_bytes(path);
  if (format == "off" || format == "obj") reject_non_finite_text(path);
  if (format == "ply") scan_ply(path, bytes);
  if (format == "off") scan_off(path, bytes);
  if (format == "obj") scan_obj(path);
}

} // namespace internal
} // namespace Lens4D
} // namespace CGAL
