// Solid models (issue 11): TetGen against Mesh_3 on closed surfaces of CGAL's demo data at
// comparable cell counts (time, cells, shape), what the mesher does to the magnification on the
// same lens, and the paper's Table 1 Melon and Kiwi rows with real solid models.
//
// usage: bench_solid [--quick] [--csv DIR]      (single thread; times are wall clock)
#include "bench_options.h"
#include "paper_table1.h"

#include <CGAL_Lens4D/magnify.h>
#include <CGAL_Lens4D/solid_mesh.h>
#include <CGAL_Lens4D/solid_texture.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <string>
#include <vector>

namespace L4 = CGAL::Lens4D;
namespace P = CGAL::Lens4D::parameters;

namespace {

struct Run {
  L4::Tetrahedral_mesh_3 mesh;
  L4::Solid_mesh_statistics stats;
};

Run mesh_with(const L4::Triangle_surface_3& s, L4::Solid_mesher m, double size) {
  Run r;
  // Mesh_3's surface criteria at the scale of the cells (its default facet distance, diagonal /
  // 1000, samples the surface much more finely than TetGen's kept surface)
  r.mesh = L4::make_solid_tetrahedral_mesh(
      s, P::mesher(m).mesh_cell_size(size).mesh_facet_distance(size / 10), &r.stats);
  return r;
}

// A lens inside the model: at its deepest mesh vertex (farthest from the surface vertices), of
// radius 0.8 x that depth, so that every model gets a lens that fits in it.
L4::Sphere_lens_3 inner_lens(const L4::Tetrahedral_mesh_3& m) {
  std::vector<L4::Point_3> surface;
  for (std::size_t i = 0; i < m.points.size(); ++i)
    if (m.is_boundary[i]) surface.push_back(m.points[i]);
  std::size_t best = 0;
  double depth = 0;
  for (std::size_t i = 0; i < m.points.size(); ++i) {
    double d = 1e300;
    for (const L4::Point_3& q : surface)
      d = std::min(d, (m.points[i] - q).norm());
    if (d > depth) {
      depth = d;
      best = i;
    }
  }
  return L4::Sphere_lens_3(m.points[best], 0.8 * depth);
}

void print_run(const char* model, const Run& r, const L4::Magnification_result& z,
               std::ofstream* csv) {
  const auto& q = r.stats.quality;
  const auto& l = z.distortion.lenses[0];
  std::printf("%-10s %-7s %7zu %7zu %8.3f %7.2f %7.2f | %4d %6.3f %6.3f %6.3f %6.3f %4zu\n", model,
              L4::mesher_name(r.stats.mesher), r.stats.vertices, r.stats.cells, r.stats.seconds,
              q.min_dihedral_angle, q.max_radius_edge_ratio, z.flattening.iterations,
              z.centre_magnification(), l.focus.distortion_mean, l.transition.distortion_mean,
              z.distortion.context.distortion_mean, z.distortion.inverted_in_output);
  if (csv)
    *csv << model << "," << L4::mesher_name(r.stats.mesher) << "," << r.stats.vertices << ","
         << r.stats.cells << "," << r.stats.seconds << "," << q.min_dihedral_angle << ","
         << q.max_radius_edge_ratio << "," << z.flattening.iterations << ","
         << z.centre_magnification() << "," << l.focus.distortion_mean << ","
         << l.transition.distortion_mean << "," << z.distortion.context.distortion_mean << ","
         << z.distortion.inverted_in_output << "\n";
}

void compare_meshers(const std::vector<std::string>& models, bool quick, const std::string& dir) {
  std::printf("== TetGen (surface kept) vs Mesh_3 at comparable cell counts; the same lens "
              "(at the deepest vertex, r = 0.8 depth, H = r, cut_gaussian) ==\n");
  std::printf("%-10s %-7s %7s %7s %8s %7s %7s | %4s %6s %6s %6s %6s %4s\n", "model", "mesher",
              "verts", "cells", "mesh s", "min dih", "max r/e", "it", "zoom", "focus", "trans",
              "ctx", "inv");
  std::ofstream csv;
  if (!dir.empty()) {
    csv.open(dir + "/bench_solid_meshers.csv");
    csv << "model,mesher,vertices,cells,mesh_seconds,min_dihedral,max_radius_edge,iterations,"
           "zoom,focus_distortion,transition_distortion,context_distortion,inverted\n";
  }
  for (const std::string& name : models) {
    const L4::Triangle_surface_3 s =
        L4::read_closed_surface(LENS4D_DEMO_MESH_DIR "/" + name + ".off");
    const auto box = L4::bounding_box(s.points);
    const double diag = (box.second - box.first).norm();
    const Run t = mesh_with(s, L4::Solid_mesher::TETGEN, diag / (quick ? 10 : 18));
    Run m = mesh_with(s, L4::Solid_mesher::MESH_3, diag / (quick ? 10 : 18));
    // corrections of Mesh_3's size bound towards TetGen's cell count
    for (int k = 0; k < (quick ? 0 : 3); ++k) {
      const double f = std::cbrt(double(m.stats.cells) / double(t.stats.cells));
      if (f > 0.9 && f < 1.1) break;
      m = mesh_with(s, L4::Solid_mesher::MESH_3, m.stats.cell_size * f);
    }
    const L4::Sphere_lens_3 lens = inner_lens(t.mesh);
    for (const Run* r : {&t, static_cast<const Run*>(&m)}) {
      L4::require_lenses_inside(r->mesh, lens);
      print_run(name.c_str(), *r, L4::magnify(r->mesh, lens), dir.empty() ? nullptr : &csv);
    }
  }
}

// A fruit: ellipsoid.off meshed by TetGen with about `vertices` vertices, its texture, a lens on
// the flesh; time = meshing + magnification.
void fruit_row(const char* model, int vertices, bool kiwi, std::ofstream* csv) {
  const L4::Triangle_surface_3 s = L4::read_closed_surface(LENS4D_DEMO_MESH_DIR "/ellipsoid.off");
  const auto box = L4::bounding_box(s.points);
  const L4::Point_3 ext = box.second - box.first;
  double size = ext.norm() / 10;
  Run r;
  for (int k = 0; k < 12; ++k) { // size bound to reach the vertex count (interior ~ size^-3)
    r = mesh_with(s, L4::Solid_mesher::TETGEN, size);
    const double surface = double(s.points.size());
    const double ratio = (double(r.stats.vertices) - surface) / (vertices - surface);
    if (std::abs(double(r.stats.vertices) / vertices - 1) < 0.03) break;
    size *= std::cbrt(std::max(0.3, std::min(3.0, ratio)));
  }
  const auto t0 = std::chrono::steady_clock::now();
  const L4::Mesh_validity_report rep = L4::check_tetrahedral_mesh(r.mesh);
  const L4::Sphere_lens_3 lens(
      box.first + L4::Point_3(0.5, kiwi ? 0.7 : 0.68, 0.5).cwiseProduct(ext), 0.3 * ext.minCoeff());
  const L4::Magnification_result z = L4::magnify(
      r.mesh, lens, P::lens_profile(L4::Lens_profile::PLATEAU).lens_height(lens.radius()));
  const double seconds =
      r.stats.seconds +
      std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  const double dist = z.distortion.all.distortion_mean - 1.0;
  std::printf("%-8s %6zu %8.3f %8.3f %6.3f %4zu %s | paper ", model, r.stats.vertices, seconds,
              dist, z.centre_magnification(), z.distortion.inverted_in_output,
              rep.is_valid() ? "" : "INVALID");
  for (const Paper_row& p : kPaper)
    if (std::string(p.model) == model)
      std::printf("%s v %.1f s %.2f\n", p.vertices, p.seconds, p.distortion);
  if (csv)
    *csv << model << "," << r.stats.vertices << "," << seconds << "," << dist << ","
         << z.centre_magnification() << "\n";
}

// Paper Fig. 5: do the focus seeds keep their relative positions? Seed distances after / before
// over the pairs of seeds centred in the focus (d < 0.5): median (the common scale) and spread
// (largest relative deviation from it), against the centre zoom, for two profiles.
void seed_spread(bool quick) {
  const L4::Triangle_surface_3 s = L4::read_closed_surface(LENS4D_DEMO_MESH_DIR "/ellipsoid.off");
  const auto box = L4::bounding_box(s.points);
  const L4::Point_3 ext = box.second - box.first;
  const Run run = mesh_with(s, L4::Solid_mesher::TETGEN, ext.norm() / (quick ? 24 : 50));
  const L4::Watermelon_texture_3 melon(box.first, box.second, 1);
  const L4::Sphere_lens_3 lens(box.first + L4::Point_3(0.5, 0.68, 0.5).cwiseProduct(ext),
                               0.3 * ext.minCoeff());
  std::printf("\n== Focus seeds of the watermelon (%zu vertices, lens r = 0.3 smallest side): "
              "seed distance scale and spread against the zoom ==\n",
              run.stats.vertices);
  std::printf("%-14s %5s %7s %7s %7s %5s %5s\n", "profile", "H/r", "zoom", "scale", "spread",
              "seeds", "lost");
  for (const L4::Lens_profile p : {L4::Lens_profile::SPHERICAL_CAP, L4::Lens_profile::PLATEAU})
    for (const double h : {0.5, 0.9, 1.0, 1.4}) {
      const L4::Magnification_result r =
          L4::magnify(run.mesh, lens, P::lens_profile(p).lens_height(h * lens.radius()));
      const auto tracks =
          L4::track_seeds(melon, run.mesh.cells, r.texture, r.points, r.centre_magnification());
      std::vector<const L4::Seed_track*> focus;
      int lost = 0;
      for (const auto& t : tracks)
        if (lens.normalized_distance(t.before) < 0.5) {
          focus.push_back(&t);
          lost += !(t.located && t.samples > 0 && t.components == 1);
        }
      std::vector<double> ratio;
      for (std::size_t i = 0; i < focus.size(); ++i)
        for (std::size_t j = i + 1; j < focus.size(); ++j)
          ratio.push_back((focus[i]->after - focus[j]->after).norm() /
                          (focus[i]->before - focus[j]->before).norm());
      if (ratio.empty()) continue;
      std::sort(ratio.begin(), ratio.end());
      const double scale = ratio[ratio.size() / 2];
      std::printf("%-14s %5.2f %7.3f %7.3f %7.3f %5zu %5d\n", L4::profile_name(p), h,
                  r.centre_magnification(), scale,
                  std::max(scale / ratio.front() - 1, ratio.back() / scale - 1), focus.size(),
                  lost);
    }
}

} // namespace

int main(int argc, char** argv) {
  Bench_options o;
  if (!parse_bench_options(argc, argv, "bench_solid", o)) return 2;
  try {
    compare_meshers(o.quick ? std::vector<std::string>{"blobby"}
                            : std::vector<std::string>{"elephant", "blobby", "knot"},
                    o.quick, o.csv_dir);
    std::printf("\n== Table 1, solid models: ellipsoid.off meshed by TetGen, watermelon / kiwi "
                "texture, plateau lens r = 0.3 smallest side, H = r; time = TetGen + magnify, "
                "distortion = mean s1/s3 - 1 over all cells (the paper does not define its "
                "figure; paper: 3 GHz Pentium IV) ==\n");
    std::printf("%-8s %6s %8s %8s %6s %4s | %s\n", "model", "#V", "time s", "dist", "zoom", "inv",
                "paper");
    std::ofstream csv;
    if (!o.csv_dir.empty()) {
      csv.open(o.csv_dir + "/bench_solid_table1.csv");
      csv << "model,vertices,seconds,distortion,zoom\n";
    }
    fruit_row("Melon", 600, false, o.csv_dir.empty() ? nullptr : &csv);
    fruit_row("Kiwi", 880, true, o.csv_dir.empty() ? nullptr : &csv);
    seed_spread(o.quick);
  } catch (const L4::Error& e) {
    std::fprintf(stderr, "bench_solid: %s\n", e.what());
    return 1;
  }
  return 0;
}
