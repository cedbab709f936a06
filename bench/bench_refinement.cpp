// Refinement of over-stretched cells (refinement.h, issue 13) on and off, at the same measured
// centre zoom.
//
// The reference set-up of bench_compare: unit box, a grid of n^3 vertices (30^3; 12^3 with
// --quick), a sphere lens of r = 0.3 at the centre. For each profile and target zoom (2, 3, 4)
// the 4D lens's height is searched by `magnification(m)` (tolerance 1%), without refinement and
// with `refinement_stretch_ratio(R)` for each R asked and with `refinement_curvature(K)` alone
// for each K asked (each trial of the search refines for its own heights). Per row: cells of the
// mesh the result was computed on, flattening iterations, focus / transition / context s1/s3 mean
// by output position, inverted cells in texture / output, the final run's time and the whole
// search's.
//
// usage: bench_refinement [--quick] [--csv DIR] [--ratios R1,R2,..] [--curvatures K1,..]
//                         [--zooms Z1,..] [--profiles NAME,..] [--grid N]
//   --quick:   12^3 grid, zoom 2 and 3, cut_gaussian and smooth_bump, R = 1.5, K = 0.04 (ctest)
//   --csv DIR: also write the table as DIR/refinement.csv
//   --grid N:  an N^3 grid instead (the discretisation share of the focus figures: the focus
//              mean of the unrefined mesh at 20, 30, 40, 50, 60 with --ratios 0 --curvatures 0)
#include <CGAL_Lens4D/grid_tetrahedralization.h>
#include <CGAL_Lens4D/magnify.h>

#include <chrono>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <sstream>
#include <string>
#include <vector>

namespace L4 = CGAL::Lens4D;
namespace P = CGAL::Lens4D::parameters;

namespace {

const L4::Sphere_lens_3 kLens(L4::Point_3(0.5, 0.5, 0.5), 0.3);
constexpr double kTolerance = 0.01; // relative, of the measured centre zoom
constexpr double kCurvature = 0.04; // the curvature criterion's row (refinement_curvature)

struct Row {
  std::string profile, status = "ok", note;
  double target = 0, ratio = 0, curvature = 0, height = 0, zoom = 0;
  std::size_t cells = 0, inv_t = 0, inv_o = 0;
  int iterations = 0, evaluations = 0, rounds = 0;
  bool cap = false;
  double focus = 0, transition = 0, context = 0, time = 0, search = 0;
};

double seconds_since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

// One row; a criterion is (R, K): `refinement_stretch_ratio` R, `refinement_curvature` K (0: off).
Row run(const L4::Tetrahedral_mesh_3& mesh, L4::Lens_profile profile, double target, double ratio,
        double curvature) {
  Row row;
  row.profile = L4::profile_name(profile);
  row.target = target;
  row.ratio = ratio;
  row.curvature = curvature;
  const auto t0 = std::chrono::steady_clock::now();
  try {
    const L4::Magnification_result r = L4::magnify(mesh, kLens,
                                                   P::magnification(target)
                                                       .magnification_tolerance(kTolerance)
                                                       .lens_profile(profile)
                                                       .refinement_stretch_ratio(ratio)
                                                       .refinement_curvature(curvature));
    row.search = seconds_since(t0);
    const L4::Distortion_report& d = r.distortion;
    row.height = r.lens_heights.at(0);
    row.zoom = r.centre_magnification();
    row.cells = r.mesh_computed_on(mesh).number_of_cells();
    row.iterations = r.flattening.iterations;
    row.evaluations = r.magnification_evaluations;
    row.rounds = r.refinement.rounds;
    row.cap = r.refinement.reached_cap;
    row.focus = d.lenses.at(0).focus.distortion_mean;
    row.transition = d.lenses.at(0).transition.distortion_mean;
    row.context = d.context.distortion_mean;
    row.inv_t = d.inverted_in_texture;
    row.inv_o = d.inverted_in_output;
    row.time = r.times.total;
  } catch (const L4::Error& e) {
    row.search = seconds_since(t0);
    row.status = e.code() == L4::Error_code::MAGNIFICATION_OUT_OF_REACH ? "out of reach" : "failed";
    row.note = e.what();
    for (char& c : row.note)
      if (c == '\n') c = ' ';
  }
  return row;
}

void print_row(const Row& r) {
  char ratio[16] = "off", curvature[16] = "off";
  if (r.ratio > 0) std::snprintf(ratio, sizeof ratio, "%.2f", r.ratio);
  if (r.curvature > 0) std::snprintf(curvature, sizeof curvature, "%.3f", r.curvature);
  if (r.status != "ok") {
    std::printf("%-14s %4.1f %5s %5s  %s (%.1f s): %.160s\n", r.profile.c_str(), r.target, ratio,
                curvature, r.status.c_str(), r.search, r.note.c_str());
    return;
  }
  std::printf(
      "%-14s %4.1f %5s %5s %6.3f %6.3f %8zu %3d%s %4d %6.3f %6.3f %6.3f %5zu %5zu %7.2f %7.1f "
      "%3d\n",
      r.profile.c_str(), r.target, ratio, curvature, r.height, r.zoom, r.cells, r.rounds,
      r.cap ? "*" : " ", r.iterations, r.focus, r.transition, r.context, r.inv_t, r.inv_o, r.time,
      r.search, r.evaluations);
}

void csv_row(std::ostream& s, const Row& r) {
  s << r.profile << "," << r.target << "," << r.ratio << "," << r.curvature << ",\"" << r.status
    << "\"," << r.height << "," << r.zoom << "," << r.cells << "," << r.rounds << "," << r.cap
    << "," << r.iterations << "," << r.focus << "," << r.transition << "," << r.context << ","
    << r.inv_t << "," << r.inv_o << "," << r.time << "," << r.search << "," << r.evaluations
    << ",\"" << r.note << "\"\n";
}

std::vector<std::string> split(const std::string& s) {
  std::vector<std::string> out;
  std::stringstream in(s);
  std::string item;
  while (std::getline(in, item, ','))
    out.push_back(item);
  return out;
}

struct Bench_refinement_options {
  bool quick = false;
  int grid = 0; // vertices per axis (0: 30, 12 with --quick)
  std::string csv_dir;
  std::vector<double> ratios, curvatures, zooms;
  std::vector<L4::Lens_profile> profiles;
};

bool parse(int argc, char** argv, Bench_refinement_options& o) {
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    const bool has_value = i + 1 < argc;
    if (a == "--quick")
      o.quick = true;
    else if (a == "--csv" && has_value)
      o.csv_dir = argv[++i];
    else if (a == "--grid" && has_value)
      o.grid = std::stoi(argv[++i]);
    else if (a == "--ratios" && has_value)
      for (const std::string& x : split(argv[++i]))
        o.ratios.push_back(std::stod(x));
    else if (a == "--curvatures" && has_value)
      for (const std::string& x : split(argv[++i]))
        o.curvatures.push_back(std::stod(x));
    else if (a == "--zooms" && has_value)
      for (const std::string& x : split(argv[++i]))
        o.zooms.push_back(std::stod(x));
    else if (a == "--profiles" && has_value)
      for (const std::string& x : split(argv[++i]))
        o.profiles.push_back(L4::profile_from_name(x));
    else {
      std::fprintf(stderr, "usage: bench_refinement [--quick] [--csv DIR] [--ratios R1,..] "
                           "[--curvatures K1,..] [--zooms Z1,..] [--profiles NAME,..] "
                           "[--grid N]\n");
      return false;
    }
  }
  using L = L4::Lens_profile;
  if (o.ratios.empty()) o.ratios = {1.5};
  if (o.curvatures.empty()) o.curvatures = {kCurvature};
  if (o.zooms.empty())
    o.zooms = o.quick ? std::vector<double>{2.0, 3.0} : std::vector<double>{2.0, 3.0, 4.0};
  if (o.profiles.empty())
    o.profiles = o.quick ? std::vector<L>{L::CUT_GAUSSIAN, L::SMOOTH_BUMP}
                         : std::vector<L>{L::SMOOTH_BUMP, L::CUT_GAUSSIAN, L::SPHERICAL_CAP,
                                          L::PLATEAU, L::PAPER};
  return true;
}

} // namespace

int main(int argc, char** argv) {
  Bench_refinement_options o;
  try {
    if (!parse(argc, argv, o)) return 2;
    const int n = o.grid > 1 ? o.grid : o.quick ? 12 : 30;
    const L4::Tetrahedral_mesh_3 mesh =
        L4::make_grid_tetrahedral_mesh({0, 0, 0}, {1, 1, 1}, n, n, n);
    std::unique_ptr<std::ofstream> csv;
    if (!o.csv_dir.empty()) {
      std::error_code ec;
      std::filesystem::create_directories(o.csv_dir, ec);
      csv = std::make_unique<std::ofstream>(o.csv_dir + "/refinement.csv");
      if (!*csv) throw L4::Error(L4::Error_code::IO_ERROR, "cannot write into " + o.csv_dir);
      *csv << "# bench_refinement: " << n << "^3 grid, unit box, sphere r = 0.3 at the centre\n"
           << "profile,target_zoom,ratio,curvature,status,H,zoom,cells,rounds,cap,iterations,focus_"
              "mean,"
              "transition_mean,context_mean,inverted_texture,inverted_output,time_s,search_s,"
              "evaluations,note\n";
    }
    std::printf("== Refinement of stretched cells: %d^3 grid (%zu cells), unit box, sphere r = "
                "0.3 at the centre; s1/s3 means by output region ==\n",
                n, mesh.number_of_cells());
    std::printf("%-14s %4s %5s %5s %6s %6s %8s %4s %4s %6s %6s %6s %5s %5s %7s %7s %3s\n",
                "profile", "zoom", "R", "K", "H", "zoom", "cells", "rnd", "iter", "foc.mn", "tr.mn",
                "ctx.mn", "inv.t", "inv.o", "time", "search", "ev");
    for (L4::Lens_profile p : o.profiles)
      for (double z : o.zooms) {
        std::vector<std::pair<double, double>> criteria = {{0.0, 0.0}};
        for (double R : o.ratios)
          if (R > 0) criteria.emplace_back(R, 0.0);
        for (double K : o.curvatures)
          if (K > 0) criteria.emplace_back(0.0, K);
        for (const auto& RK : criteria) {
          const Row row = run(mesh, p, z, RK.first, RK.second);
          print_row(row);
          std::fflush(stdout);
          if (csv) csv_row(*csv, row);
        }
      }
    std::printf("(R: refinement_stretch_ratio, K: refinement_curvature, off: no refinement; zoom: "
                "centre magnification "
                "reached within %.0f%%; cells: of the mesh the result is on; rnd: refinement "
                "rounds of the final run, * when stopped by the cell cap (4x); iter: flattening "
                "iterations; time: final run incl. refinement (s); search: whole zoom search (s); "
                "ev: runs of the search)\n",
                100 * kTolerance);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "bench_refinement: %s\n", e.what());
    return 1;
  }
  return 0;
}
