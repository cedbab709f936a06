// Copyright (c) 2026 CGAL_Lens4D developers.
// SPDX-License-Identifier: LGPL-3.0-or-later
//
// Medit .mesh reading and writing, VTK XML .vtu writing. Numbers are formatted and parsed with
// <charconv> (locale independent, shortest exact round trip) into large buffers: writing a
// 1.5 M cell mesh takes well under a second.

#include <CGAL_Lens4D/IO/mesh_io.h>
#include <CGAL_Lens4D/internal/atomic_file.h>
#include <CGAL_Lens4D/internal/byte_order.h>

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <charconv>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <limits>
#include <set>
#include <string_view>
#include <type_traits>

#include <sys/stat.h>

namespace CGAL {
namespace Lens4D {
namespace {

static_assert(sizeof(Point_3) == 3 * sizeof(double), "Point_3 must be three packed doubles");

// ---- shared ----------------------------------------------------------------------------------

/// Throws unless the mesh can be written: indices in range, label count, finite positions.
void check_mesh_for_writing(const Tetrahedral_mesh_3& mesh, const std::string& path) {
  const std::size_t n = mesh.points.size();
  if (!mesh.labels.empty() && mesh.labels.size() != mesh.cells.size())
    throw Error(Error_code::INVALID_MESH, "cannot write '" + path + "': the mesh has " +
                                              std::to_string(mesh.labels.size()) + " labels for " +
                                              std::to_string(mesh.cells.size()) + " cells");
  for (std::size_t c = 0; c < mesh.cells.size(); ++c)
    for (const Index v : mesh.cells[c])
      if (v >= n)
        throw Error(Error_code::INVALID_MESH,
                    "cannot write '" + path + "': cell " + std::to_string(c) + " names vertex " +
                        std::to_string(v) + " but the mesh has " + std::to_string(n) + " vertices");
  for (std::size_t i = 0; i < n; ++i)
    if (!mesh.points[i].allFinite())
      throw Error(Error_code::NON_FINITE_INPUT, "cannot write '" + path + "': vertex " +
                                                    std::to_string(i) +
                                                    " has a non-finite position");
}

/// A large character buffer in front of an std::ostream, with <charconv> number formatting.
/// `flush()` must be called at the end (the destructor does not write).
class Text_output {
public:
  explicit Text_output(std::ostream& os) : os_(os), buf_(new char[capacity]) {}

  /// Makes room for `n` characters at `cursor()` (n <= capacity).
  void ensure(std::size_t n) {
    if (capacity - used_ < n) flush();
  }
  char* cursor() { return buf_.get() + used_; }
  void advance(std::size_t n) { used_ += n; }

  Text_output& operator<<(std::string_view s) {
    if (s.size() > capacity / 2) {
      flush();
      os_.write(s.data(), static_cast<std::streamsize>(s.size()));
    } else {
      ensure(s.size());
      std::memcpy(cursor(), s.data(), s.size());
      used_ += s.size();
    }
    return *this;
  }
  Text_output& operator<<(const char* s) { return *this << std::string_view(s); }
  Text_output& operator<<(char c) {
    ensure(1);
    buf_[used_++] = c;
    return *this;
  }
  template <class Integer, std::enable_if_t<std::is_integral_v<Integer>, int> = 0>
  Text_output& operator<<(Integer x) {
    ensure(24);
    used_ = static_cast<std::size_t>(std::to_chars(cursor(), cursor() + 24, x).ptr - buf_.get());
    return *this;
  }
  /// The shortest decimal form that reads back to the same double.
  Text_output& operator<<(double x) {
    ensure(32);
    used_ = static_cast<std::size_t>(std::to_chars(cursor(), cursor() + 32, x).ptr - buf_.get());
    return *this;
  }

  void flush() {
    if (used_ > 0) os_.write(buf_.get(), static_cast<std::streamsize>(used_));
    used_ = 0;
  }

private:
  static constexpr std::size_t capacity = std::size_t(1) << 18;
  std::ostream& os_;
  std::unique_ptr<char[]> buf_;
  std::size_t used_ = 0;
};

// ---- Medit: writing --------------------------------------------------------------------------

} // namespace

void write_medit_mesh(const Tetrahedral_mesh_3& mesh, const std::string& path) {
  check_mesh_for_writing(mesh, path);
  internal::Atomic_output_file file(path);
  Text_output out(file.stream());
  out << "MeshVersionFormatted 2\nDimension 3\n\nVertices\n" << mesh.points.size() << '\n';
  for (const Point_3& p : mesh.points)
    out << p[0] << ' ' << p[1] << ' ' << p[2] << " 0\n";
  out << "\nTetrahedra\n" << mesh.cells.size() << '\n';
  const bool labelled = !mesh.labels.empty();
  for (std::size_t c = 0; c < mesh.cells.size(); ++c) {
    const Cell& t = mesh.cells[c];
    out << std::uint64_t(t[0]) + 1 << ' ' << std::uint64_t(t[1]) + 1 << ' '
        << std::uint64_t(t[2]) + 1 << ' ' << std::uint64_t(t[3]) + 1 << ' '
        << (labelled ? mesh.labels[c] : 0) << '\n';
  }
  out << "\nEnd\n";
  out.flush();
  file.commit();
}

// ---- Medit: reading --------------------------------------------------------------------------

namespace {

std::string read_whole_file(const std::string& path) {
  struct stat st;
  if (::stat(path.c_str(), &st) != 0) {
    const int err = errno;
    throw Error(Error_code::IO_ERROR, "cannot open '" + path + "' (" + std::strerror(err) + ")");
  }
  if (S_ISDIR(st.st_mode))
    throw Error(Error_code::IO_ERROR, "cannot read '" + path + "': it is a directory");
  std::FILE* f = std::fopen(path.c_str(), "rb");
  if (!f) {
    const int err = errno;
    throw Error(Error_code::IO_ERROR, "cannot open '" + path + "' (" + std::strerror(err) + ")");
  }
  std::string text;
  char chunk[1 << 16];
  if (st.st_size > 0) text.reserve(static_cast<std::size_t>(st.st_size));
  std::size_t got;
  while ((got = std::fread(chunk, 1, sizeof(chunk), f)) > 0)
    text.append(chunk, got);
  const bool failed = std::ferror(f) != 0;
  const int err = errno;
  std::fclose(f);
  if (failed)
    throw Error(Error_code::IO_ERROR, "cannot read '" + path + "' (" + std::strerror(err) + ")");
  return text;
}

bool iequals(std::string_view a, std::string_view b) {
  if (a.size() != b.size()) return false;
  for (std::size_t i = 0; i < a.size(); ++i)
    if (std::tolower(static_cast<unsigned char>(a[i])) !=
        std::tolower(static_cast<unsigned char>(b[i])))
      return false;
  return true;
}

/// A keyword starts with a letter; every number starts with a digit, a sign or a dot.
bool is_keyword(std::string_view tok) {
  return !tok.empty() && std::isalpha(static_cast<unsigned char>(tok[0]));
}

/// The sections read over by count: entries of a fixed number of numbers (Dimension 3).
int fixed_entry_size(std::string_view keyword) {
  static const struct {
    const char* name;
    int size;
  } table[] = {{"Edges", 3},
               {"Triangles", 4},
               {"Quadrilaterals", 5},
               {"Pyramids", 6},
               {"Prisms", 7},
               {"Hexahedra", 9},
               {"Corners", 1},
               {"Ridges", 1},
               {"RequiredVertices", 1},
               {"RequiredEdges", 1},
               {"RequiredTriangles", 1},
               {"RequiredQuadrilaterals", 1},
               {"RequiredTetrahedra", 1},
               {"RequiredHexahedra", 1},
               {"Normals", 3},
               {"NormalAtVertices", 2},
               {"NormalAtTriangleVertices", 3},
               {"NormalAtQuadrilateralVertices", 3},
               {"Tangents", 3},
               {"TangentAtVertices", 2},
               {"TangentAtEdgeVertices", 3},
               {"EdgesP2", 4},
               {"TrianglesP2", 7},
               {"TetrahedraP2", 11}};
  for (const auto& e : table)
    if (iequals(keyword, e.name)) return e.size;
  return 0;
}

/// Whitespace-separated tokens of a Medit file, with line numbers and `#` comments.
class Medit_tokens {
public:
  Medit_tokens(const std::string& text, const std::string& path)
      : p_(text.data()), end_(text.data() + text.size()), path_(path) {}

  /// The next token; false at the end of the file.
  bool next(std::string_view& tok) {
    if (has_pushed_back_) {
      has_pushed_back_ = false;
      tok = pushed_back_;
      token_line_ = pushed_back_line_;
      return true;
    }
    for (;;) {
      while (p_ < end_ && is_space(*p_)) {
        if (*p_ == '\n') ++line_;
        ++p_;
      }
      if (p_ < end_ && *p_ == '#') {
        while (p_ < end_ && *p_ != '\n')
          ++p_;
        continue;
      }
      break;
    }
    token_line_ = line_;
    if (p_ == end_) return false;
    const char* b = p_;
    while (p_ < end_ && !is_space(*p_) && *p_ != '#')
      ++p_;
    tok = std::string_view(b, static_cast<std::size_t>(p_ - b));
    return true;
  }

  /// Makes `tok` (the token just read) the next token again.
  void push_back(std::string_view tok) {
    has_pushed_back_ = true;
    pushed_back_ = tok;
    pushed_back_line_ = token_line_;
  }

  /// The line of the last token read (the last line at the end of the file).
  std::size_t line() const { return token_line_; }

  /// Bytes not read yet.
  std::size_t remaining() const { return static_cast<std::size_t>(end_ - p_); }

  [[noreturn]] void error(const std::string& what) const {
    throw Error(Error_code::MALFORMED_FILE, "malformed Medit file '" + path_ + "', line " +
                                                std::to_string(token_line_) + ": " + what);
  }

  /// The next token, or MALFORMED_FILE naming `what` at the end of the file.
  std::string_view require(const std::string& what) {
    std::string_view tok;
    if (!next(tok)) error("expected " + what + ", found the end of the file (truncated file?)");
    return tok;
  }

  /// A finite real number (MALFORMED_FILE otherwise).
  double real(const char* what) {
    const std::string_view tok = require(what);
    double x = 0;
    if (!parse_real(tok, x)) error(std::string("expected ") + what + ", found " + quote(tok));
    if (!std::isfinite(x)) error(std::string(what) + " is not finite: " + quote(tok));
    return x;
  }

  /// An integer (MALFORMED_FILE otherwise).
  long long integer(const std::string& what) {
    const std::string_view tok = require(what);
    std::string_view t = tok;
    if (!t.empty() && t[0] == '+') t.remove_prefix(1);
    long long v = 0;
    const auto r = std::from_chars(t.data(), t.data() + t.size(), v);
    if (t.empty() || r.ec != std::errc() || r.ptr != t.data() + t.size())
      error("expected " + what + ", found " + quote(tok));
    return v;
  }

  /// Reads over one number of a section that is not kept (NaN and infinities accepted).
  void any_number(const std::string& what) {
    const std::string_view tok = require(what);
    double x = 0;
    if (!parse_real(tok, x)) error("expected " + what + ", found " + quote(tok));
  }

  /// The entry count of `section`: non-negative, and small enough for the rest of the file
  /// given that one entry takes at least `min_bytes` characters (separator included).
  std::size_t count(std::string_view section, std::size_t min_bytes) {
    const std::string name(section);
    const long long n = integer("the number of " + name);
    if (n < 0) error("negative number of " + name + ": " + std::to_string(n));
    if (static_cast<unsigned long long>(n) > (remaining() + 1) / min_bytes)
      error(name + " announces " + std::to_string(n) + " entries but only " +
            std::to_string(remaining()) + " bytes follow (truncated file?)");
    return static_cast<std::size_t>(n);
  }

  static std::string quote(std::string_view tok) {
    std::string s = "'";
    for (std::size_t i = 0; i < tok.size() && i < 40; ++i)
      s += std::isprint(static_cast<unsigned char>(tok[i])) ? tok[i] : '?';
    if (tok.size() > 40) s += "...";
    return s + "'";
  }

private:
  static bool is_space(char c) {
    return c == ' ' || c == '\n' || c == '\t' || c == '\r' || c == '\v' || c == '\f';
  }

  static bool parse_real(std::string_view tok, double& x) {
    if (!tok.empty() && tok[0] == '+') tok.remove_prefix(1);
    if (tok.empty()) return false;
    const auto r = std::from_chars(tok.data(), tok.data() + tok.size(), x);
    return r.ec == std::errc() && r.ptr == tok.data() + tok.size();
  }

  const char* p_;
  const char* end_;
  const std::string& path_;
  std::size_t line_ = 1;
  std::size_t token_line_ = 1;
  bool has_pushed_back_ = false;
  std::string_view pushed_back_;
  std::size_t pushed_back_line_ = 0;
};

bool has_extension(const std::string& path, const char* ext) {
  const std::size_t n = std::strlen(ext);
  return path.size() >= n && iequals(std::string_view(path).substr(path.size() - n), ext);
}

} // namespace

Tetrahedral_mesh_3 read_medit_mesh(const std::string& path) {
  if (has_extension(path, ".meshb"))
    throw Error(Error_code::UNSUPPORTED_FORMAT,
                "cannot read '" + path + "': binary Medit files (.meshb) are not supported");
  const std::string text = read_whole_file(path);
  if (std::memchr(text.data(), '\0', std::min<std::size_t>(text.size(), 4096)) != nullptr)
    throw Error(Error_code::UNSUPPORTED_FORMAT,
                "cannot read '" + path +
                    "': it is a binary file (binary Medit .meshb files are not supported)");

  Medit_tokens in(text, path);
  std::string_view tok;
  if (!in.next(tok)) in.error("the file is empty");
  if (!iequals(tok, "MeshVersionFormatted"))
    in.error("expected MeshVersionFormatted, found " + Medit_tokens::quote(tok) +
             " (not a Medit .mesh file?)");
  const long long version = in.integer("the format version");
  if (version < 1 || version > 4)
    in.error("unknown format version " + std::to_string(version) + " (expected 1 to 4)");

  Tetrahedral_mesh_3 mesh;
  std::vector<int> refs;
  bool have_dimension = false, have_vertices = false, have_cells = false;
  std::size_t cells_line = 0;
  for (;;) {
    if (!in.next(tok)) in.error("the file ends without the End keyword (truncated file?)");
    if (!is_keyword(tok)) in.error("expected a keyword, found " + Medit_tokens::quote(tok));
    if (iequals(tok, "End")) break;

    if (iequals(tok, "Dimension")) {
      if (have_dimension) in.error("a second Dimension keyword");
      const long long d = in.integer("the dimension");
      if (d != 3)
        throw Error(Error_code::UNSUPPORTED_FORMAT,
                    "cannot read '" + path + "', line " + std::to_string(in.line()) +
                        ": Dimension " + std::to_string(d) + " (only 3 is supported)");
      have_dimension = true;
    } else if (iequals(tok, "Vertices")) {
      if (have_vertices) in.error("a second Vertices section");
      have_vertices = true;
      const std::size_t n = in.count("Vertices", 8);
      if (n > std::numeric_limits<Index>::max())
        in.error(std::to_string(n) + " vertices do not fit 32-bit indices");
      mesh.points.resize(n);
      for (std::size_t i = 0; i < n; ++i) {
        Point_3& p = mesh.points[i];
        p[0] = in.real("a vertex x coordinate");
        p[1] = in.real("a vertex y coordinate");
        p[2] = in.real("a vertex z coordinate");
        in.integer("a vertex reference");
      }
    } else if (iequals(tok, "Tetrahedra")) {
      if (have_cells) in.error("a second Tetrahedra section");
      have_cells = true;
      cells_line = in.line();
      const std::size_t m = in.count("Tetrahedra", 10);
      mesh.cells.resize(m);
      refs.resize(m);
      const std::size_t nv = mesh.points.size();
      for (std::size_t c = 0; c < m; ++c) {
        for (int k = 0; k < 4; ++k) {
          const long long v = in.integer("a vertex index of tetrahedron " + std::to_string(c + 1));
          if (v < 1 || (have_vertices && static_cast<unsigned long long>(v) > nv) ||
              static_cast<unsigned long long>(v) > std::numeric_limits<Index>::max())
            in.error("vertex index " + std::to_string(v) + " of tetrahedron " +
                     std::to_string(c + 1) + " is outside 1.." +
                     (have_vertices ? std::to_string(nv) : std::string("the number of vertices")));
          mesh.cells[c][k] = static_cast<Index>(v - 1);
        }
        const long long ref = in.integer("the reference of tetrahedron " + std::to_string(c + 1));
        if (ref < std::numeric_limits<int>::min() || ref > std::numeric_limits<int>::max())
          in.error("the reference " + std::to_string(ref) + " of tetrahedron " +
                   std::to_string(c + 1) + " does not fit an int");
        refs[c] = static_cast<int>(ref);
      }
    } else if (const int k = fixed_entry_size(tok)) {
      const std::string section(tok);
      const std::size_t n = in.count(section, 2 * static_cast<std::size_t>(k));
      for (std::size_t i = 0; i < n; ++i)
        for (int j = 0; j < k; ++j)
          in.any_number("a number of the " + section + " section");
    } else {
      // Unknown section: read over everything up to the next keyword (or the end of the file,
      // reported as a missing End by the next iteration).
      bool more;
      while ((more = in.next(tok)) && !is_keyword(tok)) {
      }
      if (more) in.push_back(tok);
    }
  }

  if (!have_vertices) in.error("the file has no Vertices section");
  if (!have_cells) in.error("the file has no Tetrahedra section (a surface mesh?)");
  // A Tetrahedra section before the Vertices section: its indices are checked now.
  const std::size_t nv = mesh.points.size();
  for (std::size_t c = 0; c < mesh.cells.size(); ++c)
    for (const Index v : mesh.cells[c])
      if (v >= nv)
        throw Error(Error_code::MALFORMED_FILE,
                    "malformed Medit file '" + path + "': vertex index " + std::to_string(v + 1) +
                        " of tetrahedron " + std::to_string(c + 1) +
                        " (Tetrahedra section at line " + std::to_string(cells_line) +
                        ") is outside 1.." + std::to_string(nv));
  if (std::any_of(refs.begin(), refs.end(), [](int r) { return r != 0; }))
    mesh.labels = std::move(refs);
  mesh.texture = mesh.points;
  return mesh;
}

// ---- VTU -------------------------------------------------------------------------------------

namespace {

/// Base64 of a byte stream, written into a Text_output; `finish()` writes the padding.
class Base64_output {
public:
  explicit Base64_output(Text_output& out) : out_(out) {}

  void write(const void* data, std::size_t n) {
    const unsigned char* p = static_cast<const unsigned char*>(data);
    while (n > 0 && pending_ > 0) {
      carry_[pending_++] = *p++;
      --n;
      if (pending_ == 3) {
        encode(carry_);
        pending_ = 0;
      }
    }
    for (; n >= 3; n -= 3, p += 3)
      encode(p);
    while (n > 0) {
      carry_[pending_++] = *p++;
      --n;
    }
  }

  void finish() {
    if (pending_ == 0) return;
    static const char* const table =
        "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
    const unsigned b0 = carry_[0], b1 = pending_ > 1 ? carry_[1] : 0;
    out_.ensure(4);
    char* d = out_.cursor();
    d[0] = table[b0 >> 2];
    d[1] = table[((b0 & 3) << 4) | (b1 >> 4)];
    d[2] = pending_ > 1 ? table[(b1 & 15) << 2] : '=';
    d[3] = '=';
    out_.advance(4);
    pending_ = 0;
  }

private:
  void encode(const unsigned char* b) {
    static const char* const table =
        "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
    out_.ensure(4);
    char* d = out_.cursor();
    const unsigned v = (unsigned(b[0]) << 16) | (unsigned(b[1]) << 8) | unsigned(b[2]);
    d[0] = table[v >> 18];
    d[1] = table[(v >> 12) & 63];
    d[2] = table[(v >> 6) & 63];
    d[3] = table[v & 63];
    out_.advance(4);
  }

  Text_output& out_;
  unsigned char carry_[3] = {0, 0, 0};
  int pending_ = 0;
};

std::string xml_escape(const std::string& s) {
  std::string r;
  for (const char c : s) {
    switch (c) {
    case '&':
      r += "&amp;";
      break;
    case '<':
      r += "&lt;";
      break;
    case '>':
      r += "&gt;";
      break;
    case '"':
      r += "&quot;";
      break;
    case '\'':
      r += "&apos;";
      break;
    default:
      r += c;
    }
  }
  return r;
}

template <class T>
const char* vtk_type_name() {
  if (std::is_same_v<T, double>) return "Float64";
  if (std::is_same_v<T, std::int32_t>) return "Int32";
  if (std::is_same_v<T, std::int64_t>) return "Int64";
  return "UInt8";
}

/// Writes one <DataArray> of `count` tuples of `components` values of type T; `get(i)` returns
/// the i-th value (tuples contiguous).
template <class T, class Get>
void write_data_array(Text_output& out, Vtu_encoding encoding, const std::string& name,
                      int components, std::size_t count, Get get) {
  out << "        <DataArray type=\"" << vtk_type_name<T>() << "\" Name=\"" << xml_escape(name)
      << "\" NumberOfComponents=\"" << components << "\" format=\""
      << (encoding == Vtu_encoding::BINARY ? "binary" : "ascii") << "\">\n";
  const std::size_t n = count * static_cast<std::size_t>(components);
  if (encoding == Vtu_encoding::BINARY) {
    out << "          ";
    Base64_output b64(out);
    const std::uint64_t bytes = static_cast<std::uint64_t>(n) * sizeof(T);
    b64.write(&bytes, sizeof(bytes));
    T block[3 * 1024];
    constexpr std::size_t block_size = sizeof(block) / sizeof(T);
    for (std::size_t i = 0; i < n; i += block_size) {
      const std::size_t m = std::min(block_size, n - i);
      for (std::size_t j = 0; j < m; ++j)
        block[j] = get(i + j);
      b64.write(block, m * sizeof(T));
    }
    b64.finish();
    out << '\n';
  } else {
    const std::size_t per_line = static_cast<std::size_t>(components);
    for (std::size_t i = 0; i < n; ++i) {
      if constexpr (std::is_same_v<T, std::uint8_t>)
        out << unsigned(get(i));
      else
        out << get(i);
      out << ((i + 1) % per_line == 0 ? '\n' : ' ');
    }
  }
  out << "        </DataArray>\n";
}

void check_fields(const std::vector<Vtu_field>& fields, std::size_t count, const char* where,
                  const std::string& path, bool reserve_label) {
  std::set<std::string> names;
  if (reserve_label) names.insert("label");
  for (const Vtu_field& f : fields) {
    const std::string prefix = "cannot write '" + path + "': " + where + " field '" + f.name + "'";
    if (f.name.empty())
      throw Error(Error_code::INVALID_PARAMETER,
                  "cannot write '" + path + "': a " + where + " field has an empty name");
    if (!names.insert(f.name).second)
      throw Error(Error_code::INVALID_PARAMETER,
                  prefix + (reserve_label && f.name == "label"
                                ? " clashes with the cell labels of the mesh"
                                : " is given twice"));
    if (f.components < 1)
      throw Error(Error_code::INVALID_PARAMETER,
                  prefix + " has " + std::to_string(f.components) + " components (at least 1)");
    const std::size_t expected = count * static_cast<std::size_t>(f.components);
    if (f.values.size() != expected)
      throw Error(Error_code::INVALID_PARAMETER,
                  prefix + " has " + std::to_string(f.values.size()) + " values, expected " +
                      std::to_string(expected) + " (" + std::to_string(f.components) + " per " +
                      where + " x " + std::to_string(count) + " " + where + "s)");
  }
}

template <class Id>
void write_cells(Text_output& out, Vtu_encoding encoding, const Tetrahedral_mesh_3& mesh) {
  const std::vector<Cell>& cells = mesh.cells;
  write_data_array<Id>(out, encoding, "connectivity", 1, 4 * cells.size(),
                       [&](std::size_t i) { return static_cast<Id>(cells[i >> 2][i & 3]); });
  write_data_array<Id>(out, encoding, "offsets", 1, cells.size(),
                       [](std::size_t i) { return static_cast<Id>(4 * (i + 1)); });
}

} // namespace

void write_vtu(const Tetrahedral_mesh_3& mesh, const std::string& path,
               const std::vector<Vtu_field>& point_fields,
               const std::vector<Vtu_field>& cell_fields, Vtu_encoding encoding) {
  const std::size_t n = mesh.points.size(), m = mesh.cells.size();
  check_fields(point_fields, n, "point", path, false);
  check_fields(cell_fields, m, "cell", path, mesh.has_labels());
  check_mesh_for_writing(mesh, path);

  internal::Atomic_output_file file(path);
  Text_output out(file.stream());
  out << "<?xml version=\"1.0\"?>\n"
      << "<VTKFile type=\"UnstructuredGrid\" version=\"1.0\" byte_order=\""
      << (internal::host_is_little_endian() ? "LittleEndian" : "BigEndian")
      << "\" header_type=\"UInt64\">\n"
      << "  <UnstructuredGrid>\n"
      << "    <Piece NumberOfPoints=\"" << n << "\" NumberOfCells=\"" << m << "\">\n";

  auto write_field = [&](const Vtu_field& f, std::size_t count) {
    const double* v = f.values.data();
    write_data_array<double>(out, encoding, f.name, f.components, count,
                             [v](std::size_t i) { return v[i]; });
  };
  if (!point_fields.empty()) {
    out << "      <PointData>\n";
    for (const Vtu_field& f : point_fields)
      write_field(f, n);
    out << "      </PointData>\n";
  }
  if (!cell_fields.empty() || mesh.has_labels()) {
    out << "      <CellData>\n";
    if (mesh.has_labels()) {
      const int* l = mesh.labels.data();
      write_data_array<std::int32_t>(out, encoding, "label", 1, m,
                                     [l](std::size_t i) { return std::int32_t(l[i]); });
    }
    for (const Vtu_field& f : cell_fields)
      write_field(f, m);
    out << "      </CellData>\n";
  }

  out << "      <Points>\n";
  const double* xyz = mesh.points.empty() ? nullptr : mesh.points[0].data();
  write_data_array<double>(out, encoding, "Points", 3, n, [xyz](std::size_t i) { return xyz[i]; });
  out << "      </Points>\n"
      << "      <Cells>\n";
  const std::uint64_t int32_max = std::numeric_limits<std::int32_t>::max();
  if (n <= int32_max && 4 * std::uint64_t(m) <= int32_max)
    write_cells<std::int32_t>(out, encoding, mesh);
  else
    write_cells<std::int64_t>(out, encoding, mesh);
  write_data_array<std::uint8_t>(out, encoding, "types", 1, m,
                                 [](std::size_t) { return std::uint8_t(10); }); // VTK_TETRA
  out << "      </Cells>\n"
      << "    </Piece>\n"
      << "  </UnstructuredGrid>\n"
      << "</VTKFile>\n";
  out.flush();
  file.commit();
}

} // namespace Lens4D
} // namespace CGAL
