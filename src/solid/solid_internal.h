// Copyright (c) 2026 CGAL_Lens4D developers.
// SPDX-License-Identifier: LGPL-3.0-or-later
//
// Private to src/solid/: the entry points of the translation units that include TetGen
// (tetgen.cpp, AGPL, only with CGAL_LENS4D_WITH_TETGEN) and Mesh_3 (mesh_3.cpp).

#ifndef CGAL_LENS4D_SRC_SOLID_INTERNAL_H
#define CGAL_LENS4D_SRC_SOLID_INTERNAL_H

#include <CGAL_Lens4D/solid_mesh.h>

#include <vector>

namespace CGAL {
namespace Lens4D {
namespace internal {

/// Raw output of a mesher: points and cells in any orientation.
struct Raw_tetrahedra {
  std::vector<Point_3> points;
  std::vector<Cell> cells;
};

/// tetgen.cpp: TetGen on `s` with the resolved options (switches built from them).
Raw_tetrahedra tetgen_tetrahedralize(const Triangle_surface_3& s, const Solid_mesh_options& o);

/// mesh_3.cpp: Mesh_3 on the polyhedral domain of `s` with the resolved options.
Raw_tetrahedra mesh_3_tetrahedralize(const Triangle_surface_3& s, const Solid_mesh_options& o);

} // namespace internal
} // namespace Lens4D
} // namespace CGAL

#endif
