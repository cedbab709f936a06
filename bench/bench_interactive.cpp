// Interactive re-solve (issue 9): a sphere lens moved across an N^3 grid of the unit box in
// steps of one cell (its strength changing every third step), re-solved through one
// Magnification_precomputation with warm starts, next to the cold one-call pipeline on the same
// lenses in the same run. Single thread. One line per grid:
//   30^3: 12.3 re-solves per second, cold 0.21 s
// then where the warm re-solve spends its time, what the precomputation holds, and how far the
// warm results are from the cold ones.
//
// usage: bench_interactive [--quick] [--moves K] [--grid N]... [--profile warm|cold] [--trace]
// (--quick: 12^3 and 16^3, 4 moves; --grid: only these grids; --trace: one line per warm
// move; --profile: for callgrind, run
// only the warm moves or only the cold runs and collect only inside them:
//   valgrind --tool=callgrind --instr-atstart=no bench_interactive --grid 30 --profile warm)
#include <CGAL_Lens4D/grid_tetrahedralization.h>
#include <CGAL_Lens4D/magnify.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <ctime>
#include <cstring>
#include <string>
#include <sys/resource.h>
#include <vector>
#if defined(__has_include)
#if __has_include(<valgrind/callgrind.h>)
#include <valgrind/callgrind.h>
#endif
#endif
#ifndef CALLGRIND_START_INSTRUMENTATION
#define CALLGRIND_START_INSTRUMENTATION
#define CALLGRIND_STOP_INSTRUMENTATION
#endif

namespace L4 = CGAL::Lens4D;
namespace P = CGAL::Lens4D::parameters;

namespace {

// Minor page faults so far: fresh memory touched (each costs microseconds in a VM, so the
// allocations of a move show here rather than in its stage times).
long page_faults() {
  rusage u;
  getrusage(RUSAGE_SELF, &u);
  return u.ru_minflt;
}

double seconds(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

L4::Lens_set_3 lens_at(int n, int k) {
  L4::Lens_set_3 s;
  const double cell = 1.0 / (n - 1);
  s.add(L4::Sphere_lens_3({0.3 + k * cell, 0.5, 0.5}, 0.25), 1.0 + 0.1 * ((k / 3) % 2));
  return s;
}

struct Totals {
  double time = 0, cpu = 0, check = 0, lift = 0, weights = 0, transfer = 0, flatten = 0,
         distortion = 0;
  int flatten_iterations = 0, cg = 0;
  long faults = 0;
  void add(const L4::Magnification_result& r, std::clock_t c0, long f0) {
    cpu += double(std::clock() - c0) / CLOCKS_PER_SEC;
    faults += page_faults() - f0;
    time += r.times.total;
    check += r.times.check;
    lift += r.times.lift;
    weights += r.times.weights;
    transfer += r.times.transfer;
    flatten += r.times.flatten;
    distortion += r.times.distortion;
    flatten_iterations += r.flattening.iterations;
    cg += r.transfer_solve.iterations + r.flattening.solver_iterations;
  }
};

// --profile: 0 both (timings), 1 warm moves only, 2 cold runs only (callgrind collects only
// inside the profiled calls).
int profile = 0;
// --trace: one line per warm move (its guess, outer iterations, first move, CG iterations).
bool trace = false;

void run(int n, int moves) {
  const L4::Tetrahedral_mesh_3 mesh = L4::make_grid_tetrahedral_mesh({0, 0, 0}, {1, 1, 1}, n, n, n);
  // cold: the one-call pipeline, every move from scratch (precomputation included)
  Totals cold;
  std::vector<L4::Magnification_result> cold_results;
  for (int k = 0; k <= moves && profile != 1; ++k) {
    const auto t0 = std::chrono::steady_clock::now();
    const std::clock_t c0 = std::clock();
    const long f0 = page_faults();
    if (profile == 2 && k > 0) CALLGRIND_START_INSTRUMENTATION;
    cold_results.push_back(L4::magnify(mesh, lens_at(n, k)));
    if (profile == 2) CALLGRIND_STOP_INSTRUMENTATION;
    cold_results.back().times.total = seconds(t0);
    if (k > 0) cold.add(cold_results.back(), c0, f0);
  }
  if (profile == 2) {
    std::printf("%d^3: cold %.3f s per run (profiled)\n", n, cold.time / moves);
    return;
  }
  // warm: one precomputation, then each move re-solved from the previous solution
  const auto tp = std::chrono::steady_clock::now();
  L4::Magnification_precomputation pre(mesh);
  const double pre_seconds = seconds(tp);
  L4::magnify(pre, lens_at(n, 0));
  Totals warm;
  double max_dx = 0, max_dphi = 0, max_dzoom = 0;
  for (int k = 1; k <= moves; ++k) {
    const auto t0 = std::chrono::steady_clock::now();
    const std::clock_t c0 = std::clock();
    const long f0 = page_faults();
    if (profile == 1) CALLGRIND_START_INSTRUMENTATION;
    L4::Magnification_result r = L4::magnify(pre, lens_at(n, k));
    if (profile == 1) CALLGRIND_STOP_INSTRUMENTATION;
    r.times.total = seconds(t0);
    warm.add(r, c0, f0);
    if (trace)
      std::printf("    move %d: guess %d, %d flattening iterations (first move %.2e), CG %d "
                  "transfer + %d flattening\n",
                  k, r.warm_start, r.flattening.iterations,
                  r.flattening.moves.empty() ? 0.0 : r.flattening.moves[0],
                  r.transfer_solve.iterations, r.flattening.solver_iterations);
    if (profile == 1) continue;
    const L4::Magnification_result& c = cold_results[std::size_t(k)];
    for (std::size_t i = 0; i < r.points.size(); ++i)
      max_dx = std::max(max_dx, (r.points[i] - c.points[i]).norm());
    for (std::size_t i = 0; i < r.texture.size(); ++i)
      max_dphi = std::max(max_dphi, (r.texture[i] - c.texture[i]).norm());
    max_dzoom =
        std::max(max_dzoom, std::abs(r.centre_magnification() / c.centre_magnification() - 1));
  }
  const double per_warm = warm.time / moves, per_cold = cold.time / moves;
  if (profile == 1) {
    std::printf("%d^3: warm %.3f s per move (profiled); %.1f flattening iterations, %.0f CG "
                "iterations per move\n",
                n, per_warm, double(warm.flatten_iterations) / moves, double(warm.cg) / moves);
    return;
  }
  std::printf("%d^3: %.1f re-solves per second, cold %.2f s\n", n, 1.0 / per_warm, per_cold);
  std::printf("    warm re-solve %.3f s (lift %.3f, weights %.3f, transfer %.3f, flatten %.3f, "
              "distortion %.3f); %.1f flattening iterations, %.0f CG iterations per move\n",
              per_warm, warm.lift / moves, warm.weights / moves, warm.transfer / moves,
              warm.flatten / moves, warm.distortion / moves,
              double(warm.flatten_iterations) / moves, double(warm.cg) / moves);
  std::printf("    cold one-call %.3f s (check %.3f, lift %.3f, weights %.3f, transfer %.3f, "
              "flatten %.3f, distortion %.3f); %.1f flattening iterations, "
              "%.0f CG iterations per move; warm/cold time ratio %.2f\n",
              per_cold, cold.check / moves, cold.lift / moves, cold.weights / moves,
              cold.transfer / moves, cold.flatten / moves, cold.distortion / moves,
              double(cold.flatten_iterations) / moves, double(cold.cg) / moves,
              per_warm / per_cold);
  std::printf(
      "    processor time per move (less sensitive to the load than the wall times "
      "above): warm %.3f s, cold %.3f s; page faults (fresh 4 KB pages) per move: warm %ld, "
      "cold %ld\n",
      warm.cpu / moves, cold.cpu / moves, warm.faults / moves, cold.faults / moves);
  std::printf("    precomputation %.3f s, %.1f MB (mesh copy, pattern + slots, last solution and "
              "its lifted cells, the buffers of a run); "
              "warm vs cold: max |dx| %.2e, max |dphi| %.2e (box 1), centre zoom %.2e relative\n",
              pre_seconds, pre.memory_bytes() / 1048576.0, max_dx, max_dphi, max_dzoom);
}

} // namespace

int main(int argc, char** argv) {
  bool quick = false;
  int moves = 10;
  std::vector<int> grids;
  for (int i = 1; i < argc; ++i) {
    if (!std::strcmp(argv[i], "--quick"))
      quick = true;
    else if (!std::strcmp(argv[i], "--moves") && i + 1 < argc)
      moves = std::max(1, std::atoi(argv[++i]));
    else if (!std::strcmp(argv[i], "--grid") && i + 1 < argc)
      grids.push_back(std::max(4, std::atoi(argv[++i])));
    else if (!std::strcmp(argv[i], "--trace"))
      trace = true;
    else if (!std::strcmp(argv[i], "--profile") && i + 1 < argc) {
      const std::string what = argv[++i];
      profile = what == "warm" ? 1 : what == "cold" ? 2 : -1;
      if (profile < 0) {
        std::fprintf(stderr, "--profile takes warm or cold\n");
        return 2;
      }
    } else {
      std::fprintf(stderr, "usage: bench_interactive [--quick] [--moves K] [--grid N]... "
                           "[--profile warm|cold] [--trace]\n");
      return 2;
    }
  }
  if (quick) moves = 4;
  std::printf("== Interactive re-solve: sphere r = 0.25 moved by one cell per step, %d moves, "
              "single thread ==\n",
              moves);
  if (grids.empty()) grids = quick ? std::vector<int>{12, 16} : std::vector<int>{20, 30, 40};
  for (int n : grids)
    run(n, moves);
  return 0;
}
