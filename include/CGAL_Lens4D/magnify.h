// Copyright (c) 2026 CGAL_Lens4D developers.
// SPDX-License-Identifier: LGPL-3.0-or-later
//
// The one-call 4D geometry lens: heights -> 4D lift -> harmonic texture transfer ->
// flattening -> distortion.

#ifndef CGAL_LENS4D_MAGNIFY_H
#define CGAL_LENS4D_MAGNIFY_H

#include <CGAL_Lens4D/distortion.h>
#include <CGAL_Lens4D/flatten_4d_mesh.h>
#include <CGAL_Lens4D/lens_heights.h>
#include <CGAL_Lens4D/refinement.h>

#include <memory>

/// \file
/// \ingroup PkgLens4DMagnify
/// \brief The one-call 4D geometry lens: heights -> 4D lift -> harmonic texture transfer ->
/// flattening -> distortion.

namespace CGAL {
namespace Lens4D {
/// \addtogroup PkgLens4DMagnify
/// @{

/// Wall-clock seconds of each stage of `magnify()`. `check` is the precomputation (input
/// checks and sparsity pattern): its time for the one-call `magnify(mesh, ...)`, 0 for
/// `magnify(precomputation, ...)`, which reuses one built before.
struct Stage_times {
  double check = 0, lift = 0, weights = 0, transfer = 0, flatten = 0, distortion = 0, total = 0;
  double refine = 0; ///< refinement of stretched cells and the refined mesh's precomputation
};
/// \var Stage_times::check
/// input checks and sparsity pattern (the precomputation)
/// \var Stage_times::lift
/// heights and 4D lift
/// \var Stage_times::weights
/// 4D cotangent weights and system assembly
/// \var Stage_times::transfer
/// harmonic texture transfer
/// \var Stage_times::flatten
/// flattening
/// \var Stage_times::distortion
/// distortion measures
/// \var Stage_times::total
/// the whole call

/// What `magnify()` returns: per vertex of the mesh its output position and the texture it
/// shows, the heights, and the distortion, solver statistics and times.
struct Magnification_result {
  std::vector<Point_3> points;     ///< output positions (the magnified mesh), one per vertex
  std::vector<Point_3> texture;    ///< texture parameters phi shown at each output vertex
  std::vector<double> heights;     ///< lens heights h of the 4D lift
  Distortion_report distortion;    ///< per-cell distortion and region statistics
  Flattening_result flattening;    ///< iterations, energy per iteration (its `points` is moved out)
  Solve_statistics transfer_solve; ///< the texture transfer's solve
  Stage_times times;               ///< wall-clock seconds per stage
  double lens_height_used = 0;     ///< H actually used (of the first lens when H defaults)
  std::vector<double> lens_heights;  ///< per lens: its H times its strength (what reached the zoom)
  int magnification_evaluations = 1; ///< pipeline runs (more than 1 with `magnification(m)`)
  /// How the solves started: 0 cold (the rest texture, the projection of the 4D mesh), 1 from
  /// the previous solution of the precomputation, 2 from it shifted with the moved lens.
  int warm_start = 0;

  /// The mesh the result was computed on when `refinement_stretch_ratio` split cells (see
  /// `refine_stretched_cells()`): then every per-vertex entry (points, texture, heights) and
  /// per-cell entry (distortion) refers to it, not to the input mesh, and every carrier must
  /// use it (`mesh_computed_on()`). Null when the result is on the input mesh (refinement off,
  /// or no edge stretched beyond the ratio).
  std::shared_ptr<const Tetrahedral_mesh_3> refined_mesh;
  Refinement_statistics refinement; ///< what the refinement did (`stretch_ratio` 0: off)

  /// The mesh of the result: the refined one, or `input` (the mesh given to `magnify`, or
  /// the precomputation's) when nothing was refined.
  const Tetrahedral_mesh_3& mesh_computed_on(const Tetrahedral_mesh_3& input) const {
    return refined_mesh ? *refined_mesh : input;
  }

  /// Centre magnification of lens i (see `Lens_statistics::centre_magnification`).
  double centre_magnification(std::size_t i = 0) const {
    return distortion.lenses.at(i).centre_magnification;
  }
};

namespace internal {
struct Precomputation_data;
}

/// What does not depend on the lens, built once per mesh and reused by every
/// `magnify(precomputation, lenses, np)` (as libigl's `arap_precomputation`/`arap_solve` or
/// CGAL's `Surface_mesh_deformation::preprocess()/deform()`): a copy of the mesh, its checks
/// (validity, boundary), the sparsity pattern and slots of the Dirichlet systems, the last
/// solution (texture and positions), from which the next solve warm-starts when the lens moved
/// or changed strength, the lifted cells of the last run (FEM weights and the flattening's
/// per-cell vectors of the isometric copies: only the cells whose heights change are
/// recomputed, to the same values), and the buffers of a run (solver vectors, iterates), so
/// that a re-solve allocates no fresh memory.
///
/// Throws `Error` for an empty or invalid mesh (`check_tetrahedral_mesh`, conformity
/// excepted), inverted or degenerate cells, NaN, or no boundary vertex.
class Magnification_precomputation {
public:
  /// Checks `mesh` and builds what every solve on it shares (see the class description).
  explicit Magnification_precomputation(const Tetrahedral_mesh_3& mesh);
  ~Magnification_precomputation(); ///< releases everything
  /// Moves (no copy: the data can be large).
  Magnification_precomputation(Magnification_precomputation&&) noexcept;
  /// Moves (no copy: the data can be large).
  Magnification_precomputation& operator=(Magnification_precomputation&&) noexcept;

  /// The checked copy of the mesh (with its boundary flags).
  const Tetrahedral_mesh_3& mesh() const;
  /// Seconds spent building it.
  double seconds() const;
  /// Bytes held (mesh copy, pattern, slots, last solution, lifted cells), an estimate from the
  /// sizes.
  std::size_t memory_bytes() const;
  /// True after a successful `magnify(*this, ...)`: the next one may warm-start.
  bool has_previous_solution() const;
  /// Forgets the last solution: the next solve is cold.
  void clear_previous_solution();

  /// \cond SKIP_IN_MANUAL
  internal::Precomputation_data& data() { return *d_; } ///< for the library's own use
  /// \endcond
private:
  std::unique_ptr<internal::Precomputation_data> d_;
};

namespace internal {
Magnification_result magnify(const Tetrahedral_mesh_3& mesh, const Lens_set_3& lenses,
                             const Options& o);
Magnification_result magnify(Magnification_precomputation& pre, const Lens_set_3& lenses,
                             const Options& o);
} // namespace internal

/// Magnifies the lens region(s) of `mesh`.
///
/// The input mesh must be valid (`check_tetrahedral_mesh`, conformity excepted, which is not
/// re-checked here); its outer boundary (`mesh.is_boundary`, computed when absent) is fixed.
///
/// The default profile, `CUT_GAUSSIAN` of width 1 (the paper's Gaussian exp(-(d/r)^2),
/// shifted to vanish at d = 1), was chosen by `bench_distortion_bar` (\ref results). With
/// `magnification(m)`, each lens's strength is searched so that its measured centre
/// magnification is within `magnification_tolerance` of m with no inverted cell; several
/// lenses end up equal, and the heights found are in `Magnification_result::lens_heights`. A
/// lens that fixes phi itself (`Texture_constraint_3`, e.g. `Object_similarity_lens_3`) has its
/// own zoom and keeps its strength; when no lens of the set is searched, the run is the one
/// without `magnification`, bit for bit.
///
/// With `refinement_stretch_ratio(R)` (R > 1; default 0, off) the cells whose lifted edges are
/// stretched beyond R times their rest lengths are split first (`refine_stretched_cells()`, cap
/// `refinement_maximum_cells`, default 4 times the cells), and the run is on the refined mesh,
/// which the result carries (`Magnification_result::refined_mesh`; every per-vertex and
/// per-cell entry refers to it). With `magnification(m)` every trial height of the search is
/// refined for (the refined mesh depends on the heights), so the heights found reproduce the
/// zoom, and the mesh, in a one-call run. When no edge is stretched beyond R the result is the
/// one without refinement, bit for bit.
///
/// \param mesh a valid mesh; its length unit is that of the lenses (mm for volumes)
/// \param lenses the lenses (a single lens converts to a `Lens_set_3`)
/// \param np the named parameters below
/// \return the output positions, texture, heights, distortion and stage times, one entry per
/// vertex (cell for the distortion) of `mesh`; never NaN
///
/// \code
/// Tetrahedral_mesh_3 mesh =
///     make_grid_tetrahedral_mesh(Point_3(0, 0, 0), Point_3(1, 1, 1), 20, 20, 20);
/// Magnification_result r = magnify(mesh, Sphere_lens_3(Point_3(0.5, 0.5, 0.5), 0.3),
///                                  parameters::lens_height(0.3).number_of_iterations(20));
/// \endcode
///
/// \cgalNamedParamsBegin
///   \np_core
/// \cgalNamedParamsEnd
/// \cgalThrows{EMPTY_MESH} or <code>INVALID_MESH</code> for an empty or invalid mesh
/// \cgalThrows{INVERTED_CELL} or <code>DEGENERATE_CELL</code> for a bad input cell
/// \cgalThrows{NON_FINITE_INPUT} for NaN or infinite positions, texture or parameters
/// \cgalThrows{INVALID_LENS} for an empty lens set or a bad lens
/// \cgalThrows{INVALID_PARAMETER} for a parameter out of its range
/// \cgalThrows{NO_FIXED_VERTEX} when the mesh has no boundary vertex
/// \cgalThrows{SOLVER_FAILED} when a sparse solve fails
/// \cgalThrows{MAGNIFICATION_OUT_OF_REACH} when <code>magnification(m)</code> cannot be reached
/// without inverted cells (the harmonic map folds first, at the centre)
template <typename NP = parameters::Default_named_parameters>
Magnification_result magnify(const Tetrahedral_mesh_3& mesh, const Lens_set_3& lenses,
                             const NP& np = parameters::default_values()) {
  return internal::magnify(mesh, lenses, internal::read_options(np));
}

/// Magnifies with a precomputation built once for the mesh; same named parameters and result
/// as `magnify(mesh, lenses, np)`. With `warm_start(true)` (default) and a previous solution,
/// the transfer and the flattening start from it (shifted with the lens when every lens moved
/// by the same translation), so a lens moved by a cell or given another strength converges in
/// fewer iterations (each flattening step's linear solve then stops at a tenfold residual
/// reduction); the result agrees with the cold one to the convergence tolerance. With
/// `warm_start(false)` the result is bit-identical to the one-call form. A target-zoom search
/// (`magnification(m)`) runs its trials cold and keeps its answer. With
/// `refinement_stretch_ratio` and a lens that needs refinement, the run is on a refined mesh
/// that differs from the precomputation's: it runs cold on a precomputation built for that
/// mesh (its cost is in `Stage_times::refine`), gives the one-call result bit for bit, and
/// neither uses nor replaces the precomputation's previous solution.
///
/// \param precomputation built once for the mesh; keeps the last solution
/// \param lenses the lenses
/// \param np the named parameters below
///
/// \cgalNamedParamsBegin
///   \np_core
///   \np_warm_start
/// \cgalNamedParamsEnd
/// \exception Error the errors of <code>magnify(mesh, lenses, np)</code>, but those of the mesh
/// checks, done by the precomputation
template <typename NP = parameters::Default_named_parameters>
Magnification_result magnify(Magnification_precomputation& precomputation, const Lens_set_3& lenses,
                             const NP& np = parameters::default_values()) {
  return internal::magnify(precomputation, lenses, internal::read_options(np));
}

/// @}
} // namespace Lens4D
} // namespace CGAL

#endif
