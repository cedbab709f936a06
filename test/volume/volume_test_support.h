// Shared helpers of the volume tests.
#ifndef CGAL_LENS4D_VOLUME_TEST_SUPPORT_H
#define CGAL_LENS4D_VOLUME_TEST_SUPPORT_H

#include "common/check_error.h"

#include <CGAL_Lens4D/volume_lens.h>

#include <boost/test/unit_test.hpp>

#include <fstream>
#include <string>

namespace volume_test {
namespace L4 = CGAL::Lens4D;

inline std::string mricron(const std::string& name) {
  const std::string p = std::string(LENS4D_MRICRON_DIR) + "/" + name;
  std::ifstream f(p);
  if (!f) BOOST_FAIL("missing " << p << ": install the Debian package mricron-data");
  return p;
}

inline const L4::Volume_3& ch2() {
  static const L4::Volume_3 v = L4::read_volume(mricron("ch2.nii.gz"));
  return v;
}

using lens4d_test::check_error;

} // namespace volume_test

#endif
