// Copyright (c) 2026 CGAL_Lens4D developers.
// SPDX-License-Identifier: LGPL-3.0-or-later
//
// Triangle surfaces through OpenMesh::IO. The only translation unit that includes OpenMesh.

#include <CGAL_Lens4D/IO/surface_io.h>
#include <CGAL_Lens4D/internal/atomic_file.h>

#include <Eigen/Dense>
#include <OpenMesh/Core/IO/MeshIO.hh>
#include <OpenMesh/Core/Mesh/PolyMesh_ArrayKernelT.hh>

#include <sys/stat.h>

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <fstream>
#include <sstream>

namespace CGAL {
namespace Lens4D {

namespace {

struct Double_traits : public OpenMesh::DefaultTraits {
  typedef OpenMesh::Vec3d Point;
  typedef OpenMesh::Vec3d Normal;
};
typedef OpenMesh::PolyMesh_ArrayKernelT<Double_traits> Poly_mesh;

std::string extension_of(const std::string& path) {
  const std::size_t dot = path.find_last_of('.');
  const std::size_t slash = path.find_last_of('/');
  if (dot == std::string::npos || (slash != std::string::npos && dot < slash)) return "";
  std::string e = path.substr(dot + 1);
  std::transform(e.begin(), e.end(), e.begin(), [](unsigned char c) { return std::tolower(c); });
  return e;
}

std::string require_format(const std::string& path) {
  const std::string e = extension_of(path);
  if (e != "off" && e != "obj" && e != "ply" && e != "stl")
    throw Error(Error_code::UNSUPPORTED_FORMAT, "surface file '" + path + "': extension '" + e +
                                                    "' is not one of .off, .obj, .ply, .stl");
  return e;
}

bool finite(const Point_3& p) {
  return std::isfinite(p[0]) && std::isfinite(p[1]) && std::isfinite(p[2]);
}

// OpenMesh's OFF reader reads "nan" as a failed number and goes on with garbage; look for
// non-finite coordinates in the text of ASCII OFF and OBJ files so that they are named as such.
void reject_non_finite_text(const std::string& path, const std::string& format) {
  if (format != "off" && format != "obj") return;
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

// ---- pre-scan: the checks OpenMesh does not make (issue 14) ---------------------------------
// OpenMesh 9 trusts the counts of a file: the PLY header loop never ends when "end_header" is
// missing (found by fuzz_surface_ply: it prints "Unsupported keyword" forever), the OFF reader
// reserves and loops over the claimed vertex, face and per-face counts without looking at the
// end of the file, and an OBJ "mtllib" line opens any path (a device or a FIFO never ends).
// These are checked here, before OpenMesh sees the file.

[[noreturn]] void malformed(const std::string& path, const std::string& what) {
  throw Error(Error_code::MALFORMED_FILE, "surface file '" + path + "': " + what);
}

std::uint64_t file_bytes(const std::string& path) {
  struct stat st;
  if (::stat(path.c_str(), &st) != 0 || !S_ISREG(st.st_mode))
    throw Error(Error_code::IO_ERROR, "surface file '" + path + "' is not a readable file");
  return std::uint64_t(st.st_size);
}

/// A count of the header: a whole number in [0, 2^31).
std::uint64_t header_count(const std::string& path, const std::string& word, const char* what) {
  char* end = nullptr;
  errno = 0;
  const unsigned long long n = std::strtoull(word.c_str(), &end, 10);
  // the whole word must be digits: c_str() stops at an embedded NUL ("\0\0eces" read as 0
  // by strtoull; fuzz_surface_ply)
  if (word.empty() || word[0] == '-' || end == word.c_str() || end != word.c_str() + word.size() ||
      errno != 0 || n >= (1ull << 31))
    malformed(path, std::string("bad ") + what + " '" + word.substr(0, 40) + "'");
  return n;
}

/// The bytes a PLY property takes at least: its binary size, or 2 characters in ASCII.
std::uint64_t ply_type_bytes(const std::string& path, const std::string& type, bool ascii) {
  static const char* const one[] = {"char", "uchar", "int8", "uint8"};
  static const char* const two[] = {"short", "ushort", "int16", "uint16"};
  static const char* const four[] = {"int", "uint", "int32", "uint32", "float", "float32"};
  std::uint64_t size = 0;
  for (const char* t : one)
    if (type == t) size = 1;
  for (const char* t : two)
    if (type == t) size = 2;
  for (const char* t : four)
    if (type == t) size = 4;
  if (type == "double" || type == "float64") size = 8;
  if (size == 0) malformed(path, "unknown PLY property type '" + type.substr(0, 40) + "'");
  return ascii ? 2 : size;
}

void scan_ply(const std::string& path, std::uint64_t bytes) {
  std::ifstream in(path, std::ios::binary);
  std::string line;
  std::uint64_t header = 0, needed = 0, element_count = 0, element_bytes = 0;
  bool ascii = true, ended = false, first = true;
  const std::uint64_t max_header = 1 << 16;
  while (!ended && header < max_header && std::getline(in, line)) {
    header += line.size() + 1;
    if (!line.empty() && line.back() == '\r') line.pop_back();
    std::istringstream words(line);
    std::string key, a, b, c;
    words >> key >> a >> b >> c;
    if (first) {
      if (key != "ply" || !a.empty()) malformed(path, "a PLY file starts with the line 'ply'");
      first = false;
    } else if (key == "format") {
      if (a != "ascii" && a != "binary_little_endian" && a != "binary_big_endian")
        malformed(path, "unknown PLY format '" + a.substr(0, 40) + "'");
      ascii = a == "ascii";
      // OpenMesh reads the version as a number: a failed read ("$.0") stops the stream and
      // its header loop never ends (fuzz_surface_ply)
      if (b != "1.0") malformed(path, "PLY format version '" + b.substr(0, 40) + "' (not 1.0)");
    } else if (key == "element") {
      // OpenMesh prints "unsupported element type" for any other element and its header loop
      // never ends (fuzz_surface_ply, element "vert3xp")
      if (a != "vertex" && a != "face")
        malformed(path, "PLY element '" + a.substr(0, 40) + "' is not read (only vertex and face)");
      needed += element_count * element_bytes;
      element_count = header_count(path, b, "PLY element count");
      element_bytes = 0;
    } else if (key == "property" && a == "list") {
      // the list count comes from the file and OpenMesh reads that many entries unchecked
      const std::uint64_t count_bytes = ply_type_bytes(path, b, false);
      if (count_bytes > 2)
        malformed(path, "a PLY list count of type '" + b +
                            "' (wider than 16 bits) is not read: use uchar or ushort");
      element_bytes += ply_type_bytes(path, b, ascii);
      ply_type_bytes(path, c, ascii);
    } else if (key == "property") {
      element_bytes += ply_type_bytes(path, a, ascii);
    } else if (key == "end_header") {
      ended = true;
    } else if (key != "comment" && key != "obj_info" && !key.empty()) {
      malformed(path, "unknown PLY header keyword '" + key.substr(0, 40) + "'");
    }
  }
  if (!ended)
    malformed(path, "no 'end_header' line in the PLY header (first " +
                        std::to_string(std::min(header, max_header)) + " bytes)");
  needed += element_count * element_bytes;
  const std::uint64_t body = bytes - std::min(bytes, header);
  if (needed > body)
    malformed(path, "the PLY header claims elements of at least " + std::to_string(needed) +
                        " bytes, more than the " + std::to_string(body) + " bytes after it");
}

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
  if (nv * 6 + nf * 8 > bytes) // "x y z\n" and "3 a b c\n" at least
    malformed(path, "the header claims " + std::to_string(nv) + " vertices and " +
                        std::to_string(nf) + " faces, more than its " + std::to_string(bytes) +
                        " bytes can hold");
  std::string token, rest;
  for (std::uint64_t i = 0; i < nv && in; ++i) { // OpenMesh: 3 (6) numbers, then the line
    for (int k = 0; k < (normals ? 6 : 3); ++k)
      in >> token;
    std::getline(in, rest);
  }
  for (std::uint64_t f = 0; f < nf; ++f) {
    long long k = 0;
    if (!(in >> k)) malformed(path, "truncated at face " + std::to_string(f));
    if (k < 3 || std::uint64_t(k) > nv)
      malformed(path, "face " + std::to_string(f) + " claims " + std::to_string(k) +
                          " vertices (the file has " + std::to_string(nv) + ")");
    for (long long j = 0; j < k; ++j)
      if (!(in >> token)) malformed(path, "truncated at face " + std::to_string(f));
    if (colours) std::getline(in, rest);
  }
}

// OBJ: OpenMesh sets the normal, colour and texture of a face's vertex by the index the file
// gives, unchecked (an index past the vertices asserted in fuzz_surface_obj, and is a write out
// of bounds without assertions): every face index must name a vertex of the file.
void scan_obj_face(const std::string& path, const std::string& line, std::uint64_t line_number,
                   long long seen, long long total) {
  std::istringstream words(line);
  std::string word;
  words >> word; // "f"
  while (words >> word) {
    const std::string first = word.substr(0, word.find('/'));
    char* end = nullptr;
    errno = 0;
    long long k = std::strtoll(first.c_str(), &end, 10);
    if (first.empty() || *end != '\0' || errno != 0)
      malformed(path, "line " + std::to_string(line_number) + ": face vertex '" +
                          word.substr(0, 40) + "' is not a vertex index");
    if (k < 0) k = seen + k + 1; // relative to the vertices before the face
    if (k < 1 || k > total)
      malformed(path, "line " + std::to_string(line_number) + ": face vertex " + first +
                          " is not one of the file's " + std::to_string(total) + " vertices");
  }
}

void scan_obj(const std::string& path) {
  const std::size_t slash = path.find_last_of('/');
  const std::string folder = slash == std::string::npos ? "" : path.substr(0, slash + 1);
  long long total = 0; // the vertices OpenMesh's first pass reads ("v x y z")
  {
    std::ifstream in(path, std::ios::binary);
    std::string line, key;
    while (std::getline(in, line)) {
      std::istringstream words(line);
      double x, y, z;
      if (words >> key && key == "v" && words >> x >> y >> z) ++total;
    }
  }
  std::ifstream in(path, std::ios::binary);
  std::string line;
  long long seen = 0;
  for (std::uint64_t number = 1; std::getline(in, line); ++number) {
    line.erase(0, line.find_first_not_of(" \t\r")); // OpenMesh trims the line first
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
      malformed(path, "its material library '" + name.substr(0, 80) + "' is not a regular file");
  }
}

/// The checks above for the format of `path`.
void prescan_surface_file(const std::string& path, const std::string& format) {
  const std::uint64_t bytes = file_bytes(path);
  if (format == "ply") scan_ply(path, bytes);
  if (format == "off") scan_off(path, bytes);
  if (format == "obj") scan_obj(path);
}

} // namespace

void check_triangle_surface(const Triangle_surface_3& s) {
  if (s.points.empty() || s.triangles.empty())
    throw Error(Error_code::EMPTY_MESH, "the surface is empty (" + std::to_string(s.points.size()) +
                                            " vertices, " + std::to_string(s.triangles.size()) +
                                            " triangles)");
  for (std::size_t i = 0; i < s.points.size(); ++i)
    if (!finite(s.points[i]))
      throw Error(Error_code::NON_FINITE_INPUT,
                  "surface vertex " + std::to_string(i) + " has a NaN or infinite coordinate");
  Point_3 lo = s.points[0], hi = s.points[0];
  for (const Point_3& p : s.points) {
    lo = lo.cwiseMin(p);
    hi = hi.cwiseMax(p);
  }
  const double scale = (hi - lo).maxCoeff();
  std::size_t non_degenerate = 0;
  for (std::size_t t = 0; t < s.triangles.size(); ++t) {
    const auto& f = s.triangles[t];
    for (int k = 0; k < 3; ++k)
      if (f[k] >= s.points.size() || f[k] == f[(k + 1) % 3])
        throw Error(Error_code::INVALID_MESH, "surface triangle " + std::to_string(t) +
                                                  " has a vertex index out of range or repeated");
    const double area2 =
        (s.points[f[1]] - s.points[f[0]]).cross(s.points[f[2]] - s.points[f[0]]).norm();
    if (area2 > 1e-14 * scale * scale) ++non_degenerate;
  }
  if (non_degenerate == 0)
    throw Error(Error_code::DEGENERATE_CELL,
                "every triangle of the surface is degenerate (zero area)");
}

struct Surface_file_3::Impl {
  Poly_mesh mesh;
  OpenMesh::IO::Options options;
  Triangle_surface_3 surface;
  std::string format;
};

Surface_file_3 Surface_file_3::read(const std::string& path) {
  const std::string format = require_format(path);
  {
    std::ifstream probe(path, std::ios::binary);
    if (!probe) throw Error(Error_code::IO_ERROR, "cannot open surface file '" + path + "'");
    if (probe.peek() == std::ifstream::traits_type::eof())
      throw Error(Error_code::EMPTY_MESH, "surface file '" + path + "' is empty");
  }
  reject_non_finite_text(path, format);
  prescan_surface_file(path, format);
  auto impl = std::make_shared<Impl>();
  impl->format = format;
  impl->mesh.request_vertex_normals();
  impl->mesh.request_vertex_texcoords2D();
  // Colours are not read: OpenMesh converts a float colour to bytes without a range check (an
  // OFF colour of 10 is undefined behaviour; fuzz_surface_off), whatever the format.
  impl->options = OpenMesh::IO::Options::VertexNormal | OpenMesh::IO::Options::VertexTexCoord;
  if (!OpenMesh::IO::read_mesh(impl->mesh, path, impl->options))
    throw Error(Error_code::MALFORMED_FILE,
                "surface file '" + path + "' cannot be parsed as " + format);
  Triangle_surface_3& s = impl->surface;
  s.points.reserve(impl->mesh.n_vertices());
  for (auto v : impl->mesh.vertices()) {
    const auto& p = impl->mesh.point(v);
    s.points.emplace_back(p[0], p[1], p[2]);
  }
  for (auto f : impl->mesh.faces()) {
    std::vector<Index> ids;
    for (auto v : impl->mesh.fv_range(f))
      ids.push_back(Index(v.idx()));
    for (std::size_t k = 1; k + 1 < ids.size(); ++k)
      s.triangles.push_back({ids[0], ids[k], ids[k + 1]});
  }
  try {
    check_triangle_surface(s);
  } catch (const Error& e) {
    throw Error(e.code(), "surface file '" + path + "': " + e.what());
  }
  Surface_file_3 file;
  file.impl_ = impl;
  return file;
}

const Triangle_surface_3& Surface_file_3::surface() const {
  return impl_->surface;
}
const std::string& Surface_file_3::format() const {
  return impl_->format;
}

void Surface_file_3::write(const std::vector<Point_3>& points, const std::string& path) const {
  const std::string format = require_format(path);
  if (points.size() != impl_->mesh.n_vertices())
    throw Error(Error_code::INVALID_PARAMETER,
                "writing a surface: " + std::to_string(points.size()) + " positions for " +
                    std::to_string(impl_->mesh.n_vertices()) + " vertices");
  for (const Point_3& p : points)
    if (!finite(p))
      throw Error(Error_code::NON_FINITE_INPUT, "writing a surface: a position is not finite");
  Poly_mesh mesh = impl_->mesh;
  for (auto v : mesh.vertices()) {
    const Point_3& p = points[std::size_t(v.idx())];
    mesh.set_point(v, OpenMesh::Vec3d(p[0], p[1], p[2]));
  }
  OpenMesh::IO::Options opt = impl_->options;
  if (opt.check(OpenMesh::IO::Options::VertexNormal)) {
    mesh.request_face_normals();
    mesh.update_normals();
  }
  if (format != impl_->format) opt -= OpenMesh::IO::Options::Binary;
  internal::Atomic_output_file file(path);
  if (!OpenMesh::IO::write_mesh(mesh, file.stream(), "." + format, opt, 17))
    throw Error(Error_code::IO_ERROR, "OpenMesh cannot write surface file '" + path + "'");
  file.commit();
}

Triangle_surface_3 read_triangle_surface(const std::string& path) {
  return Surface_file_3::read(path).surface();
}

void write_triangle_surface(const Triangle_surface_3& s, const std::string& path) {
  const std::string format = require_format(path);
  check_triangle_surface(s);
  Poly_mesh mesh;
  std::vector<Poly_mesh::VertexHandle> vh;
  vh.reserve(s.points.size());
  for (const Point_3& p : s.points)
    vh.push_back(mesh.add_vertex(OpenMesh::Vec3d(p[0], p[1], p[2])));
  for (const auto& t : s.triangles)
    mesh.add_face(vh[t[0]], vh[t[1]], vh[t[2]]); // a complex face is skipped by OpenMesh
  internal::Atomic_output_file file(path);
  if (!OpenMesh::IO::write_mesh(mesh, file.stream(), "." + format, OpenMesh::IO::Options(), 17))
    throw Error(Error_code::IO_ERROR, "OpenMesh cannot write surface file '" + path + "'");
  file.commit();
}

} // namespace Lens4D
} // namespace CGAL
