// Copyright (c) 2026 CGAL_Lens4D developers.
// SPDX-License-Identifier: LGPL-3.0-or-later
//
// lens4d surface: the polycube lens on a surface-only triangle mesh (issue 12).

#include "lens4d_cli.h"
#include "lens4d_output.h"

#include <CGAL_Lens4D/IO/mesh_io.h>
#include <CGAL_Lens4D/IO/report.h>
#include <CGAL_Lens4D/IO/surface_io.h>
#include <CGAL_Lens4D/IO/surface_pictures.h>
#include <CGAL_Lens4D/surface_lens.h>

#include <nlohmann/json.hpp>
#include <zlib.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <iostream>
#include <sstream>
#include <stdexcept>
#include <sys/stat.h>
#include <unistd.h>

namespace L4 = CGAL::Lens4D;

namespace {

const char* kSurfaceHead = R"(lens4d surface - the polycube 4D lens on a triangle surface

usage:
  lens4d surface [INPUT] (--centre-vertex N | --centre-mm X,Y,Z) --radius-mm R
                 [--polycube-resolution N] [--polycube-layers K] [--focus-zoom Z]
                 [--lens-support S] [--bounding-box-cover] -o OUTDIR

INPUT: .off, .obj, .ply or .stl. Without INPUT: man.off from CGAL's demo data
(/usr/share/doc/libcgal-dev/data.tar.gz, package libcgal-demo) with a lens on its head
(centre: the mean of the vertices in the top 7% of the height; radius: --radius-mm, else 0.12
of the height).

options (unit; default):
)";

const char* kSurfaceTail = R"(
outputs in OUTDIR (all or none): magnified.<input format>, report.json (every named parameter
once, under its name, in "parameters"), surface.png, cover.vtu
exit status: 0 on success; 1 the data or the environment is wrong; 2 the command line is wrong
(an out-of-range --centre-vertex included); 3 the result has flipped triangles (folds: a
triangle whose normal turns by more than 90 degrees) and --allow-folds was not given (see
lens4d --help).
)";

using Usage = lens4d::Usage_error;
using lens4d::parse_number;

// Copies `member` of the gzipped tar `archive` to `dest`; false when not found.
bool extract_from_tar_gz(const std::string& archive, const std::string& member,
                         const std::string& dest) {
  gzFile in = gzopen(archive.c_str(), "rb");
  if (!in) return false;
  char header[512];
  bool found = false;
  while (gzread(in, header, 512) == 512 && header[0] != '\0') {
    const std::string name(header, strnlen(header, 100));
    const std::size_t size = std::strtoull(std::string(header + 124, 12).c_str(), nullptr, 8);
    const std::size_t padded = (size + 511) / 512 * 512;
    std::string data(padded, '\0');
    if (gzread(in, &data[0], unsigned(padded)) != int(padded)) break;
    if (name == member) {
      lens4d::write_text_file(dest, data.substr(0, size));
      found = true;
      break;
    }
  }
  gzclose(in);
  return found;
}

void write_report(const std::string& path, const std::string& input,
                  const nlohmann::ordered_json& parameters, const L4::Polycube_cover_3& cover,
                  const L4::Sphere_lens_3& lens, const L4::Surface_magnification_result& r) {
  const L4::Surface_measures& m = r.measures;
  using Json = nlohmann::ordered_json;
  const Json j{{"input", input},
               {"parameters", parameters},
               {"lens",
                {{"centre", Json::array({lens.centre()[0], lens.centre()[1], lens.centre()[2]})},
                 {"radius", lens.radius()}}},
               {"cover",
                {{"cubes", cover.cubes.size()},
                 {"surface_cubes", cover.surface_cubes},
                 {"inside_cubes", cover.inside_cubes},
                 {"vertices", cover.mesh.points.size()},
                 {"cells", cover.mesh.cells.size()},
                 {"cube_size", cover.cube_size},
                 {"max_vertex_cell_distance", cover.max_vertex_cell_distance},
                 {"support_cells", r.support_mesh.cells.size()}}},
               {"core_centre_magnification", r.cover.centre_magnification()},
               {"core_magnification_target", r.core_magnification},
               {"core_focus_distortion_mean", r.cover.distortion.lenses[0].focus.distortion_mean},
               {"focus_area_zoom", m.focus_area_zoom},
               {"focus_triangles", m.focus_triangles},
               {"focus_distortion_mean", m.focus_distortion_mean},
               {"context_distortion_mean", m.context_distortion_mean},
               {"context_distortion_max", m.context_distortion_max},
               {"flipped_triangles", m.flipped_triangles},
               {"self_intersections_before", m.self_intersections_before},
               {"self_intersections_after", m.self_intersections_after},
               {"max_displacement_beyond_lens", m.max_displacement_beyond_lens},
               {"landmark_ratio_before", m.landmarks.ratio_before},
               {"landmark_ratio_after", m.landmarks.ratio_after},
               {"times",
                {{"restrict", r.times.restrict},
                 {"magnify", r.times.magnify},
                 {"carry", r.times.carry},
                 {"measure", r.times.measure},
                 {"total", r.times.total}}}};
  lens4d::write_text_file(path, j.dump(2) + "\n");
}

/// Every choice of `lens4d surface`; the core's named parameters in `library` (Lens_request),
/// the surface lens's own named parameters here, each under its name.
struct Surface_request : lens4d::Lens_request {
  Surface_request() { library.profile = L4::Lens_profile::PLATEAU; }
  std::string input;
  long centre_vertex = -1;
  std::vector<double> centre_mm;
  double radius = -1;
  // the surface rows' HELP_DEFAULT (parameter_list.h; options_list checks the default report)
  double focus_zoom = 1.5, lens_support = 1.5, focus_fraction = 0.5;
  int polycube_resolution = 48, polycube_layers = 4;
  bool box_cover = false;
};

/// The options of `lens4d surface`, in the order of its --help: the core's named parameters
/// come from the one list's rows (lens4d_cli.h), as in `lens4d magnify`.
const std::vector<lens4d::Option<Surface_request>>& surface_options() {
  using R = Surface_request;
  using lens4d::core_parameter;
  using lens4d::number;
  using lens4d::param;
  using lens4d::program;
  using lens4d::shared_option;
  static const std::vector<lens4d::Option<R>> options = lens4d::joined<R>(
      {{
           program({"--centre-vertex"}, "N", "the lens centre at this vertex of INPUT (-; -)",
                   [](R& r, const std::string& n, const std::string& v) {
                     const double x = parse_number(n, v);
                     if (x < 0 || x != std::floor(x))
                       throw Usage("--centre-vertex needs an index >= 0");
                     r.centre_vertex = long(x);
                   }),
           program({"--centre-mm"}, "X,Y,Z", "the lens centre in the surface's coordinates (mm; -)",
                   [](R& r, const std::string& n, const std::string& v) {
                     r.centre_mm.clear();
                     std::stringstream ss(v);
                     for (std::string item; std::getline(ss, item, ',');)
                       r.centre_mm.push_back(parse_number(n, item));
                     if (r.centre_mm.size() != 3) throw Usage("--centre-mm needs X,Y,Z");
                   }),
           program({"--radius-mm"}, "R", "the lens radius (mm; 0.12 of the height without INPUT)",
                   [](R& r, const std::string& n, const std::string& v) {
                     r.radius = parse_number(n, v);
                     if (!(r.radius > 0)) throw Usage("--radius-mm must be > 0");
                   }),
           // the surface lens's named parameters (surface_lens.h, polycube_cover.h): the rows of
           // the list's surface block (parameter_list.h), with this program's defaults
           param<R>("polycube_resolution",
                    number([](R& r) -> int& { return r.polycube_resolution; })),
           param<R>("polycube_layers", number([](R& r) -> int& { return r.polycube_layers; })),
           param<R>("focus_zoom", number([](R& r) -> double& { return r.focus_zoom; }),
                    "sqrt of the area ratio"),
           param<R>("lens_support", number([](R& r) -> double& { return r.lens_support; })),
           param<R>("focus_fraction", number([](R& r) -> double& { return r.focus_fraction; })),
           program({"--bounding-box-cover"}, "",
                   "cover the whole bounding box instead of the polycube",
                   lens4d::flag(&R::box_cover)),
           // the core's named parameters: the rows of `lens4d magnify`
           core_parameter<R>("lens_profile", "plateau"),
           shared_option<R>("--height"),
           core_parameter<R>("lens_height"),
           core_parameter<R>("plateau_fraction"),
           core_parameter<R>("gaussian_width"),
       },
       lens4d::solver_parameters<R>(),
       {
           shared_option<R>("-o",
                            "output folder (required); an existing non-empty OUTDIR is refused "
                            "unless --overwrite"),
           shared_option<R>("--overwrite"),
           shared_option<R>("--allow-folds",
                            "write a result with flipped triangles (else exit status 3)"),
       }});
  return options;
}

// The arguments through CLI11 (lens4d::read_command_line, lens4d_cli.cpp).
Surface_request parse(const std::vector<std::string>& args) {
  Surface_request a;
  const lens4d::Command_line line = lens4d::read_command_line(surface_options(), a, args);
  if (!line.unknown.empty()) throw Usage("unknown option '" + line.unknown + "'");
  const std::vector<std::string>& pos = line.positionals;
  if (!pos.empty() && pos[0].empty()) throw Usage("INPUT is empty ('')");
  if (pos.size() > 1) throw Usage("more than one INPUT ('" + pos[0] + "', '" + pos[1] + "')");
  if (!a.outdir_given) throw Usage("-o OUTDIR is required");
  if (!pos.empty()) a.input = pos[0];
  lens4d::check_lens_request(a);
  if (a.centre_vertex >= 0 && !a.centre_mm.empty())
    throw Usage("give --centre-vertex or --centre-mm, not both");
  if (!a.input.empty() && a.centre_vertex < 0 && a.centre_mm.empty())
    throw Usage("--centre-vertex N or --centre-mm X,Y,Z is required with an INPUT");
  if (!a.input.empty() && a.radius == -1) throw Usage("--radius-mm R is required with an INPUT");
  return a;
}

/// The "parameters" of report.json: each named parameter once, under its name.
nlohmann::ordered_json surface_parameters_json(const Surface_request& a) {
  std::vector<std::string> core = lens4d::parameter_names(surface_options());
  core.erase(std::remove_if(core.begin(), core.end(),
                            [](const std::string& name) {
                              for (const L4::internal::Parameter_info& p :
                                   L4::internal::surface_parameters)
                                if (name == p.name) return true;
                              return false;
                            }),
             core.end());
  nlohmann::ordered_json j =
      nlohmann::ordered_json::parse(L4::internal::parameters_json(a.library, a.segmentation, core));
  j["polycube_resolution"] = a.polycube_resolution;
  j["polycube_layers"] = a.polycube_layers;
  j["focus_zoom"] = a.focus_zoom;
  j["lens_support"] = a.lens_support;
  j["focus_fraction"] = a.focus_fraction;
  return j;
}

int run(const std::vector<std::string>& args) {
  const Surface_request a = parse(args);
  // checked and locked first; the outputs go to its temporary folder
  lens4d::Output_folder folder(a.outdir, a.overwrite, {a.input});
  std::string input = a.input;
  L4::Surface_file_3 file;
  if (input.empty()) { // man.off from the archive, through a temporary file
    char name[] = "/tmp/lens4d-man-XXXXXX.off";
    const int fd = mkstemps(name, 4);
    if (fd < 0) throw L4::Error(L4::Error_code::IO_ERROR, "cannot create a temporary file");
    close(fd);
    try {
      if (!extract_from_tar_gz("/usr/share/doc/libcgal-dev/data.tar.gz", "data/meshes/man.off",
                               name))
        throw L4::Error(L4::Error_code::IO_ERROR,
                        "no INPUT and man.off not found in /usr/share/doc/libcgal-dev/data.tar.gz "
                        "(install libcgal-demo)");
      file = L4::Surface_file_3::read(name);
    } catch (...) {
      std::remove(name);
      throw;
    }
    std::remove(name);
  } else
    file = L4::Surface_file_3::read(input);
  const L4::Triangle_surface_3& s = file.surface();
  if (a.centre_vertex >= 0 && std::size_t(a.centre_vertex) >= s.points.size())
    throw Usage("--centre-vertex " + std::to_string(a.centre_vertex) +
                " is out of range (the surface has " + std::to_string(s.points.size()) +
                " vertices, 0 to " + std::to_string(s.points.size() - 1) + ")");
  const L4::Sphere_lens_3 lens =
      a.centre_vertex >= 0 ? L4::surface_vertex_lens(s, std::size_t(a.centre_vertex), a.radius)
      : !a.centre_mm.empty()
          ? L4::Sphere_lens_3(L4::Point_3(a.centre_mm[0], a.centre_mm[1], a.centre_mm[2]), a.radius)
      : a.radius == -1 ? L4::top_of_surface_lens(s)
                       : L4::Sphere_lens_3(L4::top_of_surface_lens(s).centre(), a.radius);
  auto np =
      L4::parameters::polycube_resolution(a.polycube_resolution).polycube_layers(a.polycube_layers);
  const L4::Polycube_cover_3 cover =
      a.box_cover ? L4::make_bounding_box_cover(s, np) : L4::make_polycube_cover(s, np);
  const auto core =
      lens4d::core_named_parameters(a.library, L4::parameters::focus_zoom(a.focus_zoom)
                                                   .lens_support(a.lens_support)
                                                   .focus_fraction(a.focus_fraction));
  Surface_request used = a; // the report's parameters: the lens height used
  used.library.lens_height = a.height_mm.value_or(a.height() * lens.radius());
  const L4::Surface_magnification_result r =
      L4::magnify_surface(s, cover, lens, core.lens_height(used.library.lens_height));
  const L4::Surface_measures& m = r.measures;
  if (m.flipped_triangles > 0 && !a.allow_folds)
    throw lens4d::Fold_error("the result has " + std::to_string(m.flipped_triangles) +
                             " flipped triangles (folds); lower the magnification or the lens "
                             "support, or give --allow-folds to write it anyway");
  std::vector<char> focus(m.triangle_region.size());
  for (std::size_t t = 0; t < focus.size(); ++t)
    focus[t] = m.triangle_region[t] == 0;
  const std::string ext = file.format();
  // everything is computed: now the outputs, into the temporary folder
  lens4d::set_stage("writing the outputs");
  const std::string d = folder.temporary();
  file.write(r.points, d + "/magnified." + ext);
  L4::write_png(L4::surface_before_after(s, r.points, m.triangle_distortion, focus, 2.0,
                                         lens.centre(), lens.radius()),
                d + "/surface.png");
  L4::Tetrahedral_mesh_3 deformed = r.support_mesh;
  deformed.points = r.cover.points;
  std::vector<double> phi;
  for (const L4::Point_3& p : r.cover.texture)
    phi.insert(phi.end(), {p[0], p[1], p[2]});
  L4::write_vtu(deformed, d + "/cover.vtu", {{"texture", 3, phi}},
                {{"distortion", 1, r.cover.distortion.distortion}});
  write_report(d + "/report.json", a.input.empty() ? "man.off (CGAL demo data)" : a.input,
               surface_parameters_json(used), cover, lens, r);
  lens4d::check_test_failure_hook(4);
  folder.commit();
  std::cout << "lens4d surface: " << (a.input.empty() ? "man.off" : a.input) << " -> " << a.outdir
            << "/magnified." << ext << "\n  cover: " << cover.cubes.size() << " cubes, "
            << cover.mesh.points.size() << " vertices, " << cover.mesh.cells.size()
            << " cells (support " << r.support_mesh.cells.size() << ")\n  focus area zoom "
            << m.focus_area_zoom << " (core centre zoom " << r.cover.centre_magnification()
            << ", core focus s1/s3 mean " << r.cover.distortion.lenses[0].focus.distortion_mean
            << "), focus s1/s2 mean " << m.focus_distortion_mean << ", context s1/s2 mean "
            << m.context_distortion_mean << " max " << m.context_distortion_max << ", flipped "
            << m.flipped_triangles << ", self-intersections " << m.self_intersections_before
            << " -> " << m.self_intersections_after << "\n  landmark ratio "
            << m.landmarks.ratio_before << " -> " << m.landmarks.ratio_after << "\n";
  return 0;
}

} // namespace

/// `lens4d surface ...`: called by lens4d's main with the arguments after "surface".
int lens4d_surface_main(const std::vector<std::string>& args) {
  for (const std::string& a : args)
    if (a == "--help" || a == "-h") {
      std::cout << kSurfaceHead << lens4d::options_help(surface_options()) << kSurfaceTail;
      return 0;
    }
  try {
    return run(args);
  } catch (const Usage& e) {
    std::cerr << "lens4d surface: usage error: " << e.what() << "\n";
    return 2;
  } catch (const lens4d::Fold_error& e) {
    std::cerr << "lens4d surface: error: " << e.what() << "\n";
    return 3;
  } catch (const L4::Error& e) {
    std::cerr << "lens4d surface: error: " << e.what() << "\n";
    return 1;
  }
}
