// Copyright (c) 2026 CGAL_Lens4D developers.
// SPDX-License-Identifier: LGPL-3.0-or-later
//
// Reading and writing tetrahedral meshes: Medit .mesh (ASCII; read and write), the format of
// CGAL's Mesh_3, TetGen and Gmsh, and VTK XML UnstructuredGrid .vtu (write only) for ParaView.
// Every writer is atomic: the file appears complete under its name or not at all (an existing
// file keeps its content when writing fails).

#ifndef CGAL_LENS4D_IO_MESH_IO_H
#define CGAL_LENS4D_IO_MESH_IO_H

#include <CGAL_Lens4D/Error.h>
#include <CGAL_Lens4D/Tetrahedral_mesh_3.h>

#include <string>
#include <vector>

/// \file
/// \ingroup PkgLens4DIO
/// \brief Reading and writing tetrahedral meshes: Medit .mesh (ASCII; read and write), the format
/// of CGAL's Mesh_3, TetGen and Gmsh, and VTK XML UnstructuredGrid .vtu (write only) for ParaView.

namespace CGAL {
namespace Lens4D {
/// \addtogroup PkgLens4DIO
/// @{

/// Writes `mesh` as an ASCII Medit file (MeshVersionFormatted 2, Dimension 3, Vertices,
/// Tetrahedra, End). Vertices get the reference 0; a tetrahedron gets its label, or 0 when the
/// mesh has no labels. Indices are written 1-based; coordinates in the shortest decimal form that
/// reads back to the same double (the round trip through `read_medit_mesh()` is exact).
/// The texture and the boundary flags are not stored (Medit has no place for them).
///
/// Throws `Error`:
/// - INVALID_MESH when a cell names a vertex out of range or `labels` is neither empty nor of
///   one entry per cell;
/// - NON_FINITE_INPUT when a position is NaN or infinite;
/// - IO_ERROR (naming `path`) when the directory does not exist or writing fails; then no file
///   is left behind.
void write_medit_mesh(const Tetrahedral_mesh_3& mesh, const std::string& path);

/// Reads the vertices and tetrahedra of an ASCII Medit file. The tetrahedron references become
/// `labels`, except that `labels` stays empty when every reference is 0; `texture` is set to
/// `points`; `is_boundary` is left empty. Vertex references and the other sections (Edges,
/// Triangles, Corners, Normals, unknown keywords, ...) are read over and ignored; keywords are
/// matched case-insensitively and `#` starts a comment up to the end of the line. Cells are not
/// checked for orientation or repeated vertices: see `check_tetrahedral_mesh()`.
///
/// Throws `Error`:
/// - IO_ERROR (naming `path`) when the file does not exist or cannot be read;
/// - UNSUPPORTED_FORMAT for a binary .meshb file or a Dimension other than 3;
/// - MALFORMED_FILE, naming `path` and the line, when the file does not start with
///   MeshVersionFormatted, a number is missing or is not a number (truncated file), a count is
///   negative or larger than the file can hold, a coordinate is not finite, a vertex index is
///   outside 1..number of vertices, a Vertices or Tetrahedra section is missing or repeated, or
///   the End keyword is missing.
Tetrahedral_mesh_3 read_medit_mesh(const std::string& path);

/// A data array attached to the points or to the cells of a .vtu file: `values` holds
/// `components` doubles per point (or cell), the components of one item contiguous.
struct Vtu_field {
  std::string name; ///< the array name shown in ParaView (non-empty, unique)
  int components;   ///< 1 (scalar), 3 (vector), 9 (tensor), ...
  std::vector<double> values;
};

/// How the arrays of a .vtu file are stored.
enum class Vtu_encoding {
  BINARY, ///< base64 of the raw little/big-endian bytes (format="binary"): compact and fast
  ASCII   ///< decimal text (format="ascii"): readable, about twice as large, slower
};

/// Writes `mesh` as a VTK XML UnstructuredGrid file (.vtu; VTK >= 6, ParaView >= 4):
/// points as Float64, cells of type 10 (VTK_TETRA) with connectivity and offsets as Int32 (Int64
/// for meshes too large for Int32), then the given point and cell fields as Float64. When the
/// mesh has labels they are added as the Int32 cell field "label". Binary arrays use
/// header_type="UInt64" and the byte order of the machine; ASCII doubles are written in the
/// shortest form that reads back exactly.
///
/// Throws `Error`:
/// - INVALID_PARAMETER when a field has an empty or duplicated name (or is called "label" while
///   the mesh has labels), `components < 1`, or `values.size() != components * number of points`
///   (of cells for `cell_fields`); the message names the field and both sizes;
/// - INVALID_MESH when a cell names a vertex out of range or `labels` has the wrong size;
/// - NON_FINITE_INPUT when a position is NaN or infinite (field values may be NaN);
/// - IO_ERROR (naming `path`) when the directory does not exist or writing fails; then no file
///   is left behind.
void write_vtu(const Tetrahedral_mesh_3& mesh, const std::string& path,
               const std::vector<Vtu_field>& point_fields = {},
               const std::vector<Vtu_field>& cell_fields = {},
               Vtu_encoding encoding = Vtu_encoding::BINARY);


/// \var Vtu_field::values
/// The values, one per cell or per vertex (as the field says).
/// @}
} // namespace Lens4D
} // namespace CGAL

#endif // CGAL_LENS4D_IO_MESH_IO_H
