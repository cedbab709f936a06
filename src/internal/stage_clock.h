// Copyright (c) 2026 CGAL_Lens4D developers.
// SPDX-License-Identifier: LGPL-3.0-or-later
//
// Internal: the one stage timer of the library (progress lines "[lens4d] stage   0.123 s")
// and the one `seconds_since`.

#ifndef CGAL_LENS4D_SRC_INTERNAL_STAGE_CLOCK_H
#define CGAL_LENS4D_SRC_INTERNAL_STAGE_CLOCK_H

#include <chrono>
#include <iomanip>
#include <ostream>

namespace CGAL {
namespace Lens4D {
namespace internal {

typedef std::chrono::steady_clock::time_point Time_point;

inline Time_point now() {
  return std::chrono::steady_clock::now();
}

inline double seconds_since(Time_point t0) {
  return std::chrono::duration<double>(now() - t0).count();
}

/// Times consecutive stages; `lap(stage)` returns the seconds since the previous lap and, when
/// a stream is given, prints one progress line.
class Stage_clock {
public:
  explicit Stage_clock(std::ostream* out) : out_(out), t0_(now()), last_(t0_) {}
  double lap(const char* stage) {
    const Time_point t = now();
    const double s = std::chrono::duration<double>(t - last_).count();
    last_ = t;
    if (out_)
      *out_ << "[lens4d] " << std::left << std::setw(12) << stage << std::right << std::fixed
            << std::setprecision(3) << s << " s" << std::endl;
    return s;
  }
  double total() const { return seconds_since(t0_); }

private:
  std::ostream* out_;
  Time_point t0_, last_;
};

} // namespace internal
} // namespace Lens4D
} // namespace CGAL

#endif
