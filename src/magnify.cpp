// Copyright (c) 2026 CGAL_Lens4D developers.
// SPDX-License-Identifier: LGPL-3.0-or-later

#include <CGAL_Lens4D/internal/dirichlet.h>
#include <CGAL_Lens4D/magnify.h>

#include <chrono>
#include <cmath>
#include <iomanip>
#include <ostream>
#include <sstream>
#include <string>

namespace CGAL {
namespace Lens4D {
namespace internal {

namespace {
class Stage_clock {
public:
  explicit Stage_clock(std::ostream* out) : out_(out), t0_(now()), last_(t0_) {}
  double lap(const char* stage) {
    const auto t = now();
    const double s = std::chrono::duration<double>(t - last_).count();
    last_ = t;
    if (out_)
      *out_ << "[lens4d] " << std::left << std::setw(12) << stage << std::right << std::fixed
            << std::setprecision(3) << s << " s" << std::endl;
    return s;
  }
  double total() const { return std::chrono::duration<double>(now() - t0_).count(); }

private:
  static std::chrono::steady_clock::time_point now() { return std::chrono::steady_clock::now(); }
  std::ostream* out_;
  std::chrono::steady_clock::time_point t0_, last_;
};
// The checks of the input and the sparsity pattern of the systems: they depend on the mesh
// only, so a target-zoom search that runs the lens many times builds them once.
Dirichlet_laplacian prepare(const Tetrahedral_mesh_3& mesh, const Lens_set_3& lenses) {
  if (lenses.empty()) throw Error(Error_code::INVALID_LENS, "magnify: no lens given");
  require_valid_tetrahedral_mesh(mesh, /*check_conformity=*/false);
  // NO_FIXED_VERTEX when there is none
  return Dirichlet_laplacian(mesh.points.size(), mesh.cells, boundary_flags_or_compute(mesh));
}

// One run of the lens; `laplacian` is `prepare(mesh, ...)` (refilled with this run's weights).
Magnification_result magnify_once(const Tetrahedral_mesh_3& mesh, const Lens_set_3& lenses,
                                  const Options& o, Dirichlet_laplacian& laplacian,
                                  double check_seconds) {
  Stage_clock clock(o.progress);
  Magnification_result res;
  const Tetrahedral_mesh_3* m = &mesh;
  res.times.check = check_seconds;

  res.heights = compute_lens_heights(m->points, lenses, o.profile, o.lens_height, o.shape);
  res.lens_height_used = o.lens_height < 0 ? lenses[0].lens->radius() : o.lens_height;
  for (const auto& e : lenses.entries())
    res.lens_heights.push_back((o.lens_height < 0 ? e.lens->radius() : o.lens_height) * e.strength);
  const std::vector<Point_4> p4 = lift_to_4d(m->points, res.heights);
  res.times.lift = clock.lap("lift");

  // Isometric copies and FEM weights of the 4D cells: computed once, shared by the transfer
  // and the flattening (as is the sparsity pattern).
  const Lifted_geometry geometry = compute_lifted_geometry(m->cells, p4);
  res.times.weights = clock.lap("weights");

  if (o.texture_transfer)
    res.texture = harmonic_texture_transfer(*m, p4, o, &res.transfer_solve, &geometry, &laplacian);
  else
    res.texture = m->texture;
  res.times.transfer = clock.lap("transfer");

  res.flattening = flatten_4d_mesh(*m, p4, o, &geometry, &laplacian);
  res.points = std::move(res.flattening.points);
  res.flattening.points.clear();
  res.times.flatten = clock.lap("flatten");

  res.distortion =
      measure_distortion(m->cells, res.texture, res.points, lenses, o.centre_radius_fraction);
  res.times.distortion = clock.lap("distortion");
  res.times.total = check_seconds + clock.total();
  for (const Point_3& p : res.points)
    if (!p.allFinite())
      throw Error(Error_code::SOLVER_FAILED, "magnify produced non-finite positions");
  for (const Point_3& p : res.texture)
    if (!p.allFinite())
      throw Error(Error_code::SOLVER_FAILED, "magnify produced non-finite texture");
  return res;
}

} // namespace

// Target zoom: find each lens's strength so that its measured centre magnification is within
// the tolerance of the requested one. Each lens's zoom depends mostly on its own strength, so
// every lens runs its own bracketed secant search, all updated together from one pipeline run.
Magnification_result magnify(const Tetrahedral_mesh_3& mesh, const Lens_set_3& lenses,
                             const Options& o) {
  const auto t0 = std::chrono::steady_clock::now();
  Dirichlet_laplacian laplacian = prepare(mesh, lenses);
  const double check_seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  if (o.progress)
    *o.progress << "[lens4d] check       " << std::fixed << std::setprecision(3) << check_seconds
                << " s" << std::endl;
  if (!(o.magnification > 0)) return magnify_once(mesh, lenses, o, laplacian, check_seconds);
  const double target = o.magnification, tol = o.magnification_tolerance;
  const std::size_t nl = lenses.size();
  Options run = o;
  run.magnification = -1.0;
  std::ostream* progress = o.progress;
  run.progress = nullptr;
  struct Search {
    double t = 1.0;               // strength multiplier being tried
    double lo = 0.0, m_lo = 1.0;  // largest t known to be below the target
    double hi = -1.0, m_hi = 0.0; // smallest t known to be above it (or to fold)
    bool hi_folds = false;
  };
  std::vector<Search> s(nl);
  Lens_set_3 trial = lenses;
  const int max_evaluations = 30;
  std::string last_state;
  for (int ev = 1; ev <= max_evaluations; ++ev) {
    for (std::size_t l = 0; l < nl; ++l)
      trial.set_strength(l, lenses[l].strength * s[l].t);
    Magnification_result r = magnify_once(mesh, trial, run, laplacian, check_seconds);
    const bool folds = r.distortion.inverted_in_texture > 0 || r.distortion.inverted_in_output > 0;
    bool done = !folds;
    std::ostringstream state;
    for (std::size_t l = 0; l < nl; ++l) {
      const double m = r.distortion.lenses[l].centre_magnification;
      state << (l ? ", " : "") << "lens " << l << ": H = " << r.lens_heights[l] << " -> zoom " << m;
      if (std::abs(m / target - 1.0) > tol) done = false;
    }
    last_state = state.str();
    if (progress)
      *progress << "[lens4d] magnification search " << ev << ": " << last_state
                << (folds ? " (folds)" : "") << std::endl;
    if (done) {
      r.magnification_evaluations = ev;
      return r;
    }
    for (std::size_t l = 0; l < nl; ++l) {
      Search& x = s[l];
      const double m = r.distortion.lenses[l].centre_magnification;
      const bool ok = std::abs(m / target - 1.0) <= tol;
      if (ok && !folds) continue;   // this lens is there: keep its strength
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
  }
  throw Error(Error_code::MAGNIFICATION_OUT_OF_REACH,
              "magnification " + std::to_string(target) + " not reached within " +
                  std::to_string(max_evaluations) + " runs of the lens (last: " + last_state + ")");
}

} // namespace internal
} // namespace Lens4D
} // namespace CGAL
