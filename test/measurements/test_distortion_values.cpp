// measure_distortion pinned to values known in closed form: s1/s3 and det(A)^(1/3) of cells
// mapped by known affine maps, inverted-cell counts on constructed folds (cells on both sides of
// det = 0), and region statistics of a mapping whose regions are known.
#include "common/check_error.h"

#include <CGAL_Lens4D/distortion.h>
#include <CGAL_Lens4D/grid_tetrahedralization.h>

#include <Eigen/Geometry>

#include <boost/test/unit_test.hpp>

#include <algorithm>
#include <cmath>
#include <vector>

namespace L4 = CGAL::Lens4D;

namespace {

// Separate cells (4 vertices of their own each): the texture and output of every cell are free.
struct Cell_soup {
  std::vector<L4::Cell> cells;
  std::vector<L4::Point_3> phi, out;
  // A cell with texture vertices `p` (positively oriented) and output vertices A p + t.
  void add(const std::array<L4::Point_3, 4>& p, const Eigen::Matrix3d& A, const L4::Point_3& t) {
    const L4::Index base = L4::Index(phi.size());
    cells.push_back({base, base + 1, base + 2, base + 3});
    for (const L4::Point_3& q : p) {
      phi.push_back(q);
      out.push_back(A * q + t);
    }
  }
  // A cell given by its texture and output vertices.
  void add(const std::array<L4::Point_3, 4>& p, const std::array<L4::Point_3, 4>& o) {
    const L4::Index base = L4::Index(phi.size());
    cells.push_back({base, base + 1, base + 2, base + 3});
    for (int k = 0; k < 4; ++k) {
      phi.push_back(p[k]);
      out.push_back(o[k]);
    }
  }
};

// A positively oriented, irregular tetrahedron of size `s` with centroid `c`.
std::array<L4::Point_3, 4> tetrahedron(const L4::Point_3& c, double s) {
  std::array<L4::Point_3, 4> p = {L4::Point_3(0, 0, 0), L4::Point_3(1.0, 0.1, 0.2),
                                  L4::Point_3(0.3, 0.9, -0.1), L4::Point_3(0.2, 0.3, 1.1)};
  const L4::Point_3 g = 0.25 * (p[0] + p[1] + p[2] + p[3]);
  for (L4::Point_3& q : p)
    q = c + s * (q - g);
  return p;
}

Eigen::Matrix3d rotation(double angle, const L4::Point_3& axis) {
  return Eigen::AngleAxisd(angle, axis.normalized()).toRotationMatrix();
}

const L4::Lens_set_3& unit_lens() {
  static const L4::Lens_set_3 s(L4::Sphere_lens_3(L4::Point_3(0, 0, 0), 1.0));
  return s;
}

} // namespace

BOOST_AUTO_TEST_SUITE(distortion_values)

// Each map A = U diag(s) V^T: s1/s3 = max s / min s and det(A)^(1/3) = (s1 s2 s3)^(1/3), with the
// three singular values distinct so that s1/s2 or s2/s3 cannot pass for s1/s3.
BOOST_AUTO_TEST_CASE(affine_maps_give_their_singular_value_ratio_and_volume_zoom) {
  struct Case {
    const char* name;
    Eigen::Matrix3d A;
    double ratio, zoom;
  };
  std::vector<Case> cases;
  cases.push_back(
      {"diagonal (3, 2, 0.5)", Eigen::Vector3d(3, 2, 0.5).asDiagonal(), 6.0, std::cbrt(3.0)});
  cases.push_back(
      {"diagonal (0.25, 1, 4) reordered", Eigen::Vector3d(0.25, 4, 1).asDiagonal(), 16.0, 1.0});
  cases.push_back({"rotation", rotation(0.7, {1, -2, 0.5}), 1.0, 1.0});
  cases.push_back({"similarity 1.7 R", 1.7 * rotation(-1.2, {0.3, 1, 1}), 1.0, 1.7});
  const Eigen::Matrix3d U = rotation(0.9, {1, 2, 3}), V = rotation(-0.4, {-2, 1, 0.5});
  cases.push_back({"U diag(5, 2, 0.8) V^T",
                   U * Eigen::Vector3d(5, 2, 0.8).asDiagonal() * V.transpose(), 6.25,
                   std::cbrt(8.0)});
  // shear x += s y: singular values ((sqrt(s^2 + 4) +- s) / 2, 1), product 1
  const double s = 1.5, s1 = (std::sqrt(s * s + 4) + s) / 2, s3 = (std::sqrt(s * s + 4) - s) / 2;
  Eigen::Matrix3d shear = Eigen::Matrix3d::Identity();
  shear(0, 1) = s;
  cases.push_back({"shear 1.5", shear, s1 / s3, 1.0});
  cases.push_back({"rotated shear", U * shear * V, s1 / s3, 1.0});
  // a reflection inverts the cell: the signed zoom is negative, the ratio still s1/s3
  cases.push_back(
      {"reflection diag(-2, 1, 0.5)", Eigen::Vector3d(-2, 1, 0.5).asDiagonal(), 4.0, -1.0});

  for (const Case& c : cases) {
    BOOST_TEST_CONTEXT(c.name) {
      Cell_soup soup;
      soup.add(tetrahedron({0.05, -0.02, 0.03}, 0.02), c.A, L4::Point_3(0.01, 0.02, -0.03));
      const L4::Distortion_report r =
          L4::measure_distortion(soup.cells, soup.phi, soup.out, unit_lens());
      BOOST_TEST_REQUIRE(r.distortion.size() == 1u);
      BOOST_TEST(r.distortion[0] == c.ratio, boost::test_tools::tolerance(1e-9));
      BOOST_TEST(r.magnification[0] == c.zoom, boost::test_tools::tolerance(1e-9));
      BOOST_TEST(r.inverted_in_output == (c.zoom < 0 ? 1u : 0u));
      BOOST_TEST(r.inverted_in_texture == 0u);
      if (c.zoom > 0) { // the cell is at the lens centre: all its figures are the focus's
        BOOST_TEST(r.lenses[0].focus.cells == 1u);
        BOOST_TEST(r.lenses[0].focus.distortion_mean == c.ratio,
                   boost::test_tools::tolerance(1e-9));
        BOOST_TEST(r.lenses[0].focus.magnification_mean == c.zoom,
                   boost::test_tools::tolerance(1e-9));
        BOOST_TEST(r.lenses[0].centre_magnification == c.zoom, boost::test_tools::tolerance(1e-9));
      } else {
        BOOST_TEST(r.all.cells == 0u); // kept out of the statistics
      }
    }
  }
}

// Single cells whose fourth output vertex is at height h above the plane of the other three:
// det(output edges) has the sign of h. det <= 0 is inverted, det > 0 is not, however small.
BOOST_AUTO_TEST_CASE(nearly_flat_cells_on_both_sides_of_zero) {
  const std::array<L4::Point_3, 4> p = {L4::Point_3(0, 0, 0), L4::Point_3(1, 0, 0),
                                        L4::Point_3(0, 1, 0), L4::Point_3(0, 0, 1)};
  const double heights[] = {1.0, 1e-3, 1e-6, 1e-9, 0.0, -1e-9, -1e-6, -1e-3, -1.0};
  std::size_t expected = 0;
  for (double h : heights) {
    Cell_soup soup;
    soup.add(p, {p[0], p[1], p[2], L4::Point_3(0.25, 0.25, h)});
    const L4::Distortion_report r =
        L4::measure_distortion(soup.cells, soup.phi, soup.out, unit_lens());
    BOOST_TEST_CONTEXT("output height " << h) {
      BOOST_TEST(r.inverted_in_output == (h <= 0 ? 1u : 0u));
      BOOST_TEST(r.inverted_in_texture == 0u);
      // measured unless inverted or crushed (s1/s3 >= 1e6, the rule for degenerate cells)
      if (h <= 0 || h >= 1e-3) BOOST_TEST(r.all.cells == (h > 0 ? 1u : 0u));
    }
    expected += h <= 0;
  }
  // the same in one report
  Cell_soup all;
  for (double h : heights)
    all.add(p, {p[0], p[1], p[2], L4::Point_3(0.25, 0.25, h)});
  const L4::Distortion_report r = L4::measure_distortion(all.cells, all.phi, all.out, unit_lens());
  BOOST_TEST(r.inverted_in_output == expected);
  BOOST_TEST(expected == 5u);

  // folds of the texture: det(phi edges) <= 0 is inverted in the texture (exactly 0: degenerate)
  const double tex_heights[] = {1e-3, 0.0, -1e-6, -1.0};
  Cell_soup tex;
  for (double h : tex_heights)
    tex.add({p[0], p[1], p[2], L4::Point_3(0.25, 0.25, h)}, p);
  const L4::Distortion_report t = L4::measure_distortion(tex.cells, tex.phi, tex.out, unit_lens());
  BOOST_TEST(t.inverted_in_texture == 3u);
  BOOST_TEST(t.degenerate_in_texture == 1u); // the flat one
  BOOST_TEST(t.inverted_in_output == 0u);
  BOOST_TEST(t.all.cells == 1u); // only the thin positive cell is measured
}

// A grid of 5 x 5 x 5 vertices folded along the plane x = 1/2: out = (f(x), y, z) with
// f(x) = x for x <= 1/2 and 1/2 + e (x - 1/2) beyond. Half the cells lie beyond the fold; they are
// inverted when e <= 0 (e = 0: crushed flat) and not when e > 0, however small.
BOOST_AUTO_TEST_CASE(folded_grid_inverts_exactly_the_cells_beyond_the_fold) {
  const L4::Tetrahedral_mesh_3 m = L4::make_grid_tetrahedral_mesh({0, 0, 0}, {1, 1, 1}, 5, 5, 5);
  std::size_t beyond = 0;
  for (const L4::Cell& c : m.cells) {
    bool all = true;
    for (L4::Index v : c)
      all = all && m.points[v][0] >= 0.5;
    beyond += all;
  }
  BOOST_TEST_REQUIRE(2 * beyond == m.cells.size()); // every cell is on one side
  for (double e : {-1.0, -1e-4, -1e-9, 0.0, 1e-9, 1e-4, 1.0}) {
    std::vector<L4::Point_3> out = m.points;
    for (L4::Point_3& q : out)
      if (q[0] > 0.5) q[0] = 0.5 + e * (q[0] - 0.5);
    const L4::Distortion_report r = L4::measure_distortion(m.cells, m.points, out, unit_lens());
    BOOST_TEST_CONTEXT("fold slope " << e) {
      BOOST_TEST(r.inverted_in_output == (e <= 0 ? beyond : 0u));
      BOOST_TEST(r.inverted_in_texture == 0u);
      // the cells crushed to s1/s3 >= 1e6 (|e| = 1e-9) are left out of the statistics as well
      BOOST_TEST(r.all.cells == (e >= 1e-4 ? m.cells.size() : m.cells.size() - beyond));
    }
  }
}

// Cells placed at known lens distances, each mapped by its own known affine map about its
// centroid (so it stays at the same distance), one moved to another region, one inverted: every
// region's count, means (the zoom mean weighted by texture volume) and extremes are known.
BOOST_AUTO_TEST_CASE(region_statistics_of_a_known_mapping) {
  Cell_soup soup;
  const Eigen::Matrix3d I = Eigen::Matrix3d::Identity();
  auto about = [&](const L4::Point_3& c, double size, const Eigen::Matrix3d& A) {
    soup.add(tetrahedron(c, size), A, c - A * c);
  };
  const Eigen::Matrix3d A2 = Eigen::Vector3d(2, 1, 1).asDiagonal();     // s1/s3 2, zoom 2^(1/3)
  const Eigen::Matrix3d A8 = Eigen::Vector3d(4, 2, 1).asDiagonal();     // s1/s3 4, zoom 2
  const Eigen::Matrix3d A3 = Eigen::Vector3d(1, 3, 1).asDiagonal();     // s1/s3 3, zoom 3^(1/3)
  const Eigen::Matrix3d Ah = Eigen::Vector3d(0.5, 1, 0.5).asDiagonal(); // s1/s3 2, zoom 4^(-1/3)
  // focus (d < 0.5): sizes 0.02 and 0.04 (texture volumes 1 : 8)
  about({0.2, 0, 0}, 0.02, A2);
  about({0, -0.45, 0}, 0.04, A8);
  // transition (0.5 <= d < 1)
  about({0, 0, 0.55}, 0.02, A3);
  about({-0.7, 0.1, 0}, 0.02, I);
  // context (d >= 1)
  about({0.75, 0.75, 0.1}, 0.03, Ah); // d = 1.065, inside the lens set's box
  about({0, 2.0, 0.5}, 0.03, I);
  // texture in the focus (d = 0.3), moved by the map to the context (d = 1.3), rotated
  const Eigen::Matrix3d R = rotation(0.5, {0, 0, 1});
  soup.add(tetrahedron({0.3, 0, 0}, 0.02), R, L4::Point_3(1.3, 0, 0) - R * L4::Point_3(0.3, 0, 0));
  // an inverted cell in the focus: counted, kept out of every region
  about({0, 0.1, 0.1}, 0.02, Eigen::Vector3d(-1, 1, 1).asDiagonal());

  const L4::Distortion_report r =
      L4::measure_distortion(soup.cells, soup.phi, soup.out, unit_lens());
  const auto tol = boost::test_tools::tolerance(1e-9);
  BOOST_TEST(r.inverted_in_output == 1u);
  BOOST_TEST(r.inverted_in_texture == 0u);
  const std::vector<signed char> regions = {0, 0, 1, 1, 2, 2, 2, 0};
  for (std::size_t c = 0; c + 1 < regions.size(); ++c)
    BOOST_TEST(int(r.region[c]) == int(regions[c]), "cell " << c);

  const L4::Lens_statistics& L = r.lenses[0];
  // by output position
  BOOST_TEST(L.focus.cells == 2u);
  BOOST_TEST(L.focus.distortion_mean == 3.0, tol);
  BOOST_TEST(L.focus.distortion_max == 4.0, tol);
  BOOST_TEST(L.focus.magnification_mean == (std::cbrt(2.0) + 8 * 2.0) / 9, tol);
  BOOST_TEST(L.focus.magnification_min == std::cbrt(2.0), tol);
  BOOST_TEST(L.focus.magnification_max == 2.0, tol);
  BOOST_TEST(L.transition.cells == 2u);
  BOOST_TEST(L.transition.distortion_mean == 2.0, tol);
  BOOST_TEST(L.transition.magnification_mean == (std::cbrt(3.0) + 1) / 2, tol);
  BOOST_TEST(r.context.cells == 3u);
  BOOST_TEST(r.context.distortion_mean == 4.0 / 3, tol);
  BOOST_TEST(r.context.distortion_max == 2.0, tol);
  // weights: sizes 0.03, 0.03, 0.02 -> volumes 27, 27, 8
  BOOST_TEST(r.context.magnification_mean == (27 * std::cbrt(0.25) + 27 + 8) / 62, tol);
  BOOST_TEST(r.context.magnification_min == std::cbrt(0.25), tol);
  // by texture position: the moved cell counts in the focus
  BOOST_TEST(L.focus_by_texture.cells == 3u);
  BOOST_TEST(L.focus_by_texture.distortion_mean == 7.0 / 3, tol);
  BOOST_TEST(L.focus_by_texture.magnification_mean == (std::cbrt(2.0) + 16 + 1) / 10, tol);
  BOOST_TEST(L.transition_by_texture.cells == 2u);
  BOOST_TEST(r.context_by_texture.cells == 2u);
  BOOST_TEST(r.context_by_texture.magnification_mean == (std::cbrt(0.25) + 1) / 2, tol);
  // all measured cells
  BOOST_TEST(r.all.cells == 7u);
  BOOST_TEST(r.all.distortion_max == 4.0, tol);
  BOOST_TEST(r.all.magnification_min == std::cbrt(0.25), tol);
  BOOST_TEST(r.all.magnification_max == 2.0, tol);
  // the displacement of context content: over the vertices whose texture is in the context
  // (d >= 1: cells 4 and 5, not the moved cell, whose texture is in the focus), the largest
  // |out - phi|; cell 4 (d = 1.065) moved by A about its centroid, cell 5 (d > 2) not at all
  double moved = 0;
  for (std::size_t v = 0; v < soup.phi.size(); ++v)
    if (soup.phi[v].norm() >= 1.0) moved = std::max(moved, (soup.out[v] - soup.phi[v]).norm());
  double cell4 = 0;
  for (L4::Index v : soup.cells[4])
    cell4 = std::max(cell4, (soup.out[v] - soup.phi[v]).norm());
  BOOST_TEST(moved == cell4);
  BOOST_TEST(cell4 > 1e-3);
  BOOST_TEST(r.max_context_displacement == moved, boost::test_tools::tolerance(1e-12));
}

BOOST_AUTO_TEST_SUITE_END()
