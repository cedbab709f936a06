// Benchmark of the lens core (single thread): stage times and peak memory per grid size, the
// solver choice measured against Eigen's SimplicialLDLT in the same process, and a table of
// profile x height -> zoom, distortion, inverted cells, iterations.
//
// usage: bench_core [--quick]      (--quick: small grids only, for the test suite)
#include "paper_table1.h"

#include <CGAL_Lens4D/grid_tetrahedralization.h>
#include <CGAL_Lens4D/magnify.h>

#include <sys/resource.h>

#include <algorithm>
#include <cmath>

#include <cstdio>
#include <cstring>
#include <iostream>
#include <string>
#include <vector>

namespace L4 = CGAL::Lens4D;
namespace P = CGAL::Lens4D::parameters;

namespace {

double peak_rss_mb() {
  rusage u;
  getrusage(RUSAGE_SELF, &u);
  return double(u.ru_maxrss) / 1024.0;
}

const L4::Sphere_lens_3 kLens({0.5, 0.5, 0.5}, 0.3);

void stage_table(const std::vector<int>& sizes) {
  std::printf("\n== Stage times (s), single thread, unit box, sphere r = 0.3, default profile (cut "
              "Gaussian w = 1), H = r ==\n");
  std::printf("%-6s %9s %9s %7s %7s %8s %8s %8s %10s %7s %5s %8s %9s\n", "grid", "vertices",
              "cells", "check", "lift", "weights", "transfer", "flatten", "distortion", "total",
              "iter", "zoom", "peakRSS");
  for (int n : sizes) {
    const L4::Tetrahedral_mesh_3 m = L4::make_grid_tetrahedral_mesh({0, 0, 0}, {1, 1, 1}, n, n, n);
    const L4::Magnification_result r = L4::magnify(m, kLens);
    const L4::Stage_times& t = r.times;
    std::printf("%-6s %9zu %9zu %7.3f %7.3f %8.3f %8.3f %8.3f %10.3f %7.3f %5d %8.3f %7.0fMB\n",
                (std::to_string(n) + "^3").c_str(), m.number_of_vertices(), m.number_of_cells(),
                t.check, t.lift, t.weights, t.transfer, t.flatten, t.distortion, t.total,
                r.flattening.iterations, r.centre_magnification(), peak_rss_mb());
  }
  std::printf("(peak RSS is the process maximum so far: sizes run in increasing order)\n");
}

void solver_table(const std::vector<int>& sizes) {
  std::printf(
      "\n== Solver choice: block SSOR-PCG (default) vs Eigen SimplicialLDLT, same run ==\n");
  std::printf("%-6s %12s %12s %8s %14s\n", "grid", "CG total s", "LDLT total s", "ratio",
              "max |dx| / diag");
  for (int n : sizes) {
    const L4::Tetrahedral_mesh_3 m = L4::make_grid_tetrahedral_mesh({0, 0, 0}, {1, 1, 1}, n, n, n);
    const L4::Magnification_result a = L4::magnify(m, kLens);
    const L4::Magnification_result b =
        L4::magnify(m, kLens, P::linear_solver(L4::Linear_solver::SIMPLICIAL_LDLT));
    double d = 0;
    for (std::size_t i = 0; i < a.points.size(); ++i)
      d = std::max(d, (a.points[i] - b.points[i]).norm());
    std::printf("%-6s %12.3f %12.3f %7.1fx %14.2e\n", (std::to_string(n) + "^3").c_str(),
                a.times.total, b.times.total, b.times.total / a.times.total, d / std::sqrt(3.0));
  }
}

void preconditioner_table(const std::vector<int>& sizes) {
  std::printf("\n== Block CG preconditioner: Jacobi (linear_solver(CONJUGATE_GRADIENT)) vs SSOR "
              "w = 1.5 (default), same run ==\n");
  std::printf("%-6s %10s %10s %10s %10s %7s %7s %13s %13s %13s\n", "grid", "Jacobi s", "SSOR s",
              "J.transfer", "S.transfer", "J.iter", "S.iter", "J.CG its", "S.CG its",
              "max|dx|/diag");
  for (int n : sizes) {
    const L4::Tetrahedral_mesh_3 m = L4::make_grid_tetrahedral_mesh({0, 0, 0}, {1, 1, 1}, n, n, n);
    const L4::Magnification_result j =
        L4::magnify(m, kLens, P::linear_solver(L4::Linear_solver::CONJUGATE_GRADIENT));
    const L4::Magnification_result s = L4::magnify(m, kLens);
    double d = 0;
    for (std::size_t i = 0; i < j.points.size(); ++i)
      d = std::max(d, (j.points[i] - s.points[i]).norm());
    auto its = [](const L4::Magnification_result& r) {
      return std::to_string(r.transfer_solve.iterations) + "+" +
             std::to_string(r.flattening.solve.iterations);
    };
    std::printf("%-6s %10.3f %10.3f %10.3f %10.3f %7d %7d %13s %13s %13.2e\n",
                (std::to_string(n) + "^3").c_str(), j.times.total, s.times.total, j.times.transfer,
                s.times.transfer, j.flattening.iterations, s.flattening.iterations, its(j).c_str(),
                its(s).c_str(), d / std::sqrt(3.0));
  }
  std::printf("(CG its: transfer + last flattening solve; iter: flattening iterations)\n");
}

void paper_table(int n) {
  std::printf("\n== Next to the paper's Table 1 (paper: 3 GHz Pentium IV, 4 GB; here: this "
              "machine, 1 thread) ==\n");
  const L4::Tetrahedral_mesh_3 m30 = L4::make_grid_tetrahedral_mesh({0, 0, 0}, {1, 1, 1}, n, n, n);
  const L4::Magnification_result r = L4::magnify(m30, kLens);
  std::printf("%-9s %-8s %10s %10s | ours at %d^3: %.3f s, mean s1/s3 - 1 over all cells %.3f\n",
              "model", "#V", "paper s", "paper dist", n, r.times.total,
              r.distortion.all.distortion_mean - 1.0);
  for (const Paper_row& p : kPaper)
    std::printf("%-9s %-8s %10.1f %10.2f\n", p.model, p.vertices, p.seconds, p.distortion);
}

void profile_table(int n, const std::vector<double>& heights) {
  std::printf(
      "\n== Profiles on a %d^3 grid, sphere r = 0.3 at the centre; regions by output position ==\n",
      n);
  std::printf("%-14s %5s %7s %7s %7s %7s %7s %7s %7s %6s %6s %5s %6s\n", "profile", "H", "zoom",
              "foc.mn", "foc.mx", "tr.mn", "tr.mx", "ctx.mn", "ctx.mx", "inv.t", "inv.o", "iter",
              "time");
  const L4::Tetrahedral_mesh_3 m = L4::make_grid_tetrahedral_mesh({0, 0, 0}, {1, 1, 1}, n, n, n);
  for (L4::Lens_profile prof :
       {L4::Lens_profile::SMOOTH_BUMP, L4::Lens_profile::CUT_GAUSSIAN,
        L4::Lens_profile::SPHERICAL_CAP, L4::Lens_profile::PLATEAU, L4::Lens_profile::PAPER}) {
    for (double h : heights) {
      const L4::Magnification_result r =
          L4::magnify(m, kLens, P::lens_profile(prof).lens_height(h));
      const L4::Distortion_report& d = r.distortion;
      const L4::Lens_statistics& l = d.lenses[0];
      std::printf("%-14s %5.2f %7.3f %7.3f %7.3f %7.3f %7.3f %7.3f %7.3f %6zu %6zu %5d %6.2f\n",
                  L4::profile_name(prof), h, l.centre_magnification, l.focus.distortion_mean,
                  l.focus.distortion_max, l.transition.distortion_mean, l.transition.distortion_max,
                  d.context.distortion_mean, d.context.distortion_max, d.inverted_in_texture,
                  d.inverted_in_output, r.flattening.iterations, r.times.total);
    }
  }
  std::printf(
      "(zoom: (output volume / input volume)^(1/3) of the ball of radius 0.1 r at the centre;\n"
      " foc/tr/ctx: s1/s3 mean and max; inv.t / inv.o: inverted cells in texture / output)\n");
}

void weights_table(int n) {
  std::printf("\n== Flattening weights, %d^3 grid, cut Gaussian r = 0.3, H = 0.3 (DESIGN reference "
              "set-up) ==\n",
              n);
  std::printf("%-17s %5s %9s %7s %7s %7s %7s %6s %7s\n", "weights", "iter", "converged", "zoom",
              "foc.mn", "tr.mx", "ctx.mn", "inv.o", "time");
  const L4::Tetrahedral_mesh_3 m = L4::make_grid_tetrahedral_mesh({0, 0, 0}, {1, 1, 1}, n, n, n);
  for (L4::Flattening_weights w :
       {L4::Flattening_weights::COTANGENT, L4::Flattening_weights::SCALED_COTANGENT,
        L4::Flattening_weights::PAPER, L4::Flattening_weights::UNIFORM}) {
    try {
      const L4::Magnification_result r = L4::magnify(
          m, kLens,
          P::lens_profile(L4::Lens_profile::CUT_GAUSSIAN).lens_height(0.3).flattening_weights(w));
      const L4::Distortion_report& d = r.distortion;
      std::printf("%-17s %5d %9s %7.3f %7.3f %7.3f %7.3f %6zu %7.2f\n",
                  L4::flattening_weights_name(w), r.flattening.iterations,
                  r.flattening.converged ? "yes" : "no", d.lenses[0].centre_magnification,
                  d.lenses[0].focus.distortion_mean, d.lenses[0].transition.distortion_max,
                  d.context.distortion_mean, d.inverted_in_output, r.times.total);
      std::printf("%-17s energy per iteration:", "");
      for (double e : r.flattening.energies)
        std::printf(" %.3e", e);
      std::printf("\n");
    } catch (const L4::Error& e) {
      std::printf("%-17s failed: %s\n", L4::flattening_weights_name(w), e.what());
    }
  }
}

} // namespace

int main(int argc, char** argv) {
  const bool quick = argc > 1 && std::strcmp(argv[1], "--quick") == 0;
  try {
    if (quick) {
      stage_table({8, 12});
      solver_table({8});
      preconditioner_table({8, 12});
      paper_table(12);
      profile_table(12, {0.3});
      weights_table(12);
    } else {
      stage_table({20, 30, 40, 64});
      solver_table({16, 20, 25});
      preconditioner_table({20, 30, 40, 64});
      paper_table(30);
      profile_table(30, {0.15, 0.3, 0.45, 0.6});
      weights_table(30);
    }
  } catch (const std::exception& e) {
    std::fprintf(stderr, "bench_core: %s\n", e.what());
    return 1;
  }
  return 0;
}
