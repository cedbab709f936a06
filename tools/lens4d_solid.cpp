// lens4d solid: the 4D lens on a solid textured model (a closed surface meshed by TetGen or
// Mesh_3, a watermelon, kiwi or volume texture), from the command line. See kSolidHead.
#include "lens4d_solid.h"

#include "lens4d_cli.h"
#include "lens4d_output.h"

#include <CGAL_Lens4D/IO/mesh_io.h>
#include <CGAL_Lens4D/IO/report.h>
#include <CGAL_Lens4D/IO/solid_io.h>
#include <CGAL_Lens4D/magnify.h>
#include <CGAL_Lens4D/solid_mesh.h>
#include <CGAL_Lens4D/solid_texture.h>

#include <nlohmann/json.hpp>

#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <iostream>
#include <sstream>

namespace L4 = CGAL::Lens4D;
namespace P = CGAL::Lens4D::parameters;

namespace {

const char* kSolidHead = R"(lens4d solid - the 4D lens on a solid textured model

usage: lens4d solid [INPUT] [options] [-o OUTDIR]

INPUT: a closed triangle surface (.off, .obj, .ply, .stl), checked (closed, manifold, oriented,
  no self-intersection, non-zero volume) and oriented outward. Default: ellipsoid.off of CGAL's
  demo data (Debian package libcgal-demo) as a watermelon, the paper's Fig. 5.
  Or a tetrahedral mesh (Medit .mesh, e.g. the deformed.mesh of an earlier run), used as it is
  (checked, not re-meshed); its outer surface is the boundary that stays fixed.

options (unit; default):
)";

const char* kSolidTail = R"(
outputs in OUTDIR: deformed.mesh + deformed.sol (Medit; texture coordinates phi per vertex),
  deformed.vtu (ParaView: phi, height; per-cell distortion s1/s3 and magnification),
  deformed.node / deformed.ele (TetGen), report.json (every named parameter once, under its
  name, in "parameters"), cuts.png (three orthogonal cuts through the
  lens centre: before | after with the lens outline, and the distortion heat map).

exit status: 0 on success; 1 the data or the environment is wrong; 2 the command line is
wrong; 3 the result would contain inverted cells (see lens4d --help). Outputs: all or none.
)";

using Usage = lens4d::Usage_error;

std::vector<double> numbers(const std::string& opt, const std::string& s, std::size_t n) {
  std::vector<double> v;
  std::istringstream in(s);
  std::string item;
  while (std::getline(in, item, ',')) {
    char* end = nullptr;
    v.push_back(std::strtod(item.c_str(), &end));
    if (item.empty() || *end != '\0' || !std::isfinite(v.back()))
      throw Usage(opt + ": '" + s + "' is not a number list");
  }
  if (v.size() != n) throw Usage(opt + " needs " + std::to_string(n) + " numbers");
  return v;
}

bool is_tetrahedral_input(const std::string& path) {
  return path.size() > 5 && path.compare(path.size() - 5, 5, ".mesh") == 0;
}

/// Every choice of `lens4d solid`; the core's named parameters in `library` (Lens_request).
struct Solid_args : lens4d::Lens_request {
  Solid_args() {
    outdir = "lens4d_solid_output";
    library.profile = L4::Lens_profile::PLATEAU;
  }
  std::string input, mesher = "tetgen", texture = "watermelon";
  std::string texture_coordinates;
  double cell_size = 1.0 / 28, radius_edge = 2, radius = -1;
  unsigned seed = 1;
  std::vector<L4::Point_3> centres, fractions;
};

/// A number option of the program: `check` refuses a value with its message.
lens4d::Setter<Solid_args> solid_number(double Solid_args::*field, bool (*check)(double),
                                        const char* message) {
  return [=](Solid_args& s, const std::string& n, const std::string& v) {
    s.*field = numbers(n, v, 1)[0];
    if (!check(s.*field)) throw Usage(message);
  };
}

lens4d::Setter<Solid_args> solid_point(std::vector<L4::Point_3> Solid_args::*field) {
  return [=](Solid_args& s, const std::string& n, const std::string& v) {
    const auto p = numbers(n, v, 3);
    (s.*field).push_back(L4::Point_3(p[0], p[1], p[2]));
  };
}

/// The options of `lens4d solid`, in the order of its --help: the core's named parameters come
/// from the one list's rows (lens4d_cli.h), as in `lens4d magnify`.
const std::vector<lens4d::Option<Solid_args>>& solid_options() {
  using R = Solid_args;
  using lens4d::core_parameter;
  using lens4d::program;
  using lens4d::shared_option;
  static const std::vector<lens4d::Option<R>> options = lens4d::joined<R>(
      {{
           program({"--mesher"}, "NAME",
                   "tetgen | mesh3 (-; tetgen; tetgen keeps the surface vertices)",
                   [](R& s, const std::string&, const std::string& v) {
                     L4::mesher_from_name(v); // an unknown name: a usage error naming the option
                     s.mesher = v;
                   }),
           program({"--cell-size"}, "S",
                   "circumradius bound of the cells, relative to the bbox diagonal (1; 1/28)",
                   solid_number(
                       &R::cell_size, [](double x) { return x > 0 && x < 1; },
                       "--cell-size in (0, 1)")),
           program(
               {"--radius-edge"}, "Q", "radius-edge ratio bound (1; 2)",
               solid_number(
                   &R::radius_edge, [](double x) { return x > 1; }, "--radius-edge must be > 1")),
           program({"--texture"}, "NAME",
                   "watermelon | kiwi | FILE (a volume placed in the model's box) (-; watermelon)",
                   lens4d::text(&R::texture)),
           program({"--seed"}, "N", "seed of the procedural texture's seeds (-; 1)",
                   [](R& s, const std::string& n, const std::string& v) {
                     s.seed = unsigned(numbers(n, v, 1)[0]);
                   }),
           program(
               {"--texture-coordinates"}, "F",
               "texture coordinates phi per vertex of a .mesh INPUT (Medit .sol, as deformed.sol; "
               "the texture is placed in phi's box) (-; rest positions)",
               lens4d::text(&R::texture_coordinates)),
           program({"--centre"}, "X,Y,Z",
                   "a lens centre in model units; repeat for several lenses (-; -)",
                   solid_point(&R::centres)),
           program({"--centre-fraction"}, "U,V,W",
                   "a lens centre as fractions of the model's box (1; 0.5,0.68,0.5)",
                   solid_point(&R::fractions)),
           program({"--radius"}, "R",
                   "lens radius in model units (-; 0.35 x the smallest box side)",
                   solid_number(
                       &R::radius, [](double x) { return x > 0; }, "--radius must be > 0")),
           shared_option<R>("--height"),
           core_parameter<R>("lens_height"),
           core_parameter<R>("magnification"),
           core_parameter<R>("magnification_tolerance"),
           core_parameter<R>("centre_radius_fraction"),
           core_parameter<R>("lens_profile", "plateau"),
           core_parameter<R>("plateau_fraction"),
           core_parameter<R>("gaussian_width"),
       },
       lens4d::solver_parameters<R>(),
       {
           core_parameter<R>("texture_transfer"),
           shared_option<R>("--allow-folds"),
           shared_option<R>("-o", "output folder (-; lens4d_solid_output); not empty: refused"),
           shared_option<R>("--overwrite"),
           shared_option<R>("-q"),
       }});
  return options;
}

// The arguments through CLI11 (lens4d::read_command_line, lens4d_cli.cpp).
Solid_args parse(const std::vector<std::string>& args) {
  Solid_args s;
  const lens4d::Command_line line = lens4d::read_command_line(solid_options(), s, args);
  if (!line.unknown.empty()) throw Usage("unknown option " + line.unknown);
  const std::vector<std::string>& pos = line.positionals;
  if (!pos.empty() && pos[0].empty()) throw Usage("INPUT is empty ('')");
  if (pos.size() > 1) throw Usage("more than one INPUT ('" + pos[1] + "')");
  if (!pos.empty()) s.input = pos[0];
  lens4d::check_lens_request(s);
  if (!s.texture_coordinates.empty() && !is_tetrahedral_input(s.input))
    throw Usage("--texture-coordinates needs a tetrahedral INPUT (.mesh): a surface "
                "is meshed here, so its vertices are not known in advance");
  if (s.centres.empty() && s.fractions.empty()) s.fractions.push_back(L4::Point_3(0.5, 0.68, 0.5));
  return s;
}

// A solid model: its tetrahedral mesh (texture = rest positions), the model's own texture
// coordinates when given (else empty), the box the texture is placed in, the mesh figures.
struct Solid_model {
  L4::Tetrahedral_mesh_3 mesh;
  std::vector<L4::Point_3> phi;
  std::pair<L4::Point_3, L4::Point_3> box;
  L4::Solid_mesh_statistics ms;
  std::string mesher;
};

std::string default_input() {
  for (const char* dir :
       {static_cast<const char*>(std::getenv("LENS4D_DATA_DIR")), LENS4D_DEFAULT_MESH_DIR})
    if (dir && std::filesystem::exists(std::string(dir) + "/ellipsoid.off"))
      return std::string(dir) + "/ellipsoid.off";
  throw L4::Error(L4::Error_code::IO_ERROR,
                  "no INPUT and no ellipsoid.off: install libcgal-demo and extract it with `tar "
                  "xzf /usr/share/doc/libcgal-dev/data.tar.gz data/meshes/ellipsoid.off`, then "
                  "set LENS4D_DATA_DIR=data/meshes");
}

void progress(const Solid_args& a, const std::string& line) {
  if (!a.quiet) std::cerr << "[lens4d solid] " << line << std::endl;
}

L4::Lens_set_3 make_lenses(const Solid_args& a, const std::pair<L4::Point_3, L4::Point_3>& box) {
  const L4::Point_3 ext = box.second - box.first;
  const double radius = a.radius > 0 ? a.radius : 0.35 * ext.minCoeff();
  L4::Lens_set_3 lenses;
  for (const L4::Point_3& c : a.centres)
    lenses.add(L4::Sphere_lens_3(c, radius));
  for (const L4::Point_3& f : a.fractions)
    lenses.add(L4::Sphere_lens_3(box.first + f.cwiseProduct(ext), radius));
  return lenses;
}

void write_report(const std::string& path, const std::string& input, const Solid_args& a,
                  const nlohmann::ordered_json& parameters, const Solid_model& model,
                  const L4::Magnification_result& r, const L4::Lens_set_3& lenses,
                  std::size_t focus_seeds, std::size_t found) {
  using Json = nlohmann::ordered_json;
  const L4::Solid_mesh_statistics& ms = model.ms;
  Json lens_rows = Json::array();
  for (std::size_t i = 0; i < lenses.size(); ++i)
    lens_rows.push_back(
        Json{{"description", lenses[i].lens->description()},
             {"height", r.lens_heights.at(i)},
             {"centre_magnification", r.centre_magnification(i)},
             {"focus_distortion_mean", r.distortion.lenses[i].focus.distortion_mean},
             {"transition_distortion_mean", r.distortion.lenses[i].transition.distortion_mean}});
  const Json j{{"input", input},
               {"parameters", parameters},
               {"texture", a.texture},
               {"texture_coordinates", a.texture_coordinates.empty() ? std::string("rest positions")
                                                                     : a.texture_coordinates},
               {"mesher", model.mesher},
               {"mesh",
                {{"vertices", ms.vertices},
                 {"cells", ms.cells},
                 {"surface_vertices", ms.boundary_vertices},
                 {"volume", ms.mesh_volume},
                 {"surface_volume", ms.surface_volume},
                 {"min_dihedral_angle", ms.quality.min_dihedral_angle},
                 {"max_radius_edge_ratio", ms.quality.max_radius_edge_ratio},
                 {"seconds", ms.seconds}}},
               {"lenses", lens_rows},
               {"context_distortion_mean", r.distortion.context.distortion_mean},
               {"distortion_mean", r.distortion.all.distortion_mean},
               {"inverted_in_texture", r.distortion.inverted_in_texture},
               {"inverted_in_output", r.distortion.inverted_in_output},
               {"flattening_iterations", r.flattening.iterations},
               {"magnify_seconds", r.times.total},
               {"focus_seeds", focus_seeds},
               {"focus_seeds_found", found}};
  lens4d::write_text_file(path, j.dump(2) + "\n");
}

Solid_model read_tetrahedral_model(const std::string& input, const Solid_args& a) {
  Solid_model m;
  m.mesh = L4::read_medit_mesh(input);
  L4::require_valid_tetrahedral_mesh(m.mesh, true);
  if (!m.mesh.has_boundary_flags()) m.mesh.is_boundary = L4::compute_boundary_vertices(m.mesh);
  m.mesh.texture = m.mesh.points;
  m.mesher = "none (tetrahedral input)";
  m.ms.vertices = m.mesh.points.size();
  m.ms.cells = m.mesh.cells.size();
  for (char b : m.mesh.is_boundary)
    m.ms.boundary_vertices += b != 0;
  m.ms.mesh_volume = m.ms.surface_volume = L4::tetrahedral_mesh_volume(m.mesh);
  m.ms.quality = L4::tetrahedral_mesh_quality(m.mesh);
  m.box = L4::bounding_box(m.mesh.points);
  if (!a.texture_coordinates.empty()) {
    m.phi = L4::read_medit_solution(a.texture_coordinates);
    if (m.phi.size() != m.mesh.points.size())
      throw L4::Error(L4::Error_code::MALFORMED_FILE,
                      "'" + a.texture_coordinates + "' has " + std::to_string(m.phi.size()) +
                          " texture coordinates but '" + input + "' has " +
                          std::to_string(m.mesh.points.size()) + " vertices");
    for (const L4::Point_3& p : m.phi)
      if (!p.allFinite())
        throw L4::Error(L4::Error_code::MALFORMED_FILE,
                        "'" + a.texture_coordinates + "' has a non-finite texture coordinate");
    m.box = L4::bounding_box(m.phi);
  }
  progress(a, "tetrahedral mesh " + input + ": " + std::to_string(m.ms.vertices) + " vertices, " +
                  std::to_string(m.ms.cells) + " cells" +
                  (m.phi.empty() ? "" : ", texture coordinates from " + a.texture_coordinates));
  return m;
}

Solid_model load_model(const std::string& input, const Solid_args& a) {
  if (is_tetrahedral_input(input)) return read_tetrahedral_model(input, a);
  L4::Closed_surface_report rep;
  const L4::Triangle_surface_3 s = L4::read_closed_surface(input, &rep);
  progress(a, "surface " + input + ": " + std::to_string(rep.vertices) + " vertices, " +
                  std::to_string(rep.triangles) + " triangles" +
                  (rep.reoriented ? " (reoriented outward)" : ""));
  Solid_model m;
  m.box = L4::bounding_box(s.points);
  const double diagonal = (m.box.second - m.box.first).norm();
  m.mesh = L4::make_solid_tetrahedral_mesh(s,
                                           P::mesher(L4::mesher_from_name(a.mesher))
                                               .mesh_cell_size(a.cell_size * diagonal)
                                               .mesh_cell_radius_edge_ratio(a.radius_edge),
                                           &m.ms);
  m.mesher = L4::mesher_name(m.ms.mesher);
  progress(a, m.mesher + ": " + std::to_string(m.ms.vertices) + " vertices, " +
                  std::to_string(m.ms.cells) + " cells in " + std::to_string(m.ms.seconds) + " s");
  return m;
}

int run_solid_parsed(const std::string& input, const Solid_args& a) {
  // checked and locked first; the outputs go to its temporary folder
  lens4d::Output_folder folder(a.outdir, a.overwrite, {input, a.texture, a.texture_coordinates});
  lens4d::set_stage("reading and meshing the surface");
  const Solid_model model = load_model(input, a);
  const L4::Tetrahedral_mesh_3& mesh = model.mesh;
  const L4::Solid_mesh_statistics& ms = model.ms;
  const auto& box = model.box;
  const auto texture = L4::make_solid_texture(a.texture, box.first, box.second, a.seed);
  const L4::Lens_set_3 lenses = make_lenses(a, box);
  try {
    L4::require_lenses_inside(mesh, lenses);
  } catch (const L4::Error& e) { // the centre or radius given does not fit the model
    if (e.code() != L4::Error_code::INVALID_LENS) throw;
    throw Usage(e.what());
  }
  Solid_args used = a; // the report's parameters: the lens height used
  used.library.lens_height = a.height_mm.value_or(a.height() * lenses[0].lens->radius());
  const auto np =
      lens4d::core_named_parameters(a.library, P::lens_height(used.library.lens_height));
  lens4d::set_stage("magnifying");
  const L4::Magnification_result r =
      a.magnification ? L4::magnify(mesh, lenses, np.magnification(*a.magnification))
                      : L4::magnify(mesh, lenses, np);
  progress(a, "magnified: centre zoom " + std::to_string(r.centre_magnification()) + ", " +
                  std::to_string(r.flattening.iterations) + " iterations, " +
                  std::to_string(r.times.total) + " s");
  L4::Texture_composition_statistics composition;
  const std::vector<L4::Point_3> phi_out =
      model.phi.empty() ? r.texture
                        : L4::compose_texture_coordinates(mesh, model.phi, r.texture, &composition);
  if (!model.phi.empty())
    progress(a, "texture coordinates: " + std::to_string(composition.located) + " interpolated, " +
                    std::to_string(composition.at_rest) + " at rest, " +
                    std::to_string(composition.nearest) + " from the nearest vertex");
  const std::vector<L4::Point_3>& phi_rest = model.phi.empty() ? mesh.points : model.phi;
  const auto tracks =
      L4::track_seeds(*texture, mesh.cells, phi_out, r.points, r.centre_magnification());
  std::size_t focus = 0, found = 0;
  for (const auto& t : tracks)
    if (lenses.normalized_distance(t.before) < 0.5) {
      ++focus;
      found += t.located && t.samples > 0 && t.components == 1;
    }
  const L4::Rgb_image cuts = L4::solid_cuts_before_after(
      *texture, L4::Textured_cells{&mesh.cells, &mesh.points, &phi_rest, nullptr, &mesh.points},
      L4::Textured_cells{&mesh.cells, &r.points, &phi_out, &r.distortion.distortion, &r.texture},
      lenses, lenses[0].lens->centre());
  L4::Tetrahedral_mesh_3 out = mesh;
  out.points = r.points;
  out.texture = phi_out;
  std::vector<double> phi;
  for (const L4::Point_3& p : phi_out)
    phi.insert(phi.end(), {p[0], p[1], p[2]});
  const std::size_t folds = r.distortion.inverted_in_output + r.distortion.inverted_in_texture;
  if (folds > 0 && !a.allow_folds)
    throw lens4d::Fold_error("the result has " + std::to_string(folds) +
                             " inverted cells (folds, texture and output): lower the height or "
                             "the magnification, or give --allow-folds to write it anyway");
  lens4d::set_stage("writing the outputs");
  const std::string d = folder.temporary() + "/";
  L4::write_medit_mesh(out, d + "deformed.mesh");
  L4::write_medit_solution(phi_out, d + "deformed.sol");
  L4::write_vtu(out, d + "deformed.vtu", {{"phi", 3, phi}, {"height", 1, r.heights}},
                {{"distortion", 1, r.distortion.distortion},
                 {"magnification", 1, r.distortion.magnification}});
  L4::write_tetgen_mesh(out, d + "deformed");
  L4::write_png(cuts, d + "cuts.png");
  const nlohmann::ordered_json parameters =
      nlohmann::ordered_json::parse(L4::internal::parameters_json(
          used.library, used.segmentation, lens4d::parameter_names(solid_options())));
  write_report(d + "report.json", input, a, parameters, model, r, lenses, focus, found);
  lens4d::check_test_failure_hook(6);
  folder.commit();
  progress(a, "wrote " + a.outdir);
  std::cout << "solid " << input << " (" << texture->description() << "): " << ms.vertices
            << " vertices, " << ms.cells << " cells (" << model.mesher << "), centre zoom "
            << r.centre_magnification() << ", focus s1/s3 "
            << r.distortion.lenses[0].focus.distortion_mean << ", mean s1/s3 "
            << r.distortion.all.distortion_mean << ", inverted " << r.distortion.inverted_in_output
            << ", focus seeds found " << found << "/" << focus << "\n";
  return 0;
}

} // namespace

int run_solid(const std::vector<std::string>& args) {
  for (const std::string& a : args)
    if (a == "--help" || a == "-h") {
      std::cout << kSolidHead << lens4d::options_help(solid_options()) << kSolidTail;
      return 0;
    }
  try {
    const Solid_args a = parse(args);
    return run_solid_parsed(a.input.empty() ? default_input() : a.input, a);
  } catch (const Usage& e) {
    std::cerr << "lens4d solid: usage error: " << e.what() << "\n";
    return 2;
  }
}
