// The object lenses' rows of the one list on runs with --lens-labels (options_list suite): the
// offset lens's core margin and per-axis band weights, and the similarity lens's rows (simparams:
// object_similarity_rings, object_lift_height_factor, object_magnification), each reaching
// report.json under its name and the lens itself.
#include <boost/test/unit_test.hpp>

#include "hostile_support.h"
#include "options_support.h"

#include <CGAL_Lens4D/IO/volume_io.h>

#include <nlohmann/json.hpp>

#include <cmath>
#include <filesystem>
#include <string>
#include <tuple>

namespace L4 = CGAL::Lens4D;

namespace {

using namespace hostile;

/// An ellipsoid object (label 1, semi-axes 6, 3, 3 voxels along x, y, z) in a 28^3 grid of 1 mm.
std::string ellipsoid_labels() {
  const std::string labels = "options_list/ellipsoid.nii";
  if (!fs::exists(labels)) {
    fs::create_directories("options_list");
    L4::Volume_3 v = L4::make_volume({{28, 28, 28}}, {{1.0, 1.0, 1.0}}, Eigen::Vector3d(0, 0, 0),
                                     L4::Voxel_type::UINT8, 0.0);
    for (int k = 0; k < 28; ++k)
      for (int j = 0; j < 28; ++j)
        for (int i = 0; i < 28; ++i) {
          const double x = (i - 13.5) / 6, y = (j - 13.5) / 3, z = (k - 13.5) / 3;
          v(i, j, k) = x * x + y * y + z * z <= 1 ? 1 : 0;
        }
    v.is_label_image = true;
    L4::write_volume(v, labels);
  }
  return labels;
}

} // namespace

BOOST_AUTO_TEST_SUITE(options_list)

// The offset lens's core margin and per-axis band weights reach the lens: on an ellipsoid
// object (semi-axes 6, 3, 3 voxels along x, y, z), the report shows each object's values, and
// each changes the object's growth (a 2 mm margin: another voxel count; a narrower band across
// the long axis than along it: that axis grows more relative to the others than with equal
// weights).
BOOST_AUTO_TEST_CASE(offset_lens_flags_reach_the_lens) {
  const std::string labels = ellipsoid_labels();
  const auto object = [&](const Args& extra, const std::string& dir) {
    Args a = {"magnify",
              labels,
              "--lens-labels",
              labels + ":1",
              "--object-lens",
              "offset",
              "--object-band-width",
              "4",
              "--profile",
              "plateau",
              "--mesh-resolution",
              "14",
              "--height",
              "0.5",
              "-q",
              "--no-pictures",
              "--no-mesh",
              "--overwrite",
              "--allow-folds"};
    a.insert(a.end(), extra.begin(), extra.end());
    const nlohmann::json r = run_report(a, {}, dir);
    BOOST_TEST_REQUIRE(r["lens"]["objects"].size() == 1u);
    return std::make_pair(r["parameters"], r["lens"]["objects"][0]);
  };
  const auto base = object({}, "offset_base");
  const auto margin = object({"--object-core-margin", "2"}, "offset_margin");
  const auto weights = object({"--object-band-axis-weights", "1,0.4,0.4"}, "offset_weights");
  BOOST_TEST(base.first["object_core_margin"] == 0.0);
  BOOST_TEST(base.first["object_band_axis_weights"] == nlohmann::json::array({1.0, 1.0, 1.0}));
  BOOST_TEST(margin.first["object_core_margin"] == 2.0);
  BOOST_TEST(weights.first["object_band_axis_weights"] == nlohmann::json::array({1.0, 0.4, 0.4}));
  // each parameter once, under its name in "parameters" (issue 10 item 2), not again per object
  for (const char* copy : {"core_margin_mm", "band_axis_weights", "band_width_mm"})
    BOOST_TEST(!weights.second.contains(copy), copy << " written again for the object");
  const auto voxels = [](const nlohmann::json& o) { return o["voxels_after"].get<double>(); };
  // (measured: 232 voxels after with the margin, 324 without, 226 before)
  BOOST_TEST(std::abs(voxels(margin.second) - voxels(base.second)) > 10,
             voxels(margin.second) << " vs " << voxels(base.second));
  const auto elongation = [](const nlohmann::json& o) {
    return o["axis_ratios"][0].get<double>() / o["axis_ratios"][2].get<double>();
  };
  BOOST_TEST(elongation(weights.second) > elongation(base.second) + 1e-3,
             elongation(weights.second) << " vs " << elongation(base.second));
}

// The similarity lens's rows (the default --object-lens with --lens-labels): each flag puts its
// value under its named parameter's name in report.json's "parameters", once, and reaches the
// lens (the object's report: rings, lift factor, zoom s = cbrt(V) of --object-magnification, M
// of --magnification, else cbrt(2)); --magnification M is passed to the library as given (the
// report writes it) and the similarity lens takes it as its zoom without a search.
BOOST_AUTO_TEST_CASE(similarity_flags_reach_the_report) {
  const std::string labels = ellipsoid_labels();
  const auto object = [&](const Args& extra, const std::string& dir) {
    Args a = {"magnify", labels,          "--lens-labels", labels + ":1", "--mesh-resolution", "14",
              "-q",      "--no-pictures", "--no-mesh",     "--overwrite", "--allow-folds"};
    a.insert(a.end(), extra.begin(), extra.end());
    const nlohmann::json r = run_report(a, {}, dir);
    BOOST_TEST_REQUIRE(r["lens"]["objects"].size() == 1u);
    BOOST_TEST(r["lens"]["objects"][0]["lens"] == "similarity");
    return std::make_tuple(r["parameters"], r["lens"]["objects"][0], r["results"]);
  };
  using Run = std::tuple<nlohmann::json, nlohmann::json, nlohmann::json>;
  const auto transition = [](const Run& run) {
    return std::get<2>(run)["transition"]["distortion_mean"].get<double>();
  };
  Args given;
  for (const char* name : {"object_similarity_rings", "object_lift_height_factor"})
    given.insert(given.end(), {"--" + std::string(name), test_values().at(name).first});
  for (std::string& a : given)
    for (char& c : a)
      if (c == '_') c = '-';
  const auto plain = object({}, "similarity_plain");
  const auto rings = object(given, "similarity_rings"); // --object-similarity-rings 2, lift 0.5
  BOOST_TEST(std::get<0>(rings)["object_similarity_rings"] == 2);
  BOOST_TEST(std::get<0>(rings)["object_lift_height_factor"] == 0.5);
  BOOST_TEST(std::get<0>(rings)["object_magnification"] == 0.0);
  BOOST_TEST(std::get<1>(rings)["similarity_zoom"] == std::cbrt(2.0));
  // they reach the lens: a second ring and a lift change the transition's distortion
  BOOST_TEST(std::abs(transition(rings) - transition(plain)) > 1e-3,
             transition(rings) << " vs " << transition(plain));
  for (const auto& item : std::get<1>(rings).items())
    BOOST_TEST(!std::get<0>(rings).contains(item.key()), item.key() << " twice");
  for (const char* copy : {"similarity_rings", "lift_height_factor", "band_width_mm"})
    BOOST_TEST(!std::get<1>(rings).contains(copy), copy << " written again for the object");
  const auto volume = object({"--object-magnification", "1.5"}, "similarity_volume");
  BOOST_TEST(std::get<0>(volume)["object_magnification"] == 1.5);
  BOOST_TEST(std::get<0>(volume)["object_similarity_rings"] == 1);
  BOOST_TEST(std::get<1>(volume)["similarity_zoom"] == std::cbrt(1.5));
  const auto zoom = object({"--magnification", "1.3"}, "similarity_zoom");
  BOOST_TEST(std::get<0>(zoom)["magnification"] == 1.3); // as given (it was -1 for this lens)
  BOOST_TEST(std::get<1>(zoom)["similarity_zoom"] == 1.3);
  BOOST_TEST(std::abs(std::get<1>(zoom)["centre_magnification"].get<double>() / 1.3 - 1) < 0.02);
  // the program passes the user's parameters through: no -1 put in place of magnification
  for (const auto& f : fs::directory_iterator(LENS4D_SOURCE_DIR "/tools"))
    BOOST_TEST(slurp(f.path().string()).find("magnification(-1") == std::string::npos,
               f.path() << " overrides magnification");
}

BOOST_AUTO_TEST_SUITE_END()
