// C3T3 <-> Tetrahedral_mesh_3 (include/CGAL_Lens4D/interop/c3t3.h): round trips keep points,
// cells, labels and orientation exactly; a magnified mesh from a C3T3 goes back to a valid one.
#include <CGAL_Lens4D/grid_tetrahedralization.h>
#include <CGAL_Lens4D/interop/c3t3.h>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Labeled_mesh_domain_3.h>
#include <CGAL/Mesh_complex_3_in_triangulation_3.h>
#include <CGAL/Mesh_triangulation_3.h>
#include <CGAL/Random.h>

#include "common/check_error.h"

#include <boost/test/unit_test.hpp>

#include <Eigen/Geometry>

#include <algorithm>
#include <map>
#include <set>
#include <tuple>

namespace L4 = CGAL::Lens4D;
namespace P = CGAL::Lens4D::parameters;
using lens4d_test::check_error;

namespace {

typedef CGAL::Exact_predicates_inexact_constructions_kernel K;
typedef CGAL::Labeled_mesh_domain_3<K> Domain;
typedef CGAL::Mesh_triangulation_3<Domain, CGAL::Default, CGAL::Sequential_tag>::type Tr;
typedef CGAL::Mesh_complex_3_in_triangulation_3<Tr> C3t3;
typedef Tr::Geom_traits::Point_3 Bare_point;
typedef std::array<double, 3> Xyz;

// The Delaunay triangulation of an n^3 grid of the unit cube whose inner points are jittered,
// every cell in the complex, subdomain 1 for x < 1/2 (by centroid), else 2.
C3t3 make_box_c3t3(int n, unsigned seed) {
  C3t3 c3t3;
  CGAL::Random rng(seed);
  for (int k = 0; k < n; ++k)
    for (int j = 0; j < n; ++j)
      for (int i = 0; i < n; ++i) {
        const bool inner = i > 0 && j > 0 && k > 0 && i < n - 1 && j < n - 1 && k < n - 1;
        auto c = [&](int a) { return (a + (inner ? rng.get_double(-0.25, 0.25) : 0.0)) / (n - 1); };
        c3t3.triangulation().insert(Tr::Point(Bare_point(c(i), c(j), c(k))));
      }
  const Tr& tr = c3t3.triangulation();
  const auto cp = tr.geom_traits().construct_point_3_object();
  for (auto c = tr.finite_cells_begin(); c != tr.finite_cells_end(); ++c) {
    double x = 0;
    for (int v = 0; v < 4; ++v)
      x += cp(c->vertex(v)->point()).x() / 4;
    c3t3.add_to_complex(c, x < 0.5 ? 1 : 2);
  }
  return c3t3;
}

// A cell as its four points sorted, with its subdomain; the points in cell order must be
// positively oriented (CGAL's exact predicate), which is what "orientation kept" means here.
typedef std::tuple<std::array<Xyz, 4>, int> Cell_key;

std::multiset<Cell_key> cells_of(const C3t3& c3t3) {
  std::multiset<Cell_key> keys;
  const auto cp = c3t3.triangulation().geom_traits().construct_point_3_object();
  for (auto c = c3t3.cells_in_complex_begin(); c != c3t3.cells_in_complex_end(); ++c) {
    std::array<Bare_point, 4> p;
    std::array<Xyz, 4> x;
    for (int v = 0; v < 4; ++v) {
      p[v] = cp(c->vertex(v)->point());
      x[v] = {p[v].x(), p[v].y(), p[v].z()};
    }
    BOOST_CHECK(CGAL::orientation(p[0], p[1], p[2], p[3]) == CGAL::POSITIVE);
    std::sort(x.begin(), x.end());
    keys.emplace(x, c3t3.subdomain_index(c));
  }
  return keys;
}

std::multiset<Cell_key> cells_of(const L4::Tetrahedral_mesh_3& m) {
  std::multiset<Cell_key> keys;
  for (std::size_t c = 0; c < m.cells.size(); ++c) {
    std::array<Xyz, 4> x;
    for (int v = 0; v < 4; ++v) {
      const L4::Point_3& p = m.points[m.cells[c][v]];
      x[v] = {p[0], p[1], p[2]};
    }
    BOOST_CHECK(L4::signed_volume(m.points[m.cells[c][0]], m.points[m.cells[c][1]],
                                  m.points[m.cells[c][2]], m.points[m.cells[c][3]]) > 0);
    std::sort(x.begin(), x.end());
    keys.emplace(x, m.has_labels() ? m.labels[c] : 1);
  }
  return keys;
}

// faces of one cell or between two labels: the surface facets make_c3t3 must mark
std::size_t expected_surface_facets(const L4::Tetrahedral_mesh_3& m) {
  std::map<std::array<L4::Index, 3>, std::vector<int>> faces;
  for (std::size_t c = 0; c < m.cells.size(); ++c)
    for (int i = 0; i < 4; ++i) {
      std::array<L4::Index, 3> f = {m.cells[c][(i + 1) % 4], m.cells[c][(i + 2) % 4],
                                    m.cells[c][(i + 3) % 4]};
      std::sort(f.begin(), f.end());
      faces[f].push_back(m.labels[c]);
    }
  std::size_t n = 0;
  for (const auto& f : faces)
    n += f.second.size() == 1 || f.second[0] != f.second[1];
  return n;
}

} // namespace

BOOST_AUTO_TEST_SUITE(interop_c3t3)

BOOST_AUTO_TEST_CASE(c3t3_to_mesh_to_c3t3_keeps_points_cells_labels_and_orientation) {
  const C3t3 c1 = make_box_c3t3(6, 7);
  std::size_t flipped = 99;
  const L4::Tetrahedral_mesh_3 m =
      L4::make_tetrahedral_mesh_from_c3t3(c1, P::flipped_cell_count(&flipped));
  BOOST_TEST(flipped == 0u); // a triangulation's cells are positively oriented
  BOOST_TEST(m.number_of_cells() == c1.number_of_cells_in_complex());
  BOOST_TEST(m.number_of_vertices() == c1.triangulation().number_of_vertices());
  const L4::Mesh_validity_report rep = L4::check_tetrahedral_mesh(m);
  BOOST_TEST(rep.is_valid(), rep.to_string());
  BOOST_TEST(rep.isolated_vertices == 0u);
  BOOST_TEST((m.texture == m.points));
  BOOST_TEST((m.is_boundary == L4::compute_boundary_vertices(m)));
  BOOST_TEST(std::count(m.labels.begin(), m.labels.end(), 1) > 0);
  BOOST_TEST(std::count(m.labels.begin(), m.labels.end(), 2) > 0);
  BOOST_TEST((cells_of(m) == cells_of(c1)));

  const C3t3 c2 = L4::make_c3t3<C3t3>(m);
  BOOST_TEST(c2.triangulation().tds().is_valid());
  BOOST_TEST(c2.number_of_cells_in_complex() == m.number_of_cells());
  BOOST_TEST(c2.triangulation().number_of_finite_cells() == m.number_of_cells());
  BOOST_TEST((cells_of(c2) == cells_of(c1)));
  // surface facets: the outer boundary and the faces between subdomains 1 and 2, patch (a, b)
  BOOST_TEST(c2.number_of_facets_in_complex() == expected_surface_facets(m));
  std::size_t between = 0;
  for (auto f = c2.facets_in_complex_begin(); f != c2.facets_in_complex_end(); ++f) {
    const auto patch = c2.surface_patch_index(*f);
    const Tr::Cell_handle n = f->first->neighbor(f->second);
    const int a = c2.subdomain_index(f->first), b = c2.subdomain_index(n);
    BOOST_TEST(a != b);
    BOOST_TEST((patch == std::make_pair(std::min(a, b), std::max(a, b))));
    between += a != 0 && b != 0;
    for (int k = 1; k < 4; ++k)
      BOOST_TEST(c2.in_dimension(f->first->vertex((f->second + k) % 4)) == 2);
  }
  BOOST_TEST(between > 0u);
  // and back once more: the same mesh up to the order of vertices and cells
  const L4::Tetrahedral_mesh_3 m2 = L4::make_tetrahedral_mesh_from_c3t3(c2);
  BOOST_TEST((cells_of(m2) == cells_of(m)));
}

BOOST_AUTO_TEST_CASE(point_transform_and_label_map_as_the_segmentation_uses_them) {
  const C3t3 c1 = make_box_c3t3(4, 3);
  std::size_t flipped = 0;
  const auto mirror = [](const Bare_point& p) { return L4::Point_3(-p.x(), p.y(), p.z()); };
  const L4::Tetrahedral_mesh_3 m = L4::make_tetrahedral_mesh_from_c3t3(
      c1, P::point_transform(mirror)
              .subdomain_to_label([](int sd) { return 10 * sd; })
              .flipped_cell_count(&flipped));
  BOOST_TEST(flipped == m.number_of_cells()); // a mirror turns every cell over
  BOOST_TEST(L4::check_tetrahedral_mesh(m).is_valid());
  for (int l : m.labels)
    BOOST_TEST((l == 10 || l == 20));
  // back with the inverse label map: the mirrored cells, subdomains 1 and 2 again
  const C3t3 c2 = L4::make_c3t3<C3t3>(m, P::label_to_subdomain([](int l) { return l / 10; }));
  std::set<int> sd;
  for (auto c = c2.cells_in_complex_begin(); c != c2.cells_in_complex_end(); ++c)
    sd.insert(c2.subdomain_index(c));
  BOOST_TEST((sd == std::set<int>{1, 2}));
}

BOOST_AUTO_TEST_CASE(label_zero_isolated_vertices_and_bad_meshes) {
  L4::Tetrahedral_mesh_3 m = L4::make_grid_tetrahedral_mesh({0, 0, 0}, {1, 1, 1}, 3, 3, 3);
  m.labels.assign(m.cells.size(), 0);
  m.labels[0] = 5;
  // label 0 is CGAL's "outside": it becomes the largest label + 1 (CGAL's Medit reader does so)
  const C3t3 c = L4::make_c3t3<C3t3>(m);
  std::map<int, std::size_t> count;
  for (auto it = c.cells_in_complex_begin(); it != c.cells_in_complex_end(); ++it)
    ++count[c.subdomain_index(it)];
  BOOST_TEST(count.size() == 2u);
  BOOST_TEST(count[5] == 1u);
  BOOST_TEST(count[6] == m.cells.size() - 1);
  check_error([&] { L4::make_c3t3<C3t3>(m, P::label_to_subdomain([](int l) { return l; })); },
              L4::Error_code::INVALID_PARAMETER);
  // a vertex of no cell is left out of the triangulation
  L4::Tetrahedral_mesh_3 iso = m;
  iso.points.push_back({2, 2, 2});
  iso.texture.push_back({2, 2, 2});
  iso.is_boundary.push_back(0);
  const C3t3 ci = L4::make_c3t3<C3t3>(iso);
  BOOST_TEST(ci.triangulation().number_of_vertices() == m.points.size());
  BOOST_TEST(ci.triangulation().tds().is_valid());
  // an inverted cell; two separate boxes (the infinite vertex cannot close both)
  L4::Tetrahedral_mesh_3 bad = m;
  std::swap(bad.cells[3][0], bad.cells[3][1]);
  check_error([&] { L4::make_c3t3<C3t3>(bad); }, L4::Error_code::INVERTED_CELL);
  L4::Tetrahedral_mesh_3 two = m;
  const L4::Index n = L4::Index(m.points.size());
  for (const L4::Point_3& p : m.points)
    two.points.push_back(p + L4::Point_3(3, 0, 0));
  for (L4::Cell cell : m.cells) {
    for (L4::Index& v : cell)
      v += n;
    two.cells.push_back(cell);
  }
  two.labels.clear();
  two.texture = two.points;
  two.is_boundary.clear();
  check_error([&] { L4::make_c3t3<C3t3>(two); }, L4::Error_code::NON_CONFORMING_MESH);
  check_error([&] { L4::make_tetrahedral_mesh_from_c3t3(C3t3()); }, L4::Error_code::EMPTY_MESH);
}

BOOST_AUTO_TEST_CASE(magnified_mesh_from_a_c3t3_goes_back_to_a_valid_c3t3) {
  const C3t3 c1 = make_box_c3t3(8, 11);
  const L4::Tetrahedral_mesh_3 m = L4::make_tetrahedral_mesh_from_c3t3(c1);
  const L4::Sphere_lens_3 lens({0.5, 0.5, 0.5}, 0.3);
  const L4::Magnification_result r = L4::magnify(m, lens, P::lens_height(0.3));
  BOOST_TEST(r.distortion.inverted_in_output == 0u);
  BOOST_TEST(r.centre_magnification() > 1.2);
  const C3t3 c2 = L4::make_deformed_c3t3<C3t3>(m, r);
  BOOST_TEST(c2.triangulation().tds().is_valid());
  BOOST_TEST(c2.number_of_cells_in_complex() == m.number_of_cells());
  const auto cp = c2.triangulation().geom_traits().construct_point_3_object();
  std::size_t positive = 0;
  for (auto c = c2.cells_in_complex_begin(); c != c2.cells_in_complex_end(); ++c)
    positive +=
        CGAL::orientation(cp(c->vertex(0)->point()), cp(c->vertex(1)->point()),
                          cp(c->vertex(2)->point()), cp(c->vertex(3)->point())) == CGAL::POSITIVE;
  BOOST_TEST(positive == m.number_of_cells());
  // its cells are the magnified mesh's: same labels, output positions
  L4::Tetrahedral_mesh_3 out = m;
  out.points = r.points;
  BOOST_TEST((cells_of(c2) == cells_of(out)));
  // the output moved (the lens did something) but the outer boundary did not
  double moved = 0;
  for (std::size_t i = 0; i < m.points.size(); ++i) {
    moved = std::max(moved, (r.points[i] - m.points[i]).norm());
    if (m.is_boundary[i]) BOOST_TEST((r.points[i] - m.points[i]).norm() < 1e-12);
  }
  BOOST_TEST(moved > 0.01);
}

BOOST_AUTO_TEST_CASE(points_back_into_the_c3t3_of_any_topology) {
  // two balls of cells in the complex (the rest of the triangulation outside it): no single
  // closed genus-0 boundary, so make_c3t3 cannot rebuild it; the original C3T3 takes the points
  C3t3 c1 = make_box_c3t3(12, 5);
  const auto cp = c1.triangulation().geom_traits().construct_point_3_object();
  for (auto c = c1.triangulation().finite_cells_begin(); c != c1.triangulation().finite_cells_end();
       ++c) {
    L4::Point_3 g = L4::Point_3::Zero();
    for (int v = 0; v < 4; ++v) {
      const Bare_point p = cp(c->vertex(v)->point());
      g += L4::Point_3(p.x(), p.y(), p.z()) / 4;
    }
    const bool in = (g - L4::Point_3(0.3, 0.5, 0.5)).norm() < 0.22 ||
                    (g - L4::Point_3(0.72, 0.5, 0.5)).norm() < 0.18;
    c1.remove_from_complex(c);
    if (in) c1.add_to_complex(c, g[0] < 0.5 ? 1 : 2);
  }
  const L4::Tetrahedral_mesh_3 m = L4::make_tetrahedral_mesh_from_c3t3(c1);
  check_error([&] { L4::make_c3t3<C3t3>(m); }, L4::Error_code::NON_CONFORMING_MESH);
  const L4::Magnification_result r =
      L4::magnify(m, L4::Sphere_lens_3({0.3, 0.5, 0.5}, 0.15), P::lens_height(0.15));
  BOOST_TEST(r.distortion.inverted_in_output == 0u);
  const C3t3 c2 = L4::make_deformed_c3t3(c1, m, r);
  BOOST_TEST(c2.triangulation().tds().is_valid());
  BOOST_TEST(c2.number_of_cells_in_complex() == m.number_of_cells());
  BOOST_TEST(c2.triangulation().number_of_finite_cells() ==
             c1.triangulation().number_of_finite_cells());
  L4::Tetrahedral_mesh_3 out = m;
  out.points = r.points;
  BOOST_TEST((cells_of(c2) == cells_of(out))); // also: every complex cell positive
  const auto cp2 = c2.triangulation().geom_traits().construct_point_3_object();
  std::size_t positive = 0;
  for (auto c = c2.triangulation().finite_cells_begin(); c != c2.triangulation().finite_cells_end();
       ++c)
    positive +=
        CGAL::orientation(cp2(c->vertex(0)->point()), cp2(c->vertex(1)->point()),
                          cp2(c->vertex(2)->point()), cp2(c->vertex(3)->point())) == CGAL::POSITIVE;
  BOOST_TEST(positive == c2.triangulation().number_of_finite_cells());
  // the mesh of another C3T3, and points that turn a cell over, are refused (nothing written)
  C3t3 other = make_box_c3t3(4, 1);
  check_error([&] { L4::copy_points_to_c3t3(m, r.points, other); }, L4::Error_code::INVALID_MESH);
  std::vector<L4::Point_3> folded = r.points;
  const L4::Cell& k = m.cells[0];
  const L4::Point_3 nrm =
      (folded[k[2]] - folded[k[1]]).cross(folded[k[3]] - folded[k[1]]).normalized();
  folded[k[0]] -= 2 * (folded[k[0]] - folded[k[1]]).dot(nrm) * nrm; // mirrored: cell 0 inverted
  C3t3 c3 = c1;
  check_error([&] { L4::copy_points_to_c3t3(m, folded, c3); }, L4::Error_code::INVERTED_CELL);
  BOOST_TEST((cells_of(c3) == cells_of(c1)));
}

BOOST_AUTO_TEST_SUITE_END()
