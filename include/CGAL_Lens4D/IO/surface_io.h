// Copyright (c) 2026 CGAL_Lens4D developers.
// SPDX-License-Identifier: LGPL-3.0-or-later
//
// Triangle surfaces in and out with OpenMesh::IO (OFF, OBJ, PLY, STL), for the polycube lens on
// surface-only meshes. A read file keeps OpenMesh's polygon mesh (connectivity, normals,
// texture coordinates as the file had them; not colours, which OpenMesh converts unchecked);
// writing it back changes only the vertex positions (normals are recomputed when the file had
// them).

#ifndef CGAL_LENS4D_IO_SURFACE_IO_H
#define CGAL_LENS4D_IO_SURFACE_IO_H

#include <CGAL_Lens4D/Triangle_surface_3.h>

#include <memory>
#include <string>

/// \file
/// \ingroup PkgLens4DIO
/// \brief Triangle surfaces in and out with OpenMesh::IO (OFF, OBJ, PLY, STL), for the polycube
/// lens on surface-only meshes.

namespace CGAL {
namespace Lens4D {
/// \addtogroup PkgLens4DIO
/// @{

/// Throws `Error` unless `s` can be magnified: EMPTY_MESH (no point or no triangle),
/// INVALID_MESH (an index out of range or repeated in a triangle), NON_FINITE_INPUT (a NaN or
/// infinite coordinate), DEGENERATE_CELL (every triangle has zero area). Open surfaces, several
/// components and non-manifold vertices or edges are accepted.
void check_triangle_surface(const Triangle_surface_3& s);

/// A surface file as read by OpenMesh. `surface()` has one point per file vertex (same order)
/// and the file's polygons split into triangle fans.
class Surface_file_3 {
public:
  /// Reads `path` (format from the extension: .off, .obj, .ply, .stl) and checks the surface
  /// with `check_triangle_surface()`. Throws IO_ERROR (missing file), UNSUPPORTED_FORMAT (an
  /// extension OpenMesh does not read), MALFORMED_FILE (OpenMesh cannot parse it) or the errors
  /// of `check_triangle_surface()`.
  static Surface_file_3 read(const std::string& path);

  /// The surface read (positions and triangles; the file's other attributes are kept inside).
  const Triangle_surface_3& surface() const;
  /// The extension of the file read, lower case without the dot ("off").
  const std::string& format() const;

  /// Writes the file's mesh with vertex i at `points[i]` to `path` (format from its extension;
  /// the input's when it is the same), everything else as read. Written completely or not at
  /// all. Throws INVALID_PARAMETER (wrong number of points), NON_FINITE_INPUT, UNSUPPORTED_FORMAT
  /// or IO_ERROR.
  void write(const std::vector<Point_3>& points, const std::string& path) const;

private:
  struct Impl;
  std::shared_ptr<const Impl> impl_;
};

/// Reads the triangle surface of a file (`Surface_file_3::read(path).surface()`).
Triangle_surface_3 read_triangle_surface(const std::string& path);

/// Writes `s` as a new file (format from the extension of `path`), atomically.
void write_triangle_surface(const Triangle_surface_3& s, const std::string& path);

/// @}
} // namespace Lens4D
} // namespace CGAL

#endif
