// Copyright (c) 2026 CGAL_Lens4D developers.
// SPDX-License-Identifier: LGPL-3.0-or-later
//
// The package's triangle surface: the boundary of a segmented object, the closed surface of a
// solid model, the surface carried through a polycube cover. Adapters to CGAL FaceGraphs and
// OpenMesh live in interop/.

#ifndef CGAL_LENS4D_TRIANGLE_SURFACE_3_H
#define CGAL_LENS4D_TRIANGLE_SURFACE_3_H

#include <CGAL_Lens4D/Tetrahedral_mesh_3.h>

#include <array>
#include <vector>

/// \file
/// \ingroup PkgLens4DSurfaces
/// \brief The package's triangle surface: the boundary of a segmented object, the closed surface of
/// a solid model, the surface carried through a polycube cover.

namespace CGAL {
namespace Lens4D {
/// \addtogroup PkgLens4DSurfaces
/// @{

/// A triangle surface: points (world mm) and triangles (indices into `points`). The boundary of
/// an object is closed, manifold and oriented with outward normals.
struct Triangle_surface_3 {
  std::vector<Point_3> points;
  std::vector<std::array<Index, 3>> triangles;
};

/// Throws `Error` (INVALID_PARAMETER) naming the first problem unless `s` is a closed,
/// manifold, consistently oriented triangle surface: indices in range, no repeated index in a
/// triangle, finite points, every edge in exactly two triangles with opposite directions,
/// the triangles around every vertex forming one fan (no pinched vertex).
void check_closed_manifold_surface(const Triangle_surface_3& s);


/// \var Triangle_surface_3::points
/// Vertex positions (world mm).
/// \var Triangle_surface_3::triangles
/// Triangles, three indices into `points`.
/// @}
} // namespace Lens4D
} // namespace CGAL

#endif
