// Copyright (c) 2026 CGAL_Lens4D developers.
// SPDX-License-Identifier: LGPL-3.0-or-later
//
// Refinement of over-stretched cells (paper §4): before the texture transfer, the cells whose
// 4D edges are stretched beyond a ratio of their rest lengths are split, conformingly.

#ifndef CGAL_LENS4D_REFINEMENT_H
#define CGAL_LENS4D_REFINEMENT_H

#include <CGAL_Lens4D/Lens_3.h>
#include <CGAL_Lens4D/Tetrahedral_mesh_3.h>
#include <CGAL_Lens4D/internal/options.h>

#include <array>
#include <cstddef>
#include <vector>

/// \file
/// \ingroup PkgLens4DHeights
/// \brief Refinement of over-stretched cells (paper §4): the cells whose 4D edges are
/// stretched beyond a ratio of their rest lengths are split, conformingly, before the transfer.

namespace CGAL {
namespace Lens4D {
/// \addtogroup PkgLens4DHeights
/// @{

/// What `refine_stretched_cells()` did. A stretch is an edge's 4D length divided by its rest
/// length (see `refine_stretched_cells()`).
struct Refinement_statistics {
  double stretch_ratio = 0;             ///< the ratio asked (0: that criterion off)
  double curvature = 0;                 ///< the curvature threshold asked (0: off)
  std::size_t cells_before = 0;         ///< cells of the input mesh
  std::size_t cells_after = 0;          ///< cells of the refined mesh
  std::size_t vertices_before = 0;      ///< vertices of the input mesh
  std::size_t vertices_after = 0;       ///< vertices of the refined mesh
  std::size_t marked_cells = 0;         ///< input cells marked (stretch beyond R, curvature > K)
  std::size_t stretched_cells_left = 0; ///< refined cells still marked (cap, kink)
  std::size_t bisected_edges = 0;       ///< edges split (each one a new vertex)
  std::size_t maximum_cells = 0;        ///< the cell-count cap that applied
  int rounds = 0;                       ///< marking rounds run
  bool reached_cap = false;             ///< stopped by `maximum_cells` (or the round limit)
  double largest_stretch_before = 1;    ///< largest stretch of an input edge
  double largest_stretch_after = 1;     ///< largest stretch of a refined edge
  double seconds = 0;                   ///< wall-clock time of the refinement
  /// True when the refinement split at least one cell.
  bool refined() const { return cells_after > cells_before; }
};

/// A refined mesh, the lens heights at its vertices and what the refinement did.
struct Refinement_result {
  Tetrahedral_mesh_3 mesh;     ///< the refined mesh (the input when nothing was stretched)
  std::vector<double> heights; ///< the lens heights at its vertices
  /// per new vertex (index `statistics.vertices_before` + i): the edge it bisected
  std::vector<std::array<Index, 2>> bisected_edges;
  Refinement_statistics statistics; ///< counts, stretches, time
};

namespace internal {
/// Throws `Error` (INVALID_PARAMETER, NON_FINITE_INPUT) for a bad refinement parameter.
void validate_refinement_options(const Options& o);
/// `mesh` must be valid with boundary flags (a precomputation's mesh).
Refinement_result refine_stretched_cells(const Tetrahedral_mesh_3& mesh, const Lens_set_3& lenses,
                                         const Options& o);
} // namespace internal

/// Splits the cells of `mesh` whose lifted edges are stretched beyond
/// `refinement_stretch_ratio` R, by longest-edge bisection in the lifted metric (Rivara's
/// LEPP: a marked cell's longest 4D edge is followed to the terminal edge of its
/// longest-edge propagation path, and that edge is bisected by splitting every cell around
/// it in two, so no node is ever hanging), in rounds until no cell is marked or the cell count
/// would exceed `refinement_maximum_cells` (default 4 times the input's cells; at most 64
/// rounds).
///
/// Stretch of an edge ij: its 4D length sqrt(|p_i - p_j|^2 + (h_i - h_j)^2) (heights of the
/// lenses, `compute_lens_heights`) over its rest length. An input edge's rest length is its 3D
/// length |p_i - p_j| (so the first round marks the edges with 4D/3D length above R); the two
/// halves of a bisected edge keep its rest length, and a new edge m k inside a split face
/// a b k takes the mean of the rest lengths of a k and b k. So refinement stops when the lifted
/// cells are at most R times the size of the input's, instead of splitting a constant slope
/// for ever (a half of an edge has the same 4D/3D length ratio as the edge).
///
/// Curvature criterion (`refinement_curvature` K > 0, with R or alone when R = 0): a cell is
/// also marked when one of its edges ab has |h(m) - (h_a + h_b) / 2| > K |p_a - p_b|, h(m) the
/// lens's height at the midpoint m: the lifted midpoint is far from the lifted chord, about
/// h'' L / 8 > K, so the piecewise-linear lift's slope is wrong there by about that much. It
/// marks where the height bends (the cut Gaussian's centre), which the stretch criterion does
/// not (it marks the slope), and ends by itself (the deviation over the length halves with
/// each bisection). Edges across a profile kink (below) do not count. On the 30^3 reference
/// set-up at zoom 2 (bench_refinement) K = 0.04 lowers the default profile's focus s1/s3 mean
/// from 1.383 to 1.328 with 1.18 times the cells (R = 1.5 raises it to 1.390).
///
/// Kink rule: an edge across the rim d = 1 of a lens whose profile's slope jumps there
/// (`SPHERICAL_CAP`, `CUT_GAUSSIAN`: ends or midpoint on either side) is never bisected, and a
/// marked cell whose propagation path ends at such an edge is left as it is (it counts in
/// `stretched_cells_left`; refinement stops when a round splits nothing). Resolving the cap's
/// vertical rim puts edges with negative 4D cotangent weights just outside it and the harmonic
/// transfer folds there (bench_refinement: the cap folded from zoom 1.15 on before this rule).
///
/// New vertex at the midpoint m of edge ab: position and texture phi the means of the
/// endpoints' (linear interpolation), height the lens's height at m (not interpolated),
/// boundary flag set only when ab lies on a boundary face and both endpoints are flagged.
/// Split cells keep their label and positive orientation (a replaced by m, b replaced by m).
///
/// \param mesh a valid mesh (boundary flags computed when absent)
/// \param lenses the lenses whose heights are refined for
/// \param np the named parameters below
/// \return the refined mesh, its heights and statistics; the input itself (bit for bit)
/// when no edge is stretched beyond R
///
/// \cgalNamedParamsBegin
///   \np_heights
///   \cgalParamNBegin{refinement_stretch_ratio}
///     \cgalParamDescription{R: edges whose stretch exceeds it are bisected}
///     \cgalParamType{double}
///     \cgalParamDefault{0 (off: `magnify` does not refine; this function requires R > 1)}
///   \cgalParamNEnd
///   \cgalParamNBegin{refinement_curvature}
///     \cgalParamDescription{K: cells with an edge whose lifted midpoint deviates from its
///       lifted chord by more than K times its length are split too}
///     \cgalParamType{double}
///     \cgalParamDefault{0 (off)}
///   \cgalParamNEnd
///   \cgalParamNBegin{refinement_maximum_cells}
///     \cgalParamDescription{cap on the refined mesh's cell count}
///     \cgalParamType{std::size_t}
///     \cgalParamDefault{0: 4 times the input's cells}
///   \cgalParamNEnd
/// \cgalNamedParamsEnd
/// \cgalThrows{INVALID_PARAMETER} when R is not > 1 (or is not finite) and not 0 with K > 0,
/// or when K is negative or not finite
/// \cgalThrows{INVALID_MESH} and the other errors of `check_tetrahedral_mesh` for a bad mesh
template <typename NP = parameters::Default_named_parameters>
Refinement_result refine_stretched_cells(const Tetrahedral_mesh_3& mesh, const Lens_set_3& lenses,
                                         const NP& np = parameters::default_values()) {
  return internal::refine_stretched_cells(mesh, lenses, internal::read_options(np));
}

/// @}
} // namespace Lens4D
} // namespace CGAL

#endif // CGAL_LENS4D_REFINEMENT_H
