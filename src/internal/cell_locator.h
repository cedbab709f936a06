// Copyright (c) 2026 CGAL_Lens4D developers.
// SPDX-License-Identifier: LGPL-3.0-or-later
//
// Internal: point location in a tetrahedral mesh (the rest mesh of a precomputation) by a
// uniform grid of buckets over the cells' bounding boxes. Used to shift a previous solution
// when a lens moves (warm start of `magnify(precomputation, ...)`).

#ifndef CGAL_LENS4D_SRC_INTERNAL_CELL_LOCATOR_H
#define CGAL_LENS4D_SRC_INTERNAL_CELL_LOCATOR_H

#include <CGAL_Lens4D/Tetrahedral_mesh_3.h>

#include <array>
#include <vector>

namespace CGAL {
namespace Lens4D {
namespace internal {

class Cell_locator {
public:
  /// Buckets of about `cells_per_bucket` cells each. `points` and `cells` must outlive this.
  Cell_locator(const std::vector<Point_3>& points, const std::vector<Cell>& cells,
               double cells_per_bucket = 4.0);
  /// The cell containing `q` (with tolerance 1e-12 on the barycentric coordinates) and its
  /// barycentric coordinates, or -1 when q is in no cell.
  long locate(const Point_3& q, std::array<double, 4>& bary) const;
  /// Barycentric coordinates of q in cell `c` (they sum to 1).
  std::array<double, 4> barycentric(std::size_t c, const Point_3& q) const;

private:
  const std::vector<Point_3>& points_;
  const std::vector<Cell>& cells_;
  Point_3 lo_, step_;
  std::array<int, 3> n_{{1, 1, 1}};
  std::vector<std::size_t> start_; // CSR: bucket b holds items_[start_[b] .. start_[b+1])
  std::vector<std::uint32_t> items_;
  std::array<int, 3> bucket_of(const Point_3& p) const;
};

} // namespace internal
} // namespace Lens4D
} // namespace CGAL

#endif
