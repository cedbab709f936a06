// lens4d magnify: the classical lenses (--method) and --compare (see lens4d_compare.h).
#include "lens4d_compare.h"

#include <CGAL_Lens4D/IO/report.h>
#include <CGAL_Lens4D/comparison_lenses.h>
#include <CGAL_Lens4D/volume_mesh.h>

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <iomanip>
#include <limits>
#include <sstream>
#include <utility>

namespace L4 = CGAL::Lens4D;
namespace P = CGAL::Lens4D::parameters;

namespace lens4d {

namespace {

using Json = nlohmann::ordered_json;

const char* const kClassicalMethods[] = {"lamar", "lamar_cubic", "fisheye"};

const char* const kCriterion =
    "lowest mean s1/s3 of the cells inside the lens (focus and transition regions, by output "
    "position, cell-weighted) at the 4D lens's measured centre zoom: the classical lenses are "
    "the identity beyond the lens, so they differ only inside it, and the mean counts both a "
    "distorted focus (fisheye) and a compressed border ring (LaMar), where the maximum is set by "
    "one cell at a kink of the radial map";

/// The figures of one method in the comparison.
struct Method_figures {
  std::string method, status = "ok", parameter_name;
  double parameter = 0, zoom = 0, lens_mean = std::numeric_limits<double>::infinity();
  L4::Region_statistics focus, transition, context;
  std::size_t inverted_texture = 0, inverted_output = 0, beyond = 0, beyond_changed = 0;
  int evaluations = 0;
};

/// The mean s1/s3 over the focus and transition cells, cell-weighted (infinity without cells).
double lens_mean(const L4::Region_statistics& f, const L4::Region_statistics& t) {
  const double n = double(f.cells + t.cells);
  if (n == 0) return std::numeric_limits<double>::infinity();
  return (double(f.cells) * f.distortion_mean + double(t.cells) * t.distortion_mean) / n;
}

/// The voxels of `in` farther than `beyond` mm from `centre` (world), and those of them whose
/// value in `out` differs.
std::pair<std::size_t, std::size_t> changed_beyond(const L4::Volume_3& in, const L4::Volume_3& out,
                                                   const L4::Point_3& centre, double beyond) {
  std::size_t outside = 0, differ = 0;
  for (int k = 0; k < in.dims[2]; ++k)
    for (int j = 0; j < in.dims[1]; ++j)
      for (int i = 0; i < in.dims[0]; ++i)
        if ((in.world_of_voxel(i, j, k) - centre).norm() > beyond) {
          ++outside;
          differ += out(i, j, k) != in(i, j, k);
        }
  return {outside, differ};
}

/// The longest edge of the mesh's cells (mm): a cell that reaches the sphere of radius r lies
/// within r + this of its centre.
double longest_edge(const L4::Tetrahedral_mesh_3& mesh) {
  double e = 0;
  for (const auto& c : mesh.cells)
    for (int a = 0; a < 4; ++a)
      for (int b = a + 1; b < 4; ++b)
        e = std::max(e, (mesh.points[std::size_t(c[a])] - mesh.points[std::size_t(c[b])]).norm());
  return e;
}

Method_figures figures_of(const std::string& method, const L4::Volume_magnification& m,
                          const L4::Volume_3& input, const L4::Point_3& centre, double beyond) {
  Method_figures f;
  f.method = method;
  const L4::Distortion_report& d = m.result.distortion;
  const L4::Lens_statistics& l = d.lenses.at(0);
  f.zoom = l.centre_magnification;
  f.focus = l.focus;
  f.transition = l.transition;
  f.context = d.context;
  f.lens_mean = lens_mean(l.focus, l.transition);
  f.inverted_texture = d.inverted_in_texture;
  f.inverted_output = d.inverted_in_output;
  const auto changed = changed_beyond(input, m.output, centre, beyond);
  f.beyond = changed.first;
  f.beyond_changed = changed.second;
  return f;
}

Json method_json(const Method_figures& f, double target) {
  Json j{{"method", f.method}, {"status", f.status}};
  if (f.status != "ok") return j;
  j["parameter_name"] = f.parameter_name;
  j["parameter"] = f.parameter;
  j["centre_magnification"] = f.zoom;
  j["zoom_relative_difference"] = f.zoom / target - 1;
  j["focus"] = L4::region_json<Json>(f.focus);
  j["transition"] = L4::region_json<Json>(f.transition);
  j["context"] = L4::region_json<Json>(f.context);
  j["lens_distortion_mean"] = f.lens_mean;
  j["inverted_cells_texture"] = f.inverted_texture;
  j["inverted_cells_output"] = f.inverted_output;
  j["voxels_beyond_lens"] = f.beyond;
  j["voxels_beyond_lens_changed"] = f.beyond_changed;
  if (f.evaluations > 0) j["parameter_evaluations"] = f.evaluations;
  return j;
}

std::string fixed(double x, int digits) {
  std::ostringstream s;
  s << std::fixed << std::setprecision(digits) << x;
  return s.str();
}

std::string figures_line(const Method_figures& f) {
  return f.method + " " + f.parameter_name + " = " + fixed(f.parameter, 3) + ": zoom " +
         fixed(f.zoom, 3) + ", s1/s3 mean in the lens " + fixed(f.lens_mean, 3) +
         ", transition mean " + fixed(f.transition.distortion_mean, 3) + " max " +
         fixed(f.transition.distortion_max, 3) + ", " + std::to_string(f.beyond_changed) + " of " +
         std::to_string(f.beyond) + " voxels beyond the lens changed";
}

/// The upper end of the shared colour bar: 2 (as distortion.png) unless a lens's transition
/// goes beyond, then the next half unit above the larger transition maximum, at most 4.
double colour_bar_maximum(const Method_figures& a, const Method_figures& b) {
  const double top = std::max(a.transition.distortion_max, b.transition.distortion_max);
  return top <= 2 ? 2.0 : std::min(4.0, std::ceil(2 * top) / 2);
}

} // namespace

L4::Deformed_field_views figure_fields(const L4::Volume_3& volume, const L4::Lens_set_3& set,
                                       const L4::Volume_magnification& m,
                                       const std::array<int, 3>& voxel) {
  const std::vector<double>& cd = m.deformation.cell_distortion;
  if (cd.size() != m.deformation.cells.size())
    throw L4::Error(L4::Error_code::INVALID_MESH, "the deformation has no per-cell distortion");
  return L4::deformed_field_views(volume, m.deformation, set, cd, voxel, false);
}

Classical_magnification classical_magnification(const L4::Volume_3& volume,
                                                const L4::Lens_3& sphere, const std::string& method,
                                                double target, const L4::internal::Options& o) {
  Classical_magnification c;
  L4::Volume_magnification& m = c.magnification;
  m.mesh = L4::make_volume_mesh(volume, P::mesh_resolution(o.mesh_resolution));
  // cliwork2 (issue 10 item 3): the method's own parameters; a given fisheye d is applied as is
  const L4::Comparison_lens lens =
      L4::make_comparison_lens(method == "fisheye" ? L4::Comparison_lens_kind::FISHEYE
                               : method == "lamar" ? L4::Comparison_lens_kind::LAMAR_LINEAR
                                                   : L4::Comparison_lens_kind::LAMAR_CUBIC,
                               sphere.centre(), sphere.radius(),
                               P::lamar_focus_radius_fraction(o.lamar_focus_radius_fraction)
                                   .fisheye_distortion(o.fisheye_distortion));
  L4::Comparison_match match =
      method == "fisheye" && o.fisheye_distortion > 0
          ? L4::Comparison_match{lens,
                                 L4::apply_comparison_lens(m.mesh, lens, o.centre_radius_fraction),
                                 1}
          : L4::match_centre_magnification(m.mesh, lens, target, o.centre_radius_fraction,
                                           o.magnification_tolerance);
  c.parameter_name = match.lens.parameter_name();
  c.parameter = match.lens.parameter();
  c.evaluations = match.evaluations;
  m.result.points = std::move(match.result.points);
  m.result.texture = std::move(match.result.texture);
  m.result.distortion = std::move(match.result.distortion);
  m.result.heights.assign(m.mesh.number_of_vertices(), 0.0);
  m.result.lens_heights = {0.0};
  m.result.magnification_evaluations = match.evaluations;
  m.deformation = L4::make_deformation(volume, m.mesh, &m.result);
  m.output = L4::resample_volume(volume, m.deformation,
                                 P::interpolation(o.interpolation)
                                     .background_value(o.background_value)
                                     .resampling_statistics(&m.resampling));
  return c;
}

Comparison compare_methods(const L4::Volume_3& volume, const L4::Lens_set_3& lenses,
                           const Eigen::Vector3d& centre_voxel, const L4::Volume_magnification& m4d,
                           const std::string& title_4d, bool with_figure,
                           const L4::internal::Options& o, Progress& progress) {
  const L4::Lens_3& sphere = *lenses[0].lens;
  const double beyond = sphere.radius() + longest_edge(m4d.mesh);
  Method_figures f4 = figures_of("4d", m4d, volume, sphere.centre(), beyond);
  f4.parameter_name = "lens_height_mm";
  f4.parameter = m4d.result.lens_heights.at(0);
  const double target = f4.zoom;
  progress.stage("compare", figures_line(f4));
  std::vector<Method_figures> all{f4};
  Classical_magnification best;
  std::size_t best_index = 0;
  for (const char* method : kClassicalMethods) {
    Method_figures f;
    try {
      L4::internal::Options searched = o; // --compare matches the 4D zoom: d is searched
      searched.fisheye_distortion = 0;
      Classical_magnification c = classical_magnification(volume, sphere, method, target, searched);
      f = figures_of(method, c.magnification, volume, sphere.centre(), beyond);
      f.parameter_name = c.parameter_name;
      f.parameter = c.parameter;
      f.evaluations = c.evaluations;
      progress.stage("compare", figures_line(f));
      if (best_index == 0 || f.lens_mean < all[best_index].lens_mean) {
        best_index = all.size();
        best = std::move(c);
      }
    } catch (const L4::Error& e) { // the zoom is out of this lens's reach
      if (e.code() != L4::Error_code::INVALID_PARAMETER) throw;
      f.method = method;
      f.status = std::string("out of reach: ") + e.what();
      progress.stage("compare", std::string(method) + ": " + f.status);
    }
    all.push_back(f);
  }
  if (best_index == 0)
    throw Usage_error("--compare: no classical lens reaches the 4D lens's centre zoom " +
                      fixed(target, 3) + "; lower the height or the magnification");
  const Method_figures& fb = all[best_index];
  Comparison out;
  out.best = fb.method;
  Json methods = Json::array();
  for (const Method_figures& f : all)
    methods.push_back(method_json(f, target));
  Json j{{"criterion", kCriterion},
         {"target_zoom", target},
         {"target_note", "the classical lenses are matched to the 4D lens's measured centre zoom"},
         {"beyond_lens_mm", beyond},
         {"beyond_lens_note", "voxels farther than the lens radius plus the longest cell edge "
                              "from the lens centre: in cells that do not reach the lens"},
         {"best", fb.method},
         {"colour_bar_s1_s3", Json::array({1.0, colour_bar_maximum(f4, fb)})},
         {"methods", methods}};
  out.section_json = j.dump();
  out.summary = "  compare at zoom " + fixed(target, 3) + ": s1/s3 mean in the lens 4d " +
                fixed(f4.lens_mean, 3);
  for (std::size_t i = 1; i < all.size(); ++i)
    out.summary += ", " + all[i].method + " " +
                   (all[i].status == "ok" ? fixed(all[i].lens_mean, 3) : "out of reach");
  out.summary += "; best classical: " + fb.method + "\n";
  if (with_figure) {
    const std::array<int, 3> voxel = {int(std::lround(centre_voxel[0])),
                                      int(std::lround(centre_voxel[1])),
                                      int(std::lround(centre_voxel[2]))};
    const L4::Deformed_field_views v4 = figure_fields(volume, lenses, m4d, voxel);
    const L4::Deformed_field_views vc = figure_fields(volume, lenses, best.magnification, voxel);
    const std::string best_title = fb.method + " (" + fb.parameter_name + " = " +
                                   fixed(fb.parameter, 2) + "): zoom " + fixed(fb.zoom, 2);
    L4::Lens_comparison_column c4, cc;
    c4.title = title_4d + ": zoom " + fixed(f4.zoom, 2);
    c4.volume = &m4d.output;
    c4.lens_field_views = &v4.lens_distance;
    c4.distortion_views = &v4.cell_values;
    cc.title = best_title;
    cc.volume = &best.magnification.output;
    cc.lens_field_views = &vc.lens_distance;
    cc.distortion_views = &vc.cell_values;
    out.figure = L4::lens_comparison_figure({c4, cc}, voxel, L4::percentile_window(volume), 1.0,
                                            colour_bar_maximum(f4, fb));
    progress.stage("compare", "compare.png: 4d | " + fb.method);
  }
  out.best_output = std::move(best.magnification.output);
  return out;
}

std::string report_with_comparison(const std::string& report_json, const Comparison& c) {
  const Json report = Json::parse(report_json);
  Json out;
  for (auto it = report.begin(); it != report.end(); ++it) {
    if (it.key() == "outputs") out["compare"] = Json::parse(c.section_json);
    out[it.key()] = it.value();
  }
  if (!out.contains("compare")) out["compare"] = Json::parse(c.section_json);
  return out.dump(2) + "\n";
}

} // namespace lens4d
