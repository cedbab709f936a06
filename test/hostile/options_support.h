// Shared by the options_list cases (test_options_list.cpp, test_object_options.cpp): a test
// value of each row, a run's report.json, the rows that need --lens-labels.
#ifndef LENS4D_TEST_HOSTILE_OPTIONS_SUPPORT_H
#define LENS4D_TEST_HOSTILE_OPTIONS_SUPPORT_H

#include "hostile_support.h"

#include <nlohmann/json.hpp>

#include <map>
#include <string>
#include <utility>

namespace hostile {

// A value other than the default for each parameter the program sets, as given on the command
// line and as report.json writes it. A new row of the list needs one here.
inline const std::map<std::string, std::pair<std::string, nlohmann::json>>& test_values() {
  static const std::map<std::string, std::pair<std::string, nlohmann::json>> v = {
      {"lens_profile", {"plateau", "plateau"}},
      {"lens_height", {"2", 2.0}},
      {"gaussian_width", {"0.8", 0.8}},
      {"plateau_fraction", {"0.4", 0.4}},
      {"laplacian_weights", {"paper", "paper"}},
      {"flattening_weights", {"scaled_cotangent", "scaled_cotangent"}},
      {"linear_solver", {"ldlt", "ldlt"}},
      {"solver_tolerance", {"1e-6", 1e-6}},
      {"convergence_threshold", {"3e-4", 3e-4}},
      {"number_of_iterations", {"7", 7}},
      {"texture_transfer", {"false", false}},
      {"centre_radius_fraction", {"0.5", 0.5}},
      {"magnification", {"1.2", 1.2}}, // a run of its own (not with a height)
      {"magnification_tolerance", {"0.05", 0.05}},
      {"refinement_stretch_ratio", {"1.5", 1.5}},
      {"refinement_curvature", {"0.05", 0.05}}, // cliwork2: its flag
      {"preserved_axis", {"z", "z"}},
      {"mesh_resolution", {"9", 9}},
      {"interpolation", {"nearest", "nearest"}},
      {"background_value", {"5", 5.0}},
      {"lens_margin", {"1.5", 1.5}},
      {"centre_skeleton", {"false", false}},
      {"extend_skeleton", {"false", false}},
      {"object_band_width", {"7.5", 7.5}}, // with --object-lens offset (flags_and_aliases...)
      {"object_core_margin", {"1.5", 1.5}},
      {"object_band_axis_weights", {"1,0.5,0.25", nlohmann::json::array({1.0, 0.5, 0.25})}},
      // objnp: the gauge and shape lenses' border; the offset lens's band (a run of its own,
      // own_run(): the harmonic band takes no axis weights)
      {"object_lens_scale", {"3", 3.0}},
      {"object_band", {"harmonic", "harmonic"}},
      // the similarity lens's (simparams): runs with --lens-labels (needs_objects())
      {"object_similarity_rings", {"2", 2}},
      {"object_lift_height_factor", {"0.5", 0.5}},
      {"object_magnification", {"1.5", 1.5}},
      // the classical lenses' own (cliwork2; on the 4D run they play no part)
      {"lamar_focus_radius_fraction", {"0.4", 0.4}},
      {"fisheye_distortion", {"1.5", 1.5}},
      // the surface block (lens4d surface)
      {"polycube_resolution", {"9", 9}},
      {"polycube_layers", {"2", 2}},
      {"lens_support", {"1.7", 1.7}},
      {"focus_fraction", {"0.6", 0.6}},
      {"focus_zoom", {"1.2", 1.2}},
  };
  return v;
}

/// The rows that only a run with --lens-labels and the similarity lens takes (the drift test's
/// sphere run leaves them at their defaults; similarity_flags_reach_the_report gives them).
inline bool needs_objects(const std::string& name) {
  return name == "object_similarity_rings" || name == "object_lift_height_factor" ||
         name == "object_magnification";
}

/// The rows that the drift test's sphere run leaves at their defaults because they conflict with
/// another row's test value (object_band harmonic with the axis weights); test_lens4d_program's
/// offset_object_lens_runs_and_is_reported gives them.
inline bool own_run(const std::string& name) {
  return name == "object_band";
}

/// report.json of the run `a` with `options` and `-o options_list/DIR` added (exit status 0).
inline nlohmann::json run_report(Args a, const Args& options, const std::string& dir) {
  a.insert(a.end(), options.begin(), options.end());
  a.insert(a.end(), {"-o", "options_list/" + dir});
  const Result r = run(a);
  BOOST_TEST_REQUIRE(r.status == 0, r.err);
  return nlohmann::json::parse(slurp("options_list/" + dir + "/report.json"));
}

} // namespace hostile

#endif
