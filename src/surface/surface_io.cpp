// Copyright (c) 2026 CGAL_Lens4D developers.
// SPDX-License-Identifier: LGPL-3.0-or-later
//
// Triangle surfaces through OpenMesh::IO. The only translation unit that includes OpenMesh.

#include <CGAL_Lens4D/IO/surface_io.h>
#include <CGAL_Lens4D/internal/atomic_file.h>

#include "surface_scan.h"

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
  internal::prescan_surface_file(path, format); // surface_scan.cpp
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
