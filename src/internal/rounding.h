// Copyright (c) 2026 CGAL_Lens4D developers.
// SPDX-License-Identifier: LGPL-3.0-or-later
//
// Internal: std::round without the libm call (the volume writer rounds every voxel of an
// integer-typed volume; on ch2 the call was 0.135 G of write_volume's 0.91 G instructions).

#ifndef CGAL_LENS4D_SRC_INTERNAL_ROUNDING_H
#define CGAL_LENS4D_SRC_INTERNAL_ROUNDING_H

#include <cmath>
#include <cstdint>

namespace CGAL {
namespace Lens4D {
namespace internal {

// The same double as std::round(x) for every x (halves away from zero, the sign of a zero
// result kept, NaN and infinities returned as they are), in any rounding mode: below 2^52 the
// truncation is the int64 conversion and x - trunc(x) is exact; from 2^52 on x is an integer.
inline double round_half_away(double x) {
  if (!(std::fabs(x) < 4503599627370496.0)) return x; // 2^52, infinities, NaN
  const double t = static_cast<double>(static_cast<std::int64_t>(x));
  const double r = std::fabs(x - t) >= 0.5 ? t + std::copysign(1.0, x) : t;
  return std::copysign(r, x);
}

} // namespace internal
} // namespace Lens4D
} // namespace CGAL

#endif
