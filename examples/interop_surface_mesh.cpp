// A CGAL Surface_mesh through the lens: read as a Triangle_surface_3, carried through the
// magnification of a grid around it (lens at the box centre), written back as a Surface_mesh.
// usage: interop_surface_mesh [IN.off = CGAL's data/meshes/elephant.off] [OUT.off]
#include <CGAL_Lens4D/grid_tetrahedralization.h>
#include <CGAL_Lens4D/interop/face_graph.h>
#include <CGAL_Lens4D/magnify.h>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/boost/graph/IO/polygon_mesh_io.h>

#include <cstdlib>
#include <iostream>

namespace L4 = CGAL::Lens4D;
typedef CGAL::Surface_mesh<CGAL::Exact_predicates_inexact_constructions_kernel::Point_3> Mesh;

int main(int argc, char** argv) {
  const char* in = argc > 1 ? argv[1] : "data/meshes/elephant.off";
  Mesh sm;
  try {
    if (!CGAL::IO::read_polygon_mesh(in, sm))
      throw L4::Error(L4::Error_code::IO_ERROR, std::string("cannot read ") + in);
    L4::Triangle_surface_3 s = L4::make_triangle_surface_from_face_graph(sm);
    auto [lo, hi] = L4::bounding_box(s.points);
    const L4::Point_3 pad = 0.1 * (hi - lo);
    lo -= pad, hi += pad;
    const int n = 20;
    const L4::Tetrahedral_mesh_3 grid = L4::make_grid_tetrahedral_mesh(lo, hi, n, n, n);
    const L4::Sphere_lens_3 lens(0.5 * (lo + hi), 0.3 * (hi - lo).minCoeff());
    const L4::Magnification_result r = L4::magnify(grid, lens);
    const L4::Point_3 step = (hi - lo) / (n - 1);
    double moved = 0;
    for (L4::Point_3& p : s.points) { // the grid's displacement, trilinear in p's grid cube
      const L4::Point_3 u = (p - lo).cwiseQuotient(step);
      const Eigen::Array3i c = u.cast<int>().array().min(n - 2);
      const Eigen::Array3d f = u.array() - c.cast<double>();
      L4::Point_3 d = L4::Point_3::Zero();
      for (int corner = 0; corner < 8; ++corner) {
        const Eigen::Array3d o(corner & 1, (corner >> 1) & 1, corner >> 2);
        const Eigen::Array3i q = c + o.cast<int>();
        const std::size_t v = std::size_t(q[0] + n * (q[1] + n * q[2]));
        d += (o * f + (1 - o) * (1 - f)).prod() * (r.points[v] - grid.points[v]);
      }
      p += d, moved = std::max(moved, d.norm());
    }
    const Mesh out = L4::make_deformed_face_graph(sm, s);
    std::cout << in << ": " << s.points.size() << " vertices, lens " << lens.description()
              << ", centre magnification " << r.centre_magnification() << ", largest vertex move "
              << moved << "\n";
    if (argc > 2 &&
        !CGAL::IO::write_polygon_mesh(argv[2], out, CGAL::parameters::stream_precision(17)))
      throw L4::Error(L4::Error_code::IO_ERROR, std::string("cannot write ") + argv[2]);
    return EXIT_SUCCESS;
  } catch (const std::exception& e) {
    std::cerr << "interop_surface_mesh: " << e.what() << "\n";
    return EXIT_FAILURE;
  }
}
