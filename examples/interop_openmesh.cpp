// An OpenMesh mesh (CGAL graph traits) through the lens: quads refused, so triangulated; carried
// through a grid's magnification (lens at vertex 0); back into the same type (float points).
// usage: interop_openmesh [IN.off = CGAL's data/meshes/elephant.off] [OUT.off]
#include <CGAL_Lens4D/grid_tetrahedralization.h>
#include <CGAL_Lens4D/interop/face_graph.h>
#include <CGAL_Lens4D/magnify.h>

#include <OpenMesh/Core/IO/MeshIO.hh>
#include <OpenMesh/Core/Mesh/PolyMesh_ArrayKernelT.hh>

#include <CGAL/Polygon_mesh_processing/triangulate_faces.h>
#include <CGAL/boost/graph/graph_traits_PolyMesh_ArrayKernelT.h>

#include <iostream>

namespace L4 = CGAL::Lens4D;
typedef OpenMesh::PolyMesh_ArrayKernelT<> Mesh;

int main(int argc, char** argv) {
  const char* in = argc > 1 ? argv[1] : "data/meshes/elephant.off";
  Mesh mesh;
  try {
    if (!OpenMesh::IO::read_mesh(mesh, in))
      throw L4::Error(L4::Error_code::IO_ERROR, std::string("cannot read ") + in);
    if (!CGAL::is_triangle_mesh(mesh)) // the adapter refuses other faces (INVALID_MESH)
      CGAL::Polygon_mesh_processing::triangulate_faces(mesh);
    L4::Triangle_surface_3 s = L4::make_triangle_surface_from_face_graph(mesh);
    const auto [lo, hi] = L4::bounding_box(s.points);
    const L4::Point_3 a = lo - 0.25 * (hi - lo), b = hi + 0.25 * (hi - lo), step = (b - a) / 15;
    const L4::Tetrahedral_mesh_3 grid = L4::make_grid_tetrahedral_mesh(a, b, 16, 16, 16);
    const L4::Sphere_lens_3 lens(s.points[0], 0.25 * (hi - lo).minCoeff());
    const L4::Magnification_result r = L4::magnify(grid, lens);
    double moved = 0;
    for (L4::Point_3& p : s.points) { // the grid's displacement, trilinear in p's grid cube
      const L4::Point_3 u = (p - a).cwiseQuotient(step);
      const Eigen::Array3i c = u.cast<int>().array().min(14);
      const Eigen::Array3d f = u.array() - c.cast<double>();
      L4::Point_3 d = L4::Point_3::Zero();
      for (int corner = 0; corner < 8; ++corner) {
        const Eigen::Array3d o(corner & 1, (corner >> 1) & 1, corner >> 2);
        const Eigen::Array3i q = c + o.cast<int>();
        const std::size_t v = std::size_t(q[0] + 16 * (q[1] + 16 * q[2]));
        d += (o * f + (1 - o) * (1 - f)).prod() * (r.points[v] - grid.points[v]);
      }
      p += d, moved = std::max(moved, d.norm());
    }
    const Mesh out = L4::make_deformed_face_graph(mesh, s);
    std::cout << in << ": " << out.n_vertices() << " vertices, " << out.n_faces()
              << " triangles, centre magnification " << r.centre_magnification()
              << ", largest vertex move " << moved << "\n";
    if (argc > 2 && !OpenMesh::IO::write_mesh(out, argv[2]))
      throw L4::Error(L4::Error_code::IO_ERROR, std::string("cannot write ") + argv[2]);
    return EXIT_SUCCESS;
  } catch (const std::exception& e) {
    std::cerr << "interop_openmesh: " << e.what() << "\n";
    return EXIT_FAILURE;
  }
}
