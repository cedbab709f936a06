// The 4D lens against the lenses users would pick instead, at the same *measured* zoom.
//
// Unit box, a grid of n^3 vertices (30^3; 12^3 with --quick), a sphere ROI of r = 0.3 at the
// centre. For each target zoom (1.5, 2, 3) one table: the 4D lens in its default set-up
// (cut Gaussian of width 1, texture transfer, FEM Laplacian, cotangent flattening) and with one
// factor changed at a time (profile, no transfer, the paper's Laplacian, each flattening weight),
// its height found by `magnification(m)`; then LaMar et al.'s lens (linear and cubic border, r_f =
// r/2) and the Sarkar-Brown fisheye, their parameter found by `match_centre_magnification()`. All
// are measured by the same `measure_distortion` with the regions of the sphere (r, centre), by
// output position, and the same centre zoom (volume ratio of the texture ball d < 0.1).
//
// Last, the slice-preserving mode (preserved_axis z, with the sphere's heights and with a
// cylinder's) next to the 3D lens at the same in-plane centre zoom: in-plane s1/s2 per region.
//
// usage: bench_compare [--quick] [--csv DIR] [--slice-only]
//   --quick:   12^3 grid, zoom 2 only (for the test suite)
//   --csv DIR: also write every table as CSV into DIR (created if needed), and slices z = 0.5 of
//              the distortion field at zoom 2 for doc/results.md (bench/make_results).
//   --slice-only: the slice-mode table alone (slice_mode.csv with --csv)
#include "bench_configs.h"
#include "bench_options.h"
#include "paper_table1.h"

#include <CGAL_Lens4D/comparison_lenses.h>
#include <CGAL_Lens4D/grid_tetrahedralization.h>
#include <CGAL_Lens4D/magnify.h>
#include <CGAL_Lens4D/volume_lens.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <memory>
#include <sstream>
#include <string>
#include <vector>

namespace L4 = CGAL::Lens4D;
namespace P = CGAL::Lens4D::parameters;

namespace {

using bench::kCentre;
using bench::kRadius;
const L4::Sphere_lens_3 kLens(kCentre, kRadius);
constexpr double k4dTolerance = 0.01; // relative, of the measured centre zoom

/// One row of a comparison table.
struct Row {
  std::string method, label, family; // family: "4d" or "classical"
  std::string status = "ok";         // "ok", "out of reach", "failed"
  std::string note;
  std::string param_name;
  double param = 0, zoom = 0;
  double focus_mean = 0, focus_max = 0, tr_mean = 0, tr_max = 0, ctx_mean = 0, ctx_max = 0;
  double focus_tex_mean = 0, focus_tex_max = 0, all_mean = 0, ctx_disp = 0;
  std::size_t inv_t = 0, inv_o = 0;
  int iterations = -1; // -1: no flattening
  double time = 0, search = 0;
  int evaluations = 0;
};

void fill(Row& row, const L4::Distortion_report& d) {
  const L4::Lens_statistics& l = d.lenses.at(0);
  row.zoom = l.centre_magnification;
  row.focus_mean = l.focus.distortion_mean;
  row.focus_max = l.focus.distortion_max;
  row.tr_mean = l.transition.distortion_mean;
  row.tr_max = l.transition.distortion_max;
  row.ctx_mean = d.context.distortion_mean;
  row.ctx_max = d.context.distortion_max;
  row.focus_tex_mean = l.focus_by_texture.distortion_mean;
  row.focus_tex_max = l.focus_by_texture.distortion_max;
  row.all_mean = d.all.distortion_mean;
  row.ctx_disp = d.max_context_displacement;
  row.inv_t = d.inverted_in_texture;
  row.inv_o = d.inverted_in_output;
}

double seconds_since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

std::string one_line(std::string s) { // for a table note
  for (char& c : s)
    if (c == '\n') c = ' ';
  return s;
}

std::string quoted(const std::string& s) { // a CSV field (RFC 4180)
  std::string q = "\"";
  for (char c : s)
    q += c == '"' ? std::string("\"\"") : std::string(1, c);
  return q + "\"";
}

using bench::Config;
using bench::configs;

Row run_4d(const L4::Tetrahedral_mesh_3& mesh, const Config& c, double target,
           L4::Magnification_result* keep) {
  Row row;
  row.method = c.method;
  row.label = c.label;
  row.family = "4d";
  row.param_name = "H";
  const auto t0 = std::chrono::steady_clock::now();
  try {
    L4::Magnification_result r = L4::magnify(mesh, kLens,
                                             P::magnification(target)
                                                 .magnification_tolerance(k4dTolerance)
                                                 .lens_profile(c.profile)
                                                 .texture_transfer(c.transfer)
                                                 .laplacian_weights(c.laplacian)
                                                 .flattening_weights(c.flattening));
    row.search = seconds_since(t0);
    fill(row, r.distortion);
    row.param = r.lens_heights.at(0);
    row.iterations = r.flattening.iterations;
    row.time = r.times.total;
    row.evaluations = r.magnification_evaluations;
    if (keep) *keep = std::move(r);
  } catch (const L4::Error& e) {
    row.search = seconds_since(t0);
    row.status = e.code() == L4::Error_code::MAGNIFICATION_OUT_OF_REACH ? "out of reach" : "failed";
    row.note = one_line(e.what());
  }
  return row;
}

Row run_classical(const L4::Tetrahedral_mesh_3& mesh, const L4::Comparison_lens& lens,
                  const std::string& label, double target, L4::Comparison_result* keep) {
  Row row;
  row.method = lens.name();
  row.label = label;
  row.family = "classical";
  row.param_name = lens.parameter_name();
  const auto t0 = std::chrono::steady_clock::now();
  try {
    L4::Comparison_match m = L4::match_centre_magnification(mesh, lens, target, 0.1, 0.02);
    row.search = seconds_since(t0);
    fill(row, m.result.distortion);
    row.param = m.lens.parameter();
    row.time = m.result.seconds;
    row.evaluations = m.evaluations;
    if (row.inv_t > 0 || row.inv_o > 0) row.status = "out of reach";
    if (keep) *keep = std::move(m.result);
  } catch (const L4::Error& e) {
    row.search = seconds_since(t0);
    row.status = "out of reach";
    row.note = one_line(e.what());
  }
  return row;
}

const char* kCsvHeader =
    "target_zoom,method,label,family,status,param_name,param,zoom,focus_mean,focus_max,"
    "transition_mean,transition_max,context_mean,context_max,context_displacement,"
    "focus_tex_mean,focus_tex_max,all_mean,inverted_texture,inverted_output,iterations,time_s,"
    "search_s,evaluations,note";

void csv_row(std::ostream& s, double target, const Row& r) {
  char buf[1024];
  std::snprintf(buf, sizeof buf,
                "%.3g,%s,%s,%s,%s,%s,%.6g,%.6g,%.6g,%.6g,%.6g,%.6g,%.6g,%.6g,%.6g,%.6g,%.6g,%.6g,"
                "%zu,%zu,%d,%.4g,%.4g,%d,",
                target, r.method.c_str(), quoted(r.label).c_str(), r.family.c_str(),
                quoted(r.status).c_str(), r.param_name.c_str(), r.param, r.zoom, r.focus_mean,
                r.focus_max, r.tr_mean, r.tr_max, r.ctx_mean, r.ctx_max, r.ctx_disp,
                r.focus_tex_mean, r.focus_tex_max, r.all_mean, r.inv_t, r.inv_o, r.iterations,
                r.time, r.search, r.evaluations);
  s << buf << quoted(r.note) << "\n";
}

void print_table(double target, int n, const std::vector<Row>& rows) {
  std::printf("\n== Target centre zoom %.3g: %d^3 grid, unit box, sphere r = 0.3 at the centre; "
              "s1/s3 by output region ==\n",
              target, n);
  std::printf("%-38s %5s %6s %6s %6s %6s %6s %6s %6s %6s %8s %5s %5s %4s %6s %6s\n", "method",
              "par", "value", "zoom", "foc.mn", "foc.mx", "tr.mn", "tr.mx", "ctx.mn", "ctx.mx",
              "ctx.disp", "inv.t", "inv.o", "iter", "time", "search");
  for (const Row& r : rows) {
    if (r.status != "ok" && r.zoom == 0) {
      std::printf("%-38s %s (%.1f s): %.150s\n", r.label.c_str(), r.status.c_str(), r.search,
                  r.note.c_str());
      continue;
    }
    char iter[16] = "-";
    if (r.iterations >= 0) std::snprintf(iter, sizeof iter, "%d", r.iterations);
    std::printf("%-38s %5s %6.3f %6.3f %6.3f %6.3f %6.3f %6.3f %6.3f %6.3f %8.4f %5zu %5zu %4s "
                "%6.2f %6.2f%s\n",
                r.label.c_str(), r.param_name.c_str(), r.param, r.zoom, r.focus_mean, r.focus_max,
                r.tr_mean, r.tr_max, r.ctx_mean, r.ctx_max, r.ctx_disp, r.inv_t, r.inv_o, iter,
                r.time, r.search, r.status == "ok" ? "" : ("  " + r.status).c_str());
  }
}

/// Slice z = 0.5 of the output: per pixel the s1/s3 of the deformed cell containing it and
/// the lens distance |phi - c| / r of what it shows (NaN outside every cell).
void write_slice(const std::string& path, const L4::Tetrahedral_mesh_3& mesh,
                 const std::vector<L4::Point_3>& points, const std::vector<L4::Point_3>& texture,
                 const std::vector<double>& distortion, int pixels) {
  const double h = 1.0 / (pixels - 1);
  const L4::Volume_3 grid = L4::make_volume({{pixels, pixels, 1}}, {{h, h, h}},
                                            Eigen::Vector3d(0, 0, 0.5), L4::Voxel_type::FLOAT32);
  L4::Deformation_3 d;
  d.dims = grid.dims;
  d.voxel_to_world = grid.voxel_to_world;
  d.cells = mesh.cells;
  d.points = points;
  d.texture = texture;
  const L4::Volume_3 dist = L4::cell_values_volume(grid, d, distortion);
  const L4::Volume_3 lens = L4::deformed_lens_distance(grid, d, kLens);
  std::ofstream s(path);
  if (!s) throw L4::Error(L4::Error_code::IO_ERROR, "cannot write " + path);
  s << "# slice z = 0.5 of the output over [0, 1]^2: " << pixels << " x " << pixels
    << " pixels (pixel i, j at x = i / " << pixels - 1 << ", y = j / " << pixels - 1
    << "); one line per field and row j: field, j, values for i = 0 .. " << pixels - 1 << "\n";
  char buf[32];
  for (const auto& field :
       {std::make_pair("distortion", &dist), std::make_pair("lens_distance", &lens)})
    for (int j = 0; j < pixels; ++j) {
      s << field.first << "," << j;
      for (int i = 0; i < pixels; ++i) {
        std::snprintf(buf, sizeof buf, ",%.4g", (*field.second)(i, j, 0));
        s << buf;
      }
      s << "\n";
    }
}

/// The default 4D lens on grids of the paper's sizes (unit box, sphere r = 0.3 at the centre):
/// the solid models (about 600 and 880 vertices) as grids of that many vertices, the volumes as
/// grids of their sizes. Zoom 2 when it is reachable without folds, else H = r.
struct Paper_size {
  const char* model;
  const char* vertices;
  int nx, ny, nz;
};
const Paper_size kPaperSizes[] = {{"Melon (solid model)", "600", 6, 10, 10},
                                  {"Kiwi (solid model)", "880", 8, 10, 11},
                                  {"Fuel", "25^3", 25, 25, 25},
                                  {"Bonsai", "40x20^2", 40, 20, 20},
                                  {"Aneurism, Body, Smoke", "30^3", 30, 30, 30}};

void paper_table(bool quick, const std::vector<Row>& zoom2, const std::string& csv_dir) {
  std::printf("\n== Next to the paper's Table 1 (paper: 3 GHz Pentium IV, 4 GB; here: this "
              "machine, 1 thread; the paper does not define its distortion figure, ours is "
              "mean s1/s3 - 1 over all cells) ==\n");
  std::printf("%-28s %-8s %10s %10s\n", "model", "#V", "paper s", "paper dist");
  for (const Paper_row& p : kPaper)
    std::printf("%-28s %-8s %10.1f %10.2f\n", p.model, p.vertices, p.seconds, p.distortion);
  std::printf("ours, the default 4D lens on grids of the paper's sizes (unit box, r = 0.3):\n");
  std::printf("%-28s %-8s %10s %10s %6s %s\n", "grid", "#V", "time s", "dist", "zoom", "strength");
  std::vector<std::string> lines;
  for (const Paper_size& z : kPaperSizes) {
    if (quick && z.nx * z.ny * z.nz > 1000) continue;
    const L4::Tetrahedral_mesh_3 mesh =
        L4::make_grid_tetrahedral_mesh({0, 0, 0}, {1, 1, 1}, z.nx, z.ny, z.nz);
    L4::Magnification_result r;
    std::string how = "zoom 2";
    try {
      r = L4::magnify(mesh, kLens, P::magnification(2.0).magnification_tolerance(k4dTolerance));
    } catch (const L4::Error& e) {
      if (e.code() != L4::Error_code::MAGNIFICATION_OUT_OF_REACH) throw;
      r = L4::magnify(mesh, kLens);
      how = "H = r (zoom 2 out of reach)";
    }
    const std::string grid = std::to_string(z.nx) + "x" + std::to_string(z.ny) + "x" +
                             std::to_string(z.nz) + " for " + z.model;
    std::printf("%-28s %-8zu %10.3f %10.3f %6.3f %s\n", grid.c_str(), mesh.number_of_vertices(),
                r.times.total, r.distortion.all.distortion_mean - 1.0, r.centre_magnification(),
                how.c_str());
    std::ostringstream line;
    line << "ours," << quoted("default 4D lens, grid " + grid + ", " + how) << ","
         << mesh.number_of_vertices() << "," << r.times.total << ","
         << r.distortion.all.distortion_mean - 1.0 << "," << r.centre_magnification();
    lines.push_back(line.str());
  }
  std::printf("ours, every method at zoom 2 on the %s grid (the comparison above):\n",
              quick ? "12^3" : "30^3");
  for (const Row& r : zoom2)
    if (r.status == "ok")
      std::printf("%-38s %10.3f %10.3f\n", r.label.c_str(), r.time, r.all_mean - 1.0);
  if (csv_dir.empty()) return;
  std::ofstream s(csv_dir + "/paper_table1.csv");
  s << "source,model,vertices,seconds,distortion,zoom\n";
  for (const Paper_row& p : kPaper)
    s << "paper," << p.model << "," << p.vertices << "," << p.seconds << "," << p.distortion
      << ",\n";
  for (const std::string& l : lines)
    s << l << "\n";
  for (const Row& r : zoom2)
    if (r.status == "ok")
      s << "ours," << quoted(r.label) << "," << (quick ? "12^3" : "30^3") << "," << r.time << ","
        << r.all_mean - 1.0 << "," << r.zoom << "\n";
}

// ---- slice-preserving mode (issue 13) next to the 3D lens ------------------------------------

/// The lens of every slice z = c: the disc of radius r around the z axis through the centre
/// (a normalized distance in the plane), so every slice gets the same in-plane lens.
class Cylinder_lens_3 : public L4::Lens_3 {
public:
  double normalized_distance(const L4::Point_3& p) const override {
    return (p - kCentre).head<2>().norm() / kRadius;
  }
  double radius() const override { return kRadius; }
  L4::Point_3 centre() const override { return kCentre; }
  std::string description() const override { return "cylinder along z"; }
};

/// In-plane figures (the xy block of A) of a result, with the sphere's regions.
struct Slice_row {
  std::string label;
  double H = 0, zoom_in_plane = 0, zoom_3d = 0, dz = 0;
  L4::Distortion_report d;
  int iterations = 0;
  double time = 0;
  std::string status = "ok";
};

Slice_row slice_row(const L4::Tetrahedral_mesh_3& mesh, const std::string& label,
                    const L4::Lens_set_3& lens, double z, L4::Preserved_axis axis) {
  Slice_row row;
  row.label = label;
  try {
    const L4::Magnification_result r = L4::magnify(
        mesh, lens, P::magnification(z).magnification_tolerance(k4dTolerance).preserved_axis(axis));
    row.d = L4::measure_distortion(mesh.cells, r.texture, r.points, kLens,
                                   P::preserved_axis(L4::Preserved_axis::Z));
    row.H = r.lens_heights.at(0);
    row.zoom_in_plane = row.d.lenses[0].centre_in_plane_magnification;
    row.zoom_3d = row.d.lenses[0].centre_magnification;
    for (std::size_t i = 0; i < mesh.points.size(); ++i)
      row.dz = std::max(row.dz, std::abs(r.points[i][2] - mesh.points[i][2]));
    row.iterations = r.flattening.iterations;
    row.time = r.times.total;
  } catch (const L4::Error& e) {
    row.status = one_line(e.what());
  }
  return row;
}

/// The 3D lens (zoom searched on its in-plane centre zoom, which is its 3D zoom at the centre
/// up to the lens's anisotropy) against the slice mode with the sphere's heights and with a
/// cylinder's (the same lens in every slice), at the same in-plane centre zoom.
void slice_table(const L4::Tetrahedral_mesh_3& mesh, int n, const std::vector<double>& zooms,
                 const std::string& csv_dir) {
  std::printf("\n== Slice-preserving mode (preserved_axis z) next to the 3D lens, %d^3, sphere "
              "r = 0.3: in-plane s1/s2 of the xy block of each cell, by output region ==\n",
              n);
  std::printf("%-34s %5s %6s %6s %6s %6s %6s %6s %6s %6s %6s %9s %4s %4s %6s\n", "method", "zoom",
              "H", "zm.xy", "zm.3d", "foc.mn", "foc.mx", "tr.mn", "tr.mx", "ctx.mn", "ctx.mx",
              "max|dz|", "inv", "iter", "time");
  std::unique_ptr<std::ofstream> csv;
  if (!csv_dir.empty()) {
    csv = std::make_unique<std::ofstream>(csv_dir + "/slice_mode.csv");
    *csv << "target_zoom,label,status,H,zoom_in_plane,zoom_3d,focus_mean,focus_max,"
            "transition_mean,transition_max,context_mean,context_max,focus_3d_mean,max_dz,"
            "inverted,iterations,time_s\n";
  }
  const Cylinder_lens_3 cylinder;
  for (double z : zooms) {
    // the 3D lens is searched on its 3D centre zoom: at the centre it is isotropic, and its
    // in-plane zoom is printed next to it
    const Slice_row rows[] = {
        slice_row(mesh, "3D lens (default)", kLens, z, L4::Preserved_axis::NONE),
        slice_row(mesh, "slice mode z, sphere heights", kLens, z, L4::Preserved_axis::Z),
        slice_row(mesh, "slice mode z, cylinder heights", L4::Lens_set_3(cylinder), z,
                  L4::Preserved_axis::Z)};
    for (const Slice_row& r : rows) {
      if (r.status != "ok") {
        std::printf("%-34s %5.2g %s\n", r.label.c_str(), z, r.status.c_str());
        if (csv) *csv << z << "," << quoted(r.label) << "," << quoted(r.status) << "\n";
        continue;
      }
      const L4::Region_statistics &f = r.d.lenses[0].focus_in_plane,
                                  &t = r.d.lenses[0].transition_in_plane, &c = r.d.context_in_plane;
      const std::size_t inv = r.d.inverted_in_output + r.d.inverted_in_texture;
      std::printf("%-34s %5.2g %6.3f %6.3f %6.3f %6.3f %6.3f %6.3f %6.3f %6.3f %6.3f %9.2e %4zu "
                  "%4d %6.2f\n",
                  r.label.c_str(), z, r.H, r.zoom_in_plane, r.zoom_3d, f.distortion_mean,
                  f.distortion_max, t.distortion_mean, t.distortion_max, c.distortion_mean,
                  c.distortion_max, r.dz, inv, r.iterations, r.time);
      if (csv) {
        char buf[512];
        std::snprintf(buf, sizeof buf,
                      "%.3g,%s,ok,%.6g,%.6g,%.6g,%.6g,%.6g,%.6g,%.6g,%.6g,%.6g,%.6g,%.6g,%zu,%d,"
                      "%.4g\n",
                      z, quoted(r.label).c_str(), r.H, r.zoom_in_plane, r.zoom_3d,
                      f.distortion_mean, f.distortion_max, t.distortion_mean, t.distortion_max,
                      c.distortion_mean, c.distortion_max, r.d.lenses[0].focus.distortion_mean,
                      r.dz, inv, r.iterations, r.time);
        *csv << buf;
      }
    }
  }
  std::printf("(zoom: the target, the in-plane centre zoom for the slice mode; zm.xy / zm.3d: "
              "in-plane and 3D centre zoom measured; foc/tr/ctx: in-plane s1/s2 mean and max; "
              "max|dz|: largest change of a vertex's z)\n");
}

} // namespace

int main(int argc, char** argv) {
  // --slice-only: the slice-mode table alone (issue 13)
  const bool slice_only = take_flag(argc, argv, "--slice-only");
  Bench_options options;
  if (!parse_bench_options(argc, argv, "bench_compare", options)) return 2;
  const bool quick = options.quick;
  const std::string& csv_dir = options.csv_dir;
  try {
    const int n = quick ? 12 : 30;
    const int pixels = quick ? 41 : 121;
    const std::vector<double> zooms =
        quick ? std::vector<double>{2.0} : std::vector<double>{1.5, 2.0, 3.0};
    const L4::Tetrahedral_mesh_3 mesh =
        L4::make_grid_tetrahedral_mesh({0, 0, 0}, {1, 1, 1}, n, n, n);
    if (slice_only) {
      if (!csv_dir.empty()) std::filesystem::create_directories(csv_dir);
      slice_table(mesh, n, zooms, csv_dir);
      return 0;
    }
    const std::vector<Config> cfg = configs();
    std::unique_ptr<std::ofstream> all_csv;
    if (!csv_dir.empty()) {
      std::error_code ec;
      std::filesystem::create_directories(csv_dir, ec);
      all_csv = std::make_unique<std::ofstream>(csv_dir + "/comparison.csv");
      if (!*all_csv) throw L4::Error(L4::Error_code::IO_ERROR, "cannot write into " + csv_dir);
      *all_csv << "# bench_compare: " << n << "^3 grid, unit box, sphere r = 0.3 at the centre\n"
               << kCsvHeader << "\n";
    }
    std::vector<Row> zoom2;
    for (double z : zooms) {
      std::vector<Row> rows;
      const bool slices = !csv_dir.empty() && z == 2.0;
      for (const Config& c : cfg) {
        L4::Magnification_result r;
        rows.push_back(run_4d(mesh, c, z, slices && c.method == "4d_default" ? &r : nullptr));
        if (slices && c.method == "4d_default" && rows.back().status == "ok")
          write_slice(csv_dir + "/slice_zoom2_4d_default.csv", mesh, r.points, r.texture,
                      r.distortion.distortion, pixels);
      }
      const std::vector<bench::Classical> classical = bench::classical_lenses();
      for (const auto& c : classical) {
        L4::Comparison_result r;
        rows.push_back(run_classical(mesh, c.lens, c.label, z, slices ? &r : nullptr));
        if (slices && rows.back().status == "ok")
          write_slice(csv_dir + "/slice_zoom2_" + c.lens.name() + ".csv", mesh, r.points, r.texture,
                      r.distortion.distortion, pixels);
      }
      print_table(z, n, rows);
      if (!csv_dir.empty()) {
        char name[64];
        std::snprintf(name, sizeof name, "/zoom_%.3g.csv", z);
        std::ofstream s(csv_dir + name);
        s << kCsvHeader << "\n";
        for (const Row& r : rows) {
          csv_row(s, z, r);
          csv_row(*all_csv, z, r);
        }
      }
      if (z == 2.0) zoom2 = rows;
    }
    std::printf("(zoom: centre magnification, volume ratio of the texture ball d < 0.1 r, "
                "reached within %.0f%% (4D) / 0.1%% (classical);\n"
                " par/value: H of the 4D lens, m (LaMar) or d (fisheye); foc/tr/ctx: s1/s3 "
                "mean and max by output position, folded cells excluded;\n"
                " ctx.disp: largest |p_out - phi| of a vertex whose phi is in the context; "
                "inv.t / inv.o: inverted cells in texture / output;\n"
                " iter: flattening iterations; time: the final run (s); search: the whole "
                "zoom search (s))\n",
                100 * k4dTolerance);
    paper_table(quick, zoom2, csv_dir);
    slice_table(mesh, n, zooms, csv_dir);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "bench_compare: %s\n", e.what());
    return 1;
  }
  return 0;
}
