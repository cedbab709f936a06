// Copyright (c) 2026 CGAL_Lens4D developers.
// SPDX-License-Identifier: LGPL-3.0-or-later
//
// Hostile surface files (issue 14) against read_triangle_surface(): what the surface fuzzers
// found in OpenMesh 9 (a crash in the PLY header reader, allocations of gigabytes from the
// counts of OFF and PLY files) and the weak spots of its readers next to them, each refused
// by the pre-scan (src/surface/surface_scan.cpp) with a one-line error naming the file; and
// files of the same kinds that must still be read. The rows marked "(OpenMesh: ...)" crash,
// allocate gigabytes or loop in OpenMesh without the pre-scan.

#include "test_io_helpers.h"

#include <CGAL_Lens4D/IO/surface_io.h>

#include <cstring>
#include <functional>

using namespace lens4d_test;

namespace {

struct Surface_row {
  const char* name;
  const char* file;                   ///< the file name: its extension picks the format
  std::function<std::string()> bytes; ///< the file's content
  Error_code code;                    ///< the error expected (unused when accepted)
  const char* fragment;               ///< "" = the file is read
  std::size_t triangles = 0;          ///< when read: the triangles expected
};

const std::string kVertices = "element vertex 3\nproperty float x\nproperty float y\n"
                              "property float z\n";
const std::string kFace = "element face 1\nproperty list uchar int vertex_indices\n";

std::string ascii_ply(const std::string& header, const std::string& body) {
  return "ply\nformat ascii 1.0\n" + header + "end_header\n" + body;
}

/// Little-endian (or big-endian) bytes of `v`.
template <typename T>
std::string bytes_of(T v, bool big_endian = false) {
  std::string s(sizeof(T), '\0');
  std::memcpy(&s[0], &v, sizeof(T));
  if (big_endian) std::reverse(s.begin(), s.end());
  return s;
}

std::string binary_triangle(bool big_endian = false) {
  std::string s;
  for (float x : {0.f, 0.f, 0.f, 1.f, 0.f, 0.f, 0.f, 1.f, 0.f})
    s += bytes_of(x, big_endian);
  return s;
}

std::string binary_ply(const std::string& header, const std::string& body) {
  return "ply\nformat binary_little_endian 1.0\n" + header + "end_header\n" + body;
}

/// An OFF file of `n` vertices on a circle and one face through them all.
std::string off_polygon(int n) {
  std::string s = "OFF\n" + std::to_string(n) + " 1 0\n";
  for (int i = 0; i < n; ++i)
    s += std::to_string(std::cos(i * 0.001)) + " " + std::to_string(std::sin(i * 0.001)) + " 0\n";
  s += std::to_string(n);
  for (int i = 0; i < n; ++i)
    s += " " + std::to_string(i);
  return s + "\n";
}

std::string file_bytes(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
}

std::vector<Surface_row> fuzz_rows() {
  return {
      {"fuzz crash-dcb6bfe6: a PLY property before any element (OpenMesh: SEGV in can_u_read)",
       "crash_dcb6.ply",
       [] {
         return std::string("ply\nformat ascii 1.0\nproperty float y\nproperty float &z\n"
                            "element face 5\nproperty list uchar int vertex_indices\n"
                            "end_header\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n");
       },
       Error_code::MALFORMED_FILE, "a PLY property before any element"},
      {"fuzz oom-8bb81777: an element line with a NUL count and more words (OpenMesh: 2.4 GB)",
       "oom_8bb8.ply",
       [] {
         const char b[] = "ply\nformat binary_little_endian 1.0\nelement vertex \0har int "
                          "vertex_indices\nend_header\n\0\0\0\0\0\0\0\0\0\0\0t vertex_indi\n"
                          "end_header\n\0\0\0\0\0\0\0\0\0\0\x80\0\0\0";
         return std::string(b, sizeof(b) - 1);
       },
       Error_code::MALFORMED_FILE, "a PLY element line is 'element NAME COUNT'"},
      {"fuzz crash-39dead41: an OBJ vertex past the float range, skipped by OpenMesh, then a "
       "face with a texture index on it (OpenMesh: assertion in set_texcoord)",
       "crash_39de.obj",
       [] { return std::string("vt 0 0\nv 0 0 0\nv 1 0 0\nv 0 1e60 0\nf 1/1 2/1 3/1\n"); },
       Error_code::MALFORMED_FILE, "line 4: a vertex that is not three single-precision numbers"},
      {"fuzz crash-5b81ac98: an OBJ vertex line after a form feed, which OpenMesh skips, then a "
       "face naming it (OpenMesh: assertion in set_texcoord)",
       "crash_5b81.obj",
       [] {
         return std::string("vt 0 0\n\t\f\fv 0 0 0\nv 1 0 0\nv 0 1 0\nv 0 0 1\nf 4/1 2/1 3/1\n");
       },
       Error_code::MALFORMED_FILE, "face vertex 4 is not one of the file's 3 vertices"},
      {"fuzz crash-39dead41: an OBJ vertex line that is not three numbers", "v_words.obj",
       [] { return std::string("v 0vM-c1 0&0 1\nv 0 0 0\nv 1 0 0\nf 1 2 3\n"); },
       Error_code::MALFORMED_FILE, "line 1: a vertex that is not three single-precision numbers"},
      {"fuzz oom-b66fc495 (the saved input): a vertex token a float read stops in", "oom_b66f.off",
       [] { return file_bytes(LENS4D_IO_TEST_DATA "/fuzz_off_oom_b66fc495.off"); },
       Error_code::MALFORMED_FILE, "OFF vertex 103: '-0.13235"},
      {"fuzz oom-b66fc495 reduced: index '2-1', then '-1' is read as a face of 2^32-1 (OpenMesh: "
       "1.6 GB)",
       "index.off",
       [] { return std::string("OFF\n3 2 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2-1\n3 0 1 2\n"); },
       Error_code::MALFORMED_FILE, "OFF face 0: vertex index '2-1' is not one of the file's 3"},
      {"ascii PLY face count -1 (OpenMesh: an unsigned read, 1 GB)", "minus.ply",
       [] { return ascii_ply(kVertices + kFace, "0 0 0\n1 0 0\n0 1 0\n-1 0 1 2\n"); },
       Error_code::MALFORMED_FILE, "PLY face 0: '-1' is not a vertex count"},
      {"PLY face element without properties, 10^9 faces (OpenMesh: reserve, 4 GB)", "noprop.ply",
       [] { return binary_ply(kVertices + "element face 1000000000\n", binary_triangle()); },
       Error_code::MALFORMED_FILE, "PLY element 'face' has no property"},
      {"PLY element line with a second element after it (OpenMesh: 10^9 faces, 4 GB)",
       "twoelements.ply",
       [] {
         return ascii_ply("element vertex 3 element face 1000000000\nproperty float x\n"
                          "property float y\nproperty float z\n",
                          "0 0 0\n1 0 0\n0 1 0\n");
       },
       Error_code::MALFORMED_FILE, "a PLY element line is 'element NAME COUNT'"},
      {"PLY obj_info holding a keyword (OpenMesh reads its words as keywords)", "objinfo.ply",
       [] {
         return ascii_ply("obj_info element face 1000000000\n" + kVertices + kFace,
                          "0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n");
       },
       Error_code::MALFORMED_FILE, "obj_info line holds the keyword 'element'"},
  };
}

std::vector<Surface_row> layout_rows() {
  const std::string tri = "0 0 0\n1 0 0\n0 1 0\n";
  return {
      {"PLY format line not second", "format.ply",
       [tri] { return "ply\ncomment x\nformat ascii 1.0\n" + kVertices + "end_header\n" + tri; },
       Error_code::MALFORMED_FILE, "the second line of a PLY file must be 'format ascii 1.0'"},
      {"binary PLY with a comment right before end_header (OpenMesh: data read 1 byte late)",
       "comment.ply",
       [] {
         return binary_ply(kVertices + kFace + "comment last\n",
                           binary_triangle() + "\3" + bytes_of(0) + bytes_of(1) + bytes_of(2));
       },
       Error_code::MALFORMED_FILE, "a binary PLY header must end with 'end_header' alone"},
      {"binary PLY face of 200 vertices, 3 in the file", "bigface.ply",
       [] {
         return binary_ply(kVertices + kFace, binary_triangle() + "\xc8" + std::string(800, 0));
       },
       Error_code::MALFORMED_FILE, "PLY face 0 claims 200 vertices"},
      {"binary PLY vertex index past the vertices (OpenMesh drops the face silently)", "index.ply",
       [] {
         return binary_ply(kVertices + kFace,
                           binary_triangle() + "\3" + bytes_of(0) + bytes_of(1) + bytes_of(7));
       },
       Error_code::MALFORMED_FILE, "PLY face 0: vertex index 7 is not one of the file's 3"},
      {"binary PLY cut inside its faces", "cut.ply",
       [] { return binary_ply(kVertices + kFace, binary_triangle() + "\3" + bytes_of(0)); },
       Error_code::MALFORMED_FILE, "bytes after it"},
      {"ascii PLY hexadecimal float (a stream's float read stops at 'x')", "hex.ply",
       [tri] { return ascii_ply(kVertices + kFace, "0x1p3 0 0\n1 0 0\n0 1 0\n3 0 1 2\n"); },
       Error_code::MALFORMED_FILE, "PLY vertex 0: '0x1p3' is not a finite number"},
      {"PLY list property on the vertex element (OpenMesh reads one value of it)", "vlist.ply",
       [tri] {
         return ascii_ply(kVertices + "property list uchar float w\n" + kFace,
                          "0 0 0 1 5\n1 0 0 1 5\n0 1 0 1 5\n3 0 1 2\n");
       },
       Error_code::MALFORMED_FILE, "PLY list property 'w' of element 'vertex' is not read"},
      {"PLY list count of type int", "intcount.ply",
       [tri] {
         return ascii_ply(kVertices + "element face 1\nproperty list int int vertex_indices\n",
                          tri + "3 0 1 2\n");
       },
       Error_code::MALFORMED_FILE, "a PLY list count of type 'int' is not read"},
      {"OFF face of 2000 vertices (OpenMesh compares every pair)", "polygon.off",
       [] { return off_polygon(2000); }, Error_code::MALFORMED_FILE,
       "OFF face 0 claims 2000 vertices (3 to 1024 are read"},
      {"OBJ face of 1100 vertices", "polygon.obj",
       [] {
         std::string s, f = "f";
         for (int i = 0; i < 1100; ++i) {
           s += "v " + std::to_string(std::cos(i * 0.001)) + " " +
                std::to_string(std::sin(i * 0.001)) + " 0\n";
           f += " " + std::to_string(i + 1);
         }
         return s + f + "\n";
       },
       Error_code::MALFORMED_FILE, "a face of more than 1024 vertices is not read"},
  };
}

// Usual files of the same kinds: the pre-scan must not refuse them.
std::vector<Surface_row> accepted_rows() {
  return {
      {"accepted: binary big-endian PLY, CRLF header, double x y z, a quad", "big.ply",
       [] {
         std::string h = "ply\r\nformat binary_big_endian 1.0\r\ncomment made by the test\r\n"
                         "element vertex 4\r\nproperty double x\r\nproperty double y\r\n"
                         "property double z\r\nproperty uchar red\r\nelement face 1\r\n"
                         "property list uint8 uint vertex_indices\r\nend_header\r\n";
         const double xy[4][2] = {{0, 0}, {1, 0}, {1, 1}, {0, 1}};
         for (const auto& p : xy)
           h += bytes_of(p[0], true) + bytes_of(p[1], true) + bytes_of(0.0, true) + "\x7f";
         h += "\4";
         for (std::uint32_t i = 0; i < 4; ++i)
           h += bytes_of(i, true);
         return h;
       },
       Error_code::IO_ERROR, "", 2},
      {"accepted: ascii PLY with normals, a colour and a quad", "normals.ply",
       [] {
         return ascii_ply("element vertex 4\nproperty float x\nproperty float y\nproperty float z\n"
                          "property float nx\nproperty float ny\nproperty float nz\n"
                          "property uchar red\nelement face 1\n"
                          "property list uchar int vertex_indices\n",
                          "0 0 0 0 0 1 9\n1 0 0 0 0 1 9\n1 1 0 0 0 1 9\n0 1 0 0 0 1 9\n"
                          "4 0 1 2 3\n");
       },
       Error_code::IO_ERROR, "", 2},
      {"accepted: NOFF with normals", "normals.off",
       [] { return std::string("NOFF\n3 1 0\n0 0 0 0 0 1\n1 0 0 0 0 1\n0 1 0 0 0 1\n3 0 1 2\n"); },
       Error_code::IO_ERROR, "", 1},
  };
}

} // namespace

BOOST_AUTO_TEST_CASE(hostile_surface_files) {
  const std::string dir = scratch_dir("hostile_surfaces");
  std::vector<Surface_row> table = fuzz_rows();
  for (const auto& more : {layout_rows(), accepted_rows()})
    table.insert(table.end(), more.begin(), more.end());
  for (const Surface_row& row : table) {
    BOOST_TEST_CONTEXT(row.name) {
      const std::string path = dir + "/" + row.file;
      const std::string content = row.bytes();
      BOOST_REQUIRE(!content.empty());
      std::ofstream(path, std::ios::binary).write(content.data(), std::streamsize(content.size()));
      if (row.fragment[0] == '\0') {
        BOOST_CHECK_EQUAL(read_triangle_surface(path).triangles.size(), row.triangles);
        continue;
      }
      check_refused([&] { read_triangle_surface(path); }, row.code, row.fragment, row.name);
      try { // the message names the file
        read_triangle_surface(path);
      } catch (const Error& e) {
        BOOST_CHECK_MESSAGE(std::string(e.what()).find(path) != std::string::npos, e.what());
      }
    }
  }
}
