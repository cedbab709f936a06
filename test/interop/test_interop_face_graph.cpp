// CGAL FaceGraph <-> Triangle_surface_3 (include/CGAL_Lens4D/interop/face_graph.h), for
// Surface_mesh, Polyhedron_3 and OpenMesh's TriMesh / PolyMesh: round trips to the same type
// keep points, triangles and orientation exactly; isolated vertices are left out and left
// alone; quads are refused.
#include <CGAL_Lens4D/interop/face_graph.h>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Polyhedron_3.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/boost/graph/generators.h>

#include <OpenMesh/Core/Mesh/PolyMesh_ArrayKernelT.hh>
#include <OpenMesh/Core/Mesh/TriMesh_ArrayKernelT.hh>

#include <CGAL/boost/graph/graph_traits_PolyMesh_ArrayKernelT.h>
#include <CGAL/boost/graph/graph_traits_TriMesh_ArrayKernelT.h>

#include "common/check_error.h"

#include <boost/test/unit_test.hpp>

#include <Eigen/Geometry>

#include <vector>

namespace L4 = CGAL::Lens4D;
namespace P = CGAL::Lens4D::parameters;
using lens4d_test::check_error;

namespace {

typedef CGAL::Exact_predicates_inexact_constructions_kernel K;
typedef K::Point_3 Point;
typedef CGAL::Surface_mesh<Point> Surface_mesh;
typedef CGAL::Polyhedron_3<K> Polyhedron;
typedef OpenMesh::TriMesh_ArrayKernelT<> Om_tri_mesh;
typedef OpenMesh::PolyMesh_ArrayKernelT<> Om_poly_mesh;

// an outward icosahedron (radius 2 around (0.25, -0.5, 1)) and one isolated vertex
template <typename G>
G make_test_graph() {
  G g;
  CGAL::make_icosahedron(g, Point(0.25, -0.5, 1), 2.0);
  const auto iso = add_vertex(g);
  put(get(CGAL::vertex_point, g), iso, Point(9, 9, 9));
  return g;
}

double enclosed_volume(const L4::Triangle_surface_3& s) {
  double v = 0;
  for (const auto& t : s.triangles)
    v += s.points[t[0]].dot(s.points[t[1]].cross(s.points[t[2]])) / 6;
  return v;
}

// a deformation whose results are floats (OpenMesh's default points are float)
L4::Triangle_surface_3 deformed(const L4::Triangle_surface_3& s) {
  L4::Triangle_surface_3 d = s;
  for (L4::Point_3& p : d.points)
    for (int a = 0; a < 3; ++a)
      p[a] = double(float(1.5 * p[a] + 0.125 * (a + 1)));
  return d;
}

template <typename G>
void check_round_trip() {
  const G g = make_test_graph<G>();
  const L4::Triangle_surface_3 s = L4::make_triangle_surface_from_face_graph(g);
  BOOST_TEST(num_vertices(g) == 13u);
  BOOST_TEST(s.points.size() == 12u); // the isolated vertex is left out
  BOOST_TEST(s.triangles.size() == 20u);
  BOOST_CHECK_NO_THROW(L4::check_closed_manifold_surface(s));
  BOOST_TEST(enclosed_volume(s) > 0); // the faces' orientation (outward) is kept
  // points in vertices(g) order, triangles in faces(g) order from halfedge(f, g)
  const auto vpm = get(CGAL::vertex_point, g);
  std::size_t i = 0;
  for (const auto v : vertices(g))
    if (i < 12) {
      const Point p = get(vpm, v);
      BOOST_TEST((s.points[i++] == L4::Point_3(p.x(), p.y(), p.z())));
    }
  std::size_t f = 0;
  for (const auto fd : faces(g)) {
    const auto h = halfedge(fd, g);
    const Point p = get(vpm, target(h, g));
    BOOST_TEST((s.points[s.triangles[f++][0]] == L4::Point_3(p.x(), p.y(), p.z())));
  }

  const L4::Triangle_surface_3 d = deformed(s);
  const G g2 = L4::make_deformed_face_graph(g, d);
  BOOST_TEST(num_vertices(g2) == 13u);
  const L4::Triangle_surface_3 s2 = L4::make_triangle_surface_from_face_graph(g2);
  BOOST_TEST((s2.points == d.points));
  BOOST_TEST((s2.triangles == s.triangles));
  const L4::Triangle_surface_3 s_again = L4::make_triangle_surface_from_face_graph(g);
  BOOST_TEST((s_again.points == s.points)); // g itself is unchanged
  bool iso_kept = false;
  for (const auto v : vertices(g2))
    iso_kept |= get(get(CGAL::vertex_point, g2), v) == Point(9, 9, 9);
  BOOST_TEST(iso_kept);
  // a surface of another connectivity is refused
  L4::Triangle_surface_3 other = d;
  std::swap(other.triangles[0][1], other.triangles[0][2]);
  G g3 = g;
  check_error([&] { L4::copy_points_to_face_graph(other, g3); }, L4::Error_code::INVALID_MESH);
  other = d;
  other.points.pop_back();
  check_error([&] { L4::copy_points_to_face_graph(other, g3); }, L4::Error_code::INVALID_MESH);
}

template <typename G>
void check_quads_refused() {
  G g;
  CGAL::make_hexahedron(Point(0, 0, 0), Point(1, 0, 0), Point(1, 1, 0), Point(0, 1, 0),
                        Point(0, 1, 1), Point(0, 0, 1), Point(1, 0, 1), Point(1, 1, 1), g);
  check_error([&] { L4::make_triangle_surface_from_face_graph(g); }, L4::Error_code::INVALID_MESH);
  check_error([&] { L4::make_triangle_surface_from_face_graph(G()); }, L4::Error_code::EMPTY_MESH);
}

} // namespace

BOOST_AUTO_TEST_SUITE(interop_face_graph)

BOOST_AUTO_TEST_CASE(surface_mesh_round_trip) {
  check_round_trip<Surface_mesh>();
  check_quads_refused<Surface_mesh>();
}

BOOST_AUTO_TEST_CASE(polyhedron_round_trip) {
  check_round_trip<Polyhedron>();
  check_quads_refused<Polyhedron>();
}

BOOST_AUTO_TEST_CASE(openmesh_tri_and_poly_round_trips) {
  check_round_trip<Om_tri_mesh>();
  check_round_trip<Om_poly_mesh>();
  check_quads_refused<Om_poly_mesh>();
}

BOOST_AUTO_TEST_CASE(vertex_point_map_is_read_and_written_the_cgal_way) {
  Surface_mesh g = make_test_graph<Surface_mesh>();
  auto alt = g.add_property_map<Surface_mesh::Vertex_index, Point>("v:alt", Point(0, 0, 0)).first;
  for (const auto v : vertices(g))
    alt[v] = Point(g.point(v).x() + 1, 2 * g.point(v).y(), -g.point(v).z());
  const L4::Triangle_surface_3 s = L4::make_triangle_surface_from_face_graph(g);
  const L4::Triangle_surface_3 a =
      L4::make_triangle_surface_from_face_graph(g, P::vertex_point_map(alt));
  for (std::size_t i = 0; i < s.points.size(); ++i)
    BOOST_TEST(
        (a.points[i] == L4::Point_3(s.points[i][0] + 1, 2 * s.points[i][1], -s.points[i][2])));
  BOOST_TEST((a.triangles == s.triangles));
  // writing through the map leaves the internal points alone
  L4::copy_points_to_face_graph(deformed(s), g, P::vertex_point_map(alt));
  BOOST_TEST((L4::make_triangle_surface_from_face_graph(g).points == s.points));
  BOOST_TEST((L4::make_triangle_surface_from_face_graph(g, P::vertex_point_map(alt)).points ==
              deformed(s).points));
}

BOOST_AUTO_TEST_SUITE_END()
