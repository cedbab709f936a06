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

#include <memory>

namespace CGAL {
namespace Lens4D {

/// Wall-clock seconds of each stage of `magnify()`. `check` is the precomputation (input
/// checks and sparsity pattern): its time for the one-call `magnify(mesh, ...)`, 0 for
/// `magnify(precomputation, ...)`, which reuses one built before.
struct Stage_times {
  double check = 0, lift = 0, weights = 0, transfer = 0, flatten = 0, distortion = 0, total = 0;
};

struct Magnification_result {
  std::vector<Point_3> points;  ///< output positions (the magnified mesh), one per vertex
  std::vector<Point_3> texture; ///< texture parameters phi shown at each output vertex
  std::vector<double> heights;  ///< lens heights h of the 4D lift
  Distortion_report distortion;
  Flattening_result flattening; ///< iterations, energy per iteration (its `points` is moved out)
  Solve_statistics transfer_solve;
  Stage_times times;
  double lens_height_used = 0;       ///< H actually used (of the first lens when H defaults)
  std::vector<double> lens_heights;  ///< per lens: its H times its strength (what reached the zoom)
  int magnification_evaluations = 1; ///< pipeline runs (more than 1 with `magnification(m)`)
  /// How the solves started: 0 cold (the rest texture, the projection of the 4D mesh), 1 from
  /// the previous solution of the precomputation, 2 from it shifted with the moved lens.
  int warm_start = 0;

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
/// or changed strength, and the lifted cells of the last run (isometric copies and FEM
/// weights: only the cells whose heights change are recomputed, to the same values).
///
/// Throws `Error` for an empty or invalid mesh (`check_tetrahedral_mesh`, conformity
/// excepted), inverted or degenerate cells, NaN, or no boundary vertex.
class Magnification_precomputation {
public:
  explicit Magnification_precomputation(const Tetrahedral_mesh_3& mesh);
  ~Magnification_precomputation();
  Magnification_precomputation(Magnification_precomputation&&) noexcept;
  Magnification_precomputation& operator=(Magnification_precomputation&&) noexcept;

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

  internal::Precomputation_data& data() { return *d_; } ///< for the library's own use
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
/// Named parameters (all optional; each default is shown):
/// - `lens_profile(Lens_profile)`: `CUT_GAUSSIAN` (width 1: the paper's Gaussian exp(-(d/r)^2),
///   shifted to vanish at d = 1; chosen from bench_distortion_bar, see doc/results.md).
/// - `lens_height(double)`: H, in mesh length units; default (or < 0): each lens's radius.
/// - `gaussian_width(double)`: 1 (CUT_GAUSSIAN); `plateau_fraction(double)`: 0.5 (PLATEAU).
/// - `texture_transfer(bool)`: true; false skips the harmonic transfer (paper Fig. 4 ablation).
/// - `laplacian_weights(Laplacian_weights)`: `FEM`.
/// - `flattening_weights(Flattening_weights)`: `COTANGENT`.
/// - `linear_solver(Linear_solver)`: `AUTOMATIC`; `solver_tolerance(double)`: 1e-8.
/// - `convergence_threshold(double)`: 1e-4; `number_of_iterations(int)` (CGAL's): 100.
/// - `centre_radius_fraction(double)`: 0.1 (ball of the centre magnification, in radii).
/// - `progress_stream(std::ostream*)`: nullptr; when set, one line per stage with its time.
/// - `warm_start(bool)`: true; used by `magnify(precomputation, ...)` only (the one-call form
///   is always cold).
/// - `magnification(double m)`: off; when given (m >= 1), each lens's strength is searched so
///   that its measured centre magnification is within `magnification_tolerance(double)`
///   (default 0.02, relative) of m, with no inverted cell; several lenses end up equal. The
///   heights found are in `lens_heights`. Throws MAGNIFICATION_OUT_OF_REACH when m cannot be
///   reached without inverted cells (the harmonic map folds first, at the centre).
///
/// Throws `Error` for an empty or invalid mesh, inverted or degenerate cells, NaN, a bad lens,
/// a bad parameter, no boundary vertex or a failing solver. Never returns NaN.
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
/// (`magnification(m)`) runs its trials cold and keeps its answer.
template <typename NP = parameters::Default_named_parameters>
Magnification_result magnify(Magnification_precomputation& precomputation, const Lens_set_3& lenses,
                             const NP& np = parameters::default_values()) {
  return internal::magnify(precomputation, lenses, internal::read_options(np));
}

} // namespace Lens4D
} // namespace CGAL

#endif
