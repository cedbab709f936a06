// Copyright (c) 2026 CGAL_Lens4D developers.
// SPDX-License-Identifier: LGPL-3.0-or-later

#include <CGAL_Lens4D/cotangent_weights_4.h>

#include <Eigen/Dense>

#include <cmath>

namespace CGAL {
namespace Lens4D {

namespace {
// opposite edge (k, l) of each local edge (i, j)
constexpr int kOpposite[6][2] = {{2, 3}, {1, 3}, {1, 2}, {0, 3}, {0, 2}, {0, 1}};

double gram_det3(const Point_4& a, const Point_4& b, const Point_4& c) {
  Eigen::Matrix3d g;
  g << a.dot(a), a.dot(b), a.dot(c), b.dot(a), b.dot(b), b.dot(c), c.dot(a), c.dot(b), c.dot(c);
  return g.determinant();
}

[[noreturn]] void degenerate(const char* where) {
  throw Error(Error_code::DEGENERATE_CELL,
              std::string("a cell of the 4D mesh is degenerate (zero volume) in ") + where);
}
} // namespace

double cell_volume_4(const std::array<Point_4, 4>& p) {
  const double g = gram_det3(p[1] - p[0], p[2] - p[0], p[3] - p[0]);
  return g > 0 ? std::sqrt(g) / 6.0 : 0.0;
}

std::array<double, 6> cell_cotangent_weights_4(const std::array<Point_4, 4>& p,
                                               Laplacian_weights kind) {
  const double six_v = 6.0 * cell_volume_4(p); // |e^a^b|, the same for every edge triple
  const double len_scale = (p[1] - p[0]).squaredNorm() + (p[2] - p[3]).squaredNorm();
  if (!(six_v > 1e-14 * std::pow(len_scale, 1.5)) || !std::isfinite(six_v))
    degenerate("the cotangent weights");
  std::array<double, 6> w;
  for (int e = 0; e < 6; ++e) {
    const int i = cell_edge_vertices[e][0], j = cell_edge_vertices[e][1];
    const int k = kOpposite[e][0], l = kOpposite[e][1];
    const Point_4 E = p[l] - p[k], a = p[i] - p[k], b = p[j] - p[k];
    const double wedge_dot = E.dot(E) * a.dot(b) - E.dot(a) * E.dot(b); // (E^a).(E^b)
    w[e] =
        kind == Laplacian_weights::FEM ? wedge_dot / (6.0 * six_v) : wedge_dot / (E.norm() * six_v);
  }
  return w;
}

std::array<Point_3, 4> isometric_copy_3(const std::array<Point_4, 4>& p) {
  const Point_4 e1 = p[1] - p[0], e2 = p[2] - p[0], e3 = p[3] - p[0];
  const double l1 = e1.norm();
  if (!(l1 > 0)) degenerate("the isometric copy");
  const Point_4 u1 = e1 / l1;
  const double a = e2.dot(u1);
  const Point_4 r2 = e2 - a * u1;
  const double b = r2.norm();
  if (!(b > 1e-12 * l1)) degenerate("the isometric copy");
  const Point_4 u2 = r2 / b;
  const double c = e3.dot(u1), d = e3.dot(u2);
  const double f = (e3 - c * u1 - d * u2).norm();
  if (!(f > 1e-12 * l1)) degenerate("the isometric copy");
  return {Point_3(0, 0, 0), Point_3(l1, 0, 0), Point_3(a, b, 0), Point_3(c, d, f)};
}

std::array<double, 6> fem_weights_from_copy(const std::array<Point_3, 4>& q) {
  Eigen::Matrix3d D;
  D << q[1] - q[0], q[2] - q[0], q[3] - q[0];
  const double V = D.determinant() / 6.0;
  if (!(V > 0)) degenerate("the FEM weights");
  const Eigen::Matrix3d Dinv = D.inverse(); // rows: gradients of barycentric coordinates 1..3
  Eigen::Matrix<double, 4, 3> G;
  G.row(1) = Dinv.row(0);
  G.row(2) = Dinv.row(1);
  G.row(3) = Dinv.row(2);
  G.row(0) = -(G.row(1) + G.row(2) + G.row(3));
  std::array<double, 6> w;
  for (int e = 0; e < 6; ++e)
    w[e] = -V * G.row(cell_edge_vertices[e][0]).dot(G.row(cell_edge_vertices[e][1]));
  return w;
}

Eigen::SparseMatrix<double> cotangent_laplacian_4(const std::vector<Point_4>& points,
                                                  const std::vector<Cell>& cells,
                                                  Laplacian_weights kind) {
  std::vector<Eigen::Triplet<double>> t;
  t.reserve(cells.size() * 16);
  for (const Cell& c : cells) {
    const std::array<Point_4, 4> p = {points[c[0]], points[c[1]], points[c[2]], points[c[3]]};
    const std::array<double, 6> w = cell_cotangent_weights_4(p, kind);
    for (int e = 0; e < 6; ++e) {
      const Index i = c[cell_edge_vertices[e][0]], j = c[cell_edge_vertices[e][1]];
      t.emplace_back(i, j, -w[e]);
      t.emplace_back(j, i, -w[e]);
      t.emplace_back(i, i, w[e]);
      t.emplace_back(j, j, w[e]);
    }
  }
  Eigen::SparseMatrix<double> L(Eigen::Index(points.size()), Eigen::Index(points.size()));
  L.setFromTriplets(t.begin(), t.end());
  return L;
}

std::vector<Point_4> embed_flat_4d(const std::vector<Point_3>& points) {
  std::vector<Point_4> p4(points.size());
  for (std::size_t i = 0; i < points.size(); ++i)
    p4[i] << points[i], 0.0;
  return p4;
}

} // namespace Lens4D
} // namespace CGAL
