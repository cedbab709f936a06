// Copyright (c) 2026 CGAL_Lens4D developers.
// SPDX-License-Identifier: LGPL-3.0-or-later
//
// Internal: the Kuhn (Freudenthal) split of a cube into six tetrahedra around the diagonal from
// its min corner to its max corner, shared by the grid mesh of a box and the polycube cover.
// Every cube of a grid split this way gives a conforming mesh (neighbouring cubes split their
// common square along the same diagonal).

#ifndef CGAL_LENS4D_INTERNAL_KUHN_SPLIT_H
#define CGAL_LENS4D_INTERNAL_KUHN_SPLIT_H

#include <CGAL_Lens4D/Tetrahedral_mesh_3.h>

#include <algorithm>

namespace CGAL {
namespace Lens4D {
namespace internal {

/// Axis orders of the six tetrahedra: tetrahedron t follows the path (0,0,0) -> +e_a -> +e_b ->
/// +e_c = (1,1,1) with (a, b, c) = kuhn_axis_orders[t].
constexpr int kuhn_axis_orders[6][3] = {{0, 1, 2}, {0, 2, 1}, {1, 0, 2},
                                        {1, 2, 0}, {2, 0, 1}, {2, 1, 0}};

/// The six positively oriented tetrahedra of a cube, appended to `cells` in the order of
/// `kuhn_axis_orders`. `corner[b]` is the vertex of the corner with offsets
/// (b & 1, (b >> 1) & 1, (b >> 2) & 1).
inline void append_kuhn_cells(const Index corner[8], std::vector<Cell>& cells) {
  for (const auto& order : kuhn_axis_orders) {
    int bits = 0;
    Cell cell;
    cell[0] = corner[0];
    for (int s = 0; s < 3; ++s) {
      bits |= 1 << order[s];
      cell[s + 1] = corner[bits];
    }
    // the path simplex has the orientation of the sign of the permutation
    const bool odd = (order[0] == 0 && order[1] == 2) || (order[0] == 1 && order[1] == 0) ||
                     (order[0] == 2 && order[1] == 1);
    if (odd) std::swap(cell[2], cell[3]);
    cells.push_back(cell);
  }
}

/// The tetrahedron of the Kuhn split that contains the point with local coordinates `t` in
/// [0, 1]^3 of its cube, and the point's barycentric coordinates with respect to the cell as
/// `append_kuhn_cells()` stores it (non-negative, summing to 1 up to rounding). Returns the
/// index of the tetrahedron in `kuhn_axis_orders`.
inline int locate_in_kuhn_cube(const double t[3], double barycentric[4]) {
  int a = 0, b = 1, c = 2; // axes by decreasing local coordinate
  if (t[a] < t[b]) std::swap(a, b);
  if (t[b] < t[c]) std::swap(b, c);
  if (t[a] < t[b]) std::swap(a, b);
  int which = 0;
  for (int k = 0; k < 6; ++k)
    if (kuhn_axis_orders[k][0] == a && kuhn_axis_orders[k][1] == b) which = k;
  double w[4] = {1.0 - t[a], t[a] - t[b], t[b] - t[c], t[c]};
  const bool odd = (a == 0 && b == 2) || (a == 1 && b == 0) || (a == 2 && b == 1);
  if (odd) std::swap(w[2], w[3]);
  for (int k = 0; k < 4; ++k)
    barycentric[k] = w[k];
  return which;
}

} // namespace internal
} // namespace Lens4D
} // namespace CGAL

#endif
