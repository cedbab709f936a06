// Shared helpers of the segmentation tests.
#ifndef CGAL_LENS4D_SEGMENTATION_TEST_SUPPORT_H
#define CGAL_LENS4D_SEGMENTATION_TEST_SUPPORT_H

#include "common/check_error.h"

#include <CGAL_Lens4D/Skeleton_lens_3.h>

#include <boost/test/unit_test.hpp>

#include <array>
#include <cmath>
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

/// A label volume of 1 mm voxels at the origin, label 1 where `inside(voxel centre)`, else 0.
template <typename F>
L4::Volume_3 make_label_volume(const std::array<int, 3>& dims, F inside) {
  L4::Volume_3 v = L4::make_volume(dims, {{1.0, 1.0, 1.0}}, Eigen::Vector3d(0, 0, 0),
                                   L4::Voxel_type::UINT8, 0.0);
  v.is_label_image = true;
  for (int k = 0; k < dims[2]; ++k)
    for (int j = 0; j < dims[1]; ++j)
      for (int i = 0; i < dims[0]; ++i)
        v(i, j, k) = inside(Eigen::Vector3d(i, j, k)) ? 1.0 : 0.0;
  return v;
}

using lens4d_test::check_error;

// Semi-axes 12, 6, 6 voxels about (32, 24, 24) + `offset`, the long axis along x (label 1).
inline L4::Volume_3 ellipsoid_label(const Eigen::Vector3d& offset = Eigen::Vector3d::Zero()) {
  return make_label_volume({{64, 48, 48}}, [&](const Eigen::Vector3d& p) {
    const Eigen::Vector3d q = p - Eigen::Vector3d(32, 24, 24) - offset;
    return std::pow(q[0] / 12, 2) + std::pow(q[1] / 6, 2) + std::pow(q[2] / 6, 2) <= 1;
  });
}

// The message of the Error that `f` throws ("" when none); the error is INVALID_PARAMETER.
template <typename F>
std::string error_message(F&& f) {
  try {
    f();
  } catch (const L4::Error& e) {
    BOOST_TEST((e.code() == L4::Error_code::INVALID_PARAMETER));
    return e.what();
  }
  return "";
}

} // namespace segmentation_test

#endif
