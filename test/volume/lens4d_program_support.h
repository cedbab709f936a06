// Shared helpers of the tests of the lens4d program: running it, reading its outputs, the
// checks that a failed run wrote nothing and that a lens left the outside of the lens alone.
#ifndef CGAL_LENS4D_LENS4D_PROGRAM_SUPPORT_H
#define CGAL_LENS4D_LENS4D_PROGRAM_SUPPORT_H

#include "volume_test_support.h"

#include <sys/stat.h>
#include <sys/wait.h>

#include <cstdlib>
#include <fstream>
#include <sstream>
#include <string>

namespace volume_test {

/// What a run of the program gave.
struct Run {
  int status;
  std::string err, out;
};

inline std::string slurp(const std::string& path) {
  std::ifstream f(path, std::ios::binary);
  std::stringstream s;
  s << f.rdbuf();
  return s.str();
}

/// Runs `lens4d ARGS` (with --overwrite when it writes an OUTDIR: a rerun of the tests replaces
/// the outputs of the previous one), stdout and stderr captured.
inline Run run(const std::string& args) {
  const std::string overwrite = args.find(" -o ") != std::string::npos ? " --overwrite" : "";
  const std::string cmd =
      std::string(LENS4D_PROGRAM) + " " + args + overwrite + " > prog_out.txt 2> prog_err.txt";
  const int rc = std::system(cmd.c_str());
  Run r{WIFEXITED(rc) ? WEXITSTATUS(rc) : -1, slurp("prog_err.txt"), slurp("prog_out.txt")};
  return r;
}

inline bool exists(const std::string& p) {
  struct stat st;
  return stat(p.c_str(), &st) == 0;
}

/// `lens4d ARGS -o OUTDIR` fails with `status`, one last line "lens4d: ..." containing `words`,
/// and writes nothing.
inline void expect_failure(const std::string& args, const std::string& outdir,
                           const std::string& words, int status = 1) {
  BOOST_TEST_CONTEXT("lens4d " << args) {
    const Run r = run(args + " -o " + outdir);
    BOOST_TEST(r.status == status);
    BOOST_TEST(r.err.find(words) != std::string::npos, "stderr was: " << r.err);
    // one line gives the reason, and it is the last one (progress lines may come before it)
    const std::size_t last = r.err.rfind("lens4d:");
    BOOST_TEST((last != std::string::npos && r.err.find('\n', last) == r.err.size() - 1),
               "stderr was: " << r.err);
    BOOST_TEST(r.err.find("lens4d:") == last, "more than one reason line: " << r.err);
    BOOST_TEST(!exists(outdir), "lens4d wrote " << outdir << " although it failed");
  }
}

/// A lens that is the identity beyond `beyond` mm from `centre` (world): every voxel of `out`
/// there equals `in` (and there are such voxels), while more than `changed_inside` voxels
/// changed (the lens did something).
inline void check_outside_kept(const L4::Volume_3& in, const L4::Volume_3& out,
                               const Eigen::Vector3d& centre, double beyond,
                               std::size_t changed_inside = 1000) {
  BOOST_TEST_REQUIRE((out.dims == in.dims));
  std::size_t outside = 0, differ = 0;
  for (int k = 0; k < in.dims[2]; ++k)
    for (int j = 0; j < in.dims[1]; ++j)
      for (int i = 0; i < in.dims[0]; ++i)
        if ((in.world_of_voxel(i, j, k) - centre).norm() > beyond) {
          ++outside;
          differ += out(i, j, k) != in(i, j, k);
        }
  BOOST_TEST(outside > in.data.size() / 2);
  BOOST_TEST(differ == 0u);
  std::size_t changed = 0;
  for (std::size_t v = 0; v < in.data.size(); ++v)
    changed += out.data[v] != in.data[v];
  BOOST_TEST(changed > changed_inside);
}

} // namespace volume_test

#endif
