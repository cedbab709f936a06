// The lens4d program: a real run, --help, and bad inputs that must fail cleanly, writing nothing.
#include "lens4d_program_support.h"

#include <CGAL_Lens4D/segmentation.h>

#include <Eigen/LU>
#include <nlohmann/json.hpp>

#include <sys/stat.h>
#include <sys/wait.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <sstream>

using namespace volume_test;

namespace {

// A 4x4x4 float NRRD written by hand (a test fixture), with one value and given spacings.
void write_nrrd(const std::string& path, float value, const std::string& spacings) {
  std::ofstream f(path, std::ios::binary);
  f << "NRRD0004\ntype: float\ndimension: 3\nsizes: 4 4 4\nspacings: " << spacings
    << "\nencoding: raw\nendian: little\n\n";
  for (int i = 0; i < 64; ++i) {
    const float x = i == 21 ? value : float(i);
    f.write(reinterpret_cast<const char*>(&x), sizeof x);
  }
}

// A number following `key` in a report (the first occurrence after `from`); NaN if absent.
double number_after(const std::string& report, const std::string& key, std::size_t from = 0) {
  const std::size_t at = report.find("\"" + key + "\": ", from);
  if (at == std::string::npos) return std::nan("");
  return std::stod(report.substr(at + key.size() + 4));
}

// A tube of label 5 (radius 6 mm, along z) and a slab of label 2 on a 1 mm grid of 32 x 32 x 48
// voxels, and an intensity volume on the same grid: 100 in the tube, 60 in the slab, 20 + i/4
// elsewhere. Written as tube_labels.nii and tube.nii.
void write_tube_volumes() {
  L4::Volume_3 labels = L4::make_volume({{32, 32, 48}}, {{1.0, 1.0, 1.0}}, Eigen::Vector3d(0, 0, 0),
                                        L4::Voxel_type::UINT8, 0.0);
  labels.is_label_image = true;
  L4::Volume_3 gray = L4::make_volume({{32, 32, 48}}, {{1.0, 1.0, 1.0}}, Eigen::Vector3d(0, 0, 0),
                                      L4::Voxel_type::FLOAT32, 0.0);
  for (int k = 0; k < 48; ++k)
    for (int j = 0; j < 32; ++j)
      for (int i = 0; i < 32; ++i) {
        const bool tube = std::hypot(i - 15.5, j - 15.5) <= 6 && k >= 8 && k <= 39;
        const bool slab = !tube && i >= 24 && i <= 28;
        labels(i, j, k) = tube ? 5 : slab ? 2 : 0;
        gray(i, j, k) = tube ? 100 : slab ? 60 : 20 + i / 4.0;
      }
  L4::write_volume(labels, "tube_labels.nii");
  L4::write_volume(gray, "tube.nii");
}

} // namespace

BOOST_AUTO_TEST_SUITE(lens4d_program)

BOOST_AUTO_TEST_CASE(help_documents_every_option) {
  const Run r = run("--help");
  BOOST_TEST(r.status == 0);
  for (const char* opt :
       {"--centre-voxel",  "--centre-mm",     "--radius-mm", "--radius-voxels",   "--height",
        "--height-mm",     "--magnification", "--profile",   "--mesh-resolution", "--laplacian",
        "--flattening",    "--solver",        "--tolerance", "--iterations",      "--no-transfer",
        "--interpolation", "--background",    "--labels",    "--format",          "--no-pictures",
        "--mesh ",         "mesh3",           "--mesh-size", "--lens-labels",     "--no-mesh",
        "--output",        "apply",           "info"})
    BOOST_TEST(r.out.find(opt) != std::string::npos, "--help does not mention " << opt);
  BOOST_TEST(run("magnify --frobnicate").status == 2);
  BOOST_TEST(run("transmogrify").status == 2);
}

BOOST_AUTO_TEST_CASE(a_real_run_writes_every_output) {
  const std::string dir = "run_ch2";
  const Run r =
      run("magnify " + mricron("ch2.nii.gz") + " --mesh-resolution 16 --radius-mm 25 -o " + dir);
  BOOST_TEST_REQUIRE(r.status == 0, r.err);
  for (const char* f : {"magnified.nii.gz", "deformation.l4d", "deformed.mesh", "deformed.vtu",
                        "report.json", "slices.png", "distortion.png", "mip.png"})
    BOOST_TEST(exists(dir + "/" + f), "missing output " << f);
  // one progress line per stage, with its time
  for (const char* stage : {"read", "transfer", "flatten", "resample", "pictures", "write"})
    BOOST_TEST(r.err.find(std::string("[lens4d] ") + stage) != std::string::npos,
               "no progress line for " << stage);
  const L4::Volume_3 out = L4::read_volume(dir + "/magnified.nii.gz");
  BOOST_TEST((out.dims == ch2().dims));
  BOOST_TEST((out.voxel_to_world - ch2().voxel_to_world).norm() < 1e-6);
  const std::string report = slurp(dir + "/report.json");
  for (const char* key : {"\"centre_magnification\"", "\"focus\"", "\"transition\"", "\"context\"",
                          "\"inverted_cells_output\"", "\"outside_voxels\": 0",
                          "\"flattening_iterations\"", "\"times_s\"", "\"radius_mm\": 25"})
    BOOST_TEST(report.find(key) != std::string::npos, "report.json lacks " << key);
  // a target zoom instead of a height
  const Run z = run("magnify " + mricron("ch2.nii.gz") +
                    " --mesh-resolution 16 --magnification 1.8 --no-pictures --no-mesh -q -o " +
                    dir + "_zoom");
  BOOST_TEST(z.status == 0, z.err);
  const std::string zr = slurp(dir + "_zoom/report.json");
  const std::size_t at = zr.find("\"centre_magnification\": ");
  BOOST_TEST_REQUIRE(at != std::string::npos);
  const double zoom = std::stod(zr.substr(at + 24));
  BOOST_TEST(std::abs(zoom / 1.8 - 1.0) <= 0.02, "reached " << zoom);
  BOOST_TEST(zr.find("\"magnification\": 1.8") != std::string::npos); // parameters.magnification
  // segmented objects: one skeleton lens per label of aal (left hippocampus)
  const Run o =
      run("magnify " + mricron("ch2.nii.gz") + " --lens-labels " + mricron("aal.nii.gz") +
          ":37 --object-lens skeleton --mesh-resolution 20 --no-pictures --no-mesh -q -o " + dir +
          "_hippocampus");
  BOOST_TEST(o.status == 0, o.err);
  const std::string hr = slurp(dir + "_hippocampus/report.json");
  BOOST_TEST(hr.find("\"kind\": \"skeleton\"") != std::string::npos);
  BOOST_TEST(hr.find("\"d_m_mm\"") != std::string::npos);
  BOOST_TEST(hr.find("\"label\": 37") != std::string::npos);
  // the saved deformation applies to the label map on the same grid
  const Run a = run("apply " + dir + "/deformation.l4d " + mricron("aal.nii.gz") + " -o " + dir +
                    "/aal_magnified.nii");
  BOOST_TEST(a.status == 0, a.err);
  BOOST_TEST(exists(dir + "/aal_magnified.nii"));
}

// deformation.l4d is binary by default, text with --deformation-format text; `lens4d apply`
// reads both and writes byte-identical volumes from them.
BOOST_AUTO_TEST_CASE(text_and_binary_deformations_apply_identically) {
  write_tube_volumes();
  const std::string base = "magnify tube.nii --mesh-resolution 10 --no-pictures --no-mesh -q ";
  BOOST_TEST_REQUIRE(run(base + "-o def_bin").status == 0);
  const Run t = run(base + "--deformation-format text -o def_text");
  BOOST_TEST_REQUIRE(t.status == 0, t.err);
  BOOST_TEST(slurp("def_bin/deformation.l4d").substr(0, 8) == "L4DDEFB\n");
  BOOST_TEST(slurp("def_text/deformation.l4d").substr(0, 11) == "CGAL_Lens4D");
  for (const char* d : {"def_bin", "def_text"})
    BOOST_TEST(
        run(std::string("apply ") + d + "/deformation.l4d tube.nii -o " + d + "/a.nii").status ==
        0);
  const std::string a = slurp("def_bin/a.nii");
  BOOST_TEST(a.size() > 352u);
  BOOST_TEST((a == slurp("def_text/a.nii")));
  BOOST_TEST((slurp("def_bin/magnified.nii") == slurp("def_text/magnified.nii")));
  BOOST_TEST(run(base + "--deformation-format xml -o def_bad").status == 2);
}

// Labels on another grid of the same world space (JHU, FSL's MNI grid 182x218x182, on ch2's
// 181x217x181): resampled onto INPUT's grid (nearest, through both matrices), with a progress
// line; the object zoom equals that of the same labels put on ch2's grid here, independently
// (each ch2 voxel centre solved in the JHU sform by LU, rounded with lround).
BOOST_AUTO_TEST_CASE(labels_on_another_grid_of_the_same_world_space) {
  const std::string jhu_path = mricron("JHU-WhiteMatter-labels-1mm.nii.gz");
  const L4::Volume_3 jhu = L4::read_volume(jhu_path);
  BOOST_TEST_REQUIRE((jhu.dims == std::array<int, 3>{{182, 218, 182}}));
  BOOST_TEST_REQUIRE(jhu.nifti.has_value());
  const Eigen::Matrix4d S = jhu.nifti->sform_code > 0 ? jhu.nifti->sform : jhu.nifti->qform;
  const L4::Volume_3& g = ch2();
  L4::Volume_3 pre = g;
  pre.type = L4::Voxel_type::UINT8;
  pre.is_label_image = true;
  const Eigen::PartialPivLU<Eigen::Matrix4d> lu(S);
  for (int k = 0; k < g.dims[2]; ++k)
    for (int j = 0; j < g.dims[1]; ++j)
      for (int i = 0; i < g.dims[0]; ++i) {
        const Eigen::Vector4d w = g.voxel_to_world * Eigen::Vector4d(i, j, k, 1);
        const Eigen::Vector4d u = lu.solve(w);
        const long a = std::lround(u[0]), b = std::lround(u[1]), c = std::lround(u[2]);
        const bool in = a >= 0 && b >= 0 && c >= 0 && a < 182 && b < 218 && c < 182;
        pre(i, j, k) = in ? jhu(int(a), int(b), int(c)) : 0.0;
      }
  L4::write_volume(pre, "jhu_on_ch2.nii.gz");
  const std::string opts = " --lens-labels LABELS:4 --mesh-resolution 16 --no-pictures --no-mesh ";
  auto zoom_of = [&](const std::string& labels, const std::string& dir, std::string* err) {
    std::string o = opts;
    o.replace(o.find("LABELS"), 6, labels);
    const Run r = run("magnify " + mricron("ch2.nii.gz") + o + "-o " + dir);
    BOOST_TEST_REQUIRE(r.status == 0, r.err);
    if (err) *err = r.err;
    return number_after(slurp(dir + "/report.json"), "object_zoom");
  };
  std::string err;
  const double z_direct = zoom_of(jhu_path, "regrid_direct", &err);
  const double z_pre = zoom_of("jhu_on_ch2.nii.gz", "regrid_pre", nullptr);
  BOOST_TEST(err.find("resampled (nearest) onto its grid") != std::string::npos, err);
  BOOST_TEST(std::isfinite(z_direct));
  BOOST_TEST(z_direct > 1.05);
  BOOST_TEST(z_direct == z_pre);
  // no overlap: an error naming the problem, nothing written
  L4::Volume_3 far = L4::make_volume({{8, 8, 8}}, {{1.0, 1.0, 1.0}},
                                     Eigen::Vector3d(5000, 5000, 5000), L4::Voxel_type::UINT8, 1.0);
  L4::write_volume(far, "far_labels.nii");
  expect_failure("magnify " + mricron("ch2.nii.gz") + " --labels far_labels.nii --no-pictures",
                 "regrid_far", "does not overlap");
}

// --mesh mesh3: Mesh_3 on the --labels volume, with a skeleton lens, a sphere lens and a target
// zoom; the statistics in report.json; the object grows and is outlined.
BOOST_AUTO_TEST_CASE(mesh3_runs_with_skeleton_and_sphere_lenses) {
  write_tube_volumes();
  const L4::Volume_3 labels = L4::read_volume("tube_labels.nii");
  const Run r = run("magnify tube.nii --mesh mesh3 --mesh-size 4 --labels tube_labels.nii "
                    "--lens-labels tube_labels.nii:5 --object-lens skeleton --profile plateau "
                    "--height 1.5 -o m3_tube");
  BOOST_TEST_REQUIRE(r.status == 0, r.err);
  BOOST_TEST(r.err.find("[lens4d] mesh_3") != std::string::npos, r.err);
  BOOST_TEST(r.err.find("label 5: ") != std::string::npos, r.err); // cells per label
  for (const char* f : {"magnified.nii", "labels_magnified.nii", "slices.png", "deformed.vtu"})
    BOOST_TEST(exists(std::string("m3_tube/") + f), "missing output " << f);
  const std::string rep = slurp("m3_tube/report.json");
  BOOST_TEST(rep.find("\"kind\": \"mesh3\"") != std::string::npos);
  BOOST_TEST(rep.find("\"mesh3\"") == rep.rfind("\"mesh3\"")); // the mesh kind, written once
  BOOST_TEST(rep.find("\"mesh_resolution\"") == std::string::npos);
  BOOST_TEST(number_after(rep, "mesh_size_mm") == 4.0);
  BOOST_TEST(number_after(rep, "cell_size_mm") == 4.0);
  BOOST_TEST(number_after(rep, "facet_size_mm") == 2.0);
  BOOST_TEST(number_after(rep, "facet_distance_mm") == 0.5);
  // the cells of the three labels add up to the mesh's cells
  const std::size_t m3 = rep.find("\"mesh_3\": {");
  BOOST_TEST_REQUIRE(m3 != std::string::npos);
  const double cells = number_after(rep, "cells", m3);
  const std::size_t per = rep.find("\"cells_per_label\"", m3);
  BOOST_TEST_REQUIRE(per != std::string::npos);
  double sum = 0;
  for (int label : {0, 2, 5}) {
    const std::size_t at = rep.find("\"label\": " + std::to_string(label) + ",", per);
    BOOST_TEST_REQUIRE(at != std::string::npos, "no cell count of label " << label);
    const double n = number_after(rep, "cells", at);
    BOOST_TEST(n > 0);
    sum += n;
  }
  BOOST_TEST(sum == cells);
  BOOST_TEST(number_after(rep, "cells") == cells); // the mesh the lens ran on
  // voxels in no cell are counted, and the same in the pipeline's resampling
  BOOST_TEST(number_after(rep, "outside_voxels", m3) ==
             number_after(rep, "outside_voxels", rep.find("\"results\"")));
  // the tube grows, and its voxels agree with the pipeline's measured zoom
  const double zoom = number_after(rep, "object_zoom");
  const double voxel_zoom = number_after(rep, "voxel_count_zoom");
  BOOST_TEST_MESSAGE("tube on Mesh_3: zoom " << zoom << ", from voxel counts " << voxel_zoom);
  BOOST_TEST(zoom > 1.08); // 1.13 seen (a tube fills its lens: the walls move little)
  BOOST_TEST(std::abs(voxel_zoom / zoom - 1) < 0.05);
  const L4::Volume_3 lab_out = L4::read_volume("m3_tube/labels_magnified.nii");
  BOOST_TEST(double(L4::count_label_voxels(lab_out, {5})) ==
             number_after(rep, "voxels_after")); // the outline's label map is the written one
  BOOST_TEST(number_after(rep, "inverted_cells_output") == 0);

  // a sphere lens on the same Mesh_3 mesh, with a target zoom
  const Run z = run("magnify tube.nii --mesh mesh3 --mesh-size 6 --labels tube_labels.nii "
                    "--centre-voxel 15.5,15.5,24 --radius-mm 10 --magnification 1.5 "
                    "--no-pictures --no-mesh -q -o m3_sphere");
  BOOST_TEST_REQUIRE(z.status == 0, z.err);
  const std::string zr = slurp("m3_sphere/report.json");
  BOOST_TEST(zr.find("\"kind\": \"mesh3\"") != std::string::npos);
  BOOST_TEST(zr.find("\"kind\": \"sphere\"") != std::string::npos);
  BOOST_TEST(std::abs(number_after(zr, "centre_magnification") / 1.5 - 1) <= 0.02);
  // and the grid stays the default
  const Run g = run("magnify tube.nii --mesh-resolution 10 --no-pictures --no-mesh -q -o m3_grid");
  BOOST_TEST_REQUIRE(g.status == 0, g.err);
  BOOST_TEST(slurp("m3_grid/report.json").find("\"kind\": \"grid\"") != std::string::npos);
}

BOOST_AUTO_TEST_CASE(bad_inputs_fail_cleanly_and_write_nothing) {
  expect_failure("magnify /nonexistent/brain.nii.gz", "out_missing", "/nonexistent/brain.nii.gz");
  { // a truncated NIfTI
    const std::string whole = slurp(mricron("ch2.nii.gz"));
    std::ofstream("truncated.nii.gz", std::ios::binary)
        .write(whole.data(), std::streamsize(whole.size() / 2));
    expect_failure("magnify truncated.nii.gz", "out_truncated", "error");
  }
  write_nrrd("nan.nrrd", std::nanf(""), "1 1 1");
  expect_failure("magnify nan.nrrd", "out_nan", "NaN");
  write_nrrd("zero_spacing.nrrd", 1.0f, "0 1 1");
  expect_failure("magnify zero_spacing.nrrd", "out_zero_spacing", "spacing");
  write_nrrd("negative_spacing.nrrd", 1.0f, "1 -2 1");
  expect_failure("magnify negative_spacing.nrrd", "out_negative_spacing", "spacing");
  { // a raw file one byte short of 10 x 10 x 10 uint8
    std::ofstream("short.raw", std::ios::binary) << std::string(999, '\x10');
    expect_failure("magnify short.raw --raw-dims 10,10,10 --raw-type uint8", "out_raw", "999");
    std::ofstream("good.raw", std::ios::binary) << std::string(1000, '\x10');
    const Run ok = run("magnify good.raw --raw-dims 10,10,10 --raw-type uint8 --radius-mm 3 "
                       "--mesh-resolution 6 -q "
                       "--no-pictures -o out_raw_ok");
    BOOST_TEST(ok.status == 0, ok.err);
  }
  expect_failure("magnify " + mricron("ch2.nii.gz") + " --centre-voxel 500,10,10", "out_outside",
                 "outside the volume", 2);
  expect_failure("magnify " + mricron("ch2.nii.gz") + " --radius-mm 0", "out_radius0", "radius", 2);
  expect_failure("magnify " + mricron("ch2.nii.gz") + " --radius-mm -3", "out_radius_neg", "radius",
                 2);
  expect_failure("magnify " + mricron("ch2.nii.gz") + " --height -1", "out_height", "height", 2);
  expect_failure("magnify " + mricron("ch2.nii.gz") + " --profile gauss", "out_profile", "profile",
                 2);
  expect_failure("magnify " + mricron("ch2.nii.gz") + " --lens-labels " + mricron("aal.nii.gz") +
                     ":9999",
                 "out_absent_label", "9999", 2);
  // labels on another grid are resampled onto INPUT's; one that misses INPUT is refused
  L4::write_volume(L4::make_volume({{4, 4, 4}}, {{1.0, 1.0, 1.0}}, Eigen::Vector3d(900, 900, 900),
                                   L4::Voxel_type::UINT8, 1.0),
                   "small_far.nii");
  expect_failure("magnify " + mricron("ch2.nii.gz") + " --labels small_far.nii", "out_labels",
                 "does not overlap");
  // --mesh and its options
  const std::string ch2 = "magnify " + mricron("ch2.nii.gz");
  const std::string aal = " --labels " + mricron("aal.nii.gz");
  expect_failure(ch2 + " --mesh tetgen", "out_mesh_name", "--mesh: unknown 'tetgen'", 2);
  expect_failure(ch2 + " --mesh mesh3", "out_mesh3_nolabels", "--mesh mesh3 needs --labels", 2);
  expect_failure(ch2 + " --mesh mesh3 --labels small_far.nii", "out_mesh3_grid",
                 "does not overlap");
  expect_failure(ch2 + " --mesh mesh3 --labels /nonexistent/labels.nii.gz", "out_mesh3_missing",
                 "/nonexistent/labels.nii.gz");
  expect_failure(ch2 + " --mesh mesh3" + aal + " --mesh-size -3", "out_mesh_size_neg",
                 "--mesh-size", 2);
  expect_failure(ch2 + " --mesh mesh3" + aal + " --mesh-size abc", "out_mesh_size_nan",
                 "--mesh-size", 2);
  expect_failure(ch2 + " --mesh mesh3" + aal + " --mesh-size inf", "out_mesh_size_inf",
                 "--mesh-size", 2);
  expect_failure(ch2 + " --mesh mesh3" + aal + " --mesh-size 1", "out_mesh_size_small",
                 "below 4 voxel spacings", 2);
  expect_failure(ch2 + " --mesh-size 10", "out_mesh_size_grid", "--mesh-size is for --mesh mesh3",
                 2);
  expect_failure(ch2 + " --mesh mesh3" + aal + " --mesh-resolution 20", "out_mesh3_resolution",
                 "--mesh-resolution is for --mesh grid", 2);
}

BOOST_AUTO_TEST_SUITE_END()

// The options named after the named parameters they set, and today's names kept as aliases: the
// two spellings give the same report (parameters and results), each value reaches its parameter.
BOOST_AUTO_TEST_SUITE(lens4d_option_names)

nlohmann::json report_of(const std::string& options, const std::string& dir) {
  const Run r =
      run("magnify tube.nii --mesh-resolution 12 --radius-mm 12 --no-pictures --no-mesh -q " +
          options + " -o " + dir);
  BOOST_TEST_REQUIRE(r.status == 0, r.err);
  return nlohmann::json::parse(slurp(dir + "/report.json"));
}

BOOST_AUTO_TEST_CASE(old_names_are_aliases_of_the_named_parameters) {
  write_tube_volumes();
  const nlohmann::json old_names = report_of(
      "--profile plateau --laplacian paper --flattening uniform --solver ldlt --tolerance 3e-4 "
      "--iterations 7 --background 5 --center-voxel 15,14,20 --no-transfer",
      "names_old");
  const nlohmann::json new_names =
      report_of("--lens-profile plateau --laplacian-weights paper --flattening-weights uniform "
                "--linear-solver ldlt --convergence-threshold 3e-4 --number-of-iterations 7 "
                "--background-value 5 --centre-voxel 15,14,20 --texture-transfer false",
                "names_new");
  const nlohmann::json& p = new_names["parameters"];
  BOOST_TEST(p["lens_profile"] == "plateau");
  BOOST_TEST(p["laplacian_weights"] == "paper");
  BOOST_TEST(p["flattening_weights"] == "uniform");
  BOOST_TEST(p["linear_solver"] == "ldlt");
  BOOST_TEST(p["convergence_threshold"].get<double>() == 3e-4);
  BOOST_TEST(p["number_of_iterations"] == 7);
  BOOST_TEST(p["background_value"].get<double>() == 5.0);
  BOOST_TEST(p["texture_transfer"] == false);
  BOOST_TEST(new_names["lens"]["centre_voxel"] == nlohmann::json::array({15.0, 14.0, 20.0}));
  BOOST_TEST(old_names["parameters"] == p, old_names["parameters"].dump() << " vs " << p.dump());
  BOOST_TEST(old_names["lens"] == new_names["lens"]);
  BOOST_TEST(old_names["results"]["centre_magnification"] ==
             new_names["results"]["centre_magnification"]);
  BOOST_TEST(old_names["results"]["flattening_iterations"] ==
             new_names["results"]["flattening_iterations"]);
  // each parameter once: the mesh kind is under "mesh" only
  BOOST_TEST(!p.contains("mesh"));
  BOOST_TEST(new_names["mesh"]["kind"] == "grid");
}

BOOST_AUTO_TEST_CASE(new_names_reach_their_parameters) {
  const Run help = run("--help");
  for (const char* opt : {"--lens-profile", "--laplacian-weights", "--flattening-weights",
                          "--linear-solver", "--solver-tolerance", "--convergence-threshold",
                          "--number-of-iterations", "--texture-transfer", "--background-value",
                          "--magnification-tolerance", "--centre-radius-fraction", "--lens-margin",
                          "--centre-skeleton", "--extend-skeleton", "--method"})
    BOOST_TEST(help.out.find(opt) != std::string::npos, "--help does not mention " << opt);
  write_tube_volumes();
  const nlohmann::json d = report_of("", "names_default");
  BOOST_TEST(d["parameters"]["solver_tolerance"].get<double>() == 1e-8); // the library's default
  const nlohmann::json n = report_of("--solver-tolerance 1e-6 --magnification-tolerance 0.05 "
                                     "--centre-radius-fraction 0.5",
                                     "names_solver");
  const nlohmann::json& p = n["parameters"];
  BOOST_TEST(p["solver_tolerance"].get<double>() == 1e-6);
  BOOST_TEST(p["magnification_tolerance"].get<double>() == 0.05);
  BOOST_TEST(p["centre_radius_fraction"].get<double>() == 0.5);
  // the zoom is largest at the centre: measured on a larger ball, it is smaller
  BOOST_TEST(n["results"]["centre_magnification"].get<double>() <
             d["results"]["centre_magnification"].get<double>());
  // the skeleton parameters: a margin of 2 mm makes d_m 2 mm larger
  const std::string lens = "--lens-labels tube_labels.nii:5 --object-lens skeleton "
                           "--centre-skeleton false "
                           "--extend-skeleton false";
  const nlohmann::json s0 = report_of(lens, "names_skeleton0");
  const nlohmann::json s2 = report_of(lens + " --lens-margin 2", "names_skeleton2");
  BOOST_TEST(s2["parameters"]["lens_margin"].get<double>() == 2.0);
  BOOST_TEST(s2["parameters"]["centre_skeleton"] == false);
  BOOST_TEST(s2["parameters"]["extend_skeleton"] == false);
  const double margin = s2["lens"]["objects"][0]["d_m_mm"].get<double>() -
                        s0["lens"]["objects"][0]["d_m_mm"].get<double>();
  BOOST_TEST(margin == 2.0, boost::test_tools::tolerance(1e-9));
  BOOST_TEST(run("magnify --extend-skeleton maybe -o names_bad").status == 2);
}

// --object-lens offset (issue 13 item 1): the offset lens of the synthetic tube, with a distance
// band and a harmonic one; the report names the lens, its band and width, the tube grows, no
// cell inverts; the default stays the skeleton lens; a band option without it is exit 2.
BOOST_AUTO_TEST_CASE(offset_object_lens_runs_and_is_reported) {
  write_tube_volumes();
  const std::string lens = "--lens-labels tube_labels.nii:5 --profile plateau --height 0.8 ";
  for (const std::string band : {"distance", "harmonic"}) {
    BOOST_TEST_CONTEXT("--object-band " << band) {
      const nlohmann::json r = report_of(lens +
                                             "--object-lens offset --object-band-width 6 "
                                             "--object-band " +
                                             band,
                                         "offset_" + band);
      BOOST_TEST(r["lens"]["kind"] == "offset");
      BOOST_TEST(r["parameters"]["object_band_width"].get<double>() == 6.0);
      const nlohmann::json& o = r["lens"]["objects"][0];
      BOOST_TEST(o["lens"] == "offset");
      BOOST_TEST(r["parameters"]["object_band"] == band); // a named parameter (objnp)
      BOOST_TEST(!o.contains("band"));                    // under "parameters", once
      BOOST_TEST(!o.contains("band_width_mm"));           // under "parameters", once
      const double growth = o["voxels_after"].get<double>() / o["voxels_before"].get<double>();
      BOOST_TEST_MESSAGE("offset lens, " << band << " band: tube volume x" << growth
                                         << ", axis spread " << o["axis_spread"]);
      BOOST_TEST(growth > 1.5); // x1.95 (distance), x1.84 (harmonic) seen
      BOOST_TEST(r["results"]["inverted_cells_output"].get<double>() == 0);
      BOOST_TEST(r["results"]["inverted_cells_texture"].get<double>() == 0);
    }
  }
  const nlohmann::json d = report_of(lens + "--object-lens skeleton", "offset_default");
  BOOST_TEST(d["lens"]["kind"] == "skeleton");
  BOOST_TEST(!d["lens"]["objects"][0].contains("band"));
  BOOST_TEST(d["parameters"]["object_band"] == "distance");
  BOOST_TEST(d["parameters"]["object_band_width"].get<double>() == 12.0);
  for (const std::string bad :
       {"--object-band-width 0", "--object-band-width -1", "--object-band-width nan",
        "--object-lens skeleton --object-band-width 5",
        "--object-lens skeleton --object-band harmonic"}) {
    const Run r = run("magnify tube.nii " + lens + bad + " -o offset_bad");
    BOOST_TEST(r.status == 2, bad << ": " << r.err);
    BOOST_TEST(r.err.find("--object-band") != std::string::npos, bad << ": " << r.err);
  }
}

// --object-lens similarity (issue 13 item 1, objshape), the default of --lens-labels: on the
// synthetic tube, on the grid and on a Mesh_3 mesh, the magnified tube is a scaled copy (axis
// spread <= 1.05), its volume the requested ratio (--object-magnification V: s = cbrt(V), no
// search; within 5% on this small tube), no cell inverts, and report.json names the lens and its
// parameters.
BOOST_AUTO_TEST_CASE(similarity_object_lens_is_the_default_and_keeps_the_shape) {
  write_tube_volumes();
  const std::string lens = "--lens-labels tube_labels.nii:5 --no-pictures ";
  struct Case {
    std::string options, dir;
    double volume_ratio;
  };
  for (const Case& c :
       {Case{"", "sim_default", 2.0},
        Case{"--object-magnification 1.6 --object-similarity-rings 2 "
             "--object-lift-height-factor 0.05",
             "sim_v16", 1.6},
        Case{"--mesh mesh3 --mesh-size 5 --labels tube_labels.nii", "sim_mesh3", 2.0}}) {
    BOOST_TEST_CONTEXT(c.dir) {
      nlohmann::json r;
      if (c.dir != "sim_mesh3") {
        r = report_of(lens + c.options, c.dir);
      } else { // report_of's --mesh-resolution is for the grid
        const Run m = run("magnify tube.nii --no-mesh -q " + lens + c.options + " -o " + c.dir);
        BOOST_TEST_REQUIRE(m.status == 0, m.err);
        r = nlohmann::json::parse(slurp(c.dir + "/report.json"));
      }
      BOOST_TEST(r["lens"]["kind"] == "similarity");
      const nlohmann::json& o = r["lens"]["objects"][0];
      BOOST_TEST(o["lens"] == "similarity");
      BOOST_TEST(o["similarity_zoom"].get<double>() == std::cbrt(c.volume_ratio),
                 boost::test_tools::tolerance(1e-12));
      BOOST_TEST(o["axis_ratios"].size() == 3u);
      const double growth = o["voxels_after"].get<double>() / o["voxels_before"].get<double>();
      BOOST_TEST_MESSAGE(c.dir << ": tube volume x" << growth << ", axes x" << o["axis_ratios"]
                               << ", spread " << o["axis_spread"]);
      // s = cbrt(V) is exact on the mesh; the label map's voxels round the tube's border (a
      // small object: x2.08 and x1.65 measured), so 5% here; the hippocampi on ch2 land within
      // 1.3% (bench_segmentation).
      if (c.dir == "sim_mesh3") {
        // Mesh_3 at 5 mm resolves the 12 mm thick tube with two or three cells across: the lens
        // runs and folds nothing, but the shape is the mesh's (x1.89, spread 1.16 measured)
        BOOST_TEST(growth > 1.5);
        BOOST_TEST(o["axis_spread"].get<double>() <= 1.25);
      } else {
        BOOST_TEST(std::abs(growth / c.volume_ratio - 1) <= 0.05, "volume x" << growth);
        BOOST_TEST(o["axis_spread"].get<double>() <= 1.05);
      }
      BOOST_TEST(r["results"]["inverted_cells_output"].get<double>() == 0);
      BOOST_TEST(r["results"]["inverted_cells_texture"].get<double>() == 0);
    }
  }
  const nlohmann::json d = report_of(lens, "sim_params");
  BOOST_TEST(d["parameters"]["object_similarity_rings"].get<int>() == 1);
  BOOST_TEST(d["parameters"]["object_lift_height_factor"].get<double>() == 0.0);
  BOOST_TEST(!d["lens"]["objects"][0].contains("similarity_rings")); // once, under "parameters"
  BOOST_TEST(run("magnify tube.nii " + lens + "--object-similarity-rings x -o sim_bad").status ==
             2);
}

BOOST_AUTO_TEST_SUITE_END()

BOOST_AUTO_TEST_SUITE(lens4d_methods)

// lens4d magnify --method: each classical lens on ch2 reaches --magnification 2 within 2% (the
// report's measured zoom) and leaves every voxel beyond the lens (and the cells it touches)
// equal to the input.
BOOST_AUTO_TEST_CASE(classical_methods_reach_the_zoom_and_keep_the_outside) {
  const L4::Volume_3& in = ch2();
  for (const std::string method : {"lamar", "lamar_cubic", "fisheye"}) {
    BOOST_TEST_CONTEXT("--method " << method) {
      const std::string dir = "method_" + method;
      const Run r = run("magnify --method " + method +
                        " --magnification 2 --no-pictures --no-mesh -q -o " + dir);
      BOOST_TEST_REQUIRE(r.status == 0, r.err);
      const nlohmann::json rep = nlohmann::json::parse(slurp(dir + "/report.json"));
      BOOST_TEST(rep["lens"]["method"] == method);
      const double zoom = rep["results"]["centre_magnification"].get<double>();
      BOOST_TEST(std::abs(zoom / 2 - 1) <= 0.02, "zoom " << zoom);
      const L4::Volume_3 out = L4::read_volume(dir + "/magnified.nii.gz");
      const auto c = rep["lens"]["centre_mm"];
      const Eigen::Vector3d centre(c[0].get<double>(), c[1].get<double>(), c[2].get<double>());
      // the grid's cells (40 vertices along 217 mm): a diagonal is below 10 mm
      const double beyond = rep["lens"]["radius_mm"].get<double>() + 10.0;
      check_outside_kept(in, out, centre, beyond);
    }
  }
  BOOST_TEST(run("magnify --method lamar -o method_no_zoom").status == 2);
  BOOST_TEST(run("magnify --method bifocal --magnification 2 -o method_bad").status == 2);
}

// cliwork2 (issue 10 item 3): the classical lenses' own parameters reach their lens. The
// fisheye's --fisheye-distortion D is applied as given (no search): the report writes d = D and
// the measured zoom grows with D, near the analytic (D + 1) / (0.1 D + 1) of the ball d < 0.1 r
// (3% off on ch2's grid at D = 1.34). LaMar's --lamar-focus-radius-fraction F: the zoom still
// reaches --magnification 2, and a larger focus (F = 0.7: the whole focus region at zoom m)
// has a larger mean zoom in the focus region than F = 0.3.
BOOST_AUTO_TEST_CASE(classical_lens_parameters_reach_their_lens) {
  const auto report = [](const std::string& args, const std::string& dir) {
    const Run r = run("magnify " + args + " --no-pictures --no-mesh -q -o " + dir);
    BOOST_TEST_REQUIRE(r.status == 0, r.err);
    return nlohmann::json::parse(slurp(dir + "/report.json"));
  };
  double previous = 1.0;
  for (const double d : {1.0, 3.0}) {
    const std::string text = d == 1.0 ? "1" : "3";
    const nlohmann::json rep =
        report("--method fisheye --fisheye-distortion " + text, "method_fisheye_d" + text);
    BOOST_TEST(rep["parameters"]["fisheye_distortion"].get<double>() == d);
    BOOST_TEST(rep["lens"]["d"].get<double>() == d);
    const double zoom = rep["results"]["centre_magnification"].get<double>();
    BOOST_TEST(std::abs(zoom / ((d + 1) / (0.1 * d + 1)) - 1) <= 0.06, "zoom " << zoom);
    BOOST_TEST(zoom > previous);
    previous = zoom;
  }
  const nlohmann::json narrow = report(
      "--method lamar --magnification 2 --lamar-focus-radius-fraction 0.3", "method_lamar_f03");
  const nlohmann::json wide = report(
      "--method lamar --magnification 2 --lamar-focus-radius-fraction 0.7", "method_lamar_f07");
  BOOST_TEST(narrow["parameters"]["lamar_focus_radius_fraction"].get<double>() == 0.3);
  BOOST_TEST(wide["parameters"]["lamar_focus_radius_fraction"].get<double>() == 0.7);
  for (const nlohmann::json* rep : {&narrow, &wide})
    BOOST_TEST(std::abs((*rep)["results"]["centre_magnification"].get<double>() / 2 - 1) <= 0.02);
  BOOST_TEST(wide["results"]["focus"]["magnification_mean"].get<double>() >
             narrow["results"]["focus"]["magnification_mean"].get<double>() + 0.05);
}

// cliwork2: --refinement-curvature K reaches the named parameter refinement_curvature (the
// report) and the run refines (more cells than the run without it).
BOOST_AUTO_TEST_CASE(refinement_curvature_flag_reaches_the_report) {
  const Run off = run("magnify --mesh-resolution 16 --no-pictures --no-mesh -q -o curv_off");
  const Run on = run("magnify --mesh-resolution 16 --refinement-curvature 0.08 --no-pictures "
                     "--no-mesh -q -o curv_on");
  BOOST_TEST_REQUIRE(off.status == 0, off.err);
  BOOST_TEST_REQUIRE(on.status == 0, on.err);
  const nlohmann::json a = nlohmann::json::parse(slurp("curv_off/report.json"));
  const nlohmann::json b = nlohmann::json::parse(slurp("curv_on/report.json"));
  BOOST_TEST(a["parameters"]["refinement_curvature"].get<double>() == 0.0);
  BOOST_TEST(b["parameters"]["refinement_curvature"].get<double>() == 0.08);
  BOOST_TEST(b["mesh"]["cells"].get<double>() > a["mesh"]["cells"].get<double>());
}

BOOST_AUTO_TEST_SUITE_END()
