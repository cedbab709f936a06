// Copyright (c) 2026 CGAL_Lens4D developers.
// SPDX-License-Identifier: LGPL-3.0-or-later
//
// Internal: the rotation closest to a 3 x 3 matrix (the local step of the flattening).

#ifndef CGAL_LENS4D_INTERNAL_POLAR_3_H
#define CGAL_LENS4D_INTERNAL_POLAR_3_H

#include <Eigen/Dense>
#include <Eigen/SVD>

#include <cmath>

namespace CGAL {
namespace Lens4D {
namespace internal {

/// argmax over R in SO(3) of trace(R^T S): the rotation factor U V^T of S = U Sigma V^T with
/// the sign fixed so that det R = +1 (paper Eq. 6). For det S > 0 this is the orthogonal polar
/// factor, found by Higham's scaled Newton iteration (about 6 iterations, 5x faster than a
/// Jacobi SVD); otherwise, or when Newton stalls, by the SVD.
inline Eigen::Matrix3d closest_rotation(const Eigen::Matrix3d& S) {
  const double det = S.determinant();
  const double scale = S.squaredNorm();
  if (det > 1e-9 * scale * std::sqrt(scale)) {
    Eigen::Matrix3d X = S;
    for (int it = 0; it < 30; ++it) {
      const Eigen::Matrix3d Xi = X.inverse();
      const double g = std::sqrt(std::sqrt(Xi.squaredNorm() / X.squaredNorm()));
      const Eigen::Matrix3d Xn = 0.5 * (g * X + (1.0 / g) * Xi.transpose());
      const double change = (Xn - X).squaredNorm();
      X = Xn;
      if (change < 1e-26) return X;
    }
  }
  Eigen::JacobiSVD<Eigen::Matrix3d> svd(S, Eigen::ComputeFullU | Eigen::ComputeFullV);
  Eigen::Matrix3d U = svd.matrixU();
  const Eigen::Matrix3d Vt = svd.matrixV().transpose();
  if ((U * Vt).determinant() < 0) U.col(2) = -U.col(2);
  return U * Vt;
}

} // namespace internal
} // namespace Lens4D
} // namespace CGAL

#endif
