// Solid models from closed surfaces (issue 11): TetGen and Mesh_3 meshes of demo surfaces, the
// ball magnified with its surface fixed, and bad inputs, each its own error.
#include "solid_test_support.h"

#include <CGAL_Lens4D/grid_tetrahedralization.h>
#include <CGAL_Lens4D/magnify.h>
#include <CGAL_Lens4D/interop/face_graph.h>
#include <CGAL_Lens4D/solid_mesh.h>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/boost/graph/IO/polygon_mesh_io.h>

#include "common/check_error.h"

#include <boost/test/unit_test.hpp>

#include <cmath>
#include <map>

namespace L4 = CGAL::Lens4D;
namespace P = CGAL::Lens4D::parameters;
using lens4d_test::check_error;
using lens4d_test::demo_mesh;
using lens4d_test::scratch_file;

namespace {

void check_solid_mesh(const L4::Triangle_surface_3& s, const L4::Tetrahedral_mesh_3& m,
                      double volume_tolerance, bool kept) {
  const L4::Mesh_validity_report r = L4::check_tetrahedral_mesh(m);
  BOOST_TEST(r.is_valid(), r.to_string());
  for (const L4::Cell& c : m.cells)
    BOOST_REQUIRE(
        L4::signed_volume(m.points[c[0]], m.points[c[1]], m.points[c[2]], m.points[c[3]]) > 0);
  BOOST_TEST(m.texture == m.points);
  BOOST_REQUIRE(m.has_boundary_flags());
  const double vs = L4::enclosed_volume(s), vm = L4::tetrahedral_mesh_volume(m);
  BOOST_TEST(std::abs(vm - vs) <= volume_tolerance * vs, "mesh volume " << vm << " surface " << vs);
  if (!kept) return;
  std::map<std::array<double, 3>, std::size_t> at;
  for (std::size_t i = 0; i < m.points.size(); ++i)
    at[{m.points[i][0], m.points[i][1], m.points[i][2]}] = i;
  std::size_t found = 0, flagged = 0;
  for (const L4::Point_3& p : s.points) {
    auto it = at.find({p[0], p[1], p[2]});
    found += it != at.end();
    flagged += it != at.end() && m.is_boundary[it->second];
  }
  BOOST_TEST(found == s.points.size());
  BOOST_TEST(flagged == s.points.size());
  std::size_t boundary = 0;
  for (char b : m.is_boundary)
    boundary += b != 0;
  BOOST_TEST(boundary == s.points.size()); // -Y: no Steiner point on the surface
}

void mesh_both(const std::string& name, double cell_fraction) {
  L4::Closed_surface_report rep;
  const L4::Triangle_surface_3 s = L4::read_closed_surface(demo_mesh(name), &rep);
  BOOST_TEST(rep.volume > 0);
  const auto box = L4::bounding_box(s.points);
  const double size = cell_fraction * (box.second - box.first).norm();
  L4::Solid_mesh_statistics st;
  const L4::Tetrahedral_mesh_3 t = L4::make_solid_tetrahedral_mesh(
      s, P::mesher(L4::Solid_mesher::TETGEN).mesh_cell_size(size), &st);
  BOOST_TEST_MESSAGE(name << " tetgen: " << st.vertices << " v " << st.cells << " cells");
  check_solid_mesh(s, t, 1e-9, true);
  BOOST_TEST(st.quality.min_dihedral_angle > 0);
  const L4::Tetrahedral_mesh_3 m = L4::make_solid_tetrahedral_mesh(
      s, P::mesher(L4::Solid_mesher::MESH_3).mesh_cell_size(size), &st);
  BOOST_TEST_MESSAGE(name << " mesh3: " << st.vertices << " v " << st.cells << " cells");
  check_solid_mesh(s, m, 0.01, false);
}

const char* tetra_points = "0 0 0\n1 0 0\n0 1 0\n0 0 1\n";
const char* tetra_faces = "3 0 2 1\n3 0 1 3\n3 0 3 2\n3 1 2 3\n";

} // namespace

BOOST_AUTO_TEST_CASE(sphere_tetgen_and_mesh_3) {
  mesh_both("sphere", 0.08);
  // TetGen allowed to split the surface: still the same solid, more surface vertices
  const L4::Triangle_surface_3 s = L4::read_closed_surface(demo_mesh("sphere"));
  const L4::Tetrahedral_mesh_3 m =
      L4::make_solid_tetrahedral_mesh(s, P::keep_surface_vertices(false).mesh_cell_size(0.05));
  check_solid_mesh(s, m, 1e-9, false);
  std::size_t boundary = 0;
  for (char b : m.is_boundary)
    boundary += b != 0;
  BOOST_TEST(boundary > s.points.size());
}

// A CGAL FaceGraph is a solid source through the interop adapter: a Surface_mesh of sphere.off
// gives the same surface and the same TetGen mesh as the file read by read_closed_surface.
BOOST_AUTO_TEST_CASE(a_cgal_surface_mesh_is_a_solid_source) {
  typedef CGAL::Exact_predicates_inexact_constructions_kernel K;
  CGAL::Surface_mesh<K::Point_3> sm;
  BOOST_TEST_REQUIRE(CGAL::IO::read_polygon_mesh(demo_mesh("sphere"), sm));
  L4::Triangle_surface_3 from_graph = L4::make_triangle_surface_from_face_graph(sm);
  L4::prepare_closed_surface(from_graph);
  const L4::Triangle_surface_3 from_file = L4::read_closed_surface(demo_mesh("sphere"));
  BOOST_TEST_REQUIRE(from_graph.points.size() == from_file.points.size());
  BOOST_TEST_REQUIRE(from_graph.triangles.size() == from_file.triangles.size());
  for (std::size_t i = 0; i < from_file.points.size(); ++i)
    BOOST_TEST((from_graph.points[i] - from_file.points[i]).norm() == 0.0);
  BOOST_TEST((from_graph.triangles == from_file.triangles));
  const L4::Tetrahedral_mesh_3 a = L4::make_solid_tetrahedral_mesh(from_graph);
  const L4::Tetrahedral_mesh_3 b = L4::make_solid_tetrahedral_mesh(from_file);
  BOOST_TEST((a.cells == b.cells));
  BOOST_TEST(a.points.size() == b.points.size());
  check_solid_mesh(from_graph, a, 1e-9, true);
}

BOOST_AUTO_TEST_CASE(elephant_tetgen_and_mesh_3) {
  mesh_both("elephant", 0.05);
}

// The grid pipeline on a ball-shaped region: the cells of a grid of the ball's box whose
// centroid lies in the ball, outer boundary recomputed.
L4::Tetrahedral_mesh_3 grid_ball(const L4::Point_3& c, double radius, int n) {
  const L4::Tetrahedral_mesh_3 g = L4::make_grid_tetrahedral_mesh(
      c - L4::Point_3::Constant(radius), c + L4::Point_3::Constant(radius), n, n, n);
  L4::Tetrahedral_mesh_3 b;
  std::vector<L4::Index> remap(g.points.size(), L4::Index(-1));
  for (L4::Cell cell : g.cells) {
    const L4::Point_3 m =
        0.25 * (g.points[cell[0]] + g.points[cell[1]] + g.points[cell[2]] + g.points[cell[3]]);
    if ((m - c).norm() >= radius) continue;
    for (L4::Index& i : cell) {
      if (remap[i] == L4::Index(-1)) {
        remap[i] = L4::Index(b.points.size());
        b.points.push_back(g.points[i]);
      }
      i = remap[i];
    }
    b.cells.push_back(cell);
  }
  b.texture = b.points;
  b.is_boundary = L4::compute_boundary_vertices(b);
  return b;
}

BOOST_AUTO_TEST_CASE(ball_magnified_like_the_grid) {
  const L4::Triangle_surface_3 s = L4::read_closed_surface(demo_mesh("sphere"));
  const auto box = L4::bounding_box(s.points);
  const L4::Point_3 c = 0.5 * (box.first + box.second);
  const double radius = 0.5 * (box.second - box.first).maxCoeff();
  const L4::Tetrahedral_mesh_3 ball =
      L4::make_solid_tetrahedral_mesh(s, P::mesh_cell_size(radius / 16));
  const L4::Sphere_lens_3 lens(c, 0.4 * radius);
  const L4::Magnification_result r = L4::magnify(ball, lens);
  std::size_t fixed = 0;
  for (std::size_t i = 0; i < ball.points.size(); ++i)
    if (ball.is_boundary[i]) {
      ++fixed;
      BOOST_REQUIRE(r.points[i] == ball.points[i]); // bit-exact
    }
  BOOST_TEST(fixed == s.points.size());
  const L4::Tetrahedral_mesh_3 grid = grid_ball(c, radius, 31);
  const L4::Magnification_result g = L4::magnify(grid, lens);
  BOOST_TEST_MESSAGE("ball " << ball.number_of_vertices() << " v: centre zoom "
                             << r.centre_magnification() << ", grid ball "
                             << grid.number_of_vertices() << " v: " << g.centre_magnification());
  BOOST_TEST(r.centre_magnification() > 1.3);
  BOOST_TEST(std::abs(r.centre_magnification() / g.centre_magnification() - 1) < 0.05);
  BOOST_TEST(r.distortion.inverted_in_output == 0u);
}

BOOST_AUTO_TEST_CASE(inverted_surface_is_reoriented) {
  const std::string p = scratch_file("inverted.off", std::string("OFF\n4 4 0\n") + tetra_points +
                                                         "3 0 1 2\n3 0 3 1\n3 0 2 3\n3 1 3 2\n");
  L4::Closed_surface_report rep;
  const L4::Triangle_surface_3 s = L4::read_closed_surface(p, &rep);
  BOOST_TEST(rep.reoriented);
  BOOST_TEST(std::abs(rep.volume - 1.0 / 6) < 1e-15);
  BOOST_TEST(std::abs(L4::enclosed_volume(s) - 1.0 / 6) < 1e-15);
  const L4::Tetrahedral_mesh_3 m = L4::make_solid_tetrahedral_mesh(s);
  BOOST_TEST(std::abs(L4::tetrahedral_mesh_volume(m) - 1.0 / 6) < 1e-12);
}

BOOST_AUTO_TEST_CASE(bad_surfaces_each_their_own_error) {
  typedef L4::Error_code E;
  auto read = [](const std::string& name, const std::string& text) {
    return [=] { L4::read_closed_surface(scratch_file(name, text)); };
  };
  const std::string tetra = std::string(tetra_points);
  check_error(read("open.off", "OFF\n4 3 0\n" + tetra + "3 0 2 1\n3 0 1 3\n3 0 3 2\n"),
              E::SURFACE_NOT_CLOSED);
  check_error(read("edge.off", "OFF\n6 8 0\n" + tetra + "0 -1 0\n0 0 -1\n" + tetra_faces +
                                   "3 0 4 1\n3 0 1 5\n3 0 5 4\n3 1 4 5\n"),
              E::SURFACE_NOT_MANIFOLD);
  check_error(read("pinched.off", "OFF\n7 8 0\n" + tetra + "-1 0 0\n0 -1 0\n0 0 -1\n" +
                                      tetra_faces + "3 0 4 5\n3 0 6 4\n3 0 5 6\n3 4 6 5\n"),
              E::SURFACE_NOT_MANIFOLD);
  check_error(
      read("unoriented.off", "OFF\n4 4 0\n" + tetra + "3 0 2 1\n3 0 1 3\n3 0 3 2\n3 1 3 2\n"),
      E::SURFACE_NOT_ORIENTED);
  check_error(read("crossing.off", "OFF\n8 8 0\n" + tetra +
                                       ".2 .2 .2\n1.2 .2 .2\n.2 1.2 .2\n.2 .2 1.2\n" + tetra_faces +
                                       "3 4 6 5\n3 4 5 7\n3 4 7 6\n3 5 6 7\n"),
              E::SURFACE_SELF_INTERSECTS);
  check_error(
      read("flat.off", "OFF\n4 4 0\n0 0 0\n1 0 0\n0 1 0\n1 1 0\n" + std::string(tetra_faces)),
      E::SURFACE_ZERO_VOLUME);
  check_error(read("empty.off", ""), E::MALFORMED_FILE);
  check_error(read("garbage.off", "this is not a mesh\n1 2 3\n"), E::MALFORMED_FILE);
  check_error([] { L4::read_closed_surface(std::string(LENS4D_SOLID_SCRATCH) + "/missing.off"); },
              E::IO_ERROR);
  const L4::Triangle_surface_3 s =
      L4::read_closed_surface(scratch_file("tetra.off", "OFF\n4 4 0\n" + tetra + tetra_faces));
  const L4::Tetrahedral_mesh_3 m = L4::make_solid_tetrahedral_mesh(s);
  check_error([&] { L4::require_lenses_inside(m, L4::Sphere_lens_3(L4::Point_3(5, 5, 5), 0.2)); },
              E::INVALID_LENS);
  L4::require_lenses_inside(m, L4::Sphere_lens_3(L4::Point_3(0.2, 0.2, 0.2), 0.1));
  check_error([&] { L4::make_solid_tetrahedral_mesh(s, P::mesh_cell_radius_edge_ratio(0.5)); },
              E::INVALID_PARAMETER);
  check_error(
      [&] {
        L4::make_solid_tetrahedral_mesh(
            s, P::mesher(L4::Solid_mesher::MESH_3).keep_surface_vertices(true));
      },
      E::INVALID_PARAMETER);
}
