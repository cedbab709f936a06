// Copyright (c) 2026 CGAL_Lens4D developers.
// SPDX-License-Identifier: LGPL-3.0-or-later
//
// The tetrahedral mesh that every stage of the lens shares: positions, cells, texture
// parameters phi = (u, v, w), optional per-cell labels and outer-boundary flags.

#ifndef CGAL_LENS4D_TETRAHEDRAL_MESH_3_H
#define CGAL_LENS4D_TETRAHEDRAL_MESH_3_H

#include <CGAL_Lens4D/Error.h>

#include <Eigen/Core>

#include <array>
#include <cstdint>
#include <string>
#include <vector>

/// \file
/// \ingroup PkgLens4DMeshes
/// \brief The tetrahedral mesh that every stage of the lens shares: positions, cells, texture
/// parameters phi = (u, v, w), optional per-cell labels and outer-boundary flags.

namespace CGAL {
namespace Lens4D {
/// \addtogroup PkgLens4DMeshes
/// @{

typedef Eigen::Vector3d Point_3;   ///< a position or a texture parameter in R^3
typedef Eigen::Vector4d Point_4;   ///< a lifted position (x, y, z, h)
typedef std::uint32_t Index;       ///< a vertex or cell index
typedef std::array<Index, 4> Cell; ///< four vertex indices, positively oriented

/// A tetrahedral mesh with a volume texture.
///
/// Invariants checked by `check_tetrahedral_mesh()`:
/// - `texture.size() == points.size()`; `labels` is empty or has one entry per cell;
///   `is_boundary` is empty (computed on demand) or has one entry per vertex;
/// - each cell names four distinct vertices and is positively oriented:
///   det(p1 - p0, p2 - p0, p3 - p0) > 0;
/// - the mesh is conforming: a face is shared by at most two cells, with opposite orientations.
///
/// `texture[i]` is the point of the volume texture shown at vertex i (for a volume: the world
/// position of the sample; for a solid textured model: its (u, v, w)). A fresh mesh of a volume
/// has `texture == points`.
struct Tetrahedral_mesh_3 {
  std::vector<Point_3> points;
  std::vector<Cell> cells;
  std::vector<Point_3> texture;
  std::vector<int> labels;       ///< optional subdomain label per cell
  std::vector<char> is_boundary; ///< optional: 1 for outer-boundary vertices

  std::size_t number_of_vertices() const { return points.size(); }
  std::size_t number_of_cells() const { return cells.size(); }
  bool has_labels() const { return !labels.empty(); }
  bool has_boundary_flags() const { return is_boundary.size() == points.size(); }
};

/// What `check_tetrahedral_mesh()` found. `is_valid()` is true when every count is zero.
struct Mesh_validity_report {
  std::size_t bad_indices = 0;        ///< cells with an index out of range or repeated
  std::size_t non_finite_points = 0;  ///< vertices with NaN/inf position or texture
  std::size_t inverted_cells = 0;     ///< negative signed volume
  std::size_t degenerate_cells = 0;   ///< |volume| below 1e-12 of the mean edge length cubed
  std::size_t non_manifold_faces = 0; ///< faces shared by three or more cells
  std::size_t inconsistent_faces = 0; ///< faces shared by two cells with the same orientation
  std::size_t boundary_faces = 0;     ///< faces of one cell only (information, not an error)
  /// vertices of no cell (information; `require_valid_tetrahedral_mesh()` refuses those not
  /// flagged as fixed in `is_boundary`: nothing would hold them in the lens's solves)
  std::size_t isolated_vertices = 0;
  bool sizes_consistent = true; ///< texture/labels/is_boundary sizes match
  bool is_valid() const {
    return bad_indices == 0 && non_finite_points == 0 && inverted_cells == 0 &&
           degenerate_cells == 0 && non_manifold_faces == 0 && inconsistent_faces == 0 &&
           sizes_consistent;
  }
  /// One line naming every problem found, or "valid".
  std::string to_string() const;
};

/// Signed volume of a tetrahedron: det(b - a, c - a, d - a) / 6.
double signed_volume(const Point_3& a, const Point_3& b, const Point_3& c, const Point_3& d);

/// Checks sizes, indices, finiteness, orientation, degeneracy and conformity (O(n log n)).
Mesh_validity_report check_tetrahedral_mesh(const Tetrahedral_mesh_3& mesh,
                                            bool check_conformity = true);

/// Throws `Error` with the first problem `check_tetrahedral_mesh()` finds.
void require_valid_tetrahedral_mesh(const Tetrahedral_mesh_3& mesh, bool check_conformity);

/// Flags the vertices of the outer boundary (vertices of faces that belong to one cell only).
std::vector<char> compute_boundary_vertices(const Tetrahedral_mesh_3& mesh);

/// Axis-aligned bounding box of the points: (min, max).
std::pair<Point_3, Point_3> bounding_box(const std::vector<Point_3>& points);


/// \var Tetrahedral_mesh_3::points
/// Vertex positions (the mesh's length unit; world mm for volumes).
/// \var Tetrahedral_mesh_3::cells
/// Cells, positively oriented.
/// \var Tetrahedral_mesh_3::texture
/// Texture parameter phi per vertex.
/// \var Tetrahedral_mesh_3::number_of_vertices
/// `points.size()`.
/// \var Tetrahedral_mesh_3::number_of_cells
/// `cells.size()`.
/// \var Tetrahedral_mesh_3::has_labels
/// True when `labels` is not empty.
/// \var Tetrahedral_mesh_3::has_boundary_flags
/// True when `is_boundary` has one flag per vertex.
/// \var Mesh_validity_report::is_valid
/// True when no problem was found (information counts excepted).
/// @}
} // namespace Lens4D
} // namespace CGAL

#endif // CGAL_LENS4D_TETRAHEDRAL_MESH_3_H
