// Shared helpers of the segmentation tests.
#ifndef CGAL_LENS4D_SEGMENTATION_TEST_SUPPORT_H
#define CGAL_LENS4D_SEGMENTATION_TEST_SUPPORT_H

#include "common/check_error.h"

#include <CGAL_Lens4D/Skeleton_lens_3.h>

#include <boost/test/unit_test.hpp>

#include <fstream>
#include <string>

namespace segmentation_test {
namespace L4 = CGAL::Lens4D;

inline std::string data_file(const std::string& p, const char* package) {
  std::ifstream f(p);
  if (!f) BOOST_FAIL("missing " << p << ": install the Debian package " << package);
  return p;
}

inline const L4::Volume_3& aal() {
  static const L4::Volume_3 v =
      L4::read_volume(data_file(std::string(LENS4D_MRICRON_DIR) + "/aal.nii.gz", "mricron-data"));
  return v;
}

inline const L4::Volume_3& ch2() {
  static const L4::Volume_3 v =
      L4::read_volume(data_file(std::string(LENS4D_MRICRON_DIR) + "/ch2.nii.gz", "mricron-data"));
  return v;
}

inline const L4::Volume_3& liver() {
  static const L4::Volume_3 v = L4::read_volume(data_file(LENS4D_LIVER_PATH, "libcgal-demo"));
  return v;
}

/// The Mesh_3 mesh of liver.inr.gz with the default criteria (made once).
inline const L4::Labeled_tetrahedral_mesh& liver_mesh() {
  static const L4::Labeled_tetrahedral_mesh m = L4::make_labeled_tetrahedral_mesh(liver());
  return m;
}

using lens4d_test::check_error;

} // namespace segmentation_test

#endif
