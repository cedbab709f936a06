// Copyright (c) 2026 CGAL_Lens4D developers.
// SPDX-License-Identifier: LGPL-3.0-or-later
//
// Internal: the rotation closest to a 3 x 3 matrix (the local step of the flattening).

#ifndef CGAL_LENS4D_INTERNAL_POLAR_3_H
#define CGAL_LENS4D_INTERNAL_POLAR_3_H

#include <Eigen/Dense>
#include <Eigen/SVD>

#include <cmath>
#include <cstddef>
#if defined(__SSE2__)
#include <emmintrin.h>
#endif

namespace CGAL {
namespace Lens4D {
namespace internal {

/// The rotation factor U V^T of S = U Sigma V^T, with the sign fixed so that det R = +1, by
/// the SVD (any S).
inline Eigen::Matrix3d closest_rotation_svd(const Eigen::Matrix3d& S) {
  Eigen::JacobiSVD<Eigen::Matrix3d> svd(S, Eigen::ComputeFullU | Eigen::ComputeFullV);
  Eigen::Matrix3d U = svd.matrixU();
  const Eigen::Matrix3d Vt = svd.matrixV().transpose();
  if ((U * Vt).determinant() < 0) U.col(2) = -U.col(2);
  return U * Vt;
}

/// Higham's scaled Newton iteration X <- (g X + X^-T / g) / 2, g = (|X^-1| / |X|)^(1/2), on
/// L matrices in lock-step (structure of arrays: the lanes' divisions and square roots
/// overlap, where one matrix alone waits on their latency; each lane computes exactly what it
/// would alone). X starts at S / |S| (the polar factor does not depend on the scale, and the
/// products below then stay far from underflow). X^-T is the cofactor matrix C (cross
/// products of the columns) over d = det X; with D = 1 / (|C|^2 |X|^2 d^2), g^4 = |C|^4 D and
/// 1 / (g d) = g^3 |X|^4 d^3 D: one division per iteration. Newton converges quadratically
/// (singular values s -> (s + 1/s) / 2, error e -> e^2 / 2), so once a step moves X by less
/// than 1e-8 the new iterate is orthogonal to machine precision. R[l] is written for every
/// lane; ok[l] is false where det S is not clearly positive or Newton did not settle (the
/// caller then uses the SVD).
#if defined(__GNUC__) && !defined(__clang__) && defined(__x86_64__) && !defined(__AVX__)
// The lanes' loops are vectorized; on a processor with AVX they are also compiled for it (4
// lanes per instruction instead of SSE2's 2), chosen at run time. Every lane computes the same
// IEEE operations in the same order either way (no FMA: target "avx" does not allow the
// compiler to contract, and Eigen's own packets stay SSE2: they follow __AVX__, which the
// target attribute does not define), so the rotations are bit for bit the same.
#define CGAL_LENS4D_POLAR_AVX 1
#define CGAL_LENS4D_POLAR_INLINE __attribute__((always_inline)) inline
#else
#define CGAL_LENS4D_POLAR_INLINE inline
#endif

/// v[l] = sqrt(v[l]) (as SIMD where the compiler would not: std::sqrt may set errno).
template <int L>
CGAL_LENS4D_POLAR_INLINE void lane_sqrt(double* v) {
  int l = 0;
#if defined(__SSE2__)
  for (; l + 1 < L; l += 2)
    _mm_storeu_pd(v + l, _mm_sqrt_pd(_mm_loadu_pd(v + l)));
#endif
  for (; l < L; ++l)
    v[l] = std::sqrt(v[l]);
}

template <int L>
CGAL_LENS4D_POLAR_INLINE void newton_polar_lanes(const Eigen::Matrix3d* S, Eigen::Matrix3d* R,
                                                 bool* ok) {
  double x[9][L], c[9][L];
  bool active[L];
  for (int l = 0; l < L; ++l) {
    const double scale = S[l].squaredNorm();
    const double inv = scale > 0 ? 1.0 / std::sqrt(scale) : 0.0;
    for (int k = 0; k < 9; ++k)
      x[k][l] = S[l].data()[k] * inv;
    active[l] = S[l].determinant() > 1e-9 * scale * std::sqrt(scale);
    ok[l] = false;
  }
  for (int it = 0; it < 30; ++it) {
    bool any = false;
    for (int l = 0; l < L; ++l)
      any = any || active[l];
    if (!any) break;
    // One statement per loop over the lanes, short dependency chains (sums as trees): the
    // lanes' operations are independent and issue back to back (or as SIMD).
    double d[L], xx[L], cc[L], q[L], g[L], a[L], b[L], change[L];
    for (int l = 0; l < L; ++l) {
      // column-major: x[0..2] column 0, x[3..5] column 1, x[6..8] column 2
      c[0][l] = x[4][l] * x[8][l] - x[5][l] * x[7][l];
      c[1][l] = x[5][l] * x[6][l] - x[3][l] * x[8][l];
      c[2][l] = x[3][l] * x[7][l] - x[4][l] * x[6][l];
      c[3][l] = x[7][l] * x[2][l] - x[8][l] * x[1][l];
      c[4][l] = x[8][l] * x[0][l] - x[6][l] * x[2][l];
      c[5][l] = x[6][l] * x[1][l] - x[7][l] * x[0][l];
      c[6][l] = x[1][l] * x[5][l] - x[2][l] * x[4][l];
      c[7][l] = x[2][l] * x[3][l] - x[0][l] * x[5][l];
      c[8][l] = x[0][l] * x[4][l] - x[1][l] * x[3][l];
    }
    for (int l = 0; l < L; ++l)
      d[l] = x[0][l] * c[0][l] + (x[1][l] * c[1][l] + x[2][l] * c[2][l]);
    for (int l = 0; l < L; ++l)
      xx[l] = ((x[0][l] * x[0][l] + x[1][l] * x[1][l]) + (x[2][l] * x[2][l] + x[3][l] * x[3][l])) +
              ((x[4][l] * x[4][l] + x[5][l] * x[5][l]) +
               (x[6][l] * x[6][l] + (x[7][l] * x[7][l] + x[8][l] * x[8][l])));
    for (int l = 0; l < L; ++l)
      cc[l] = ((c[0][l] * c[0][l] + c[1][l] * c[1][l]) + (c[2][l] * c[2][l] + c[3][l] * c[3][l])) +
              ((c[4][l] * c[4][l] + c[5][l] * c[5][l]) +
               (c[6][l] * c[6][l] + (c[7][l] * c[7][l] + c[8][l] * c[8][l])));
    for (int l = 0; l < L; ++l)
      q[l] = 1.0 / (cc[l] * xx[l] * (d[l] * d[l])); // D
    for (int l = 0; l < L; ++l)
      g[l] = cc[l] * cc[l] * q[l];
    lane_sqrt<L>(g);
    lane_sqrt<L>(g);
    for (int l = 0; l < L; ++l) { // frozen lanes: a = 1, b = 0 leave X as it is
      const bool live = active[l] && d[l] > 0;
      a[l] = live ? 0.5 * g[l] : 1.0;
      b[l] = live ? 0.5 * (g[l] * g[l]) * (g[l] * xx[l]) * (xx[l] * d[l]) * ((d[l] * d[l]) * q[l])
                  : 0.0;
    }
    for (int l = 0; l < L; ++l)
      change[l] = 0;
    for (int k = 0; k < 9; ++k)
      for (int l = 0; l < L; ++l) {
        const double xn = a[l] * x[k][l] + b[l] * c[k][l];
        const double dx = xn - x[k][l];
        change[l] += dx * dx;
        x[k][l] = xn;
      }
    for (int l = 0; l < L; ++l) {
      if (!active[l]) continue;
      if (!(d[l] > 0)) {
        active[l] = false; // lost the sign: the SVD decides
      } else if (change[l] < 1e-16) {
        active[l] = false;
        ok[l] = true;
      }
    }
  }
  for (int l = 0; l < L; ++l)
    for (int k = 0; k < 9; ++k)
      R[l].data()[k] = x[k][l];
}

/// argmax over R in SO(3) of trace(R^T S) (paper Eq. 6). For det S > 0 this is the orthogonal
/// polar factor, found by the scaled Newton iteration above (3 to 4 iterations, several times
/// faster than a Jacobi SVD); otherwise, or when Newton stalls, by the SVD.
inline Eigen::Matrix3d closest_rotation(const Eigen::Matrix3d& S) {
  Eigen::Matrix3d R;
  bool ok;
  newton_polar_lanes<1>(&S, &R, &ok);
  return ok ? R : closest_rotation_svd(S);
}

/// closest_rotation of S[0 .. count-1] into R (the same values), 8 matrices at a time.
CGAL_LENS4D_POLAR_INLINE void closest_rotations_lanes(const Eigen::Matrix3d* S, Eigen::Matrix3d* R,
                                                      std::size_t count) {
  constexpr int L = 8;
  std::size_t i = 0;
  for (; i + L <= count; i += L) {
    bool ok[L];
    newton_polar_lanes<L>(S + i, R + i, ok);
    for (int l = 0; l < L; ++l)
      if (!ok[l]) R[i + std::size_t(l)] = closest_rotation_svd(S[i + std::size_t(l)]);
  }
  for (; i < count; ++i)
    R[i] = closest_rotation(S[i]);
}

/// max over R in SO(3) of trace(R^T S) without R (perf, issue 9: the flattening's last energy
/// needs no rotation): s1 + s2 + sign(det S) s3 for the singular values s1 >= s2 >= s3. It is
/// the largest root of (p^2 - c1)^2 - 4 c2 - 8 r p, c1 = |S|^2 = sum s_i^2, c2 = |cof S|^2 =
/// sum_{i<j} s_i^2 s_j^2, r = det S (from p^2 = c1 + 2 q, q^2 = c2 + 2 r p, q the sum of the
/// products of pairs of the signed singular values), found by Newton's method from
/// sqrt(3 c1) >= p, where the quartic is convex: the iterates decrease to the root. Its
/// derivative there is 8 (s1 + s2')(s1 + s3')(s2' + s3') (s' signed): when two signed values
/// nearly cancel (det S < 0 and s2 ~ s3: a reflection-like S, a folded cell) the root is
/// (nearly) multiple and ill-conditioned, and the function returns false (the caller uses the
/// rotation); otherwise the root has a relative error below 1e-12.
inline bool max_rotation_trace(const Eigen::Matrix3d& S, double& p) {
  const double c1 = S.squaredNorm();
  if (!(c1 > 0)) {
    p = 0;
    return c1 == 0;
  }
  const Eigen::Vector3d a = S.col(0), b = S.col(1), c = S.col(2);
  const double c2 = b.cross(c).squaredNorm() + c.cross(a).squaredNorm() + a.cross(b).squaredNorm();
  const double r = a.dot(b.cross(c));
  p = std::sqrt(3.0 * c1);
  for (int it = 0; it < 40; ++it) {
    const double u = p * p - c1;
    const double f = u * u - 4.0 * c2 - 8.0 * r * p, df = 4.0 * p * u - 8.0 * r;
    if (!(df > 1e-3 * p * p * p)) return false; // a (nearly) multiple root
    const double step = f / df;
    p -= step;
    if (!(std::abs(step) > 1e-15 * p)) return true;
  }
  return false;
}

#ifdef CGAL_LENS4D_POLAR_AVX
__attribute__((target("avx"))) inline void
closest_rotations_avx(const Eigen::Matrix3d* S, Eigen::Matrix3d* R, std::size_t count) {
  closest_rotations_lanes(S, R, count);
}
#endif

inline void closest_rotations(const Eigen::Matrix3d* S, Eigen::Matrix3d* R, std::size_t count) {
#ifdef CGAL_LENS4D_POLAR_AVX
  static const bool avx = __builtin_cpu_supports("avx");
  if (avx) {
    closest_rotations_avx(S, R, count);
    return;
  }
#endif
  closest_rotations_lanes(S, R, count);
}

} // namespace internal
} // namespace Lens4D
} // namespace CGAL

#endif
