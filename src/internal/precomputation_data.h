// Copyright (c) 2026 CGAL_Lens4D developers.
// SPDX-License-Identifier: LGPL-3.0-or-later
//
// Internal: what a `Magnification_precomputation` holds.

#ifndef CGAL_LENS4D_SRC_INTERNAL_PRECOMPUTATION_DATA_H
#define CGAL_LENS4D_SRC_INTERNAL_PRECOMPUTATION_DATA_H

#include "cell_locator.h"

#include "dirichlet.h"
#include <CGAL_Lens4D/magnify.h>

#include <memory>

namespace CGAL {
namespace Lens4D {
namespace internal {

struct Precomputation_data {
  explicit Precomputation_data(const Tetrahedral_mesh_3& m);

  Tetrahedral_mesh_3 mesh;               // the rest mesh (the pattern refers to its cells)
  Dirichlet_laplacian laplacian;         // pattern and slots of the transfer and flattening systems
  double seconds = 0;                    // to build the above
  std::unique_ptr<Cell_locator> locator; // built at the first shifted warm start

  // The last solution, for warm starts.
  bool has_previous = false;
  std::vector<Point_3> previous_points, previous_texture;
  std::vector<Point_3> previous_centres; // one per lens

  std::size_t memory_bytes() const;
};

} // namespace internal
} // namespace Lens4D
} // namespace CGAL

#endif
