// Copyright (c) 2026 CGAL_Lens4D developers.
// SPDX-License-Identifier: LGPL-3.0-or-later
//
// Internal: small helpers used across the library's areas, defined once.

#ifndef CGAL_LENS4D_SRC_INTERNAL_COMMON_H
#define CGAL_LENS4D_SRC_INTERNAL_COMMON_H

#include "stage_clock.h"

#include <CGAL_Lens4D/Error.h>
#include <CGAL_Lens4D/Tetrahedral_mesh_3.h>
#include <CGAL_Lens4D/Volume_3.h>

#include <cmath>
#include <iomanip>
#include <sstream>
#include <string>

namespace CGAL {
namespace Lens4D {
namespace internal {

[[noreturn]] inline void fail(Error_code c, const std::string& s) {
  throw Error(c, s);
}

/// "(x, y, z)" with 5 significant digits, for messages.
inline std::string str(const Point_3& p) {
  std::ostringstream s;
  s << std::setprecision(5) << "(" << p[0] << ", " << p[1] << ", " << p[2] << ")";
  return s.str();
}

} // namespace internal
} // namespace Lens4D
} // namespace CGAL

#endif
