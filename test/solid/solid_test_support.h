// Shared by the solid tests: data paths (libcgal-demo) and small surfaces written as OFF.
#ifndef CGAL_LENS4D_TEST_SOLID_SUPPORT_H
#define CGAL_LENS4D_TEST_SOLID_SUPPORT_H

#include <CGAL_Lens4D/solid_mesh.h>

#include <boost/test/unit_test.hpp>

#include <filesystem>
#include <fstream>
#include <string>

namespace lens4d_test {

/// A demo surface (data/meshes/NAME.off of libcgal-demo's data.tar.gz, extracted by CMake).
inline std::string demo_mesh(const std::string& name) {
  const std::string p = std::string(LENS4D_SOLID_MESH_DIR) + "/" + name + ".off";
  if (!std::filesystem::exists(p))
    BOOST_FAIL("missing " << p << ": install the Debian package libcgal-demo and re-run cmake");
  return p;
}

/// Writes `text` to LENS4D_SOLID_SCRATCH/name and returns the path.
inline std::string scratch_file(const std::string& name, const std::string& text) {
  std::filesystem::create_directories(LENS4D_SOLID_SCRATCH);
  const std::string p = std::string(LENS4D_SOLID_SCRATCH) + "/" + name;
  std::ofstream(p) << text;
  return p;
}

} // namespace lens4d_test

#endif
