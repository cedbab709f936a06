// Copyright (c) 2026 CGAL_Lens4D developers.
// SPDX-License-Identifier: LGPL-3.0-or-later
//
// Internal: what a `Magnification_precomputation` holds.

#ifndef CGAL_LENS4D_SRC_INTERNAL_PRECOMPUTATION_DATA_H
#define CGAL_LENS4D_SRC_INTERNAL_PRECOMPUTATION_DATA_H

#include "cell_locator.h"

#include "dirichlet.h"
#include "workspace.h"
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

  // The lifted per-cell geometry of the last run and the heights it was computed for: a
  // cell whose four heights did not change keeps its copy and weights (bit for bit the same).
  Lifted_geometry geometry;
  std::vector<double> geometry_heights;
  /// Brings `geometry` to the heights `h` (the lift of the mesh points), recomputing only the
  /// cells with a changed height; returns the number recomputed.
  std::size_t update_geometry(const std::vector<Point_4>& p4, const std::vector<double>& h);

  Workspace workspace; // the buffers of a run, kept for the next one

  // The last solution, for warm starts.
  bool has_previous = false;
  std::vector<Point_3> previous_points, previous_texture;
  std::vector<Point_3> previous_centres;  // one per lens
  std::vector<double> previous_strengths; // one per lens

  // Extrapolated warm starts (perf, issue 9): what the last shifted warm move had to correct
  // beyond its guess (solution minus guess: mostly the part of the displacement tied to the
  // fixed boundary, which does not move with the lens) and the shift it made; empty unless
  // that move kept the strengths of the one before it.
  std::vector<Point_3> correction_points, correction_texture;
  Point_3 correction_shift = Point_3::Zero();
  Point_3 guess_shift = Point_3::Zero(); // the shift of the current run's guess
  double guess_alpha = 0;                // and the factor of the correction it added
  double guess_scale = 0; // the factor of its displacements (strength ratio), 0: not uniform

  // The mesh points p located at p - t for the last shift t (cell, -1 outside, and
  // barycentric coordinates): a lens dragged in equal steps locates them once.
  Point_3 located_shift = Point_3::Zero();
  std::vector<long> located_cell;
  std::vector<std::array<double, 4>> located_bary;
  void clear_previous();

  std::size_t memory_bytes() const;
};

} // namespace internal
} // namespace Lens4D
} // namespace CGAL

#endif
