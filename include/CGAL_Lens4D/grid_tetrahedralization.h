// Copyright (c) 2026 CGAL_Lens4D developers.
// SPDX-License-Identifier: LGPL-3.0-or-later
//
// Tetrahedral mesh of an axis-aligned box (the paper's input for volumes, Fig. 1 bottom).

#ifndef CGAL_LENS4D_GRID_TETRAHEDRALIZATION_H
#define CGAL_LENS4D_GRID_TETRAHEDRALIZATION_H

#include <CGAL_Lens4D/Tetrahedral_mesh_3.h>

/// \file
/// \ingroup PkgLens4DMeshes
/// \brief Tetrahedral mesh of an axis-aligned box (the paper's input for volumes, Fig. 1 bottom).

namespace CGAL {
namespace Lens4D {
/// \addtogroup PkgLens4DMeshes
/// @{

/// Meshes the box [box_min, box_max] with nx * ny * nz vertices (each >= 2) on a regular grid;
/// every grid cube is split into the six tetrahedra of its Kuhn (Freudenthal) subdivision
/// around the diagonal from its min corner to its max corner. The result is conforming (shared
/// faces match, also between cubes), every cell is positively oriented, `texture == points`,
/// and the outer-boundary flags are set.
///
/// Vertex (i, j, k) has index i + nx * (j + ny * k).
/// Throws `Error` (INVALID_PARAMETER) for a resolution below 2, an empty or non-finite box, or
/// a mesh too large for 32-bit indices.
Tetrahedral_mesh_3 make_grid_tetrahedral_mesh(const Point_3& box_min, const Point_3& box_max,
                                              int nx, int ny, int nz);

/// @}
} // namespace Lens4D
} // namespace CGAL

#endif
