// Copyright (c) 2026 CGAL_Lens4D developers.
// SPDX-License-Identifier: LGPL-3.0-or-later

#include <CGAL_Lens4D/distortion.h>

#include "internal/extreme_eigenvalues.h"

#include <Eigen/Dense>
#include <Eigen/Eigenvalues>

#include <cmath>
#include <iomanip>
#include <limits>
#include <random>
#include <algorithm>
#include <sstream>

namespace CGAL {
namespace Lens4D {

namespace {

struct Accumulator {
  std::size_t n = 0;
  double sum_d = 0, max_d = 0, sum_m_w = 0, sum_w = 0;
  double min_m = std::numeric_limits<double>::infinity(),
         max_m = -std::numeric_limits<double>::infinity();
  void add(double d, double m, double weight) {
    ++n;
    sum_d += d;
    max_d = std::max(max_d, d);
    sum_m_w += m * weight;
    sum_w += weight;
    min_m = std::min(min_m, m);
    max_m = std::max(max_m, m);
  }
  Region_statistics get() const {
    Region_statistics r;
    r.cells = n;
    if (n) {
      r.distortion_mean = sum_d / double(n);
      r.distortion_max = max_d;
      r.magnification_mean = sum_w > 0 ? sum_m_w / sum_w : 0.0;
      r.magnification_min = min_m;
      r.magnification_max = max_m;
    }
    return r;
  }
};

int region_of(double d) {
  return d < 0.5 ? 0 : (d < 1.0 ? 1 : 2);
}

void print_region(std::ostream& s, const char* name, const Region_statistics& r) {
  s << "  " << std::left << std::setw(22) << name << std::right << " cells " << std::setw(8)
    << r.cells << "  s1/s3 mean " << std::setw(6) << r.distortion_mean << " max " << std::setw(6)
    << r.distortion_max << "  zoom mean " << std::setw(6) << r.magnification_mean << " ["
    << r.magnification_min << ", " << r.magnification_max << "]\n";
}

// Fixed barycentric sample points, uniform in the simplex.
std::vector<Eigen::Vector4d> simplex_samples() {
  std::vector<Eigen::Vector4d> samples(125);
  std::mt19937 rng(12345);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  for (Eigen::Vector4d& b : samples) {
    double x[3] = {u(rng), u(rng), u(rng)};
    std::sort(x, x + 3);
    b << x[0], x[1] - x[0], x[2] - x[1], 1.0 - x[2];
  }
  return samples;
}

// Slice mode (issue 13): the 2 x 2 block of A in the plane of the axes other than `axis`:
// its s1/s2 (distortion within a slice) and its determinant (area ratio, signed).
void in_plane_block(const Eigen::Matrix3d& A, int axis, double& distortion, double& det) {
  const int i = (axis + 1) % 3, j = (axis + 2) % 3;
  Eigen::Matrix2d B;
  B << A(i, i), A(i, j), A(j, i), A(j, j);
  det = B.determinant();
  // s1 = q + r, s2 = |q - r| from the conformal and anti-conformal parts of B (no cancellation:
  // a similarity gives r = 0, so s1/s2 = 1 to rounding)
  const double q = std::hypot(0.5 * (B(0, 0) + B(1, 1)), 0.5 * (B(1, 0) - B(0, 1)));
  const double r = std::hypot(0.5 * (B(0, 0) - B(1, 1)), 0.5 * (B(1, 0) + B(0, 1)));
  const double s1 = q + r, s2 = std::abs(q - r);
  distortion = s2 > 0 ? s1 / s2 : std::numeric_limits<double>::max();
}

// ---- the map of one cell (perf, issue 9) -------------------------------------------------
// A = Do Dp^-1 (Dp, Do: the edges from vertex 0 in phi and in the output) and what the
// statistics read of it, as the Eigen expressions Dp.determinant(), Dp.colwise().norm().prod(),
// Do * Dp.inverse(), A.transpose() * A and A.determinant() compute them in this build, without
// their expression overhead (about half of this stage's instructions): the same operations in
// the same order, so bit for bit the same values (test_core compares them with the Eigen
// expressions). Eigen sums the three products of a coefficient of a 3 x 3 product as
// (a + b) + c, except on the third row of Do * inverse (a + (b + c): its first two rows are
// one SSE2 packet); a column norm is sqrt((x^2 + y^2) + z^2) and their product n0 (n1 n2).
typedef double Mat3[3][3]; // [column][row], column-major as Eigen

double det3(const Mat3& m) { // Eigen's bruteforce_det3_helper sum
  return m[0][0] * (m[1][1] * m[2][2] - m[2][1] * m[1][2]) -
         m[1][0] * (m[0][1] * m[2][2] - m[2][1] * m[0][2]) +
         m[2][0] * (m[0][1] * m[1][2] - m[1][1] * m[0][2]);
}

struct Cell_map {
  double det_p, det_o;
  double edge[3]; // |Dp columns|: the lengths of the edges from vertex 0 in phi
  double scale;   // their product
  Mat3 A;
  double M[6]; // A^T A, upper triangle: m00 m01 m02 m11 m12 m22
};

// Dp, Do and the determinants only (enough when Dp is degenerate).
void cell_edges(const Cell& c, const std::vector<Point_3>& phi, const std::vector<Point_3>& out,
                Mat3& Dp, Mat3& Do, Cell_map& m) {
  for (int j = 0; j < 3; ++j)
    for (int i = 0; i < 3; ++i) {
      Dp[j][i] = phi[c[j + 1]][i] - phi[c[0]][i];
      Do[j][i] = out[c[j + 1]][i] - out[c[0]][i];
    }
  m.det_p = det3(Dp);
  m.det_o = det3(Do);
  for (int j = 0; j < 3; ++j)
    m.edge[j] = std::sqrt((Dp[j][0] * Dp[j][0] + Dp[j][1] * Dp[j][1]) + Dp[j][2] * Dp[j][2]);
  m.scale = m.edge[0] * (m.edge[1] * m.edge[2]);
}

// A and A^T A from Dp, Do (Dp invertible).
void cell_map(const Mat3& Dp, const Mat3& Do, Cell_map& m) {
  // cofactor (i, j) of Dp, i1 = i + 1, i2 = i + 2 (mod 3), the same for j
  auto cof = [&](int i, int j) {
    const int i1 = (i + 1) % 3, i2 = (i + 2) % 3, j1 = (j + 1) % 3, j2 = (j + 2) % 3;
    return Dp[j1][i1] * Dp[j2][i2] - Dp[j2][i1] * Dp[j1][i2];
  };
  const double c0[3] = {cof(0, 0), cof(1, 0), cof(2, 0)};
  const double invdet = 1.0 / ((c0[0] * Dp[0][0] + c0[1] * Dp[0][1]) + c0[2] * Dp[0][2]);
  Mat3 inv; // inv(r, c) = cofactor(c, r) / det
  for (int r = 0; r < 3; ++r)
    for (int k = 0; k < 3; ++k)
      inv[k][r] = (r == 0 ? c0[k] : cof(k, r)) * invdet;
  for (int k = 0; k < 3; ++k) {
    for (int r = 0; r < 2; ++r)
      m.A[k][r] = (Do[0][r] * inv[k][0] + Do[1][r] * inv[k][1]) + Do[2][r] * inv[k][2];
    m.A[k][2] = Do[0][2] * inv[k][0] + (Do[1][2] * inv[k][1] + Do[2][2] * inv[k][2]);
  }
  const auto dot = [&](int a, int b) {
    return (m.A[a][0] * m.A[b][0] + m.A[a][1] * m.A[b][1]) + m.A[a][2] * m.A[b][2];
  };
  m.M[0] = dot(0, 0), m.M[1] = dot(0, 1), m.M[2] = dot(0, 2);
  m.M[3] = dot(1, 1), m.M[4] = dot(1, 2), m.M[5] = dot(2, 2);
}
// ---- end of the map of one cell -----------------------------------------------------------

// How far the cell c reaches from its centroid cp in phi (the largest vertex distance, the cell
// being their convex hull), a little enlarged (1e-9 relative, and 1e-12 on the normalized
// distance) so that a cell it leaves out of the centre-ball sampling has no sample whose
// rounded distance is inside (perf, issue 9: the
// edge bound 2 diam taken first keeps about 9 times as many cells, all of whose samples are
// outside; the samples taken are the same, so the figures are bit for bit the same).
double reach(const std::vector<Point_3>& phi, const Cell& c, const Point_3& cp) {
  double m = 0;
  for (int k = 0; k < 4; ++k)
    m = std::max(m, (phi[c[k]] - cp).squaredNorm());
  return std::sqrt(m) * (1.0 + 1e-9);
}

// lenses.normalized_distance(p, which), without its loop for one lens (perf, issue 9: two calls
// per cell); the same value, 2 where the lens gives no finite distance or p is out of its box.
double set_distance(const Lens_set_3& lenses, const Point_3& p, std::size_t* which) {
  if (lenses.size() != 1) return lenses.normalized_distance(p, which);
  *which = 0;
  const double d = lenses[0].may_contain(p) ? lenses[0].lens->normalized_distance(p) : 2.0;
  return std::isfinite(d) ? d : 2.0;
}

// In-plane accumulators of the slice mode, by output region.
struct In_plane_accumulators {
  std::vector<Accumulator> focus, transition;
  Accumulator context, all;
  std::vector<double> ball_area; // sum of w det(block) over the centre samples, per lens
};

} // namespace

namespace internal {
Distortion_report measure_distortion(const std::vector<Cell>& cells,
                                     const std::vector<Point_3>& phi,
                                     const std::vector<Point_3>& out, const Lens_set_3& lenses,
                                     double centre_fraction, int axis) {
  if (phi.size() != out.size())
    throw Error(Error_code::INVALID_MESH,
                "distortion: texture and output have different vertex counts");
  if (lenses.empty()) throw Error(Error_code::INVALID_LENS, "distortion: no lens given");
  const std::size_t nc = cells.size(), nl = lenses.size();
  Distortion_report r;
  r.distortion.assign(nc, 0.0);
  r.magnification.assign(nc, 0.0);
  r.region.assign(nc, 2);
  std::vector<Accumulator> focus(nl), trans(nl), focus_t(nl), trans_t(nl), centre(nl);
  Accumulator ctx, ctx_t, all;
  std::vector<std::size_t> centre_folded(nl, 0);
  std::vector<double> ball_tex(nl, 0.0), ball_out(nl, 0.0);
  const std::vector<Eigen::Vector4d> samples = simplex_samples();
  In_plane_accumulators ip; // slice mode (issue 13)
  if (axis >= 0) {
    r.preserved_axis = axis;
    r.in_plane_distortion.assign(nc, 0.0);
    ip.focus.resize(nl);
    ip.transition.resize(nl);
    ip.ball_area.assign(nl, 0.0);
  }
  std::vector<double> nearest_d(nl, std::numeric_limits<double>::infinity()), nearest_m(nl, 0.0);

  for (std::size_t ci = 0; ci < nc; ++ci) {
    const Cell& c = cells[ci];
    for (Index v : c)
      if (v >= phi.size())
        throw Error(Error_code::INVALID_MESH, "distortion: vertex index out of range");
    Mat3 Dp, Do;
    Cell_map cm;
    cell_edges(c, phi, out, Dp, Do, cm);
    const double det_p = cm.det_p, det_o = cm.det_o, scale = cm.scale;
    if (det_o <= 0) ++r.inverted_in_output;
    if (!(std::abs(det_p) > 1e-14 * scale)) {
      ++r.degenerate_in_texture;
      ++r.inverted_in_texture;
      continue;
    }
    if (det_p <= 0) ++r.inverted_in_texture;
    bool folded = det_p <= 0 || det_o <= 0; // counted above, kept out of the means
    cell_map(Dp, Do, cm);
    // s1 / s3 from the largest and smallest eigenvalues of A^T A (without trigonometry)
    const double det_a = det3(cm.A);
    double ev_lo, ev_hi;
    const double* M = cm.M;
    if (!internal::extreme_eigenvalues_3(M[0], M[1], M[2], M[3], M[4], M[5], det_a * det_a, ev_lo,
                                         ev_hi)) {
      Eigen::Matrix3d Ms;
      Ms << M[0], M[1], M[2], M[1], M[3], M[4], M[2], M[4], M[5];
      Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig; // two nearly equal: the closed form
      eig.computeDirect(Ms, Eigen::EigenvaluesOnly);
      ev_lo = eig.eigenvalues()[0];
      ev_hi = eig.eigenvalues()[2];
    }
    const double dist = ev_lo > 0 ? std::sqrt(ev_hi / ev_lo) : std::numeric_limits<double>::max();
    const double mag = std::cbrt(det_a);
    if (!folded &&
        !(dist < 1e6)) { // crushed to (almost) nothing in the texture: a fold in the making
      ++r.degenerate_in_texture;
      folded = true;
    }
    r.distortion[ci] = dist;
    r.magnification[ci] = mag;
    const double weight = std::abs(det_p);
    double dist2 = 0, det2 = 0; // slice mode: the in-plane block
    if (axis >= 0) {
      in_plane_block(Eigen::Map<const Eigen::Matrix3d>(&cm.A[0][0]), axis, dist2, det2);
      r.in_plane_distortion[ci] = dist2;
    }

    const Point_3 co = 0.25 * (out[c[0]] + out[c[1]] + out[c[2]] + out[c[3]]);
    const Point_3 cp = 0.25 * (phi[c[0]] + phi[c[1]] + phi[c[2]] + phi[c[3]]);
    std::size_t lo = 0, lp = 0;
    const double d_out = set_distance(lenses, co, &lo);
    const double d_phi = set_distance(lenses, cp, &lp);
    const int ro = region_of(d_out), rp = region_of(d_phi);
    r.region[ci] = static_cast<signed char>(ro);
    for (std::size_t l = 0; l < nl; ++l) {
      const Lens_3& lens = *lenses[l].lens;
      const double dl =
          nl == 1 ? d_phi : (lenses[l].may_contain(cp) ? lens.normalized_distance(cp) : 2.0);
      if (dl < centre_fraction) {
        if (folded)
          ++centre_folded[l];
        else
          centre[l].add(dist, mag, 1.0);
      }
      if (!folded && dl < nearest_d[l]) {
        nearest_d[l] = dl;
        nearest_m[l] = mag;
      }
      // the region d < f of texture space, sampled inside the cells that can reach it
      // (d is 1/radius-Lipschitz): its output volume over its texture volume
      if (!folded) {
        const double diam = std::max(std::max(cm.edge[0], cm.edge[1]), cm.edge[2]);
        if (dl - 2.0 * diam / lens.radius() < centre_fraction &&
            dl - reach(phi, c, cp) / lens.radius() < centre_fraction + 1e-12) {
          const double w = std::abs(det_p) / 6.0 / double(samples.size());
          for (const Eigen::Vector4d& b : samples) {
            const Point_3 y =
                b[0] * phi[c[0]] + b[1] * phi[c[1]] + b[2] * phi[c[2]] + b[3] * phi[c[3]];
            if (lens.normalized_distance(y) < centre_fraction) {
              ball_tex[l] += w;
              ball_out[l] += w * mag * mag * mag;
              if (axis >= 0) ip.ball_area[l] += w * det2;
            }
          }
        }
      }
    }
    if (folded) continue;
    all.add(dist, mag, weight);
    if (axis >= 0) {
      const double m2 = std::copysign(std::sqrt(std::abs(det2)), det2);
      ip.all.add(dist2, m2, weight);
      (ro == 0 ? ip.focus[lo] : ro == 1 ? ip.transition[lo] : ip.context).add(dist2, m2, weight);
    }
    if (ro == 0)
      focus[lo].add(dist, mag, weight);
    else if (ro == 1)
      trans[lo].add(dist, mag, weight);
    else
      ctx.add(dist, mag, weight);
    if (rp == 0)
      focus_t[lp].add(dist, mag, weight);
    else if (rp == 1)
      trans_t[lp].add(dist, mag, weight);
    else
      ctx_t.add(dist, mag, weight);
  }
  r.lenses.resize(nl);
  for (std::size_t l = 0; l < nl; ++l) {
    Lens_statistics& s = r.lenses[l];
    s.focus = focus[l].get();
    s.transition = trans[l].get();
    s.focus_by_texture = focus_t[l].get();
    s.transition_by_texture = trans_t[l].get();
    s.centre_cells = centre[l].n;
    s.centre_inverted_cells = centre_folded[l];
    s.centre_cell_average = centre[l].n ? centre[l].sum_m_w / centre[l].sum_w : nearest_m[l];
    s.centre_magnification =
        ball_tex[l] > 0 ? std::cbrt(ball_out[l] / ball_tex[l]) : s.centre_cell_average;
    if (axis >= 0) {
      s.focus_in_plane = ip.focus[l].get();
      s.transition_in_plane = ip.transition[l].get();
      s.centre_in_plane_magnification =
          ball_tex[l] > 0 ? std::sqrt(std::max(0.0, ip.ball_area[l] / ball_tex[l])) : 0.0;
    }
  }
  if (axis >= 0) {
    r.context_in_plane = ip.context.get();
    r.all_in_plane = ip.all.get();
  }
  r.context = ctx.get();
  r.context_by_texture = ctx_t.get();
  r.all = all.get();
  for (std::size_t v = 0; v < phi.size(); ++v)
    if (lenses.normalized_distance(phi[v]) >= 1.0)
      r.max_context_displacement = std::max(r.max_context_displacement, (out[v] - phi[v]).norm());
  const auto bb = bounding_box(out);
  r.bbox_diagonal = out.empty() ? 0.0 : (bb.second - bb.first).norm();
  return r;
}
} // namespace internal

std::string Distortion_report::to_string() const {
  std::ostringstream s;
  s << std::fixed << std::setprecision(3);
  for (std::size_t l = 0; l < lenses.size(); ++l) {
    const Lens_statistics& L = lenses[l];
    s << "lens " << l << ": centre magnification " << L.centre_magnification
      << " (volume ratio of the ball d < "
      << "0.1; mean over the " << L.centre_cells
      << " cells with centroid inside: " << L.centre_cell_average << ")\n";
    print_region(s, "focus (output)", L.focus);
    print_region(s, "transition (output)", L.transition);
    print_region(s, "focus (texture)", L.focus_by_texture);
    print_region(s, "transition (texture)", L.transition_by_texture);
  }
  if (preserved_axis >= 0) { // slice mode (issue 13)
    s << "in the plane of the axes other than "
      << "xyz"[preserved_axis] << " (s1/s2, zoom):\n";
    for (std::size_t l = 0; l < lenses.size(); ++l) {
      s << "lens " << l << ": in-plane centre zoom " << lenses[l].centre_in_plane_magnification
        << "\n";
      print_region(s, "focus in-plane", lenses[l].focus_in_plane);
      print_region(s, "transition in-plane", lenses[l].transition_in_plane);
    }
    print_region(s, "context in-plane", context_in_plane);
  }
  print_region(s, "context (output)", context);
  print_region(s, "context (texture)", context_by_texture);
  print_region(s, "all cells", all);
  s << "inverted cells: " << inverted_in_texture << " in texture, " << inverted_in_output
    << " in output\n";
  s << "max context displacement: " << max_context_displacement << " ("
    << (bbox_diagonal > 0 ? 100.0 * max_context_displacement / bbox_diagonal : 0.0)
    << "% of the diagonal)\n";
  return s.str();
}

} // namespace Lens4D
} // namespace CGAL
