// Shared helpers of the core tests: small meshes made by the code.
#ifndef CGAL_LENS4D_TEST_SUPPORT_H
#define CGAL_LENS4D_TEST_SUPPORT_H

#include "common/check_error.h"

#include <CGAL_Lens4D/grid_tetrahedralization.h>

#include <Eigen/Dense>

#include <boost/test/unit_test.hpp>

#include <cmath>
#include <functional>
#include <random>

namespace lens4d_test {
namespace L4 = CGAL::Lens4D;

/// A grid whose interior vertices are moved by `f` (boundary vertices stay on the box).
inline L4::Tetrahedral_mesh_3
deformed_grid(int n, const std::function<L4::Point_3(const L4::Point_3&)>& f) {
  L4::Tetrahedral_mesh_3 m = L4::make_grid_tetrahedral_mesh({0, 0, 0}, {1, 1, 1}, n, n, n);
  for (std::size_t i = 0; i < m.points.size(); ++i)
    if (!m.is_boundary[i]) m.points[i] = f(m.points[i]);
  m.texture = m.points;
  return m;
}

/// Graded grid: coordinates x -> x^1.6 on each axis (cells shrink towards the origin).
inline L4::Tetrahedral_mesh_3 graded_grid(int n) {
  return deformed_grid(n, [](const L4::Point_3& p) {
    return L4::Point_3(std::pow(p[0], 1.6), std::pow(p[1], 1.6), std::pow(p[2], 1.6));
  });
}

/// Jittered grid: interior vertices moved at random by up to `amount` of the cell size.
inline L4::Tetrahedral_mesh_3 jittered_grid(int n, double amount, unsigned seed = 7) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  const double h = 1.0 / (n - 1);
  return deformed_grid(n, [&](const L4::Point_3& p) {
    // drawn in a fixed order (z, y, x: what GCC did with the three draws as arguments, whose
    // order is unspecified; clang's left-to-right order made an inverted cell)
    const double dz = u(rng), dy = u(rng), dx = u(rng);
    return L4::Point_3(p[0] + amount * h * dx, p[1] + amount * h * dy, p[2] + amount * h * dz);
  });
}

/// A 4 x 3 matrix with orthonormal columns: a tilted 3-flat of R^4.
inline Eigen::Matrix<double, 4, 3> tilted_frame(unsigned seed = 3) {
  std::mt19937 rng(seed);
  std::normal_distribution<double> g;
  Eigen::Matrix4d M;
  for (int i = 0; i < 16; ++i)
    M(i / 4, i % 4) = g(rng);
  Eigen::HouseholderQR<Eigen::Matrix4d> qr(M);
  Eigen::Matrix4d Q = qr.householderQ();
  return Q.leftCols<3>();
}

inline std::vector<L4::Point_4> embed(const std::vector<L4::Point_3>& pts,
                                      const Eigen::Matrix<double, 4, 3>& Q,
                                      const L4::Point_4& offset) {
  std::vector<L4::Point_4> out(pts.size());
  for (std::size_t i = 0; i < pts.size(); ++i)
    out[i] = Q * pts[i] + offset;
  return out;
}

} // namespace lens4d_test

#endif
