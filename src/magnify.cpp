// Copyright (c) 2026 CGAL_Lens4D developers.
// SPDX-License-Identifier: LGPL-3.0-or-later

#include "internal/precomputation_data.h"
#include "internal/stage_clock.h"

#include <CGAL_Lens4D/magnify.h>

#include <algorithm>
#include <cmath>
#include <ostream>
#include <sstream>
#include <string>

namespace CGAL {
namespace Lens4D {
namespace internal {

namespace {
const Tetrahedral_mesh_3& checked(const Tetrahedral_mesh_3& mesh) {
  require_valid_tetrahedral_mesh(mesh, /*check_conformity=*/false);
  return mesh;
}
} // namespace

// The checks of the input and the sparsity pattern of the systems: they depend on the mesh
// only. NO_FIXED_VERTEX when there is no boundary vertex.
Precomputation_data::Precomputation_data(const Tetrahedral_mesh_3& m)
    : mesh(checked(m)), laplacian(mesh.points.size(), mesh.cells, boundary_flags_or_compute(mesh)) {
  mesh.is_boundary = laplacian.fixed();
}

std::size_t Precomputation_data::update_geometry(const std::vector<Point_4>& p4,
                                                 const std::vector<double>& h) {
  laplacian.forget_weights(); // the weights it holds may be the ones about to change
  const std::size_t nc = mesh.cells.size();
  if (geometry.size() != nc || geometry_heights.size() != h.size()) {
    geometry_heights.clear();
    geometry = compute_lifted_geometry(mesh.cells, p4);
    geometry_heights = h;
    return nc;
  }
  std::size_t changed = 0;
  try {
    for (std::size_t ci = 0; ci < nc; ++ci) {
      const Cell& c = mesh.cells[ci];
      if (h[c[0]] == geometry_heights[c[0]] && h[c[1]] == geometry_heights[c[1]] &&
          h[c[2]] == geometry_heights[c[2]] && h[c[3]] == geometry_heights[c[3]])
        continue;
      update_lifted_cell(c, p4, geometry, ci);
      ++changed;
    }
  } catch (...) { // a degenerate cell: forget the half-updated geometry
    geometry = Lifted_geometry();
    geometry_heights.clear();
    throw;
  }
  geometry_heights = h;
  return changed;
}

void Precomputation_data::clear_previous() {
  has_previous = false;
  previous_points.clear();
  previous_texture.clear();
  previous_centres.clear();
  previous_strengths.clear();
  correction_points.clear();
  correction_texture.clear();
  correction_shift = Point_3::Zero();
}

std::size_t Precomputation_data::memory_bytes() const {
  const std::size_t n = mesh.points.size(), nc = mesh.cells.size();
  const Eigen::SparseMatrix<double>& A = laplacian.matrix();
  std::size_t b = n * (2 * sizeof(Point_3) + 1) + nc * sizeof(Cell);             // mesh copy
  b += std::size_t(A.nonZeros()) * (sizeof(double) + sizeof(int)) +              // pattern + values
       std::size_t(A.outerSize() + 1) * sizeof(int) + nc * 16 * sizeof(int) + n; // slots, flags
  b += (previous_points.size() + previous_texture.size()) * sizeof(Point_3);
  b += (correction_points.size() + correction_texture.size()) * sizeof(Point_3) +
       located_cell.size() * (sizeof(long) + sizeof(std::array<double, 4>));
  b += geometry.size() * (sizeof(Cell_weights) + sizeof(Cell_vectors) + sizeof(double)) +
       geometry_heights.size() * sizeof(double);
  return b + workspace.bytes();
}

namespace {

// Locates the mesh points p at p - t (for the shifted guess), reusing the last shift's result.
void locate_shifted(Precomputation_data& d, const Point_3& t) {
  const std::size_t n = d.mesh.points.size();
  if (d.located_cell.size() == n && d.located_shift == t) return;
  if (!d.locator) d.locator.reset(new Cell_locator(d.mesh.points, d.mesh.cells));
  d.located_cell.resize(n);
  d.located_bary.resize(n);
  for (std::size_t v = 0; v < n; ++v)
    d.located_cell[v] = d.locator->locate(d.mesh.points[v] - t, d.located_bary[v]);
  d.located_shift = t;
}

// The common factor of the lenses' strengths over the previous ones `s` (1 when they are the
// same), 0 when they changed by different factors.
double strength_ratio(const std::vector<double>& s, const Lens_set_3& lenses) {
  if (s.size() != lenses.size() || lenses.empty()) return 0.0;
  const double r = lenses[0].strength / s[0];
  for (std::size_t l = 1; l < lenses.size(); ++l)
    if (std::abs(lenses[l].strength / s[l] - r) > 1e-12 * r) return 0.0;
  return r;
}

// The initial guesses of a warm start: the previous solution, shifted by t when every lens
// moved by the same translation t (the displacement fields are moved with the lens: the guess
// at a vertex p is p + D(p - t), D the previous displacement, 0 where p - t leaves the mesh).
// A shifted guess misses what is tied to the fixed boundary, which does not move with the
// lens (its error is largest next to the boundary). That part is extrapolated: the last
// shifted move's correction C (its solution minus its guess, for a shift t') is added where it
// was, scaled by the projection of t on t' (clamped to [0, 1]). Measured at 30^3
// (bench_interactive path, strengths kept): the first flattening step moves 1.0e-4 to 3.2e-4
// instead of 5e-4 to 1.4e-3, 2 outer iterations instead of 3 or 4.
// When every strength changed by the same factor q (perf, issue 9 item 3), the displacements
// (shifted D and C) are multiplied by q: on the bench path (strength 1 <-> 1.1 every third
// move) the first step after a change then moves 2.5e-4 to 3.5e-4 instead of 1.1e-3 to 1.2e-3
// (q^2 gave 1.3e-3 to 1.7e-3, q^0.8 3.7e-4 to 4.9e-4, q^1.2 4.8e-4 to 5.5e-4), the moves after
// a change keep their correction, and a warm move takes 2.2 outer iterations instead of 2.9.
// Strengths changed by different factors: no scaling and no correction.
int warm_guess(Precomputation_data& d, const Lens_set_3& lenses, std::vector<Point_3>& points,
               std::vector<Point_3>& texture) {
  d.guess_shift = Point_3::Zero();
  d.guess_alpha = 0.0;
  d.guess_scale = 0.0;
  if (!d.has_previous || d.previous_centres.size() != lenses.size()) return 0;
  const Point_3 t = lenses[0].lens->centre() - d.previous_centres[0];
  const auto bb = bounding_box(d.mesh.points);
  const double eps = 1e-12 * (bb.second - bb.first).norm();
  for (std::size_t l = 1; l < lenses.size(); ++l)
    if ((lenses[l].lens->centre() - d.previous_centres[l] - t).norm() > eps) return 0;
  const double ratio = strength_ratio(d.previous_strengths, lenses);
  const double q = ratio > 0 ? ratio : 1.0;
  const std::size_t n = d.mesh.points.size();
  if (t.norm() <= eps) {
    points = d.previous_points;
    texture = d.previous_texture;
    if (q != 1.0)
      for (std::size_t v = 0; v < n; ++v) {
        points[v] = d.mesh.points[v] + q * (points[v] - d.mesh.points[v]);
        texture[v] = d.mesh.texture[v] + q * (texture[v] - d.mesh.texture[v]);
      }
    return 1;
  }
  locate_shifted(d, t);
  points.resize(n);
  texture.resize(n);
  const double tt = d.correction_shift.squaredNorm();
  const double alpha = d.correction_points.size() == n && tt > 0 && ratio > 0
                           ? std::max(0.0, std::min(1.0, t.dot(d.correction_shift) / tt))
                           : 0.0;
  for (std::size_t v = 0; v < n; ++v) {
    const long c = d.located_cell[v];
    const std::array<double, 4>& b = d.located_bary[v];
    Point_3 dp = Point_3::Zero(), dt = Point_3::Zero();
    if (c >= 0)
      for (int k = 0; k < 4; ++k) {
        const Index w = d.mesh.cells[std::size_t(c)][k];
        dp += b[k] * (d.previous_points[w] - d.mesh.points[w]);
        dt += b[k] * (d.previous_texture[w] - d.mesh.texture[w]);
      }
    if (alpha > 0) {
      dp += alpha * d.correction_points[v];
      dt += alpha * d.correction_texture[v];
    }
    points[v] = d.mesh.points[v] + q * dp;
    texture[v] = d.mesh.texture[v] + q * dt;
  }
  d.guess_shift = t;
  d.guess_alpha = alpha;
  d.guess_scale = ratio > 0 ? q : 0.0;
  return 2;
}

// One run of the lens on the precomputation.
Magnification_result magnify_once(Precomputation_data& d, const Lens_set_3& lenses,
                                  const Options& o, bool warm) {
  Stage_clock clock(o.progress);
  Magnification_result res;
  const Tetrahedral_mesh_3& m = d.mesh;
  Workspace& ws = d.workspace;
  std::vector<Point_3>& guess_points = ws.guess_points;
  std::vector<Point_3>& guess_texture = ws.guess_texture;
  if (warm) res.warm_start = warm_guess(d, lenses, guess_points, guess_texture);

  res.heights = internal::compute_lens_heights(m.points, lenses, o.profile, o.lens_height, o.shape);
  res.lens_height_used = o.lens_height < 0 ? lenses[0].lens->radius() : o.lens_height;
  for (const auto& e : lenses.entries())
    res.lens_heights.push_back((o.lens_height < 0 ? e.lens->radius() : o.lens_height) * e.strength);
  std::vector<Point_4>& p4 = ws.p4; // lift_to_4d, in a kept buffer
  p4.resize(m.points.size());
  for (std::size_t i = 0; i < m.points.size(); ++i)
    p4[i] << m.points[i], res.heights[i];
  res.times.lift = clock.lap("lift");

  // Isometric copies and FEM weights of the 4D cells: shared by the transfer and the
  // flattening (as is the sparsity pattern), recomputed only where the heights changed.
  d.update_geometry(p4, res.heights);
  const Lifted_geometry& geometry = d.geometry;
  res.times.weights = clock.lap("weights");

  const bool has_guess = res.warm_start > 0;
  // lenses that prescribe phi from the flattened positions (Texture_constraint_3, issue 13):
  // then the flattening (which does not read phi) runs first
  std::vector<const Texture_constraint_3*> constraining;
  for (const auto& e : lenses.entries())
    if (auto c = dynamic_cast<const Texture_constraint_3*>(e.lens.get())) constraining.push_back(c);
  if (constraining.empty()) {
    if (o.texture_transfer)
      res.texture =
          harmonic_texture_transfer(m, p4, o, &res.transfer_solve, &geometry, &d.laplacian,
                                    has_guess ? &guess_texture : nullptr, &ws);
    else
      res.texture = m.texture;
    res.times.transfer = clock.lap("transfer");
  }

  res.flattening =
      flatten_4d_mesh(m, p4, o, &geometry, &d.laplacian, has_guess ? &guess_points : nullptr, &ws);
  res.points = std::move(res.flattening.points);
  res.flattening.points.clear();
  res.times.flatten = clock.lap("flatten");
  if (!constraining.empty()) {
    Texture_constraints tc;
    for (const Texture_constraint_3* c : constraining)
      c->texture_constraints(m, res.points, tc.vertices, tc.values);
    res.texture =
        o.texture_transfer
            ? harmonic_texture_transfer(m, p4, o, &res.transfer_solve, &geometry, &d.laplacian,
                                        has_guess ? &guess_texture : nullptr, &ws, tc)
            : m.texture;
    res.times.transfer = clock.lap("transfer");
  }

  res.distortion = internal::measure_distortion(m.cells, res.texture, res.points, lenses,
                                                o.centre_radius_fraction, int(o.preserved_axis));
  res.times.distortion = clock.lap("distortion");
  res.times.total = clock.total();
  for (const Point_3& p : res.points)
    if (!p.allFinite())
      throw Error(Error_code::SOLVER_FAILED, "magnify produced non-finite positions");
  for (const Point_3& p : res.texture)
    if (!p.allFinite())
      throw Error(Error_code::SOLVER_FAILED, "magnify produced non-finite texture");
  return res;
}

// ---- refinement of over-stretched cells (issue 13, refinement.h) ---------------------------
// With `refinement_stretch_ratio`, each run (each trial of a target-zoom search too, since its
// heights change) first refines the precomputation's mesh for the heights of its lenses. When
// that splits cells, the run is cold, on a precomputation built for the refined mesh, and the
// result carries that mesh; the precomputation's warm start is neither used nor updated (its
// previous solution is on its own mesh). When nothing is stretched beyond the ratio, the run
// is the one without refinement, bit for bit.
Magnification_result magnify_once_refined(Precomputation_data& d, const Lens_set_3& lenses,
                                          const Options& o, bool warm) {
  if (o.refinement_stretch_ratio == 0 && o.refinement_curvature == 0)
    return magnify_once(d, lenses, o, warm);
  const Time_point t0 = now();
  Refinement_result refined = refine_stretched_cells(d.mesh, lenses, o);
  if (!refined.statistics.refined()) {
    Magnification_result r = magnify_once(d, lenses, o, warm);
    r.refinement = refined.statistics;
    r.times.refine = seconds_since(t0);
    r.times.total += r.times.refine;
    return r;
  }
  if (o.progress)
    *o.progress << "[lens4d] refine      " << std::fixed << std::setprecision(3)
                << refined.statistics.seconds << " s (" << refined.statistics.cells_before << " -> "
                << refined.statistics.cells_after << " cells, " << refined.statistics.rounds
                << " rounds" << (refined.statistics.reached_cap ? ", stopped by the cell cap" : "")
                << ")" << std::endl;
  Precomputation_data rd(refined.mesh);
  refined.mesh = Tetrahedral_mesh_3(); // rd holds its copy
  const double refine_seconds = seconds_since(t0);
  Magnification_result r = magnify_once(rd, lenses, o, false);
  r.refinement = refined.statistics;
  r.refined_mesh = std::make_shared<const Tetrahedral_mesh_3>(std::move(rd.mesh));
  r.times.refine = refine_seconds;
  r.times.total += refine_seconds;
  return r;
}
// ---- end of the refinement hook -----------------------------------------------------------

void keep_solution(Precomputation_data& d, const Lens_set_3& lenses,
                   const Magnification_result& r) {
  // the correction of a shifted warm move that kept the strengths (warm_guess)
  const std::size_t n = r.points.size();
  const std::vector<Point_3>& gp = d.workspace.guess_points;
  const std::vector<Point_3>& gt = d.workspace.guess_texture;
  if (r.warm_start == 2 && d.guess_scale > 0 && gp.size() == n && gt.size() == n &&
      r.texture.size() == n) {
    // relative to the shifted guess without the extrapolated part (q alpha C of the last one)
    const double a = d.correction_points.size() == n ? d.guess_scale * d.guess_alpha : 0.0;
    d.correction_points.resize(n, Point_3::Zero());
    d.correction_texture.resize(n, Point_3::Zero());
    for (std::size_t v = 0; v < n; ++v) {
      d.correction_points[v] = r.points[v] - gp[v] + a * d.correction_points[v];
      d.correction_texture[v] = r.texture[v] - gt[v] + a * d.correction_texture[v];
    }
    d.correction_shift = d.guess_shift;
  } else {
    d.correction_points.clear();
    d.correction_texture.clear();
    d.correction_shift = Point_3::Zero();
  }
  d.previous_strengths.clear();
  for (const auto& e : lenses.entries())
    d.previous_strengths.push_back(e.strength);
  d.previous_points = r.points;
  d.previous_texture = r.texture;
  d.previous_centres.clear();
  for (const auto& e : lenses.entries())
    d.previous_centres.push_back(e.lens->centre());
  d.has_previous = true;
}

// The zoom that the search aims at: in the plane with a preserved axis (slice mode, issue 13).
double searched_zoom(const Lens_statistics& s, const Options& o) {
  return o.preserved_axis == Preserved_axis::NONE ? s.centre_magnification
                                                  : s.centre_in_plane_magnification;
}

struct Search {
  double t = 1.0;               // strength multiplier being tried
  double lo = 0.0, m_lo = 1.0;  // largest t known to be below the target
  double hi = -1.0, m_hi = 0.0; // smallest t known to be above it (or to fold)
  bool hi_folds = false;
};

// The next strength multiplier of one lens after a run that gave zoom m (bracketed secant).
void next_strength(Search& x, double m, bool folds, double target, std::size_t l) {
  if (folds || !(m < target)) { // too strong (or folded): a new upper end of the bracket
    if (x.hi < 0 || x.t <= x.hi) {
      x.hi = x.t;
      x.m_hi = m;
      x.hi_folds = folds;
    }
  } else if (x.t > x.lo) { // too weak: a new lower end
    x.lo = x.t;
    x.m_lo = m;
  }
  // next guess: secant between the bracket ends when both are usable, else expand
  double next;
  if (x.hi < 0) {
    const double gain = (m > 1.0 + 1e-9) ? (target - 1.0) / (m - 1.0) : 4.0;
    next = x.t * std::min(4.0, std::max(1.1, gain));
  } else if (!x.hi_folds && x.m_hi > x.m_lo) {
    next = x.lo + (target - x.m_lo) * (x.hi - x.lo) / (x.m_hi - x.m_lo);
    const double w = x.hi - x.lo; // stay inside the bracket, away from its ends
    next = std::min(x.hi - 0.1 * w, std::max(x.lo + 0.1 * w, next));
  } else {
    next = 0.5 * (x.lo + x.hi);
  }
  if (x.hi > 0 && x.hi_folds && (x.hi - x.lo) < 1e-3 * x.hi)
    throw Error(Error_code::MAGNIFICATION_OUT_OF_REACH,
                "magnification " + std::to_string(target) +
                    " is out of reach without inverted cells for lens " + std::to_string(l) +
                    ": the largest zoom reached without folds is " + std::to_string(x.m_lo) +
                    " (try a flatter profile, a larger radius or a finer mesh)");
  if (x.t > 1e3) // absurd heights: say so rather than search forever
    throw Error(Error_code::MAGNIFICATION_OUT_OF_REACH,
                "magnification " + std::to_string(target) + " is out of reach for lens " +
                    std::to_string(l) + " (zoom " + std::to_string(m) +
                    " at a height of 1000 times the start)");
  x.t = next;
}

// A lens that fixes phi itself has its own zoom: its strength only lifts the context, and the
// zoom search leaves it as it is (is_zoom_searched(), texture_transfer.h).
bool searched_lens(const Lens_set_3::Entry& e) {
  return is_zoom_searched(*e.lens);
}

// Target zoom: find each lens's strength so that its measured centre magnification is within
// the tolerance of the requested one. Each lens's zoom depends mostly on its own strength, so
// every lens runs its own bracketed secant search, all updated together from one pipeline run.
// The trials run cold, so that the heights found reproduce the zoom in a one-call run.
Magnification_result search_magnification(Precomputation_data& d, const Lens_set_3& lenses,
                                          const Options& o) {
  const double target = o.magnification, tol = o.magnification_tolerance;
  const std::size_t nl = lenses.size();
  std::vector<char> searched(nl);
  for (std::size_t l = 0; l < nl; ++l)
    searched[l] = searched_lens(lenses[l]);
  Options run = o;
  run.magnification = -1.0;
  run.progress = nullptr;
  std::vector<Search> s(nl);
  Lens_set_3 trial = lenses;
  const int max_evaluations = 30;
  std::string last_state;
  for (int ev = 1; ev <= max_evaluations; ++ev) {
    for (std::size_t l = 0; l < nl; ++l)
      trial.set_strength(l, lenses[l].strength * s[l].t);
    Magnification_result r = magnify_once_refined(d, trial, run, false);
    const bool folds = r.distortion.inverted_in_texture > 0 || r.distortion.inverted_in_output > 0;
    bool done = !folds;
    std::ostringstream state;
    for (std::size_t l = 0; l < nl; ++l) {
      const double m = searched_zoom(r.distortion.lenses[l], o);
      state << (l ? ", " : "") << "lens " << l << ": H = " << r.lens_heights[l] << " -> zoom " << m;
      if (searched[l] && std::abs(m / target - 1.0) > tol) done = false;
    }
    last_state = state.str();
    if (o.progress)
      *o.progress << "[lens4d] magnification search " << ev << ": " << last_state
                  << (folds ? " (folds)" : "") << std::endl;
    if (done) {
      r.magnification_evaluations = ev;
      return r;
    }
    for (std::size_t l = 0; l < nl; ++l) {
      const double m = searched_zoom(r.distortion.lenses[l], o);
      if (!searched[l]) continue;
      if (std::abs(m / target - 1.0) <= tol && !folds) continue; // there: keep its strength
      next_strength(s[l], m, folds, target, l);
    }
  }
  throw Error(Error_code::MAGNIFICATION_OUT_OF_REACH,
              "magnification " + std::to_string(target) + " not reached within " +
                  std::to_string(max_evaluations) + " runs of the lens (last: " + last_state + ")");
}

Magnification_result run(Precomputation_data& d, const Lens_set_3& lenses, const Options& o,
                         bool warm) {
  if (lenses.empty()) throw Error(Error_code::INVALID_LENS, "magnify: no lens given");
  const auto& e = lenses.entries();
  const bool search = o.magnification > 0 && std::any_of(e.begin(), e.end(), searched_lens);
  Magnification_result r =
      search ? search_magnification(d, lenses, o) : magnify_once_refined(d, lenses, o, warm);
  if (!r.refined_mesh) keep_solution(d, lenses, r); // a refined result is on another mesh
  return r;
}

} // namespace

Magnification_result magnify(Magnification_precomputation& pre, const Lens_set_3& lenses,
                             const Options& o) {
  return run(pre.data(), lenses, o, o.warm_start);
}

Magnification_result magnify(const Tetrahedral_mesh_3& mesh, const Lens_set_3& lenses,
                             const Options& o) {
  if (lenses.empty()) throw Error(Error_code::INVALID_LENS, "magnify: no lens given");
  Magnification_precomputation pre(mesh);
  if (o.progress)
    *o.progress << "[lens4d] check       " << std::fixed << std::setprecision(3) << pre.seconds()
                << " s" << std::endl;
  Magnification_result r = run(pre.data(), lenses, o, false);
  r.times.check = pre.seconds();
  r.times.total += pre.seconds();
  return r;
}

} // namespace internal

Magnification_precomputation::Magnification_precomputation(const Tetrahedral_mesh_3& mesh) {
  const internal::Time_point t0 = internal::now();
  d_.reset(new internal::Precomputation_data(mesh));
  d_->seconds = internal::seconds_since(t0);
}
Magnification_precomputation::~Magnification_precomputation() = default;
Magnification_precomputation::Magnification_precomputation(
    Magnification_precomputation&&) noexcept = default;
Magnification_precomputation&
Magnification_precomputation::operator=(Magnification_precomputation&&) noexcept = default;

const Tetrahedral_mesh_3& Magnification_precomputation::mesh() const {
  return d_->mesh;
}
double Magnification_precomputation::seconds() const {
  return d_->seconds;
}
std::size_t Magnification_precomputation::memory_bytes() const {
  return d_->memory_bytes();
}
bool Magnification_precomputation::has_previous_solution() const {
  return d_->has_previous;
}
void Magnification_precomputation::clear_previous_solution() {
  d_->clear_previous();
}

} // namespace Lens4D
} // namespace CGAL
