// The refinement section of doc/results.md: refinement of over-stretched cells on and off at
// each target zoom and profile (from bench_refinement's refinement.csv).
#include "results_support.h"

#include <cstdlib>

namespace results {

namespace {

// The row's criterion: "off", "R = 1.50" (stretch ratio) or "K = 0.030" (curvature).
std::string criterion_label(const Record& r) {
  const double R = r.num("ratio"), K = r.str("curvature").empty() ? 0 : r.num("curvature");
  if (R > 0 && K > 0) return "R = " + fmt(R, 2) + ", K = " + fmt(K, 3);
  if (R > 0) return "R = " + fmt(R, 2);
  if (K > 0) return "K = " + fmt(K, 3);
  return "off";
}

// The largest zoom reached without folds, from an out-of-reach row's note ("" when absent).
std::string reached_note(const Record& r) {
  const std::string key = "without folds is ", note = r.str("note");
  const std::size_t at = note.find(key);
  if (at == std::string::npos) return "";
  return " (largest " + fmt(std::atof(note.c_str() + at + key.size()), 2) + ")";
}

// Largest target zoom reached without folds, per profile and criterion.
std::map<std::pair<std::string, std::string>, double>
largest_reached(const std::vector<Record>& rows) {
  std::map<std::pair<std::string, std::string>, double> best;
  for (const Record& r : rows) {
    double& b = best[{r.str("profile"), criterion_label(r)}];
    const bool clean = r.ok() && r.num("inverted_texture") == 0 && r.num("inverted_output") == 0;
    if (clean) b = std::max(b, r.num("target_zoom"));
  }
  return best;
}

} // namespace

void refinement_section(const std::string& data, std::ostringstream& md) {
  {
    std::ifstream test(data + "/refinement.csv");
    if (!test) return;
  }
  const std::vector<Record> rows = read_csv(data + "/refinement.csv");
  if (rows.empty()) return;
  md << "## Refinement of over-stretched cells\n\n"
     << "*From `bench/bench_refinement` (regenerate: `build/bench/bench_refinement --csv "
        "doc/results_data`, then `make_results`).* The reference set-up of the comparison (30^3 "
        "grid, unit box, sphere r = 0.3 at the centre); for each profile and target centre zoom "
        "the 4D lens's height is searched (1%) without refinement (R off) and with "
        "`refinement_stretch_ratio` R (`--refinement-stretch-ratio`; each trial of the search "
        "refines for its own heights). Longest-edge bisection in the lifted metric (Rivara's "
        "LEPP), new vertices at edge midpoints with the lens's height, at most 4 times the input's "
        "cells. The kink rule: an edge that crosses the rim d = 1 of a profile whose slope jumps "
        "there (spherical cap, cut Gaussian) is not bisected, so the lift across the kink stays "
        "the input's piecewise-linear one; resolving the cap's vertical rim made the harmonic "
        "transfer fold just outside it (negative 4D cotangent weights). The curvature criterion "
        "K (`refinement_curvature`, alone here: R off) also marks a cell when an edge's lifted "
        "midpoint is more than K times its length from the lifted chord (|h(m) - (h_a + h_b) / 2| "
        "> K |ab|, edges across a kink excluded): it splits where the height bends (the cut "
        "Gaussian's centre), where the stretch ratio, which marks the slope, does not. Why the "
        "default needs it: its zoom-2 focus mean on unrefined uniform grids is 1.435, 1.383, "
        "1.363, 1.353, 1.347 at 20^3, 30^3, 40^3, 50^3, 60^3 (`bench_refinement --grid N "
        "--zooms 2 --profiles cut_gaussian`), so part of it is discretisation; R = 1.5 lowers it "
        "at 20^3 (1.406) but "
        "raises it from 30^3 on (1.390, 1.378, 1.376, 1.373): its splits are in the slope, "
        "not at the centre. K at 30^3, zoom 2 (`--ratios 0 --curvatures 0.06,0.04,0.03,0.02`): "
        "focus mean 1.341, 1.328, 1.321, 1.319 with cells x1.02, x1.18, x1.67, x3.55 (below "
        "the 60^3 grid's 1.347 from K = 0.06 on: the rest, about 1.32, is the continuum map's "
        "own anisotropy); the rows below use K = 0.04.\n\n";
  const auto best = largest_reached(rows);
  md << "| profile | largest target zoom without folds, off | with refinement |\n|---|---|---|\n";
  std::vector<std::string> profiles;
  for (const Record& r : rows)
    if (std::find(profiles.begin(), profiles.end(), r.str("profile")) == profiles.end())
      profiles.push_back(r.str("profile"));
  for (const std::string& p : profiles) {
    md << "| " << p << " | " << fmt(best.count({p, "off"}) ? best.at({p, "off"}) : kNaN, 1) << " |";
    const char* sep = " ";
    for (const auto& b : best)
      if (b.first.first == p && b.first.second != "off") {
        double top = 0; // the largest target zoom measured with this criterion
        for (const Record& r : rows)
          if (r.str("profile") == p && criterion_label(r) == b.first.second)
            top = std::max(top, r.num("target_zoom"));
        md << sep << fmt(b.second, 1) << " (" << b.first.second;
        if (top > b.second || top < 3) md << "; measured up to zoom " << fmt(top, 1);
        md << ")";
        sep = "; ";
      }
    md << " |\n";
  }
  // zoom 2: the focus mean and the cell count with refinement against without
  md << "\nAt target zoom 2, focus s1/s3 mean and cells with refinement against without:";
  const char* sep = " ";
  for (const Record& on : rows) {
    if (criterion_label(on) == "off" || on.num("target_zoom") != 2 || !on.ok()) continue;
    for (const Record& off : rows)
      if (off.str("profile") == on.str("profile") && criterion_label(off) == "off" &&
          off.num("target_zoom") == 2 && off.ok()) {
        md << sep << on.str("profile") << " " << criterion_label(on) << " "
           << fmt(off.num("focus_mean")) << " -> " << fmt(on.num("focus_mean")) << " ("
           << fmt(100 * (on.num("focus_mean") / off.num("focus_mean") - 1), 1) << "%, cells x"
           << fmt(on.num("cells") / off.num("cells"), 2) << ", final run's time x"
           << fmt(on.num("time_s") / off.num("time_s"), 1) << ")";
        sep = "; ";
      }
  }
  md << ".\n";
  md << "\n| profile | target zoom | criterion | H | zoom | cells | rounds | iter | focus mean | "
        "transition mean | context mean | inverted t / o | time s | search s |\n"
     << "|---|---|---|---|---|---|---|---|---|---|---|---|---|---|\n";
  for (const Record& r : rows) {
    md << "| " << r.str("profile") << " | " << fmt(r.num("target_zoom"), 1) << " | "
       << criterion_label(r) << " | ";
    if (!r.ok()) {
      md << r.str("status") << reached_note(r) << " | | | | | | | | | | "
         << fmt(r.num("search_s"), 1) << " |\n";
      continue;
    }
    md << fmt(r.num("H")) << " | " << fmt(r.num("zoom")) << " | " << r.str("cells") << " | "
       << r.str("rounds") << (r.num("cap") > 0 ? "*" : "") << " | " << r.str("iterations") << " | "
       << fmt(r.num("focus_mean")) << " | " << fmt(r.num("transition_mean")) << " | "
       << fmt(r.num("context_mean")) << " | " << r.str("inverted_texture") << " / "
       << r.str("inverted_output") << " | " << fmt(r.num("time_s"), 2) << " | "
       << fmt(r.num("search_s"), 1) << " |\n";
  }
  md << "\n*cells: of the mesh the result is on; rounds: refinement rounds of the final run (* "
        "stopped by the cell cap); focus / transition / context: s1/s3 means by output position; "
        "time: the final run with its refinement, search: the whole zoom search, both "
        "wall-clock seconds on a shared 2-core machine at load 5-8 (two benches at once); the "
        "K rows were measured in another session, at load about 10, so their time ratios to the "
        "off rows are overstated (in one process at that load, zoom 2: off 1.56 s, K 9.64 s).*\n\n";
}

} // namespace results
