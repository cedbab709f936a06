// Shared by the test executables: fresh output directories and their contents.
#ifndef CGAL_LENS4D_TEST_SCRATCH_DIR_H
#define CGAL_LENS4D_TEST_SCRATCH_DIR_H

#include <algorithm>
#include <filesystem>
#include <string>
#include <vector>

namespace lens4d_test {

/// A fresh, empty directory `base`/`name` for one test case.
inline std::string make_scratch_dir(const std::string& base, const std::string& name) {
  const std::filesystem::path dir = std::filesystem::path(base) / name;
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  return dir.string();
}

/// The names of the entries of `dir`, sorted (a failed write must leave none behind).
inline std::vector<std::string> entries(const std::string& dir) {
  std::vector<std::string> names;
  for (const auto& e : std::filesystem::directory_iterator(dir))
    names.push_back(e.path().filename().string());
  std::sort(names.begin(), names.end());
  return names;
}

} // namespace lens4d_test

#endif
