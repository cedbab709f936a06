// The frontier section of doc/results.md: each configuration's largest load next to the
// continuum bound of radial maps, at each zoom (from bench_distortion_bar's frontier.csv).
#include "results_support.h"

#include <set>

namespace results {

namespace {

struct Frontier_point {
  double bound = kNaN;
  std::vector<const Record*> rows;
};

// One table per zoom: the four loads, the largest, its ratio to the bound, the binding limit.
void frontier_table(double z, const Frontier_point& p, std::ostringstream& md) {
  md << "### Zoom " << fmt(z, 1) << ": continuum bound of radial maps " << fmt(p.bound) << "\n\n"
     << "| configuration | zoom reached | focus mean | transition max | context mean | worst "
        "cell | **largest load** | x bound | binding limit |\n"
     << "|---|---|---|---|---|---|---|---|---|\n"
     << "| *ideal radial map (continuum bound)* | " << fmt(z, 2) << " | | | | | **" << fmt(p.bound)
     << "** | 1.00 | every limit at once |\n";
  for (const Record* r : p.rows) {
    md << "| " << r->str("label") << " | ";
    if (r->str("status") != "ok") {
      md << r->str("status") << " | | | | | | | |\n";
      continue;
    }
    md << fmt(r->num("zoom")) << " | " << fmt(r->num("load_focus_mean"), 2) << " | "
       << fmt(r->num("load_transition_max"), 2) << " | " << fmt(r->num("load_context_mean"), 2)
       << " | " << fmt(r->num("load_worst"), 2) << " | **" << fmt(r->num("load"), 2) << "** | "
       << fmt(r->num("load") / p.bound, 1) << " | " << r->str("binding") << " |\n";
  }
  md << "\n";
}

} // namespace

void frontier_section(const std::string& data, const std::string& doc, std::ostringstream& md) {
  {
    std::ifstream test(data + "/frontier.csv");
    if (!test) return;
  }
  const std::vector<Record> rows = read_csv(data + "/frontier.csv");
  std::map<double, Frontier_point> by_zoom;
  std::vector<std::string> methods;
  std::map<std::string, std::string> label_of;
  for (const Record& r : rows) {
    Frontier_point& p = by_zoom[r.num("target_zoom")];
    p.bound = r.num("bound");
    p.rows.push_back(&r);
    if (!label_of.count(r.str("method"))) {
      methods.push_back(r.str("method"));
      label_of[r.str("method")] = r.str("label");
    }
  }
  if (by_zoom.empty()) return;
  md << "## The frontier: how far each lens is from the best possible\n\n"
     << "*From `bench/bench_distortion_bar` (regenerate this section alone: "
        "`build/bench/bench_distortion_bar --csv doc/results_data --frontier-only`, then "
        "`make_results`).* Every configuration of the comparison above (the 4D lens's profiles "
        "and weights, the classical lenses), run again at each zoom, with each of its four "
        "figures turned into a load (figure - 1) / (limit - 1) with the limits of the bar (focus "
        "mean 1.10, transition max 1.6, context mean 1.03, worst cell 0.7 x the fisheye's 2.308 "
        "at zoom 2; the same limits at every zoom, so that loads compare across zooms). The "
        "*continuum bound* is the smallest largest load that any radially symmetric map can "
        "have at that zoom (the exact knapsack of the bar section, with the log zoom to remove "
        "being log z and the core ending at the measuring ball's output radius 0.1 R z): a lens "
        "cannot go below it, and its ratio to it says how far it is from the best possible. "
        "The binding limit is the figure that sets the largest load: the trade-off the lens "
        "takes (the four loads of a lens that balances them are equal, as at the bound).\n\n";
  for (const auto& zp : by_zoom)
    frontier_table(zp.first, zp.second, md);

  // the picture: largest load against zoom, the bound as a black line
  const std::vector<std::pair<std::string, L4::Rgb_colour>> plotted = {
      {"4d_default", {200, 30, 30}},        {"4d_smooth_bump", {240, 130, 20}},
      {"4d_spherical_cap", {150, 60, 170}}, {"4d_plateau", {200, 90, 150}},
      {"4d_paper_profile", {140, 110, 60}}, {"lamar_linear", {20, 90, 200}},
      {"lamar_cubic", {0, 160, 180}},       {"fisheye", {40, 150, 40}}};
  std::vector<double> zooms;
  for (const auto& zp : by_zoom)
    zooms.push_back(zp.first);
  std::vector<Series> series;
  Series bound;
  bound.label = "continuum bound";
  bound.colour = kBlack;
  bound.marker = 0;
  for (const auto& zp : by_zoom)
    bound.points.push_back({zp.first, zp.second.bound});
  series.push_back(bound);
  for (const auto& pc : plotted) {
    if (!label_of.count(pc.first)) continue;
    Series s;
    s.label = short_label(pc.first, label_of[pc.first]);
    s.colour = pc.second;
    s.marker = pc.first.compare(0, 3, "4d_") == 0 ? 0 : 1;
    for (const auto& zp : by_zoom) {
      double y = kNaN;
      for (const Record* r : zp.second.rows)
        if (r->str("method") == pc.first && r->str("status") == "ok") y = r->num("load");
      s.points.push_back({zp.first, y});
    }
    series.push_back(s);
  }
  if (zooms.size() >= 2) {
    const L4::Rgb_image p = plot("Largest load against zoom", "largest load", series, zooms);
    const L4::Rgb_image fig = L4::vconcat({p, legend(series, std::max(p.width, 900))}, 0, kWhite);
    L4::write_png(fig, doc + "/images/results_frontier.png");
    md << "![the frontier](images/results_frontier.png)\n\n*The largest load of each lens "
          "(squares: 4D profiles; diamonds: classical lenses) against the measured centre zoom; "
          "black: the continuum bound of radial maps, which no radial map can go below. A "
          "missing point is a zoom out of reach without folds.*\n\n";
  }
}

} // namespace results
