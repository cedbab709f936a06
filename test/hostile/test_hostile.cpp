// Hostile command lines against the lens4d program (issue 14): one table of rows, each = (name,
// input made here, command line, expected exit status, expected message fragment) and the check
// "nothing written": the output absent or unchanged, no temporary folder, no lock left behind.
// The program runs as a child process (fork + exec, so that '' and '/' reach it verbatim).
#define BOOST_TEST_MODULE hostile
#include <boost/test/unit_test.hpp>

#include "hostile_support.h"

#include <CGAL_Lens4D/IO/deformation_io.h>
#include <CGAL_Lens4D/object_lenses_cost.h>
#include <CGAL_Lens4D/volume_lens.h>

#include <sys/file.h>
#include <sys/resource.h>
#include <sys/stat.h>
#include <sys/wait.h>

#include <fcntl.h>
#include <unistd.h>

#include <chrono>
#include <csignal>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <functional>
#include <map>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

namespace L4 = CGAL::Lens4D;
namespace fs = std::filesystem;

namespace {

using namespace hostile;

// ---- inputs made by the test ------------------------------------------------------------

const std::string kV = "in/v16.nii";      // 16^3 float volume, 1 mm
const std::string kLab = "in/lab16.nii";  // labels 3 (a ball) and 0 on the same grid
const std::string kV8 = "in/v8.nii";      // 8^3: another grid
const std::string kNan = "in/nan16.nrrd"; // one NaN voxel
const std::string kD = "in/base/deformation.l4d";
const std::string kCube = "in/cube.off";
const std::string kZeroLabels = "in/zero16.nii";  // labels, every voxel 0
const std::string kFlat = "in/flat.l4d";          // a deformation whose only cell is degenerate
const std::string kFloatLabels = "in/flab16.nii"; // labels stored as float, 1.5 and 0
const std::string kConstant = "in/const16.nii";   // every voxel 1e20

L4::Volume_3 volume(int n, L4::Voxel_type t) {
  return L4::make_volume({{n, n, n}}, {{1.0, 1.0, 1.0}}, Eigen::Vector3d(0, 0, 0), t, 0.0);
}

void write_cube(const std::string& path) {
  std::ofstream f(path);
  f << "OFF\n8 12 0\n";
  for (int i = 0; i < 8; ++i)
    f << (i & 1) * 10 << " " << (i >> 1 & 1) * 10 << " " << (i >> 2 & 1) * 10 << "\n";
  const int faces[12][3] = {{0, 2, 1}, {1, 2, 3}, {4, 5, 6}, {5, 7, 6}, {0, 1, 4}, {1, 5, 4},
                            {2, 6, 3}, {3, 6, 7}, {0, 4, 2}, {2, 4, 6}, {1, 3, 5}, {3, 7, 5}};
  for (const auto& t : faces)
    f << "3 " << t[0] << " " << t[1] << " " << t[2] << "\n";
}

void make_inputs() {
  static bool done = false;
  if (done) return;
  done = true;
  fs::remove_all("in");
  fs::remove_all("rows");
  fs::create_directories("in");
  fs::create_directories("rows");
  L4::Volume_3 v = volume(16, L4::Voxel_type::FLOAT32), lab = volume(16, L4::Voxel_type::UINT8);
  for (int k = 0; k < 16; ++k)
    for (int j = 0; j < 16; ++j)
      for (int i = 0; i < 16; ++i) {
        v(i, j, k) = 10 + i + 2 * j + 3 * k;
        lab(i, j, k) = (i - 7.5) * (i - 7.5) + (j - 7.5) * (j - 7.5) + (k - 7.5) * (k - 7.5) < 16;
        lab(i, j, k) *= 3;
      }
  lab.is_label_image = true;
  L4::write_volume(v, kV);
  L4::write_volume(lab, kLab);
  L4::write_volume(volume(8, L4::Voxel_type::FLOAT32), kV8);
  L4::Volume_3 flab = volume(16, L4::Voxel_type::FLOAT32),
               big = volume(16, L4::Voxel_type::FLOAT64);
  for (std::size_t i = 0; i < flab.data.size(); ++i) {
    flab.data[i] = i % 16 > 8 ? 1.5 : 0.0;
    big.data[i] = 1e20;
  }
  L4::write_volume(flab, kFloatLabels);
  L4::Volume_3 zero = volume(16, L4::Voxel_type::UINT8);
  zero.is_label_image = true;
  L4::write_volume(zero, kZeroLabels);
  L4::Deformation_3 flat; // one cell, its four vertices at one point
  flat.dims = {{16, 16, 16}};
  flat.cells = {{{0, 1, 2, 3}}};
  flat.points.assign(4, L4::Point_3(3, 3, 3));
  flat.texture = flat.points;
  L4::write_deformation(flat, kFlat);
  L4::write_volume(big, kConstant);
  std::ofstream n(kNan, std::ios::binary);
  n << "NRRD0004\ntype: float\ndimension: 3\nsizes: 16 16 16\nspacings: 1 1 1\nencoding: "
       "raw\nendian: little\n\n";
  for (int i = 0; i < 4096; ++i) {
    const float x = i == 100 ? std::nanf("") : float(i);
    n.write(reinterpret_cast<const char*>(&x), sizeof x);
  }
  n.close();
  write_cube(kCube);
  const Result base = run({"magnify", kV, "--mesh-resolution", "8", "--radius-mm", "5",
                           "--no-pictures", "--no-mesh", "-q", "-o", "in/base"});
  BOOST_TEST_REQUIRE(base.status == 0, base.err);
}

// A magnify command on the 16^3 volume (coarse mesh, no pictures) with `extra` options.
Args magnify(const Args& extra, const std::string& out) {
  Args a = {"magnify", kV, "--mesh-resolution", "8", "--radius-mm", "5", "--no-pictures", "-q"};
  a.insert(a.end(), extra.begin(), extra.end());
  a.insert(a.end(), {"-o", out});
  return a;
}

// A magnify command with options that replace the defaults' radius.
Args magnify_raw(const Args& options, const std::string& out) {
  Args a = {"magnify", kV, "--mesh-resolution", "8", "--no-pictures", "-q"};
  a.insert(a.end(), options.begin(), options.end());
  a.insert(a.end(), {"-o", out});
  return a;
}

// A previous result in `dir`, with one stale file that a new run must not keep.
void previous_result(const std::string& dir) {
  fs::remove_all(dir);
  const Result r = run(magnify({}, dir));
  BOOST_TEST_REQUIRE(r.status == 0, r.err);
  std::ofstream(dir + "/stale.txt") << "from an older run\n";
}

} // namespace

namespace {

std::size_t g_rows = 0;

void run_group(const std::vector<Row>& rows) {
  make_inputs();
  for (const Row& r : rows)
    run_row(r);
  g_rows += rows.size();
}

void copy(const std::string& from, const std::string& to) {
  fs::create_directories(fs::path(to).parent_path());
  fs::copy_file(from, to, fs::copy_options::overwrite_existing);
}

} // namespace

BOOST_AUTO_TEST_SUITE(hostile_inputs)

// Outputs that would land on the root, on an input, or on the folder the run is in.
BOOST_AUTO_TEST_CASE(writes_where_they_must_not) {
  const std::string W = "writes";
  const std::string cwd = fs::current_path().string();
  auto in_output = [](const std::string& dir, const std::string& file) {
    return [dir, file] {
      fs::remove_all(dir);
      copy(kV, dir + "/" + file);
    };
  };
  run_group({
      {W, "empty output path", magnify({}, ""), 2, "path is empty", ""},
      {W, "root output path", magnify({}, "/"), 2, "root folder", ""},
      {W, "root output path //", magnify({"--overwrite"}, "//"), 2, "root folder", ""},
      {W, "output '.'", magnify({"--overwrite"}, "."), 2, "not . or ..", ""},
      {W, "output '..'", magnify({}, ".."), 2, "not . or ..", ""},
      {W, "output is the working folder", magnify({"--overwrite"}, cwd), 2, "working folder", ""},
      {W, "output above the working folder", magnify({"--overwrite"}, fs::path(cwd).parent_path()),
       2, "working folder", ""},
      {W,
       "apply onto its input",
       {"apply", kD, "rows/w_in.nii", "-o", "rows/w_in.nii"},
       2,
       "is the input",
       "rows/w_in.nii",
       Expect::NOTHING_WRITTEN,
       [] { copy(kV, "rows/w_in.nii"); }},
      {W,
       "apply onto its input with --overwrite",
       {"apply", kD, "rows/w_in2.nii", "-o", "rows/w_in2.nii", "--overwrite"},
       2,
       "is the input",
       "rows/w_in2.nii",
       Expect::NOTHING_WRITTEN,
       [] { copy(kV, "rows/w_in2.nii"); }},
      {W,
       "apply onto a hard link of its input (identity, not name)",
       {"apply", kD, "rows/w_in3.nii", "-o", "rows/w_link3.nii", "--overwrite"},
       2,
       "is the input",
       "rows/w_link3.nii",
       Expect::NOTHING_WRITTEN,
       [] {
         copy(kV, "rows/w_in3.nii");
         fs::remove("rows/w_link3.nii");
         fs::create_hard_link("rows/w_in3.nii", "rows/w_link3.nii");
       }},
      {W,
       "apply onto its deformation",
       {"apply", "rows/w_d.l4d", kV, "-o", "rows/w_d.l4d", "--overwrite"},
       2,
       "is the input",
       "rows/w_d.l4d",
       Expect::NOTHING_WRITTEN,
       [] { copy(kD, "rows/w_d.l4d"); }},
      {W,
       "apply onto an existing file",
       {"apply", kD, kV, "-o", "rows/w_exist.nii"},
       2,
       "--overwrite",
       "rows/w_exist.nii",
       Expect::NOTHING_WRITTEN,
       [] { copy(kV8, "rows/w_exist.nii"); }},
      {W,
       "apply onto a folder",
       {"apply", kD, kV, "-o", "rows", "--overwrite"},
       2,
       "is a folder",
       ""},
      {W,
       "input inside OUTDIR under an output's name",
       {"magnify", "rows/w_dir/magnified.nii", "--mesh-resolution", "8", "--radius-mm", "5",
        "--no-pictures", "-q", "--overwrite", "-o", "rows/w_dir"},
       2,
       "lies in the output folder",
       "rows/w_dir",
       Expect::NOTHING_WRITTEN,
       in_output("rows/w_dir", "magnified.nii")},
      {W, "--labels inside OUTDIR as labels_magnified",
       magnify({"--labels", "rows/w_lab/labels_magnified.nii", "--overwrite"}, "rows/w_lab"), 2,
       "lies in the output folder", "rows/w_lab", Expect::NOTHING_WRITTEN,
       [] {
         fs::remove_all("rows/w_lab");
         copy(kLab, "rows/w_lab/labels_magnified.nii");
       }},
      {W,
       "input reached through a symbolic link to OUTDIR",
       {"magnify", "rows/w_sym_link/v.nii", "--mesh-resolution", "8", "--radius-mm", "5",
        "--no-pictures", "-q", "--overwrite", "-o", "rows/w_sym"},
       2,
       "lies in the output folder",
       "rows/w_sym",
       Expect::NOTHING_WRITTEN,
       [] {
         fs::remove_all("rows/w_sym");
         copy(kV, "rows/w_sym/v.nii");
         fs::remove("rows/w_sym_link");
         fs::create_directory_symlink(fs::absolute("rows/w_sym"), "rows/w_sym_link");
       }},
      {W, "OUTDIR is a file", magnify({}, "rows/w_file"), 2, "not a folder", "rows/w_file",
       Expect::NOTHING_WRITTEN, [] { std::ofstream("rows/w_file") << "x"; }},
      {W,
       "surface with an empty output path",
       {"surface", kCube, "--centre-vertex", "0", "--radius-mm", "3", "-o", ""},
       2,
       "path is empty",
       ""},
      {W, "solid into the root", {"solid", kCube, "-o", "/"}, 2, "root folder", ""},
  });
}

// Values that used to run on something else than what was asked.
BOOST_AUTO_TEST_CASE(exit_0_on_nonsense) {
  const std::string N = "nonsense";
  const std::string o = "rows/n_out";
  auto bad = [&](const std::string& name, const Args& options, const std::string& words,
                 int status = 2) {
    return Row{N, name, magnify_raw(options, o), status, words, o};
  };
  const std::string lab = kLab + ":";
  run_group({
      {N, "empty INPUT", {"magnify", "", "-o", o}, 2, "INPUT is empty", o},
      bad("negative radius", {"--radius-mm", "-1"}, "must be > 0"),
      bad("zero radius", {"--radius-mm", "0"}, "must be > 0"),
      bad("NaN radius", {"--radius-mm", "nan"}, "not a finite number"),
      bad("infinite radius", {"--radius-mm", "inf"}, "not a finite number"),
      bad("negative radius in voxels", {"--radius-voxels", "-1"}, "must be > 0"),
      bad("NaN radius in voxels", {"--radius-voxels", "nan"}, "not a finite number"),
      bad("negative height", {"--radius-mm", "5", "--height", "-1"}, "must be >= 0"),
      bad("NaN height", {"--radius-mm", "5", "--height", "nan"}, "not a finite number"),
      bad("negative height in mm", {"--radius-mm", "5", "--height-mm", "-1"}, "must be >= 0"),
      bad("infinite height in mm", {"--radius-mm", "5", "--height-mm", "inf"}, "finite"),
      bad("negative magnification", {"--radius-mm", "5", "--magnification", "-1"}, "must be > 1"),
      bad("magnification 1", {"--radius-mm", "5", "--magnification", "1"}, "must be > 1"),
      bad("NaN magnification", {"--radius-mm", "5", "--magnification", "nan"}, "finite"),
      bad("--height with --height-mm", {"--radius-mm", "5", "--height", "2", "--height-mm", "5"},
          "not both"),
      bad("--height with --magnification",
          {"--radius-mm", "5", "--height", "2", "--magnification", "2"}, "not both"),
      bad("--height-mm with --magnification",
          {"--radius-mm", "5", "--height-mm", "3", "--magnification", "2"}, "not both"),
      bad("--radius-mm with --radius-voxels", {"--radius-mm", "5", "--radius-voxels", "5"},
          "not both"),
      bad("label id 1.5", {"--lens-labels", lab + "1.5"}, "not an integer"),
      bad("label id 1e20", {"--lens-labels", lab + "1e20"}, "not an integer"),
      bad("label id -3", {"--lens-labels", lab + "-3"}, "not an integer"),
      bad("label 0 (background)", {"--lens-labels", lab + "0"}, "background"),
      bad("label absent from the file", {"--lens-labels", lab + "77"}, "not in"),
      bad("centre outside the volume", {"--radius-mm", "5", "--centre-voxel", "100,5,5"},
          "outside the volume"),
      bad("centre in mm far outside", {"--radius-mm", "5", "--centre-mm", "1e9,0,0"},
          "outside the volume"),
      bad("NaN centre", {"--radius-mm", "5", "--centre-voxel", "nan,1,1"}, "finite"),
      bad("radius below one cell", {"--radius-mm", "0.5"}, "below one cell"),
      bad("mesh resolution 1", {"--radius-mm", "5", "--mesh-resolution", "1"}, "must be >= 2"),
      bad("height 1e6 folds the mesh", {"--radius-mm", "5", "--height", "1e6"}, "inverted cells",
          3),
      {N, "height 1e6 with --allow-folds is written",
       magnify_raw({"--radius-mm", "5", "--height", "1e6", "--allow-folds"}, "rows/n_folds"), 0,
       "inverted cells", "rows/n_folds", Expect::WRITTEN},
      {N, "solid: negative radius", {"solid", kCube, "--radius", "-1", "-o", o}, 2, "--radius", o},
      {N,
       "solid: magnification 1",
       {"solid", kCube, "--magnification", "1", "-o", o},
       2,
       "must be > 1",
       o},
      {N, "solid: empty INPUT", {"solid", "", "-o", o}, 2, "INPUT is empty", o},
      {N,
       "surface: negative radius",
       {"surface", kCube, "--centre-vertex", "0", "--radius-mm", "-1", "-o", o},
       2,
       "must be > 0",
       o},
      {N,
       "surface: NaN radius",
       {"surface", kCube, "--centre-vertex", "0", "--radius-mm", "nan", "-o", o},
       2,
       "finite",
       o},
      {N,
       "surface: magnification 0.5",
       {"surface", kCube, "--centre-vertex", "0", "--radius-mm", "3", "--magnification", "0.5",
        "-o", o},
       2,
       "must be 0 (no search) or finite and >= 1", // focus_zoom's range (0: no search)
       o},
      {N, "apply: empty DEFORMATION", {"apply", "", kV, "-o", o}, 2, "empty path", o},
      {N, "info: empty INPUT", {"info", ""}, 2, "INPUT is empty", ""},
  });
}

namespace {

const std::string kSlow = "in/v48.nii";

// A run slow enough (a second or more) to be interrupted or raced.
Args slow_run(const std::string& out) {
  if (!fs::exists(kSlow)) {
    L4::Volume_3 v = volume(48, L4::Voxel_type::FLOAT32);
    for (std::size_t i = 0; i < v.data.size(); ++i)
      v.data[i] = double(i % 97);
    L4::write_volume(v, kSlow);
  }
  return {"magnify", kSlow, "--mesh-resolution", "40", "--radius-mm", "15", "-q", "-o", out};
}

// Waits until the run `pid` into `out` has made its temporary folder; false if it ended first.
bool wait_for_temporary(pid_t pid, const std::string& out) {
  for (int i = 0; i < 3000; ++i) {
    if (!leftovers(out).empty()) {
      for (const std::string& l : leftovers(out))
        if (l.find(".tmp-") != std::string::npos) return true;
    }
    int rc;
    if (waitpid(pid, &rc, WNOHANG) == pid) return false;
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  return false;
}

void interrupted(int sig, const std::string& out) {
  BOOST_TEST_CONTEXT("partial / " << strsignal(sig) << " during a run") {
    fs::remove_all(out);
    const pid_t pid = spawn(slow_run(out), "slow");
    BOOST_TEST_REQUIRE(wait_for_temporary(pid, out), "the run ended before its signal");
    std::this_thread::sleep_for(std::chrono::milliseconds(200));
    kill(pid, sig);
    const Result r = wait_for(pid, "slow");
    BOOST_TEST(r.status == 128 + sig);
    BOOST_TEST(!fs::exists(out));
    BOOST_TEST(leftovers(out).empty(), "left behind: " << leftovers(out).size());
  }
  ++g_rows;
}

// A lock on `out` held by this process (as a concurrent run would) during `body`.
void with_lock(const std::string& out, const std::function<void()>& body) {
  const std::string lock = "rows/." + fs::path(out).filename().string() + ".lock";
  const int fd = ::open(lock.c_str(), O_RDWR | O_CREAT, 0644);
  BOOST_TEST_REQUIRE(flock(fd, LOCK_EX) == 0);
  body();
  ::unlink(lock.c_str());
  ::close(fd);
}

Child_options fail_after(int n) {
  Child_options o;
  o.env = {{"LENS4D_FAIL_AFTER_OUTPUTS", std::to_string(n)}};
  return o;
}

} // namespace

// A run must end with every output or none: never a partial set, a mix, or leftovers.
BOOST_AUTO_TEST_CASE(partial_outputs) {
  const std::string P = "partial";
  auto replaced_whole = [](const std::string& dir) {
    return [dir](const Result&) {
      BOOST_TEST(fs::is_regular_file(dir + "/magnified.nii"));
      BOOST_TEST(fs::exists(dir + "/report.json"));
      BOOST_TEST(!fs::exists(dir + "/stale.txt"), "a stale file was kept in " << dir);
      BOOST_TEST(!fs::exists(dir + "/magnified.nii/blocker"));
    };
  };
  auto blocked = [](const std::string& dir) {
    return [dir] {
      fs::remove_all(dir);
      fs::create_directories(dir + "/magnified.nii");
      std::ofstream(dir + "/magnified.nii/blocker") << "x";
    };
  };
  run_group({
      {P, "blocked file name in OUTDIR", magnify({}, "rows/p_block"), 2, "--overwrite",
       "rows/p_block", Expect::NOTHING_WRITTEN, blocked("rows/p_block")},
      {P,
       "blocked file name replaced whole with --overwrite",
       magnify({"--overwrite"}, "rows/p_block2"),
       0,
       "",
       "rows/p_block2",
       Expect::WRITTEN,
       blocked("rows/p_block2"),
       {},
       replaced_whole("rows/p_block2")},
      {P, "rerun into a previous result", magnify({}, "rows/p_prev"), 2, "not empty", "rows/p_prev",
       Expect::NOTHING_WRITTEN, [] { previous_result("rows/p_prev"); }},
      {P,
       "rerun with --overwrite keeps no stale file",
       magnify({"--overwrite"}, "rows/p_prev2"),
       0,
       "",
       "rows/p_prev2",
       Expect::WRITTEN,
       [] { previous_result("rows/p_prev2"); },
       {},
       replaced_whole("rows/p_prev2")},
      {P, "late failure after two outputs", magnify({}, "rows/p_late"), 1, "test hook",
       "rows/p_late", Expect::NOTHING_WRITTEN, [] { fs::remove_all("rows/p_late"); },
       fail_after(2)},
      {P, "late failure after every output, before the move", magnify({}, "rows/p_late5"), 1,
       "test hook", "rows/p_late5", Expect::NOTHING_WRITTEN, [] { fs::remove_all("rows/p_late5"); },
       fail_after(5)},
      {P, "late failure with --overwrite keeps the previous result",
       magnify({"--overwrite"}, "rows/p_late_prev"), 1, "test hook", "rows/p_late_prev",
       Expect::NOTHING_WRITTEN, [] { previous_result("rows/p_late_prev"); }, fail_after(3)},
      {P, "late failure into nested new folders removes them", magnify({}, "rows/p_nest/a/b"), 1,
       "test hook", "rows/p_nest", Expect::NOTHING_WRITTEN, [] { fs::remove_all("rows/p_nest"); },
       fail_after(1)},
      {P,
       "apply: late failure",
       {"apply", kD, kV, "-o", "rows/p_apply.nii"},
       1,
       "test hook",
       "rows/p_apply.nii",
       Expect::NOTHING_WRITTEN,
       {},
       fail_after(1)},
      {P,
       "apply: replaces a file whole with --overwrite",
       {"apply", kD, kV, "-o", "rows/p_apply2.nii", "--overwrite"},
       0,
       "",
       "rows/p_apply2.nii",
       Expect::WRITTEN,
       [] { copy(kV8, "rows/p_apply2.nii"); },
       {},
       [](const Result&) { BOOST_TEST(L4::read_volume("rows/p_apply2.nii").dims[0] == 16); }},
      {P, "an empty OUTDIR is accepted", magnify({}, "rows/p_empty"), 0, "", "rows/p_empty",
       Expect::WRITTEN,
       [] {
         fs::remove_all("rows/p_empty");
         fs::create_directory("rows/p_empty");
       }},
      {P, "leftovers of a killed run are removed", magnify({}, "rows/p_stale"), 0, "",
       "rows/p_stale", Expect::WRITTEN,
       [] {
         fs::remove_all("rows/p_stale");
         fs::create_directories("rows/.p_stale.tmp-999999");
         std::ofstream("rows/.p_stale.tmp-999999/magnified.nii") << "half";
       }},
  });
  // failures that used to come after the whole computation are found before it
  run_group({
      {P, "float --labels volume (was a late failure)",
       magnify({"--labels", kFloatLabels}, "rows/p_flab"), 1, "integer voxel type", "rows/p_flab"},
      {P,
       "constant 1e20 volume (was a late failure in the pictures)",
       {"magnify", kConstant, "--mesh-resolution", "8", "--radius-mm", "5", "-q", "-o",
        "rows/p_const"},
       1,
       "no grey range",
       "rows/p_const"},
      {P,
       "mesh3 on an empty label volume (was a no-op)",
       {"magnify", kV, "--mesh", "mesh3", "--labels", kZeroLabels, "-q", "-o", "rows/p_zero"},
       1,
       "nothing to mesh",
       "rows/p_zero"},
      {P,
       "apply: a deformation of degenerate cells (was an all-zero volume)",
       {"apply", kFlat, kV, "-o", "rows/p_flat.nii"},
       1,
       "lies in one of its cells",
       "rows/p_flat.nii"},
      {P, "lens at a box corner is a correct result",
       magnify({"--centre-voxel", "0,0,0"}, "rows/p_corner"), 0, "", "rows/p_corner",
       Expect::WRITTEN, [] { fs::remove_all("rows/p_corner"); }},
  });
  // a second run into a folder that a run is writing fails at once
  with_lock("rows/p_locked", [&] {
    run_group({{P, "second run into a locked OUTDIR", magnify({}, "rows/p_locked"), 1,
                "another lens4d run", ""},
               {P,
                "apply into a locked OUTPUT",
                {"apply", kD, kV, "-o", "rows/p_locked"},
                1,
                "another lens4d run",
                ""}});
    BOOST_TEST(!fs::exists("rows/p_locked"));
    BOOST_TEST(!fs::exists("rows/.p_locked.tmp-" + std::to_string(getpid())));
  });
  { // two real runs into one folder: the second fails, the first ends whole
    fs::remove_all("rows/p_two");
    const pid_t first = spawn(slow_run("rows/p_two"), "first");
    BOOST_TEST_REQUIRE(wait_for_temporary(first, "rows/p_two"));
    const Result second = run(magnify({}, "rows/p_two"));
    BOOST_TEST(second.status == 1);
    check_message(second, "another lens4d run");
    const Result r = wait_for(first, "first");
    BOOST_TEST(r.status == 0, r.err);
    BOOST_TEST(fs::exists("rows/p_two/slices.png"));
    BOOST_TEST(slurp("rows/p_two/report.json").find("v48.nii") != std::string::npos);
    BOOST_TEST(leftovers("rows/p_two").empty());
    ++g_rows;
  }
  interrupted(SIGTERM, "rows/p_term");
  interrupted(SIGINT, "rows/p_int");
}

// --max-memory reaches every count read from a file (issue 14: the deformation, the grid
// mesh, the Mesh_3 mesh), and the surface program's own checks (centre vertex, folds).
BOOST_AUTO_TEST_CASE(memory_budget_and_surface) {
  const std::string B = "budget";
  const std::string o = "rows/b_out";
  const std::string full = "in/full16.nii"; // labels: every voxel 3
  make_inputs();                            // once per process: it clears in/ first
  if (!fs::exists(full)) {
    L4::Volume_3 lab = volume(16, L4::Voxel_type::UINT8);
    for (double& x : lab.data)
      x = 3;
    lab.is_label_image = true;
    L4::write_volume(lab, full);
  }
  run_group({
      {B, "grid mesh over --max-memory 1M", magnify({"--max-memory", "1M"}, o), 1,
       "the memory budget is 1.0 MiB", o},
      {B, "grid mesh within --max-memory 64M is written",
       magnify({"--max-memory", "64M"}, "rows/b_written"), 0, "", "rows/b_written",
       Expect::WRITTEN},
      {B,
       "Mesh_3 mesh over --max-memory 100K",
       {"magnify", kV, "--mesh", "mesh3", "--labels", full, "--mesh-size", "4", "--radius-mm", "6",
        "--max-memory", "100K", "--no-pictures", "-q", "-o", "rows/b_mesh3"},
       1,
       "cells that needs about",
       "rows/b_mesh3"},
      {B,
       "apply: deformation over --max-memory 64K",
       {"apply", kD, kV, "--max-memory", "64K", "-o", "rows/b_apply.nii"},
       1,
       "cells need",
       "rows/b_apply.nii"},
      {B,
       "apply: bad --max-memory",
       {"apply", kD, kV, "--max-memory", "-1G", "-o", "rows/b_apply.nii"},
       2,
       "--max-memory",
       "rows/b_apply.nii"},
      {B,
       "surface: --centre-vertex past the last vertex",
       {"surface", kCube, "--centre-vertex", "8", "--radius-mm", "3", "-o", o},
       2,
       "--centre-vertex 8 is out of range (the surface has 8 vertices",
       o},
      // man.off with its lens on the head and the former default support 1.3 flips one
      // triangle of the surface (the default 1.5 flips none)
      {B,
       "surface: flipped triangles are folds",
       {"surface", "--lens-support", "1.3", "-o", o},
       3,
       "flipped triangles",
       o},
      {B,
       "surface: flipped triangles with --allow-folds are written",
       {"surface", "--lens-support", "1.3", "--allow-folds", "-o", "rows/b_surface"},
       0,
       "",
       "rows/b_surface",
       Expect::WRITTEN},
  });
}

// The number of object lenses (--lens-labels) against their cost (issue 14: all 116 AAL labels
// timed out): refused before any lens is made, a handful still accepted.
BOOST_AUTO_TEST_CASE(object_lens_budget) {
  const std::string B = "budget", dir = LENS4D_MRICRON_DIR, o = "rows/b_objects";
  std::string all = dir + "/aal.nii.gz:1";
  for (int id = 2; id <= 116; ++id)
    all += "," + std::to_string(id);
  const Args ch2 = {"magnify", dir + "/ch2.nii.gz", "--no-pictures", "-q", "--lens-labels", all};
  auto with = [&](Args a, const Args& more) {
    a.insert(a.end(), more.begin(), more.end());
    return a;
  };
  run_group({
      {B, "116 AAL labels as object lenses", with(ch2, {"-o", o}), 2,
       "boundary voxel faces in all; at most 200000 are meshed", o},
      {B, "116 AAL labels over --max-memory 1G", with(ch2, {"--max-memory", "1G", "-o", o}), 1,
       "116 object lenses need about", o},
  });
  const L4::Volume_3 aal = L4::read_volume(dir + "/aal.nii.gz");
  BOOST_TEST(L4::check_object_lenses_cost(aal, {37, 38}, {}) == "");
  BOOST_TEST(L4::check_object_lenses_cost(aal, {1, 2, 3, 4, 5, 6, 7, 8}, {}) == "");
  L4::Volume_read_limits small;
  small.maximum_memory = 20 << 20; // 2 objects of 4 bytes per voxel: 57 MB
  BOOST_CHECK_THROW(L4::check_object_lenses_cost(aal, {37, 38}, small), L4::Error);
}

// One specific line per failure, the right exit status for each kind of fault.
BOOST_AUTO_TEST_CASE(messages) {
  const std::string M = "messages";
  const std::string o = "rows/m_out";
  run_group({
      // (out of memory: test_hostile_mesh.cpp)
      {M, "no cell in the context is said, not 0.000",
       magnify_raw({"--radius-mm", "100", "--allow-folds", "--no-mesh"}, "rows/m_context"), 0,
       "context s1/s3 mean no cell", "rows/m_context", Expect::WRITTEN},
      {M, "unknown option", magnify({"--frobnicate"}, o), 2, "unknown option --frobnicate", o},
      {M, "not a number", magnify_raw({"--radius-mm", "abc"}, o), 2, "is not a number", o},
      {M, "unknown command", {"transmogrify"}, 2, "unknown command", ""},
      {M,
       "missing input names the file",
       {"magnify", "in/missing.nii", "-o", o},
       1,
       "in/missing.nii",
       o},
      // labels on another grid are resampled onto INPUT's (issue 10); the type is checked first
      {M, "float labels on another grid", magnify({"--labels", kV8}, o), 1,
       "needs an integer voxel type", o},
      {M, "NaN in the volume is NaN", {"magnify", kNan, "-q", "-o", o}, 1, "NaN", o},
      {M,
       "garbage deformation",
       {"apply", kV, kV, "-o", "rows/m_apply.nii"},
       1,
       "",
       "rows/m_apply.nii"},
  });
  BOOST_TEST_MESSAGE("hostile-input table: " << g_rows << " rows");
  BOOST_TEST(g_rows >= 45);
}

BOOST_AUTO_TEST_SUITE_END()
