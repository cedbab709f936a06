// The one list of named parameters (internal/parameter_list.h) against everything that repeats
// it: the library's defaults, `lens4d magnify --help`, the manual's named-parameter table
// (doc/named_parameters.doxy, used by doc/pages/named_parameters.md) and report.json, where each
// flag and each of its older aliases must put the value given under the parameter's name.
#include <boost/test/unit_test.hpp>

#include "hostile_support.h"
#include "options_support.h"

#include <CGAL_Lens4D/IO/mesh_io.h>
#include <CGAL_Lens4D/IO/volume_io.h>
#include <CGAL_Lens4D/grid_tetrahedralization.h>
#include <CGAL_Lens4D/internal/options.h>
#include <CGAL_Lens4D/internal/parameter_list.h>
#include <CGAL_Lens4D/internal/segmentation_options.h>
#include <CGAL_Lens4D/surface_lens.h>

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <cctype>
#include <map>
#include <set>
#include <sstream>
#include <string>
#include <vector>

namespace L4 = CGAL::Lens4D;
namespace I = CGAL::Lens4D::internal;

namespace {

using namespace hostile;

std::string squeeze(const std::string& s) { // words separated by one space, no backticks
  std::istringstream in(s);
  std::string out;
  for (std::string w; in >> w;) {
    w.erase(std::remove(w.begin(), w.end(), '`'), w.end());
    out += (out.empty() ? "" : " ") + w;
  }
  return out;
}

std::vector<std::string> words(const std::string& s) {
  std::istringstream in(s);
  std::vector<std::string> w;
  for (std::string x; in >> x;)
    w.push_back(x);
  return w;
}

/// The option blocks of --help: first line "  --flag VALUE ..." with its continuation lines.
std::map<std::string, std::string> help_blocks(const std::string& help) {
  std::map<std::string, std::string> blocks;
  std::istringstream in(help);
  std::string line, current;
  while (std::getline(in, line)) {
    if (line.rfind("  -", 0) == 0) {
      current = words(line)[0];
      if (current.back() == ',') current = words(line)[1]; // "-o, --output"
      BOOST_TEST(blocks.count(current) == 0, current << " is listed twice in --help");
      blocks[current] = line;
    } else if (!current.empty() && line.rfind(std::string(27, ' '), 0) == 0)
      blocks[current] += " " + line;
    else
      current.clear();
  }
  return blocks;
}

/// The text between `open` and the next "}\cgal" after it, in `row`.
std::string field(const std::string& row, const std::string& open) {
  const std::size_t a = row.find(open);
  if (a == std::string::npos) return "<no " + open + ">";
  const std::size_t b = row.find("}\\cgal", a + open.size());
  return row.substr(a + open.size(), b - a - open.size());
}

/// ALIASES of the doxygen set-up: name -> its text.
std::map<std::string, std::string> doxygen_aliases(const std::string& path) {
  std::map<std::string, std::string> aliases;
  std::istringstream in(slurp(path));
  for (std::string line; std::getline(in, line);) {
    const std::string start = "ALIASES += \"";
    if (line.rfind(start, 0) != 0) continue;
    const std::size_t eq = line.find('=', start.size());
    aliases[line.substr(start.size(), eq - start.size())] =
        line.substr(eq + 1, line.size() - eq - 2);
  }
  return aliases;
}

/// The \np_ rows that `text` uses, through the group aliases (\np_core, ...).
void used_rows(const std::string& text, const std::map<std::string, std::string>& aliases,
               std::set<std::string>& rows) {
  for (std::size_t at = text.find("\\np_"); at != std::string::npos;
       at = text.find("\\np_", at + 1)) {
    std::size_t end = at + 1;
    while (end < text.size() &&
           (std::isalnum(static_cast<unsigned char>(text[end])) || text[end] == '_'))
      ++end;
    const std::string name = text.substr(at + 1, end - at - 1);
    if (!rows.insert(name).second) continue;
    const auto a = aliases.find(name);
    if (a != aliases.end()) used_rows(a->second, aliases, rows);
  }
}

/// The rows of the volume lens's list, then (`with_surface`) those of the surface lens's.
std::vector<const I::Parameter_info*> all_rows(bool with_surface = true) {
  std::vector<const I::Parameter_info*> rows;
  for (const I::Parameter_info& p : I::user_parameters)
    rows.push_back(&p);
  if (with_surface)
    for (const I::Parameter_info& p : I::surface_parameters)
      rows.push_back(&p);
  return rows;
}

bool is_surface_row(const std::string& name) {
  for (const I::Parameter_info& p : I::surface_parameters)
    if (name == p.name) return true;
  return false;
}

const std::string kVolume = "options_list/v16.nii";

nlohmann::json report_of(const Args& options, const std::string& dir) {
  if (!fs::exists(kVolume)) {
    fs::create_directories("options_list");
    L4::Volume_3 v = L4::make_volume({{16, 16, 16}}, {{1.0, 1.0, 1.0}}, Eigen::Vector3d(0, 0, 0),
                                     L4::Voxel_type::FLOAT32, 0.0);
    for (std::size_t i = 0; i < v.data.size(); ++i)
      v.data[i] = double(i % 23);
    L4::write_volume(v, kVolume);
  }
  return run_report({"magnify", kVolume, "--radius-mm", "5", "--mesh-resolution", "8", "-q",
                     "--no-pictures", "--no-mesh", "--overwrite", "--allow-folds"},
                    options, dir);
}

} // namespace

BOOST_AUTO_TEST_SUITE(options_list)

// The library's structs start from the list's defaults.
BOOST_AUTO_TEST_CASE(defaults_are_the_list) {
  namespace D = I::defaults;
  const I::Options o;
  BOOST_TEST((o.profile == D::lens_profile));
  BOOST_TEST(o.lens_height == D::lens_height);
  BOOST_TEST(o.shape.gaussian_width == D::gaussian_width);
  BOOST_TEST(o.shape.plateau_fraction == D::plateau_fraction);
  BOOST_TEST((o.laplacian_weights == D::laplacian_weights));
  BOOST_TEST((o.flattening_weights == D::flattening_weights));
  BOOST_TEST((o.linear_solver == D::linear_solver));
  BOOST_TEST(o.solver_tolerance == D::solver_tolerance);
  BOOST_TEST(o.convergence_threshold == D::convergence_threshold);
  BOOST_TEST(o.number_of_iterations == D::number_of_iterations);
  BOOST_TEST(o.texture_transfer == D::texture_transfer);
  BOOST_TEST(o.centre_radius_fraction == D::centre_radius_fraction);
  BOOST_TEST(o.magnification == D::magnification);
  BOOST_TEST(o.magnification_tolerance == D::magnification_tolerance);
  BOOST_TEST(o.refinement_stretch_ratio == D::refinement_stretch_ratio);
  BOOST_TEST(o.refinement_maximum_cells == D::refinement_maximum_cells);
  BOOST_TEST(o.refinement_curvature == D::refinement_curvature); // refine2
  BOOST_TEST((o.preserved_axis == D::preserved_axis));
  BOOST_TEST(o.progress == D::progress_stream);
  BOOST_TEST(o.warm_start == D::warm_start);
  BOOST_TEST(o.mesh_resolution == D::mesh_resolution);
  BOOST_TEST((o.interpolation == D::interpolation));
  BOOST_TEST(o.background_value == D::background_value);
  BOOST_TEST(o.lamar_focus_radius_fraction == D::lamar_focus_radius_fraction); // cliwork2
  BOOST_TEST(o.fisheye_distortion == D::fisheye_distortion);
  const I::Segmentation_options s;
  BOOST_TEST(s.lens_margin == D::lens_margin);
  BOOST_TEST(s.centre_skeleton == D::centre_skeleton);
  BOOST_TEST(s.extend_skeleton == D::extend_skeleton);
  BOOST_TEST(s.object_band_width == D::object_band_width);
  BOOST_TEST(s.object_core_margin == D::object_core_margin);
  BOOST_TEST((s.object_band_axis_weights == D::object_band_axis_weights));
  BOOST_TEST(s.object_lens_scale == D::object_lens_scale);
  BOOST_TEST(s.object_band == D::object_band);
  const I::Cover_options c;
  BOOST_TEST(c.resolution == D::polycube_resolution);
  BOOST_TEST(c.layers == D::polycube_layers);
  const I::Surface_lens_options sl;
  BOOST_TEST(sl.lens_support == D::lens_support);
  BOOST_TEST(sl.focus_fraction == D::focus_fraction);
  BOOST_TEST(sl.focus_zoom == D::focus_zoom);
  // the named-parameter readers start from the same defaults
  const I::Cover_options read = I::read_cover_options(CGAL::parameters::default_values());
  BOOST_TEST(read.resolution == D::polycube_resolution);
  BOOST_TEST(read.layers == D::polycube_layers);
  BOOST_TEST(I::ranges::polycube_resolution.high == L4::max_polycube_resolution);
  // the defaults are in their ranges, and the ranges are what validate() refuses
  for (const I::Parameter_info* p : all_rows())
    BOOST_TEST(p->range.is_any() == (p->range.text[0] == '\0'));
  o.validate();
  I::Options bad;
  bad.solver_tolerance = 1;
  BOOST_CHECK_THROW(bad.validate(), L4::Error);
  bad = I::Options();
  bad.centre_radius_fraction = 1; // (0, 1]: accepted
  bad.validate();
}

namespace {

/// The rows of the list (`with_surface`: and of the surface list) whose flag or an alias heads a
/// block of `blocks` (a --help): each such
/// block is headed by the row's flag (never by an alias), with the row's value name,
/// documentation, unit and default (`defaults_here`: a subcommand's own default, by name), and
/// lists every alias.
std::set<std::string> check_help_rows(const std::map<std::string, std::string>& blocks,
                                      const std::map<std::string, std::string>& defaults_here,
                                      bool with_surface = false) {
  std::set<std::string> found;
  for (const I::Parameter_info* row : all_rows(with_surface)) {
    const I::Parameter_info& p = *row;
    if (p.flag[0] == '\0') continue;
    BOOST_TEST_CONTEXT("parameter " << p.name) {
      for (const std::string& a : words(p.aliases))
        BOOST_TEST(blocks.count(a) == 0, a << " heads its own block: it is an alias of " << p.flag);
      const auto b = blocks.find(p.flag);
      if (b == blocks.end()) continue;
      found.insert(p.name);
      const std::string text = squeeze(b->second);
      BOOST_TEST(words(text).at(1) == p.value);
      BOOST_TEST(text.find(squeeze(p.doc)) != std::string::npos, text);
      const auto here = defaults_here.find(p.name);
      const std::string unit_default =
          "(" + std::string(p.unit) + "; " +
          (here == defaults_here.end() ? p.help_default : here->second) + ")";
      BOOST_TEST(text.find(unit_default) != std::string::npos, unit_default << " not in " << text);
      for (const std::string& a : words(p.aliases))
        BOOST_TEST(text.find(a) != std::string::npos, a << " not in " << text);
    }
  }
  return found;
}

} // namespace

// Each row with a flag has one block in `lens4d magnify --help`: the flag, its value, its
// documentation, unit, default and aliases; and no two rows share a flag or an alias.
BOOST_AUTO_TEST_CASE(help_is_the_list) {
  const Result help = run({"magnify", "--help"});
  BOOST_TEST_REQUIRE(help.status == 0);
  const std::map<std::string, std::string> blocks = help_blocks(help.out);
  const std::set<std::string> found = check_help_rows(blocks, {});
  std::set<std::string> names;
  for (const I::Parameter_info& p : I::user_parameters) {
    if (p.flag[0] == '\0') continue;
    BOOST_TEST(found.count(p.name) == 1, p.flag << " is not in --help");
    BOOST_TEST(names.insert(p.flag).second, p.flag << " twice in the list");
    for (const std::string& a : words(p.aliases))
      BOOST_TEST(names.insert(a).second, a << " twice in the list");
  }
  // the surface rows are not options of magnify; their flags are not the volume list's
  std::set<std::string> surface_names;
  for (const I::Parameter_info& p : I::surface_parameters) {
    BOOST_TEST(blocks.count(p.flag) == 0, p.flag << " is in lens4d magnify --help");
    BOOST_TEST(names.count(p.flag) == 0, p.flag << " is a flag of both lists");
    BOOST_TEST(surface_names.insert(p.flag).second, p.flag << " twice in the surface list");
    for (const std::string& a : words(p.aliases))
      BOOST_TEST(surface_names.insert(a).second, a << " twice in the surface list");
  }
}

// The manual's row of each parameter has the list's description, type and default, and the
// named-parameter page shows it (directly or through a group such as \np_core).
BOOST_AUTO_TEST_CASE(manual_table_is_the_list) {
  const std::string doc = LENS4D_SOURCE_DIR "/doc/";
  const std::map<std::string, std::string> aliases = doxygen_aliases(doc + "named_parameters.doxy");
  std::set<std::string> shown;
  used_rows(slurp(doc + "pages/named_parameters.md"), aliases, shown);
  for (const I::Parameter_info* q : all_rows()) {
    const I::Parameter_info& p = *q;
    BOOST_TEST_CONTEXT("parameter " << p.name) {
      const auto row = aliases.find(std::string("np_") + p.name);
      BOOST_TEST_REQUIRE((row != aliases.end()), "no row np_" << p.name);
      const std::string& r = row->second;
      BOOST_TEST(field(r, "\\cgalParamNBegin{") == p.name);
      BOOST_TEST(field(r, "\\cgalParamDescription{") == p.doc);
      BOOST_TEST(field(r, "\\cgalParamType{") == "`" + std::string(p.type) + "`");
      BOOST_TEST(field(r, "\\cgalParamDefault{") == p.manual_default);
      BOOST_TEST(shown.count(std::string("np_") + p.name) == 1,
                 "named_parameters.md does not show np_" << p.name);
    }
  }
}

// Every flag and every older alias puts its value under the parameter's name in report.json,
// once; the two spellings give the same parameters.
BOOST_AUTO_TEST_CASE(flags_and_aliases_reach_the_report) {
  Args by_flag, by_alias;
  for (const I::Parameter_info& p : I::user_parameters) {
    if (p.flag[0] == '\0' || std::string(p.name) == "magnification" || needs_objects(p.name) ||
        own_run(p.name))
      continue;
    const auto v = test_values().find(p.name);
    BOOST_TEST_REQUIRE((v != test_values().end()), "no test value for " << p.name);
    by_flag.insert(by_flag.end(), {p.flag, v->second.first});
    const std::vector<std::string> a = words(p.aliases);
    by_alias.insert(by_alias.end(), {a.empty() ? p.flag : a.back(), v->second.first});
  }
  // --object-band-width is for the offset object lens only (on a sphere run it plays no part)
  for (Args* a : {&by_flag, &by_alias})
    a->insert(a->end(), {"--object-lens", "offset"});
  const nlohmann::json f = report_of(by_flag, "by_flag");
  const nlohmann::json a = report_of(by_alias, "by_alias");
  const nlohmann::json m = report_of({"--magnification", "1.2"}, "magnification");
  for (const I::Parameter_info& p : I::user_parameters) {
    if (p.flag[0] == '\0') continue;
    BOOST_TEST_CONTEXT("parameter " << p.name) {
      BOOST_TEST_REQUIRE(test_values().count(p.name) == 1u, "no test value for " << p.name);
      // the sphere run writes the similarity lens's rows at their defaults (given: a test of
      // their own, similarity_flags_reach_the_report)
      const nlohmann::json want =
          needs_objects(p.name)
              ? nlohmann::json::parse(p.help_default == std::string("none") ? "0" : p.help_default)
          : own_run(p.name) ? nlohmann::json(p.help_default)
                            : test_values().at(p.name).second;
      const nlohmann::json& got =
          std::string(p.name) == "magnification" ? m["parameters"] : f["parameters"];
      BOOST_TEST_REQUIRE(got.contains(p.name));
      BOOST_TEST(got[p.name] == want, got[p.name].dump() << " instead of " << want.dump());
      // the default run writes the default (or null: omitted)
      BOOST_TEST(m["parameters"].contains(p.name));
    }
  }
  BOOST_TEST(a["parameters"] == f["parameters"], a["parameters"].dump()
                                                     << " vs " << f["parameters"].dump());
  // each parameter once: not again under "lens" or "mesh"
  for (const nlohmann::json* r : {&f, &m})
    for (const char* part : {"lens", "mesh", "results"})
      for (const auto& item : (*r)[part].items())
        BOOST_TEST(!(*r)["parameters"].contains(item.key()), item.key() << " twice");
  BOOST_TEST(!m["lens"].contains("requested_magnification"));
  BOOST_TEST(m["mesh"]["kind"] == "grid");
  BOOST_TEST(!m["parameters"].contains("kind"));
}

namespace {

// `magnify` with `options` last fails with exit status 2 and one line containing `fragment`.
void usage_errors(const std::vector<std::pair<Args, std::string>>& rows) {
  for (const auto& row : rows) {
    Args a = {"magnify", "options_list/none.nii", "-o", "options_list/bad"};
    a.insert(a.end(), row.first.begin(), row.first.end());
    const Result r = run(a);
    BOOST_TEST_CONTEXT(row.first[0]) {
      BOOST_TEST(r.status == 2);
      check_message(r, row.second);
    }
  }
}

} // namespace

// A value out of the list's range is a usage error (exit 2) naming the option and the range.
BOOST_AUTO_TEST_CASE(ranges_are_usage_errors) {
  usage_errors({
      {{"--solver-tolerance", "1"}, "--solver-tolerance: '1' must be in (0, 1)"},
      {{"--magnification-tolerance", "0.5"}, "must be in (0, 0.5)"},
      {{"--centre-radius-fraction", "0"}, "must be in (0, 1]"},
      {{"--tolerance", "-1"}, "--tolerance: '-1' must be finite and > 0"},
      {{"--plateau-fraction", "1"}, "must be in [0, 1)"},
      {{"--lens-margin", "-1"}, "must be finite and >= 0"},
      {{"--object-band-width", "0"}, "--object-band-width: '0' must be finite and > 0"},
      {{"--object-band-width", "-1"}, "--object-band-width: '-1' must be finite and > 0"},
      {{"--object-band-width", "nan"}, "--object-band-width: 'nan' is not a finite number"},
      {{"--object-band-width", "5"},
       "--object-band-width and --object-band are for --object-lens offset"},
      {{"--object-lens", "offset", "--object-band", "cubic"}, "--object-band: unknown 'cubic'"},
      // --object-lens similarity (objshape): its rings and its lift's height factor
      {{"--object-lens", "cubic"}, "--object-lens: unknown 'cubic'"},
      // (simparams: rows of the list, their range's messages)
      {{"--object-similarity-rings", "-1"}, "--object-similarity-rings: '-1' must be in [0, 16]"},
      {{"--object-similarity-rings", "17"}, "--object-similarity-rings: '17' must be in [0, 16]"},
      {{"--object-similarity-rings", "1.5"}, "'1.5' is not an integer"},
      {{"--object-similarity-rings", "nan"}, "'nan' is not a finite number"},
      {{"--object-lift-height-factor", "-0.1"}, "'-0.1' must be finite and >= 0"},
      {{"--object-lift-height-factor", "inf"}, "--object-lift-height-factor: 'inf'"},
      {{"--object-lift-height-factor", "nan"}, "'nan' is not a finite number"},
      {{"--object-magnification", "1"},
       "--object-magnification: '1' must be 0 (none) or finite and > 1"},
      {{"--object-magnification", "-2"}, "'-2' must be 0 (none) or finite and > 1"},
      {{"--object-magnification", "nan"}, "--object-magnification: 'nan' is not a finite"},
      {{"--object-magnification", "2"}, "--object-magnification needs --lens-labels"},
      {{"--object-similarity-rings", "2"}, "are for --object-lens similarity with --lens-labels"},
      {{"--object-lift-height-factor", "0.1"}, "are for --object-lens similarity"},
      {{"--number-of-iterations", "0"}, "must be >= 1"},
      // the offset lens's core margin and per-axis band weights (cliwork)
      {{"--object-lens", "offset", "--object-core-margin", "-1"},
       "--object-core-margin: '-1' must be finite and >= 0"},
      {{"--object-lens", "offset", "--object-core-margin", "inf"},
       "--object-core-margin: 'inf' is not a finite number"},
      {{"--object-core-margin", "1"},
       "--object-core-margin and --object-band-axis-weights are for --object-lens offset"},
      {{"--object-lens", "offset", "--object-band-axis-weights", "1,0,1"},
       "--object-band-axis-weights: '1,0,1' must be three values finite and > 0"},
      {{"--object-lens", "offset", "--object-band-axis-weights", "1,-2,1"},
       "must be three values finite and > 0"},
      {{"--object-lens", "offset", "--object-band-axis-weights", "1,1"},
       "--object-band-axis-weights needs 3 comma-separated numbers"},
      {{"--object-lens", "offset", "--object-band-axis-weights", "1,x,1"},
       "is not a list of finite numbers"},
      {{"--object-band-axis-weights", "1,1,1"}, "are for --object-lens offset"},
      {{"--object-lens", "offset", "--object-band", "harmonic", "--object-band-axis-weights",
        "1,2,1"},
       "--object-band-axis-weights is for --object-band distance"},
      // the classical lenses' own parameters (cliwork2) and the curvature criterion's flag
      {{"--lamar-focus-radius-fraction", "1"},
       "--lamar-focus-radius-fraction: '1' must be in (0, 1)"},
      {{"--lamar-focus-radius-fraction", "0"}, "must be in (0, 1)"},
      {{"--fisheye-distortion", "-1"},
       "--fisheye-distortion: '-1' must be 0 (searched) or finite and > 0"},
      {{"--fisheye-distortion", "inf"}, "--fisheye-distortion: 'inf'"},
      {{"--method", "fisheye", "--fisheye-distortion", "2", "--magnification", "2"},
       "give --fisheye-distortion D or --magnification M, not both"},
      {{"--method", "fisheye"},
       "--method fisheye needs --magnification M or --fisheye-distortion D"},
      {{"--method", "lamar", "--fisheye-distortion", "2"},
       "--method lamar needs --magnification M"},
      {{"--refinement-curvature", "-0.1"},
       "--refinement-curvature: '-0.1' must be finite and >= 0"},
  });
}

// The parser (CLI11) keeps the old parser's rules and messages: the spelling given is named,
// a value is the next argument whatever it looks like, anything else starting with '-' is an
// unknown option, one INPUT, and the last of repeated options counts.
BOOST_AUTO_TEST_CASE(parser_keeps_todays_rules) {
  usage_errors({
      {{"--radius-mm"}, "--radius-mm needs a value"},
      {{"-5"}, "unknown option -5 (see lens4d --help)"},
      {{"--", "x"}, "unknown option --"},
      {{"--frobnicate"}, "unknown option --frobnicate"},
      {{"--center-skeleton", "maybe"}, "--center-skeleton: 'maybe' is not true or false"},
      {{"--profile", "wobble"}, "--profile: unknown lens profile 'wobble'"},
      {{"second.nii"}, "more than one INPUT given: 'options_list/none.nii' and 'second.nii'"},
      {{"--centre-mm", "-1,-2,-3", "--centre-voxel", "1,2,3"}, "not both"},
  });
  const nlohmann::json r = report_of(
      {"--iterations", "3", "--number-of-iterations", "7", "--solver", "cg", "--linear-solver",
       "ldlt", "--profile", "plateau", "--lens-profile", "spherical_cap", "--center-mm", "7,6,5"},
      "repeated");
  BOOST_TEST(r["parameters"]["number_of_iterations"] == 7);
  BOOST_TEST(r["parameters"]["linear_solver"] == "ldlt");
  BOOST_TEST(r["parameters"]["lens_profile"] == "spherical_cap");
  BOOST_TEST(r["lens"]["centre_mm"] == nlohmann::json::array({7.0, 6.0, 5.0})); // old spelling
}

namespace {

/// The rows of the list that a subcommand sets (its --help shows exactly these), and its own
/// defaults where they are not the library's.
struct Subcommand_rows {
  std::string name;
  std::set<std::string> rows;
  std::map<std::string, std::string> defaults_here;
};

std::vector<Subcommand_rows> subcommand_rows() {
  const std::set<std::string> core = {
      "lens_profile",          "lens_height",         "plateau_fraction", "gaussian_width",
      "laplacian_weights",     "flattening_weights",  "linear_solver",    "solver_tolerance",
      "convergence_threshold", "number_of_iterations"};
  std::set<std::string> solid = core;
  solid.insert(
      {"magnification", "magnification_tolerance", "centre_radius_fraction", "texture_transfer"});
  std::set<std::string> surface = core;
  for (const I::Parameter_info& p : I::surface_parameters)
    surface.insert(p.name);
  return {{"solid", solid, {{"lens_profile", "plateau"}}},
          {"surface", surface, {{"lens_profile", "plateau"}}},
          {"apply", {"interpolation"}, {}}};
}

const std::string kSphere = "options_list/sphere.off";   // surface
const std::string kSolidMesh = "options_list/grid.mesh"; // solid: a tetrahedral INPUT, used as is

/// A UV sphere of radius 5 about (5, 5, 5): 24 meridians, 12 parallels, the poles first and last.
void write_sphere(const std::string& path) {
  const int nu = 24, nv = 12;
  const double pi = std::acos(-1.0);
  std::ofstream f(path);
  f << "OFF\n" << 2 + (nv - 1) * nu << " " << 2 * nu * (nv - 1) << " 0\n5 5 10\n";
  f.precision(17);
  for (int j = 1; j < nv; ++j)
    for (int i = 0; i < nu; ++i) {
      const double t = pi * j / nv, p = 2 * pi * i / nu;
      f << 5 + 5 * std::sin(t) * std::cos(p) << " " << 5 + 5 * std::sin(t) * std::sin(p) << " "
        << 5 + 5 * std::cos(t) << "\n";
    }
  f << "5 5 0\n";
  const auto ring = [nu](int j, int i) { return 1 + (j - 1) * nu + i % nu; };
  const int south = 1 + (nv - 1) * nu;
  for (int i = 0; i < nu; ++i)
    f << "3 0 " << ring(1, i) << " " << ring(1, i + 1) << "\n3 " << south << " "
      << ring(nv - 1, i + 1) << " " << ring(nv - 1, i) << "\n";
  for (int j = 1; j + 1 < nv; ++j)
    for (int i = 0; i < nu; ++i)
      f << "3 " << ring(j, i) << " " << ring(j + 1, i) << " " << ring(j + 1, i + 1) << "\n3 "
        << ring(j, i) << " " << ring(j + 1, i + 1) << " " << ring(j, i + 1) << "\n";
}

/// report.json of `lens4d CMD` in the box [0, 10]^3 (solid: its grid mesh; surface: the sphere;
/// a small lens, a coarse mesh) with `options`.
nlohmann::json subcommand_report(const std::string& cmd, const Args& options,
                                 const std::string& dir) {
  if (!fs::exists(kSolidMesh)) {
    fs::create_directories("options_list");
    write_sphere(kSphere);
    L4::write_medit_mesh(
        L4::make_grid_tetrahedral_mesh(L4::Point_3(0, 0, 0), L4::Point_3(10, 10, 10), 9, 9, 9),
        kSolidMesh);
  }
  Args a = cmd == "solid" ? Args{"solid", kSolidMesh, "--centre", "5,5,5", "--radius", "2.5", "-q"}
                          : Args{"surface",     kSphere, "--centre-vertex",       "0",
                                 "--radius-mm", "3",     "--polycube-resolution", "8"};
  a.insert(a.end(), {"--overwrite", "--allow-folds"});
  return run_report(a, options, dir);
}

} // namespace

// The --help of solid, surface and apply shows the rows each sets, each block as the list
// writes it; a row with no default of its own here is the very block of `magnify --help`.
BOOST_AUTO_TEST_CASE(subcommand_help_is_the_list) {
  const Result magnify = run({"magnify", "--help"});
  const std::map<std::string, std::string> magnify_blocks = help_blocks(magnify.out);
  for (const Subcommand_rows& c : subcommand_rows())
    BOOST_TEST_CONTEXT("lens4d " << c.name) {
      const Result help = run({c.name, "--help"});
      BOOST_TEST_REQUIRE(help.status == 0);
      const std::map<std::string, std::string> blocks = help_blocks(help.out);
      const std::set<std::string> found =
          check_help_rows(blocks, c.defaults_here, c.name == "surface");
      for (const std::string& name : c.rows)
        BOOST_TEST(found.count(name) == 1, name << " is not in lens4d " << c.name << " --help");
      for (const std::string& name : found) {
        BOOST_TEST(c.rows.count(name) == 1, name << ": not expected in --help");
        const std::string flag = I::find_user_parameter(name.c_str())->flag;
        if (c.defaults_here.count(name) == 0 && !is_surface_row(name))
          BOOST_TEST(squeeze(blocks.at(flag)) == squeeze(magnify_blocks.at(flag)));
      }
    }
}

// Every flag and older alias of solid and surface puts its value under the parameter's name in
// report.json's "parameters", once; the default run writes each of them.
BOOST_AUTO_TEST_CASE(subcommand_flags_and_aliases_reach_the_report) {
  for (const Subcommand_rows& c : subcommand_rows()) {
    if (c.name == "apply") continue; // no report
    BOOST_TEST_CONTEXT("lens4d " << c.name) {
      const auto value = [&](const std::string& name) {
        // the default profile here is plateau: another one shows that the option reaches it
        return name == "lens_profile"
                   ? std::pair<std::string, nlohmann::json>{"spherical_cap", "spherical_cap"}
                   : test_values().at(name);
      };
      Args by_flag, by_alias;
      for (const std::string& name : c.rows) {
        if (name == "magnification") continue; // a run of its own (not with a height)
        const I::Parameter_info& p = *I::find_user_parameter(name.c_str());
        by_flag.insert(by_flag.end(), {p.flag, value(name).first});
        const std::vector<std::string> a = words(p.aliases);
        by_alias.insert(by_alias.end(), {a.empty() ? p.flag : a.back(), value(name).first});
      }
      const nlohmann::json f = subcommand_report(c.name, by_flag, c.name + "_by_flag");
      const nlohmann::json a = subcommand_report(c.name, by_alias, c.name + "_by_alias");
      const nlohmann::json d = subcommand_report(c.name, {}, c.name + "_default");
      for (const std::string& name : c.rows)
        BOOST_TEST_CONTEXT("parameter " << name) {
          BOOST_TEST(d["parameters"].contains(name));
          // a surface row's default here is the one its --help shows (the row's HELP_DEFAULT)
          // (but the resolution, which subcommand_report() sets to 8 to keep the runs short)
          if (is_surface_row(name) && name != "polycube_resolution")
            BOOST_TEST(
                d["parameters"][name] ==
                    nlohmann::json::parse(I::find_user_parameter(name.c_str())->help_default),
                d["parameters"][name].dump());
          if (name == "magnification") continue;
          BOOST_TEST(f["parameters"][name] == value(name).second,
                     f["parameters"][name].dump() << " instead of " << value(name).second.dump());
        }
      BOOST_TEST(a["parameters"] == f["parameters"], a["parameters"].dump()
                                                         << " vs " << f["parameters"].dump());
      // the height used, when not given: H = r (2.5 for solid's, 3 for surface's lens)
      BOOST_TEST(d["parameters"]["lens_height"] == (c.name == "solid" ? 2.5 : 3.0));
      BOOST_TEST(d["parameters"]["lens_profile"] == "plateau");
      // each parameter once: not again outside "parameters"
      for (const auto& item : f.items())
        BOOST_TEST(!f["parameters"].contains(item.key()), item.key() << " twice");
      if (c.rows.count("magnification")) {
        const nlohmann::json m =
            subcommand_report(c.name, {"--magnification", "1.2"}, c.name + "_magnification");
        BOOST_TEST(m["parameters"]["magnification"] == 1.2);
        BOOST_TEST(d["parameters"]["magnification"] == nullptr);
      }
    }
  }
}

// focus_zoom 0 is the library's "no search" on the command line too (the row's range: 0, or
// finite and >= 1): `lens4d surface --focus-zoom 0` runs the core once at the lens height, no
// target; a value between 0 and 1 or below 0 is a usage error naming the range.
BOOST_AUTO_TEST_CASE(focus_zoom_0_is_no_search) {
  BOOST_TEST(I::ranges::focus_zoom.contains(0.0));
  BOOST_TEST(I::ranges::focus_zoom.contains(1.0)); // the library accepts 1 (the identity)
  BOOST_TEST(!I::ranges::focus_zoom.contains(0.5));
  BOOST_TEST(!I::ranges::focus_zoom.contains(-1.0));
  const nlohmann::json z = subcommand_report("surface", {"--focus-zoom", "0"}, "surface_zoom_0");
  BOOST_TEST(z["parameters"]["focus_zoom"] == 0.0);
  BOOST_TEST(z["core_magnification_target"] == 0.0); // no search: the height given (H = r)
  BOOST_TEST(z["parameters"]["lens_height"] == 3.0);
  BOOST_TEST(z["focus_area_zoom"].get<double>() > 1.0);
  for (const char* bad : {"0.5", "-1"}) {
    const Result r = run({"surface", kSphere, "--centre-vertex", "0", "--radius-mm", "3",
                          "--focus-zoom", bad, "-o", "options_list/surface_bad_zoom"});
    BOOST_TEST(r.status == 2);
    check_message(r, std::string("--focus-zoom: '") + bad +
                         "' must be 0 (no search) or finite and >= 1");
  }
}

BOOST_AUTO_TEST_SUITE_END()
