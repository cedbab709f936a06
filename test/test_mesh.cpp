// Mesh type, validity check and grid tetrahedralization.
#include "test_support.h"

#include <CGAL_Lens4D/Lens_3.h>
#include <CGAL_Lens4D/lens_heights.h>

using namespace lens4d_test;

BOOST_AUTO_TEST_SUITE(mesh)

BOOST_AUTO_TEST_CASE(grid_is_conforming_oriented_and_textured) {
  for (auto dims :
       {std::array<int, 3>{2, 2, 2}, std::array<int, 3>{5, 4, 3}, std::array<int, 3>{9, 9, 9}}) {
    L4::Tetrahedral_mesh_3 m =
        L4::make_grid_tetrahedral_mesh({-1, 0, 2}, {1, 3, 2.5}, dims[0], dims[1], dims[2]);
    const std::size_t cubes = std::size_t(dims[0] - 1) * (dims[1] - 1) * (dims[2] - 1);
    BOOST_TEST(m.number_of_vertices() == std::size_t(dims[0] * dims[1] * dims[2]));
    BOOST_TEST(m.number_of_cells() == 6 * cubes);
    L4::Mesh_validity_report r = L4::check_tetrahedral_mesh(m);
    BOOST_TEST(r.is_valid(), r.to_string());
    // the boundary of the box: 2 triangles per boundary square
    const std::size_t squares =
        2 * (std::size_t(dims[0] - 1) * (dims[1] - 1) + std::size_t(dims[1] - 1) * (dims[2] - 1) +
             std::size_t(dims[0] - 1) * (dims[2] - 1));
    BOOST_TEST(r.boundary_faces == 2 * squares);
    double vol = 0;
    for (const L4::Cell& c : m.cells) {
      const double v =
          L4::signed_volume(m.points[c[0]], m.points[c[1]], m.points[c[2]], m.points[c[3]]);
      BOOST_TEST(v > 0);
      vol += v;
    }
    BOOST_TEST(vol == 2.0 * 3.0 * 0.5, boost::test_tools::tolerance(1e-12));
    for (std::size_t i = 0; i < m.points.size(); ++i)
      BOOST_TEST((m.texture[i] - m.points[i]).norm() == 0.0);
    BOOST_TEST((L4::compute_boundary_vertices(m) == m.is_boundary));
  }
}

BOOST_AUTO_TEST_CASE(validity_check_finds_each_problem) {
  const L4::Tetrahedral_mesh_3 good = L4::make_grid_tetrahedral_mesh({0, 0, 0}, {1, 1, 1}, 3, 3, 3);
  {
    L4::Tetrahedral_mesh_3 m = good;
    std::swap(m.cells[5][0], m.cells[5][1]);
    L4::Mesh_validity_report r = L4::check_tetrahedral_mesh(m);
    BOOST_TEST(r.inverted_cells == 1u);
    BOOST_TEST(r.inconsistent_faces > 0u); // its faces now agree in orientation with neighbours
    check_error([&] { L4::require_valid_tetrahedral_mesh(m, true); },
                L4::Error_code::INVERTED_CELL);
  }
  {
    L4::Tetrahedral_mesh_3 m = good;
    m.cells.push_back(m.cells[3]); // a duplicated cell: its faces are shared 3+ times
    BOOST_TEST(L4::check_tetrahedral_mesh(m).non_manifold_faces > 0u);
    check_error([&] { L4::require_valid_tetrahedral_mesh(m, true); },
                L4::Error_code::NON_CONFORMING_MESH);
  }
  {
    L4::Tetrahedral_mesh_3 m = good;
    const L4::Cell c = m.cells[0];
    m.points[c[3]] = (m.points[c[0]] + m.points[c[1]] + m.points[c[2]]) / 3.0; // flat cell
    BOOST_TEST(L4::check_tetrahedral_mesh(m).degenerate_cells >= 1u);
  }
  {
    L4::Tetrahedral_mesh_3 m = good;
    m.cells[2][1] = 999;
    BOOST_TEST(L4::check_tetrahedral_mesh(m).bad_indices == 1u);
    check_error([&] { L4::require_valid_tetrahedral_mesh(m, true); }, L4::Error_code::INVALID_MESH);
    m = good;
    m.cells[2][1] = m.cells[2][0];
    check_error([&] { L4::require_valid_tetrahedral_mesh(m, true); }, L4::Error_code::INVALID_MESH);
  }
  {
    L4::Tetrahedral_mesh_3 m = good;
    m.points[4][1] = std::nan("");
    check_error([&] { L4::require_valid_tetrahedral_mesh(m, true); },
                L4::Error_code::NON_FINITE_INPUT);
    m = good;
    m.texture.pop_back();
    check_error([&] { L4::require_valid_tetrahedral_mesh(m, true); }, L4::Error_code::INVALID_MESH);
  }
  check_error([] { L4::require_valid_tetrahedral_mesh(L4::Tetrahedral_mesh_3(), true); },
              L4::Error_code::EMPTY_MESH);
}

BOOST_AUTO_TEST_CASE(grid_rejects_bad_parameters) {
  check_error(
      [] {
        L4::make_grid_tetrahedral_mesh({0, 0, 0}, {1, 1, 1}, 1, 4, 4);
      },
      L4::Error_code::INVALID_PARAMETER);
  check_error(
      [] {
        L4::make_grid_tetrahedral_mesh({0, 0, 0}, {1, 0, 1}, 4, 4, 4);
      },
      L4::Error_code::INVALID_PARAMETER);
  check_error(
      [] {
        L4::make_grid_tetrahedral_mesh({0, 0, 0}, {1, std::nan(""), 1}, 4, 4, 4);
      },
      L4::Error_code::INVALID_PARAMETER);
}

BOOST_AUTO_TEST_CASE(lens_profiles) {
  using P = L4::Lens_profile;
  for (P p : {P::CUT_GAUSSIAN, P::SPHERICAL_CAP, P::SMOOTH_BUMP, P::PLATEAU}) {
    BOOST_TEST(L4::profile_value(p, 0.0) == 1.0, boost::test_tools::tolerance(1e-12));
    BOOST_TEST(L4::profile_value(p, 1.0) == 0.0); // vanish on the border ...
    BOOST_TEST(L4::profile_value(p, 1.7) == 0.0); // ... and outside
    BOOST_TEST(L4::profile_from_name(L4::profile_name(p)) == p);
    double prev = 2.0; // non-increasing in d
    for (double d = 0; d <= 1.0; d += 0.01) {
      const double v = L4::profile_value(p, d);
      BOOST_TEST(v <= prev + 1e-15);
      prev = v;
    }
  }
  // the paper's literal Gaussian is largest at d = 1 and not zero outside
  BOOST_TEST(L4::profile_value(P::PAPER, 1.0) == 1.0);
  BOOST_TEST(L4::profile_value(P::PAPER, 0.0) == std::exp(-1.0),
             boost::test_tools::tolerance(1e-12));
  BOOST_TEST(L4::profile_value(P::PAPER, 2.0) > 0.3);
  // flat top of the plateau
  BOOST_TEST(L4::profile_value(P::PLATEAU, 0.49) == 1.0);
  BOOST_TEST(L4::profile_value(P::PLATEAU, 0.75) == 0.5, boost::test_tools::tolerance(1e-12));
  // sqrt(r^2 - d^2) of the paper = H * cap with H = r
  L4::Sphere_lens_3 lens({0, 0, 0}, 2.0);
  std::vector<L4::Point_3> pts = {{0, 0, 0}, {1, 0, 0}, {0, 1.5, 0}, {3, 0, 0}};
  std::vector<double> h =
      L4::compute_lens_heights(pts, lens, L4::parameters::lens_profile(P::SPHERICAL_CAP));
  for (std::size_t i = 0; i < pts.size(); ++i)
    BOOST_TEST(h[i] == std::sqrt(std::max(0.0, 4.0 - pts[i].squaredNorm())),
               boost::test_tools::tolerance(1e-12));
  check_error([] { L4::profile_from_name("gauss"); }, L4::Error_code::INVALID_PARAMETER);
}

BOOST_AUTO_TEST_CASE(several_lenses_combine_by_max) {
  L4::Lens_set_3 set;
  set.add(L4::Sphere_lens_3({0, 0, 0}, 1.0)).add(L4::Sphere_lens_3({3, 0, 0}, 1.0), 2.0);
  std::vector<L4::Point_3> pts = {{0, 0, 0}, {3, 0, 0}, {1.5, 0, 0}, {0.5, 0, 0}};
  std::vector<double> h = L4::compute_lens_heights(
      pts, set, L4::parameters::lens_profile(L4::Lens_profile::SMOOTH_BUMP).lens_height(0.5));
  BOOST_TEST(h[0] == 0.5);
  BOOST_TEST(h[1] == 1.0);
  BOOST_TEST(h[2] == 0.0);
  BOOST_TEST(h[3] == 0.5 * std::pow(0.75, 3), boost::test_tools::tolerance(1e-12));
  std::size_t which = 9;
  BOOST_TEST(set.normalized_distance({2.5, 0, 0}, &which) == 0.5,
             boost::test_tools::tolerance(1e-12));
  BOOST_TEST(which == 1u);
  check_error([] { L4::Sphere_lens_3({0, 0, 0}, 0.0); }, L4::Error_code::INVALID_LENS);
  check_error([] { L4::Sphere_lens_3({0, 0, 0}, -1.0); }, L4::Error_code::INVALID_LENS);
  check_error([] { L4::Sphere_lens_3({0, 0, 0}, std::nan("")); }, L4::Error_code::INVALID_LENS);
  check_error([] { L4::Sphere_lens_3({std::nan(""), 0, 0}, 1.0); }, L4::Error_code::INVALID_LENS);
  check_error(
      [&] {
        L4::Lens_set_3().add(L4::Sphere_lens_3({0, 0, 0}, 1.0), -2.0);
      },
      L4::Error_code::INVALID_PARAMETER);
  check_error(
      [&] {
        L4::compute_lens_heights(pts, L4::Lens_set_3(),
                                 L4::parameters::lens_profile(L4::Lens_profile::SMOOTH_BUMP));
      },
      L4::Error_code::INVALID_LENS);
}

BOOST_AUTO_TEST_SUITE_END()
