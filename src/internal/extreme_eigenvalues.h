// Copyright (c) 2026 CGAL_Lens4D developers.
// SPDX-License-Identifier: LGPL-3.0-or-later
//
// Internal (perf, issue 9): the largest and the smallest eigenvalue of a symmetric 3 x 3 matrix
// without trigonometric functions (the distortion stage needs only these two, of A^T A).

#ifndef CGAL_LENS4D_INTERNAL_EXTREME_EIGENVALUES_H
#define CGAL_LENS4D_INTERNAL_EXTREME_EIGENVALUES_H

#include <algorithm>
#include <cmath>

namespace CGAL {
namespace Lens4D {
namespace internal {

// The same reduction as the closed form (Eigen's computeDirect, Smith's method): with
// q = trace / 3, B = M - q I, p = sqrt(|B|_F^2 / 6) and r = det(B / p) / 2 in [-1, 1], the
// eigenvalues are q + p x for the three roots x of x^3 - 3 x - 2 r = 0 (all in [-2, 2]). The
// largest root is 1 + t with t in [0, 1] the root of t^2 (3 + t) = 2 (1 + r); Newton's method
// (the function is convex there: monotone from above the root, see the start below) converges to it
// quadratically, also near the double root t = 0 (r = -1) where Newton on x itself would only halve
// its error. The two other roots sum to -x1 with product 2 r / x1, so the smallest is (-x1 -
// sqrt(x1^2 - 8 r / x1)) / 2 (no cancellation). The roots have the conditioning of the closed form
// (both go through r). m: the upper triangle m00 m01 m02 m11 m12 m22; det_m: its determinant if
// known more accurately than through the roots (det(A)^2 for M = A^T A), else negative. Returns
// lambda_min, lambda_max in lo, hi, or false (lo, hi unset) when |r| >= 1 - 1e-3: two eigenvalues
// nearly equal, where the roots of the cubic are ill-conditioned in r and this would not follow the
// closed form (Eigen's computeDirect, through atan2 of sqrt(1 - r^2)) to 1e-12; the caller then
// uses the closed form.
inline bool extreme_eigenvalues_3(double m00, double m01, double m02, double m11, double m12,
                                  double m22, double det_m, double& lo, double& hi) {
  const double q = (m00 + m11 + m22) / 3.0;
  const double b00 = m00 - q, b11 = m11 - q, b22 = m22 - q;
  const double off = m01 * m01 + m02 * m02 + m12 * m12;
  const double p2 = (b00 * b00 + b11 * b11 + b22 * b22 + 2.0 * off) / 6.0;
  if (!(p2 > 0)) { // a multiple of the identity (or NaN)
    lo = hi = q;
    return true;
  }
  const double p = std::sqrt(p2);
  const double det_b =
      b00 * (b11 * b22 - m12 * m12) - m01 * (m01 * b22 - m12 * m02) + m02 * (m01 * m12 - b11 * m02);
  const double r = det_b / (2.0 * p2 * p);
  if (!(std::abs(r) < 1.0 - 1e-3)) return false; // near a double root: the caller's closed form
  const double rhs = 2.0 * (1.0 + r);
  // start (perf, issue 9): s / sqrt(1 + s / 3), s = sqrt(rhs / 3), the fixed-point map
  // t = s / sqrt(1 + t / 3) applied to the upper bound s: a lower bound within 2 % (t = 1) and
  // O(s^2) relative near t = 0, so the first Newton step lands above the root and the iteration
  // is monotone from there. A step of size e leaves an error below e^2 / (2 t) (g'' / 2 g'), at
  // most 2e-17 (1 + t) after a step <= 1e-9 (1 + t) (t >= 0.02 here as |r| < 1 - 1e-3): stop
  // there, without the step of size ~0 that would confirm it (4 steps instead of about 6).
  const double s = std::sqrt(rhs / 3.0);
  double t = s / std::sqrt(1.0 + s / 3.0);
  for (int it = 0; it < 8; ++it) {
    const double g = t * t * (3.0 + t) - rhs, dg = t * (6.0 + 3.0 * t);
    if (!(dg > 0)) break; // t = 0: r = -1 exactly, the double root
    const double step = g / dg;
    t -= step;
    if (!(std::abs(step) > 1e-9 * (1.0 + t))) break;
  }
  const double x1 = 1.0 + t;
  const double x3 = -0.5 * (x1 + std::sqrt(std::max(0.0, x1 * x1 - 8.0 * r / x1)));
  hi = q + p * x1;
  lo = q + p * x3;
  // a small lo cancels in q + p x3: from the determinant instead, lo = det / (hi mid)
  const double mid = q - p * (x1 + x3);
  if (det_m >= 0 && mid > 4.0 * lo) lo = det_m / (hi * mid);
  return true;
}

} // namespace internal
} // namespace Lens4D
} // namespace CGAL

#endif
