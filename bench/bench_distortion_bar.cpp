// Can any lens reach issue 5's distortion bar at zoom 2? (doc/results.md, "The bar")
//
// The bar, on the unit box with a sphere ROI of R = 0.3 at the centre and the regions of
// bench_compare (by output position: focus |p - c| < R/2, transition R/2..R, context beyond R;
// s1/s3 of each cell, folded cells excluded): at a measured centre zoom of 2,
//   focus mean <= 1.10, transition max <= 1.6, context mean <= 1.03, no inverted cell,
//   and a worst cell at least 30% below the best comparison lens (Sarkar-Brown fisheye,
//   worst s1/s3 2.308 in bench_compare: so <= 1.616).
// Each figure is turned into a "load" (figure - 1) / (limit - 1): the bar is met when the
// largest load is <= 1. This program minimises the largest load over two families:
//
// 1. Radially symmetric texture displacements (the family of every classical lens): the
//    output radius t is cut into bands; in band j the map compresses radially by a constant
//    factor K_j = (t / s) / (dt / ds) >= 1, i.e. log(zoom) falls linearly in log(t) with slope
//    1 - K_j, from log(2) in the core (constant zoom 2, which holds the whole measuring ball)
//    to 0 at the outer end t_e <= 0.5 (the box faces). On the mesh: phi = c + (s(t)/t)(p - c),
//    measured by the same measure_distortion. Nelder-Mead over the band radii and the share of
//    log(2) each band takes. Log(2) must be spent somewhere: a band of constant K over a range
//    of log(t) of length L removes (K - 1) L of log(zoom), so the limits on the transition
//    (K <= 1.6 over log 2: 0.42 of 0.69) and on the context mean leave most of it to the focus,
//    whose mean then exceeds 1.10 unless the removal is packed next to the core, where the
//    volume is small.
// 2. The 4D lens (texture transfer, FEM Laplacian, cotangent flattening): each profile with
//    its shape parameter, and lens supports larger than the ROI (support radius rho R, regions
//    and centre zoom still those of the ROI), H found for a measured zoom of 2 within 1%.
//    The best configuration is then re-run on a finer grid: the figures that change are
//    resolution effects (what refinement of stretched cells could gain), the others are not.
//
// 3. The frontier: every configuration of bench_compare (profiles, weights, the classical
//    lenses) at zoom 2 and 3, its four loads next to the continuum bound of radial maps at that
//    zoom (the bound of 1., with the core at the measuring ball's output radius 0.1 R z).
//
// usage: bench_distortion_bar [--quick] [--csv DIR] [--frontier-only]
//   --quick: 12^3 grid, few evaluations (for the test suite)
//   --csv DIR: bar_radial.csv, bar_4d.csv and frontier.csv into DIR (for bench/make_results)
//   --frontier-only: section 3 alone (frontier.csv only)
#include "bench_configs.h"
#include "bench_options.h"
#include "nelder_mead.h"

#include <CGAL_Lens4D/grid_tetrahedralization.h>
#include <CGAL_Lens4D/magnify.h>

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <functional>
#include <memory>
#include <string>
#include <vector>

namespace L4 = CGAL::Lens4D;
namespace P = CGAL::Lens4D::parameters;

namespace {

using bench::kCentre;
using bench::kRadius;
constexpr double kTarget = 2.0;
// the bar (issue 5, item 6)
constexpr double kFocusMean = 1.10, kTransitionMax = 1.6, kContextMean = 1.03;
constexpr double kBestClassicalWorst = 2.308; // Sarkar-Brown fisheye at zoom 2 (bench_compare)
constexpr double kWorst = 0.7 * kBestClassicalWorst;

struct Figures {
  double zoom = 0, focus_mean = 0, focus_max = 0, tr_mean = 0, tr_max = 0, ctx_mean = 0,
         ctx_max = 0, worst = 0, ctx_disp = 0;
  std::size_t inverted = 0;
  int iterations = -1;
  double seconds = 0;
  /// the load of each figure: focus mean, transition max, context mean, worst cell
  std::array<double, 4> loads() const {
    return {(focus_mean - 1) / (kFocusMean - 1), (tr_max - 1) / (kTransitionMax - 1),
            (ctx_mean - 1) / (kContextMean - 1), (worst - 1) / (kWorst - 1)};
  }
  /// the largest load (100 at least with an inverted cell)
  double load() const {
    const std::array<double, 4> l = loads();
    double m = *std::max_element(l.begin(), l.end());
    if (inverted > 0) m = std::max(m, 100.0);
    return m;
  }
  bool meets_bar() const { return load() <= 1.0 && iterations <= 5; }
};

Figures figures(const L4::Distortion_report& d) {
  Figures f;
  const L4::Lens_statistics& l = d.lenses.at(0);
  f.zoom = l.centre_magnification;
  f.focus_mean = l.focus.distortion_mean;
  f.focus_max = l.focus.distortion_max;
  f.tr_mean = l.transition.distortion_mean;
  f.tr_max = l.transition.distortion_max;
  f.ctx_mean = d.context.distortion_mean;
  f.ctx_max = d.context.distortion_max;
  f.worst = std::max({f.focus_max, f.tr_max, f.ctx_max});
  f.ctx_disp = d.max_context_displacement;
  f.inverted = d.inverted_in_output + d.inverted_in_texture;
  return f;
}

double logistic(double x) {
  return 1.0 / (1.0 + std::exp(-x));
}

// ---------------------------------------------------------------- 1. radial maps

/// Output radii t_0 < t_1 < ... < t_m (t_0: end of the constant-zoom core) and the K of each
/// band [t_{j-1}, t_j]; the identity beyond t_m.
struct Radial_schedule {
  std::vector<double> t, K;
  /// log(zoom) at output radius t
  double log_zoom(double r) const {
    double g = 0;
    for (std::size_t j = 1; j < t.size(); ++j)
      if (r < t[j]) g += (K[j - 1] - 1.0) * std::log(t[j] / std::max(r, t[j - 1]));
    return g;
  }
};

/// Parameters x (6) -> schedule with log zoom log(core_zoom) in the core.
/// x0: core end in [0.06, 0.15] (the core holds the measuring ball: texture radius 0.03 at
/// zoom 2); x1: end of the inner focus band; x2: end of the context band in [0.3, 0.5];
/// x3..x5 (and 0): softmax shares of log(2) for the bands inner focus, outer focus,
/// transition, context.
Radial_schedule schedule_of(const std::vector<double>& x, double core_zoom) {
  const double core = 2.0 * 0.1 * kRadius * 1.001 + (0.5 * kRadius - 0.06) * logistic(x[0]);
  const double inner = core + (0.5 * kRadius - core) * (0.02 + 0.96 * logistic(x[1]));
  const double outer = kRadius + (0.5 - kRadius) * (0.02 + 0.98 * logistic(x[2]));
  Radial_schedule s;
  s.t = {core, inner, 0.5 * kRadius, kRadius, outer};
  const double e[4] = {std::exp(x[3]), std::exp(x[4]), std::exp(x[5]), 1.0};
  const double sum = e[0] + e[1] + e[2] + e[3];
  for (int j = 0; j < 4; ++j)
    s.K.push_back(1.0 + (e[j] / sum) * std::log(core_zoom) / std::log(s.t[j + 1] / s.t[j]));
  return s;
}

Figures measure_radial(const L4::Tetrahedral_mesh_3& mesh, const Radial_schedule& s) {
  const auto t0 = std::chrono::steady_clock::now();
  std::vector<L4::Point_3> phi(mesh.points.size());
  for (std::size_t v = 0; v < phi.size(); ++v) {
    const L4::Point_3 d = mesh.points[v] - kCentre;
    const double t = d.norm();
    phi[v] = t > 0 ? L4::Point_3(kCentre + std::exp(-s.log_zoom(t)) * d) : kCentre;
  }
  Figures f = figures(L4::measure_distortion(mesh.cells, phi, mesh.points,
                                             L4::Lens_set_3(L4::Sphere_lens_3(kCentre, kRadius))));
  f.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return f;
}

struct Radial_map {
  Radial_schedule schedule;
  Figures figures;
};

/// The schedule of x whose *measured* centre zoom is kTarget within 0.5%: the piecewise-linear
/// phi of the mesh does not follow the map exactly near the core, so the core's zoom is adjusted
/// (fixed-point on the measured zoom, which grows with it).
Radial_map apply_radial(const L4::Tetrahedral_mesh_3& mesh, const std::vector<double>& x) {
  double z = kTarget;
  Radial_map m;
  for (int it = 0; it < 8; ++it) {
    m.schedule = schedule_of(x, z);
    m.figures = measure_radial(mesh, m.schedule);
    if (std::abs(m.figures.zoom / kTarget - 1) < 0.005) break;
    z *= std::pow(kTarget / m.figures.zoom, 1.2);
  }
  return m;
}

/// The continuum limit of the radial family, exactly: for a largest load L every band may
/// compress by K - 1 <= 0.616 L (worst cell; <= 0.6 L in the transition), the focus mean and
/// the context mean (volume-weighted in the output, as on a uniform mesh) cap the sum of
/// (K - 1) dV / V of their bands, and a band removes (K - 1) d(log t) of log(zoom). The most
/// log(zoom) a load L can remove is a fractional knapsack: fill the bands with the most
/// d(log t) per volume first (the smallest radii). Bisection on L for a removal of log 2 gives
/// the smallest largest load any radial map can have (core: zoom 2 up to output radius 0.06,
/// which holds the measuring ball; identity beyond 0.5, the box faces).
struct Continuum_bound {
  double zoom = kTarget; // the centre zoom whose log the bands remove
  double load = 0;
  double focus_band_end = 0, context_band_end = 0; // where the packed compression ends
  double zoom_after_focus_band = 0;
};

// core: the output radius of the measuring ball (texture radius 0.1 R) at centre zoom z.
double continuum_removal(double L, double zoom, Continuum_bound* where) {
  const double pi = 3.14159265358979323846, core = zoom * 0.1 * kRadius;
  const double v_focus = 4.0 / 3 * pi * std::pow(0.5 * kRadius, 3);
  const double v_context = 1.0 - 4.0 / 3 * pi * std::pow(kRadius, 3);
  const double cap = (kWorst - 1) * L;
  auto fill = [&](double a, double b, double budget, double volume, double* end) {
    const int steps = 4000;
    double removed = 0;
    *end = a;
    for (int i = 0; i < steps && budget > 0; ++i) {
      const double r0 = a * std::pow(b / a, double(i) / steps);
      const double r1 = a * std::pow(b / a, double(i + 1) / steps);
      const double dv = 4.0 / 3 * pi * (r1 * r1 * r1 - r0 * r0 * r0) / volume;
      const double k = std::min(cap, budget / dv);
      removed += k * std::log(r1 / r0);
      budget -= k * dv;
      *end = r1;
    }
    return removed;
  };
  double focus_end = 0, context_end = 0;
  const double in_focus = fill(core, 0.5 * kRadius, (kFocusMean - 1) * L, v_focus, &focus_end);
  const double in_transition = std::min(cap, (kTransitionMax - 1) * L) * std::log(2.0);
  const double in_context = fill(kRadius, 0.5, (kContextMean - 1) * L, v_context, &context_end);
  if (where) {
    where->focus_band_end = focus_end;
    where->context_band_end = context_end;
    where->zoom_after_focus_band = zoom * std::exp(-in_focus);
  }
  return in_focus + in_transition + in_context;
}

/// The bound at centre zoom `zoom` (the same limits: the loads stay comparable across zooms).
Continuum_bound continuum_bound(double zoom = kTarget) {
  double lo = 0, hi = 10;
  for (int it = 0; it < 60; ++it) {
    const double m = 0.5 * (lo + hi);
    (continuum_removal(m, zoom, nullptr) >= std::log(zoom) ? hi : lo) = m;
  }
  Continuum_bound b;
  b.zoom = zoom;
  b.load = hi;
  continuum_removal(hi, zoom, &b);
  return b;
}

/// The ideal schedule of the bound as bands, and a cross-check of the two computations: its
/// log zoom at the centre (Radial_schedule::log_zoom) must be log 2 and its focus and context
/// means (closed-form shell volumes) those the knapsack allowed. Returns the largest error.
double check_bound(const Continuum_bound& b) {
  const double pi = 3.14159265358979323846, L = b.load, cap = (kWorst - 1) * L;
  Radial_schedule s;
  s.t = {b.zoom * 0.1 * kRadius, b.focus_band_end, 0.5 * kRadius, kRadius, b.context_band_end};
  s.K = {1 + cap, 1.0, 1 + std::min(cap, (kTransitionMax - 1) * L), 1 + cap};
  auto shell = [&](double a, double c) { return 4.0 / 3 * pi * (c * c * c - a * a * a); };
  const double focus_mean = 1 + cap * shell(s.t[0], s.t[1]) / shell(0, 0.5 * kRadius);
  const double context_mean = 1 + cap * shell(kRadius, s.t[4]) / (1.0 - shell(0, kRadius));
  return std::max({std::abs(s.log_zoom(0) - std::log(b.zoom)),
                   std::abs(focus_mean - (1 + (kFocusMean - 1) * L)),
                   std::abs(context_mean - (1 + (kContextMean - 1) * L))});
}

struct Radial_best {
  std::vector<double> x;
  Radial_schedule schedule;
  Figures figures;
  int evaluations = 0;
};

Radial_best best_radial(const L4::Tetrahedral_mesh_3& mesh, int budget, std::vector<double> start) {
  int evaluations = 0;
  auto objective = [&](const std::vector<double>& x) {
    ++evaluations;
    const Figures f = apply_radial(mesh, x).figures;
    // a map whose zoom could not be set counts as failing the bar by its zoom error
    return std::max(f.load(), 100.0 * std::abs(f.zoom / kTarget - 1));
  };
  std::vector<double> x = start;
  for (int restart = 0; restart < 3; ++restart) // restarts shake the simplex out of a crease
    x = nelder_mead(objective, x, 1.0 / (1 + restart), budget / 3);
  Radial_best b;
  const Radial_map m = apply_radial(mesh, x);
  b.x = x;
  b.schedule = m.schedule;
  b.figures = m.figures;
  b.evaluations = evaluations;
  return b;
}

// ---------------------------------------------------------------- 2. the 4D lens

struct Config_4d {
  std::string label;
  L4::Lens_profile profile;
  double shape = 0;   // gaussian width or plateau fraction (0: the default)
  double support = 1; // lens support radius / R
};

/// The 4D lens with height H, measured with the ROI's regions and centre ball.
Figures run_4d(const L4::Tetrahedral_mesh_3& mesh, const Config_4d& c, double H) {
  const L4::Sphere_lens_3 lens(kCentre, c.support * kRadius);
  L4::Profile_shape shape;
  if (c.profile == L4::Lens_profile::CUT_GAUSSIAN && c.shape > 0) shape.gaussian_width = c.shape;
  if (c.profile == L4::Lens_profile::PLATEAU && c.shape > 0) shape.plateau_fraction = c.shape;
  const auto t0 = std::chrono::steady_clock::now();
  const L4::Magnification_result r = L4::magnify(mesh, lens,
                                                 P::lens_height(H)
                                                     .lens_profile(c.profile)
                                                     .gaussian_width(shape.gaussian_width)
                                                     .plateau_fraction(shape.plateau_fraction));
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  Figures f = figures(L4::measure_distortion(mesh.cells, r.texture, r.points,
                                             L4::Lens_set_3(L4::Sphere_lens_3(kCentre, kRadius))));
  f.iterations = r.flattening.iterations;
  f.seconds = seconds;
  return f;
}

struct Result_4d {
  Config_4d config;
  double H = 0;
  Figures figures;
  bool reached = false;
  std::string note;
  int runs = 0;
};

/// H for a measured ROI zoom of kTarget within 1%: bracket from H = 0 (zoom 1) upwards, then
/// the Illinois method on log(zoom); a height whose run folds counts as too high.
Result_4d search_4d(const L4::Tetrahedral_mesh_3& mesh, const Config_4d& c) {
  Result_4d res;
  res.config = c;
  auto zoom_at = [&](double H, Figures* f) {
    ++res.runs;
    try {
      *f = run_4d(mesh, c, H);
    } catch (const L4::Error& e) {
      f->inverted = 1;
      res.note = e.what();
    }
    return f->inverted > 0 ? 1e9 : std::log(f->zoom / kTarget);
  };
  double lo = 0, glo = -std::log(kTarget), hi = 0.25 * c.support * kRadius, ghi;
  Figures fhi;
  ghi = zoom_at(hi, &fhi);
  while (ghi < 0 && hi < 4.0) {
    lo = hi, glo = ghi;
    hi *= 1.6;
    ghi = zoom_at(hi, &fhi);
  }
  if (ghi < 0) {
    res.note = "zoom 2 not reached up to H = 4";
    return res;
  }
  int side = 0;
  for (int it = 0; it < 30; ++it) {
    double H;
    if (ghi > 1e8)
      H = 0.5 * (lo + hi); // folds above: bisect
    else
      H = lo + (hi - lo) * (-glo) / (ghi - glo);
    Figures f;
    const double g = zoom_at(H, &f);
    if (g < 1e8 && std::abs(g) < std::log(1.01)) {
      res.H = H;
      res.figures = f;
      res.reached = true;
      return res;
    }
    if (g < 0) {
      lo = H, glo = g;
      if (side == -1 && ghi < 1e8) ghi *= 0.5;
      side = -1;
    } else {
      hi = H, ghi = g;
      if (side == 1) glo *= 0.5;
      side = 1;
    }
    if (hi - lo < 1e-4 * hi) break;
  }
  res.note = "zoom 2 needs folds (largest zoom without folds below 2)";
  return res;
}

std::vector<Config_4d> configs_4d(bool quick) {
  using LP = L4::Lens_profile;
  if (quick) return {{"smooth_bump", LP::SMOOTH_BUMP, 0, 1.0}};
  std::vector<Config_4d> v;
  // the lens support = the ROI (the profiles vanish at d = 1: nothing beyond R moves in 4D)
  v.push_back({"smooth_bump", LP::SMOOTH_BUMP, 0, 1.0});
  for (double w : {0.35, 0.5, 0.7, 1.0, 1.5})
    v.push_back({"cut_gaussian w=" + std::to_string(w).substr(0, 4), LP::CUT_GAUSSIAN, w, 1.0});
  v.push_back({"spherical_cap", LP::SPHERICAL_CAP, 0, 1.0});
  for (double t : {0.1, 0.2, 0.3, 0.4, 0.5})
    v.push_back({"plateau t=" + std::to_string(t).substr(0, 4), LP::PLATEAU, t, 1.0});
  // a support wider than the ROI: what spreading the lens into the context buys
  for (double rho : {1.5, 2.0}) {
    v.push_back({"smooth_bump", LP::SMOOTH_BUMP, 0, rho});
    v.push_back({"cut_gaussian w=0.70", LP::CUT_GAUSSIAN, 0.7, rho});
    v.push_back({"plateau t=0.20", LP::PLATEAU, 0.2, rho});
  }
  return v;
}

void print_figures(const char* label, const Figures& f) {
  std::printf("%-34s %6.3f %6.3f %6.3f %6.3f %6.3f %6.3f %6.3f %6.3f %7.4f %4zu %4s %6.2f\n", label,
              f.zoom, f.focus_mean, f.focus_max, f.tr_mean, f.tr_max, f.ctx_mean, f.ctx_max,
              f.worst, f.load(), f.inverted,
              f.iterations < 0 ? "-" : std::to_string(f.iterations).c_str(), f.seconds);
}

void print_header() {
  std::printf("%-34s %6s %6s %6s %6s %6s %6s %6s %6s %7s %4s %4s %6s\n", "method", "zoom", "foc.mn",
              "foc.mx", "tr.mn", "tr.mx", "ctx.mn", "ctx.mx", "worst", "load", "inv", "iter",
              "time");
  std::printf("%-34s %6s %6.3f %6s %6s %6.3f %6.3f %6s %6.3f %7s\n", "the bar (limits)", "2",
              kFocusMean, "", "", kTransitionMax, kContextMean, "", kWorst, "<= 1");
}

const char* kCsvHeader = "family,label,grid,support,parameter,zoom,focus_mean,focus_max,"
                         "transition_mean,transition_max,context_mean,context_max,worst,"
                         "context_displacement,load,inverted,iterations,time_s,note";

void csv_row(std::ostream& s, const std::string& family, const std::string& label, int n,
             double support, const std::string& parameter, const Figures& f,
             const std::string& note) {
  char buf[512];
  std::snprintf(buf, sizeof buf,
                "%s,\"%s\",%d,%.3g,\"%s\",%.5g,%.5g,%.5g,%.5g,%.5g,%.5g,%.5g,%.5g,%.5g,%.5g,%zu,%d,"
                "%.4g,",
                family.c_str(), label.c_str(), n, support, parameter.c_str(), f.zoom, f.focus_mean,
                f.focus_max, f.tr_mean, f.tr_max, f.ctx_mean, f.ctx_max, f.worst, f.ctx_disp,
                f.load(), f.inverted, f.iterations, f.seconds);
  s << buf << "\"" << note << "\"\n";
}

std::string schedule_text(const Radial_schedule& s) {
  std::string out;
  char buf[96];
  std::snprintf(buf, sizeof buf, "core zoom %.3f to t = %.3f", std::exp(s.log_zoom(0)), s.t[0]);
  out = buf;
  for (std::size_t j = 0; j < s.K.size(); ++j) {
    std::snprintf(buf, sizeof buf, "; K = %.3f to t = %.3f", s.K[j], s.t[j + 1]);
    out += buf;
  }
  return out;
}

// ---------------------------------------------------------------- 3. the frontier

/// Every configuration of bench_compare (the 4D lens's profiles and weights, the classical
/// lenses) at each zoom: its four loads next to the continuum bound of radial maps there (the
/// same limits at every zoom, so the loads compare). frontier.csv for bench/make_results.
void frontier(const L4::Tetrahedral_mesh_3& mesh, int n, bool quick, const std::string& csv_dir) {
  const std::vector<double> zooms = quick ? std::vector<double>{2.0} : std::vector<double>{2, 3};
  const L4::Sphere_lens_3 roi(kCentre, kRadius);
  std::unique_ptr<std::ofstream> csv;
  if (!csv_dir.empty()) {
    csv = std::make_unique<std::ofstream>(csv_dir + "/frontier.csv");
    *csv << "# bench_distortion_bar: " << n << "^3 grid; loads (figure - 1) / (limit - 1) with "
         << "the limits of the bar at every zoom\n"
         << "target_zoom,method,label,family,status,zoom,bound,load,load_focus_mean,"
            "load_transition_max,load_context_mean,load_worst,binding,note\n";
  }
  const char* names[] = {"focus mean", "transition max", "context mean", "worst cell"};
  std::printf("\n== 3. The frontier: each configuration's largest load next to the continuum "
              "bound of radial maps, %d^3 ==\n%-36s %5s %6s %6s %6s | %6s %6s %6s %6s  %s\n",
              n, "method", "zoom", "meas.", "bound", "load", "focus", "trans", "ctx", "worst",
              "binding");
  for (double z : zooms) {
    const Continuum_bound b = continuum_bound(z);
    std::vector<bench::Config> cfg = bench::configs();
    std::vector<bench::Classical> cl = bench::classical_lenses();
    if (quick) { // the default and the first classical lens
      cfg.erase(cfg.begin() + 1, cfg.end());
      cl.erase(cl.begin() + 1, cl.end());
    }
    for (std::size_t k = 0; k < cfg.size() + cl.size(); ++k) {
      const bool is4d = k < cfg.size();
      const std::string method = is4d ? cfg[k].method : cl[k - cfg.size()].lens.name();
      const std::string label = is4d ? cfg[k].label : cl[k - cfg.size()].label;
      Figures f;
      std::string status = "ok", note;
      try {
        if (is4d) {
          const bench::Config& c = cfg[k];
          const L4::Magnification_result r = L4::magnify(mesh, roi,
                                                         P::magnification(z)
                                                             .magnification_tolerance(0.01)
                                                             .lens_profile(c.profile)
                                                             .texture_transfer(c.transfer)
                                                             .laplacian_weights(c.laplacian)
                                                             .flattening_weights(c.flattening));
          f = figures(r.distortion);
          f.iterations = r.flattening.iterations;
        } else {
          f = figures(L4::match_centre_magnification(mesh, cl[k - cfg.size()].lens, z, 0.1, 0.02)
                          .result.distortion);
          if (f.inverted > 0) status = "out of reach";
        }
      } catch (const L4::Error& e) {
        status = "out of reach";
        note = e.what();
        for (char& ch : note)
          if (ch == '\n' || ch == '"') ch = ' ';
      }
      const std::array<double, 4> l = f.loads();
      const int bind = int(std::max_element(l.begin(), l.end()) - l.begin());
      if (status == "ok")
        std::printf("%-36s %5.2g %6.3f %6.3f %6.3f | %6.2f %6.2f %6.2f %6.2f  %s\n", label.c_str(),
                    z, f.zoom, b.load, f.load(), l[0], l[1], l[2], l[3], names[bind]);
      else
        std::printf("%-36s %5.2g %s %.100s\n", label.c_str(), z, status.c_str(), note.c_str());
      if (csv) {
        char buf[400];
        std::snprintf(
            buf, sizeof buf, "%.3g,%s,\"%s\",%s,%s,%.5g,%.5g,%.5g,%.5g,%.5g,%.5g,%.5g,%s,", z,
            method.c_str(), label.c_str(), is4d ? "4d" : "classical", status.c_str(), f.zoom,
            b.load, f.load(), l[0], l[1], l[2], l[3], status == "ok" ? names[bind] : "");
        *csv << buf << "\"" << note << "\"\n";
      }
    }
  }
  std::printf("(bound: the smallest largest load of any radial map at that zoom; a load below "
              "it is impossible for a radial map, one above it is that far from the best)\n");
}

} // namespace

int main(int argc, char** argv) {
  std::setvbuf(stdout, nullptr, _IOLBF, 0);
  // --frontier-only: section 3 alone (the frontier of the results page, a few minutes)
  const bool frontier_only = take_flag(argc, argv, "--frontier-only");
  Bench_options options;
  if (!parse_bench_options(argc, argv, "bench_distortion_bar", options)) return 2;
  const bool quick = options.quick;
  const std::string& csv_dir = options.csv_dir;
  try {
    const int n = quick ? 12 : 30, fine = quick ? 16 : 45;
    const L4::Tetrahedral_mesh_3 mesh =
        L4::make_grid_tetrahedral_mesh({0, 0, 0}, {1, 1, 1}, n, n, n);
    std::error_code ec;
    if (!csv_dir.empty()) std::filesystem::create_directories(csv_dir, ec);
    if (frontier_only) {
      frontier(mesh, n, quick, csv_dir);
      return 0;
    }
    std::unique_ptr<std::ofstream> radial_csv, csv4d;
    if (!csv_dir.empty()) {
      radial_csv = std::make_unique<std::ofstream>(csv_dir + "/bar_radial.csv");
      csv4d = std::make_unique<std::ofstream>(csv_dir + "/bar_4d.csv");
      if (!*radial_csv || !*csv4d)
        throw L4::Error(L4::Error_code::IO_ERROR, "cannot write into " + csv_dir);
      *radial_csv << kCsvHeader << "\n";
      *csv4d << kCsvHeader << "\n";
    }

    std::printf("== 1. The best radially symmetric displacement at zoom 2 (Nelder-Mead on the "
                "largest load), unit box, sphere R = 0.3 ==\n");
    const Continuum_bound bound = continuum_bound();
    std::printf("continuum limit of radial maps: smallest largest load %.3f (the bar is %s by an "
                "ideal radial map): zoom 2 up to t = 0.06, compression at the largest K up to t = "
                "%.3f (zoom %.2f beyond), K = %.3f over the whole transition, the context's share "
                "packed from R to t = %.3f\n",
                bound.load, bound.load <= 1 ? "reachable" : "out of reach", bound.focus_band_end,
                bound.zoom_after_focus_band,
                1 + std::min(kWorst - 1, kTransitionMax - 1) * bound.load, bound.context_band_end);
    const double bound_error = check_bound(bound);
    std::printf("(the bound's bands re-checked by the radial-map code: largest error %.2e)\n",
                bound_error);
    if (!(bound_error < 2e-3))
      throw L4::Error(L4::Error_code::INVALID_PARAMETER,
                      "the continuum bound and the radial-map code disagree");
    print_header();
    const int budget = quick ? 60 : 600;
    const Radial_best coarse = best_radial(mesh, budget, {0, 0, 0, 0, 0.5, 1.0});
    char label[96];
    std::snprintf(label, sizeof label, "best radial map, %d^3", n);
    print_figures(label, coarse.figures);
    std::printf("   %s (%d evaluations)\n", schedule_text(coarse.schedule).c_str(),
                coarse.evaluations);
    const L4::Tetrahedral_mesh_3 fine_mesh =
        L4::make_grid_tetrahedral_mesh({0, 0, 0}, {1, 1, 1}, fine, fine, fine);
    const Figures same_on_fine = measure_radial(fine_mesh, coarse.schedule);
    std::snprintf(label, sizeof label, "same map measured on %d^3", fine);
    print_figures(label, same_on_fine);
    // the continuum limit of the same family: the measure on a fine grid, optimised there
    const Radial_best refined = best_radial(fine_mesh, quick ? 30 : 300, coarse.x);
    std::snprintf(label, sizeof label, "best radial map, %d^3", fine);
    print_figures(label, refined.figures);
    std::printf("   %s (%d evaluations)\n", schedule_text(refined.schedule).c_str(),
                refined.evaluations);
    const int finest = quick ? 20 : 60;
    const Figures on_finest =
        apply_radial(L4::make_grid_tetrahedral_mesh({0, 0, 0}, {1, 1, 1}, finest, finest, finest),
                     refined.x)
            .figures;
    std::snprintf(label, sizeof label, "same map (zoom re-set) on %d^3", finest);
    print_figures(label, on_finest);
    if (radial_csv) {
      Figures ideal; // the continuum figures at the bound: every constraint at its load
      ideal.zoom = kTarget;
      ideal.focus_mean = 1 + (kFocusMean - 1) * bound.load;
      ideal.focus_max = ideal.worst = 1 + (kWorst - 1) * bound.load;
      ideal.tr_max = ideal.tr_mean = 1 + std::min(kWorst - 1, kTransitionMax - 1) * bound.load;
      ideal.ctx_mean = 1 + (kContextMean - 1) * bound.load;
      ideal.ctx_max = ideal.worst;
      char text[160];
      std::snprintf(text, sizeof text,
                    "zoom 2 to t = 0.06; largest K to t = %.3f (zoom %.2f beyond); transition K "
                    "%.3f; context compressed from R to t = %.3f",
                    bound.focus_band_end, bound.zoom_after_focus_band, ideal.tr_max,
                    bound.context_band_end);
      csv_row(*radial_csv, "radial", "ideal radial map (continuum limit)", 0, 1, text, ideal,
              "exact bound of the radial family: no mesh");
      csv_row(*radial_csv, "radial", "best radial map", n, 1, schedule_text(coarse.schedule),
              coarse.figures, "optimised on this grid");
      csv_row(*radial_csv, "radial", "same map, finer grid", fine, 1,
              schedule_text(coarse.schedule), same_on_fine, "the 30^3 optimum measured finer");
      csv_row(*radial_csv, "radial", "best radial map", fine, 1, schedule_text(refined.schedule),
              refined.figures, "optimised on this grid");
      csv_row(*radial_csv, "radial", "same map, finer grid", finest, 1,
              schedule_text(refined.schedule), on_finest, "the 45^3 optimum measured finer");
    }

    std::printf("\n== 2. The 4D lens at zoom 2: profiles, shapes and supports rho R (regions and "
                "centre zoom of the ROI R = 0.3), %d^3 ==\n",
                n);
    print_header();
    std::vector<Result_4d> results;
    for (const Config_4d& c : configs_4d(quick)) {
      Result_4d r = search_4d(mesh, c);
      std::snprintf(label, sizeof label, "%s, rho %.2g", c.label.c_str(), c.support);
      if (r.reached) {
        print_figures(label, r.figures);
      } else {
        std::printf("%-34s %s\n", label, r.note.c_str());
      }
      if (csv4d) {
        char par[32];
        std::snprintf(par, sizeof par, "H = %.4g", r.H);
        csv_row(*csv4d, "4d", c.label, n, c.support, r.reached ? par : "", r.figures,
                r.reached ? "" : r.note);
      }
      results.push_back(r);
    }
    const Result_4d* best = nullptr;
    for (const Result_4d& r : results)
      if (r.reached && (!best || r.figures.load() < best->figures.load())) best = &r;
    if (best) {
      std::printf("\nlowest largest load: %s, rho %.2g, H = %.4g (load %.3f); on %d^3:\n",
                  best->config.label.c_str(), best->config.support, best->H, best->figures.load(),
                  fine);
      Result_4d f = search_4d(fine_mesh, best->config);
      std::snprintf(label, sizeof label, "%s, rho %.2g, %d^3", best->config.label.c_str(),
                    best->config.support, fine);
      if (f.reached)
        print_figures(label, f.figures);
      else
        std::printf("%s: %s\n", label, f.note.c_str());
      if (csv4d && f.reached) {
        char par[32];
        std::snprintf(par, sizeof par, "H = %.4g", f.H);
        csv_row(*csv4d, "4d_fine", best->config.label, fine, best->config.support, par, f.figures,
                "the lowest-load configuration on a finer grid");
      }
    }
    std::printf("\n(load: the largest of (figure - 1) / (limit - 1) over focus mean, transition "
                "max, context mean and worst cell; the bar is met at load <= 1 with <= 5 "
                "iterations and no inverted cell)\n");
    frontier(mesh, n, quick, csv_dir);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "bench_distortion_bar: %s\n", e.what());
    return 1;
  }
  return 0;
}
