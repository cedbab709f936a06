// Copyright (c) 2026 CGAL_Lens4D developers.
// SPDX-License-Identifier: LGPL-3.0-or-later
//
// bench_surface: the polycube lens on surface-only meshes (issue 12). For man.off, armadillo.off
// and elephant.off (CGAL demo data) at two cover resolutions: stage times (cover with vertex
// location, support restriction, magnify, carry, measure), peak memory, and the side-by-side
// table at the same focus area zoom: polycube cover, bounding-box cover, radial fisheye and ARAP
// editing (focus and context sigma1/sigma2, area zoom, landmark ratio change, flips, time).
//   bench_surface [--quick] [--csv DIR]      (meshes from LENS4D_MESH_DIR or ./data/meshes)

#include "bench_options.h"

#include <CGAL_Lens4D/IO/surface_io.h>
#include <CGAL_Lens4D/surface_comparison.h>

#include <chrono>
#include <cstdlib>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <sstream>

namespace L4 = CGAL::Lens4D;

namespace {

double peak_rss_mb() {
  std::ifstream in("/proc/self/status");
  std::string line;
  while (std::getline(in, line))
    if (line.rfind("VmHWM:", 0) == 0) return std::atof(line.c_str() + 6) / 1024.0;
  return 0;
}

struct Model {
  const char* file;
  double radius_fraction; // of the height
};

std::ostringstream csv;

void row(const std::string& model, int res, const char* method, const L4::Surface_measures& m,
         double seconds) {
  std::cout << std::left << std::setw(14) << model << std::setw(5) << res << std::setw(10) << method
            << std::right << std::fixed << std::setprecision(3) << std::setw(8) << m.focus_area_zoom
            << std::setw(8) << m.focus_distortion_mean << std::setw(8) << m.context_distortion_mean
            << std::setw(8) << m.context_distortion_max << std::setw(9)
            << 100 * m.landmarks.ratio_change() << std::setw(6) << m.flipped_triangles
            << std::setw(8) << m.self_intersections_after - m.self_intersections_before
            << std::setw(8) << seconds << "\n";
  csv << model << "," << res << "," << method << "," << m.focus_area_zoom << ","
      << m.focus_distortion_mean << "," << m.context_distortion_mean << ","
      << m.context_distortion_max << "," << m.landmarks.ratio_change() << "," << m.flipped_triangles
      << "," << seconds << "\n";
}

void failed(const std::string& model, int res, const char* method, const L4::Error& e) {
  std::cout << std::left << std::setw(14) << model << std::setw(5) << res << std::setw(10) << method
            << "  not reached: " << std::string(e.what()).substr(0, 90) << "\n";
}

} // namespace

int main(int argc, char** argv) {
  Bench_options opt;
  if (!parse_bench_options(argc, argv, "bench_surface", opt)) return 2;
  const char* env = std::getenv("LENS4D_MESH_DIR");
  const std::string dir = env ? env : "data/meshes";
  const Model models[] = {{"man.off", 0.12}, {"armadillo.off", 0.2}, {"elephant.off", 0.2}};
  const double zoom = 1.5, f = 0.5;
  std::cout << "focus area zoom " << zoom << ", focus patch d < " << f
            << ", lens at the top of each model (top_of_surface_lens), plateau profile, 4 layers\n";
  std::cout << "model         res  method       zoom  focus   ctx-mean ctx-max ratio%  flip  "
               "+selfX    time\n";
  std::ostringstream stages;
  for (const Model& model : models) {
    L4::Surface_file_3 file;
    try {
      file = L4::Surface_file_3::read(dir + "/" + model.file);
    } catch (const L4::Error& e) {
      std::cout << model.file << ": skipped (" << e.what() << ")\n";
      continue;
    }
    const L4::Triangle_surface_3& s = file.surface();
    const L4::Sphere_lens_3 lens = L4::top_of_surface_lens(s, 0.07, model.radius_fraction);
    auto lens_np =
        L4::parameters::focus_zoom(zoom).focus_fraction(f).lens_profile(L4::Lens_profile::PLATEAU);
    for (int res : {32, 48}) {
      if (opt.quick && res != 32) continue;
      auto cover_np = L4::parameters::polycube_resolution(res).polycube_layers(4);
      for (int box = 0; box < 2; ++box) {
        const auto t0 = std::chrono::steady_clock::now();
        const L4::Polycube_cover_3 c =
            box ? L4::make_bounding_box_cover(s, cover_np) : L4::make_polycube_cover(s, cover_np);
        const double cover_s =
            std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
        const char* method = box ? "bbox" : "polycube";
        try {
          const L4::Surface_magnification_result r = L4::magnify_surface(s, c, lens, lens_np);
          row(model.file, res, method, r.measures, cover_s + r.times.total);
          stages << std::left << std::setw(14) << model.file << std::setw(5) << res << std::setw(10)
                 << method << std::right << std::fixed << std::setprecision(3) << std::setw(8)
                 << cover_s << std::setw(9) << r.times.restrict << std::setw(9) << r.times.magnify
                 << std::setw(8) << r.times.carry << std::setw(9) << r.times.measure << std::setw(5)
                 << r.zoom_evaluations << std::setw(9) << c.mesh.cells.size() << std::setw(9)
                 << r.support_mesh.cells.size() << std::setw(9) << std::setprecision(1)
                 << peak_rss_mb() << "\n";
        } catch (const L4::Error& e) {
          failed(model.file, res, method, e);
        }
      }
    }
    try {
      const L4::Surface_comparison_result fish = L4::fisheye_at_focus_zoom(s, lens, zoom, f);
      row(model.file, 0, "fisheye", fish.measures, fish.seconds);
    } catch (const L4::Error& e) {
      failed(model.file, 0, "fisheye", e);
    }
    if (opt.quick) continue;
    try {
      const L4::Surface_comparison_result arap = L4::arap_at_focus_zoom(s, lens, zoom, f);
      row(model.file, 0, "ARAP", arap.measures, arap.seconds);
    } catch (const L4::Error& e) {
      failed(model.file, 0, "ARAP", e);
    }
  }
  std::cout << "\nstage times (s; cover includes locating the vertices), core runs of the zoom "
               "search, cells, peak RSS (MB, cumulative)\n"
            << "model         res  cover        cover restrict  magnify   carry  measure runs"
               "    cells  support  peakRSS\n"
            << stages.str();
  if (!opt.csv_dir.empty()) {
    std::ofstream out(opt.csv_dir + "/bench_surface.csv");
    out << "model,resolution,method,area_zoom,focus_sigma,context_sigma_mean,context_sigma_max,"
           "ratio_change,flipped,seconds\n"
        << csv.str();
  }
  return 0;
}
