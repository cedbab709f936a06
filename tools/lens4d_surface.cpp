// Copyright (c) 2026 CGAL_Lens4D developers.
// SPDX-License-Identifier: LGPL-3.0-or-later
//
// lens4d surface: the polycube lens on a surface-only triangle mesh (issue 12).

#include "lens4d_common.h"
#include "lens4d_output.h"

#include <CGAL_Lens4D/IO/mesh_io.h>
#include <CGAL_Lens4D/IO/surface_io.h>
#include <CGAL_Lens4D/IO/surface_pictures.h>
#include <CGAL_Lens4D/surface_lens.h>

#include <nlohmann/json.hpp>
#include <zlib.h>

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

const char* kSurfaceHelp = R"(lens4d surface - the polycube 4D lens on a triangle surface

usage:
  lens4d surface [INPUT] (--centre-vertex N | --centre-mm X,Y,Z) --radius-mm R
                 [--polycube-resolution N] [--polycube-layers K] [--magnification M]
                 [--lens-support S] [--bounding-box-cover] -o OUTDIR

INPUT: .off, .obj, .ply or .stl. Without INPUT: man.off from CGAL's demo data
(/usr/share/doc/libcgal-dev/data.tar.gz, package libcgal-demo) with a lens on its head
(centre: the mean of the vertices in the top 7% of the height; radius: --radius-mm, else 0.12
of the height).
  --polycube-resolution N  cubes along the longest axis of the surface (48)
  --polycube-layers K      dilation of the cover in cubes (4)
  --magnification M        area zoom of the focus patch (sqrt of its area ratio) (1.5)
  --lens-support S         cover cells within S lens radii move (1.3)
  --focus-fraction F       focus patch: triangles within F lens radii of the centre (0.5)
  --bounding-box-cover     cover the whole bounding box instead of the polycube
  --overwrite              replace a non-empty OUTDIR whole (else it is refused)
  --allow-folds            write a result with flipped triangles (else exit status 3)
outputs in OUTDIR (all or none): magnified.<input format>, report.json, surface.png, cover.vtu
exit status: 0 on success; 1 the data or the environment is wrong; 2 the command line is wrong
(an out-of-range --centre-vertex included); 3 the result has flipped triangles (folds: a
triangle whose normal turns by more than 90 degrees) and --allow-folds was not given (see
lens4d --help).
)";

struct Usage : std::runtime_error {
  using std::runtime_error::runtime_error;
};

double number(const std::string& opt, const std::string& s) {
  char* end = nullptr;
  const double x = std::strtod(s.c_str(), &end);
  if (s.empty() || *end != '\0') throw Usage(opt + ": '" + s + "' is not a number");
  if (!std::isfinite(x)) throw Usage(opt + ": '" + s + "' is not a finite number");
  return x;
}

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
                  const L4::Polycube_cover_3& cover, const L4::Sphere_lens_3& lens,
                  const L4::Surface_magnification_result& r) {
  const L4::Surface_measures& m = r.measures;
  using Json = nlohmann::ordered_json;
  const Json j{{"input", input},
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

struct Surface_args {
  std::string input, outdir;
  long centre_vertex = -1;
  std::vector<double> centre_mm;
  double radius = -1, zoom = 1.5, support = 1.3, focus = 0.5;
  int resolution = 48, layers = 4;
  bool box_cover = false, overwrite = false, input_given = false, allow_folds = false;
  L4::Lens_profile profile = L4::Lens_profile::PLATEAU;
};

Surface_args parse(const std::vector<std::string>& args) {
  Surface_args a;
  for (std::size_t i = 0; i < args.size(); ++i) {
    const std::string& o = args[i];
    auto next = [&]() -> std::string {
      if (i + 1 >= args.size()) throw Usage(o + " needs a value");
      return args[++i];
    };
    if (o == "-o")
      a.outdir = next();
    else if (o == "--centre-vertex") {
      const double v = number(o, next());
      if (v < 0 || v != std::floor(v)) throw Usage("--centre-vertex needs an index >= 0");
      a.centre_vertex = long(v);
    } else if (o == "--centre-mm") {
      std::stringstream ss(next());
      std::string item;
      while (std::getline(ss, item, ','))
        a.centre_mm.push_back(number(o, item));
      if (a.centre_mm.size() != 3) throw Usage("--centre-mm needs X,Y,Z");
    } else if (o == "--radius-mm") {
      a.radius = number(o, next());
      if (!(a.radius > 0)) throw Usage("--radius-mm must be > 0");
    } else if (o == "--magnification")
      a.zoom = number(o, next());
    else if (o == "--lens-support")
      a.support = number(o, next());
    else if (o == "--focus-fraction")
      a.focus = number(o, next());
    else if (o == "--profile")
      a.profile = L4::profile_from_name(next());
    else if (o == "--polycube-resolution")
      a.resolution = int(number(o, next()));
    else if (o == "--polycube-layers")
      a.layers = int(number(o, next()));
    else if (o == "--bounding-box-cover")
      a.box_cover = true;
    else if (o == "--overwrite")
      a.overwrite = true;
    else if (o == "--allow-folds")
      a.allow_folds = true;
    else if (!o.empty() && o[0] == '-')
      throw Usage("unknown option '" + o + "'");
    else if (!a.input_given) {
      if (o.empty()) throw Usage("INPUT is empty ('')");
      a.input = o;
      a.input_given = true;
    } else
      throw Usage("more than one INPUT ('" + a.input + "', '" + o + "')");
  }
  if (!(a.zoom > 1)) throw Usage("--magnification must be > 1");
  if (!(a.support > 0)) throw Usage("--lens-support must be > 0");
  if (!(a.focus > 0 && a.focus <= 1)) throw Usage("--focus-fraction must be in (0, 1]");
  if (a.layers < 0) throw Usage("--polycube-layers must be >= 0");
  if (a.resolution < 1 || a.resolution > L4::max_polycube_resolution)
    throw Usage("--polycube-resolution must be in [1, " +
                std::to_string(L4::max_polycube_resolution) + "]");
  if (a.centre_vertex >= 0 && !a.centre_mm.empty())
    throw Usage("give --centre-vertex or --centre-mm, not both");
  if (!a.input.empty() && a.centre_vertex < 0 && a.centre_mm.empty())
    throw Usage("--centre-vertex N or --centre-mm X,Y,Z is required with an INPUT");
  if (!a.input.empty() && a.radius == -1) throw Usage("--radius-mm R is required with an INPUT");
  return a;
}

int run(const std::vector<std::string>& args) {
  bool outdir_given = false;
  for (const std::string& o : args)
    outdir_given = outdir_given || o == "-o";
  if (!outdir_given) throw Usage("-o OUTDIR is required");
  Surface_args a = parse(args);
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
  auto np = L4::parameters::polycube_resolution(a.resolution).polycube_layers(a.layers);
  const L4::Polycube_cover_3 cover =
      a.box_cover ? L4::make_bounding_box_cover(s, np) : L4::make_polycube_cover(s, np);
  const L4::Surface_magnification_result r = L4::magnify_surface(s, cover, lens,
                                                                 L4::parameters::focus_zoom(a.zoom)
                                                                     .lens_support(a.support)
                                                                     .focus_fraction(a.focus)
                                                                     .lens_profile(a.profile));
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
  write_report(d + "/report.json", a.input.empty() ? "man.off (CGAL demo data)" : a.input, cover,
               lens, r);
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
      std::cout << kSurfaceHelp;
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
