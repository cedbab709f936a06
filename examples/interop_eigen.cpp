// libigl-style matrices through the lens: V (#V by 3) and T (#T by 4) of a tetrahedral mesh in,
// the magnified positions out as V, with the same T (here the mesh is CGAL_Lens4D's grid of a
// box written as matrices; any V/T, e.g. from igl::copyleft::tetgen, goes the same way).
//
// usage: interop_eigen [resolution = 16]
#include <CGAL_Lens4D/grid_tetrahedralization.h>
#include <CGAL_Lens4D/interop/eigen_matrices.h>

#include <cstdlib>
#include <iostream>
#include <string>

namespace L4 = CGAL::Lens4D;
namespace P = CGAL::Lens4D::parameters;

int main(int argc, char** argv) {
  try {
    const int n = argc > 1 ? std::stoi(argv[1]) : 16;
    Eigen::MatrixXd V;
    Eigen::MatrixXi T;
    L4::tetrahedral_mesh_to_matrices(
        L4::make_grid_tetrahedral_mesh({0, 0, 0}, {2, 1, 1}, 2 * n, n, n), V, T);
    // a label per tetrahedron (left / right half), kept through the adapter
    Eigen::VectorXi labels(T.rows());
    for (Eigen::Index c = 0; c < T.rows(); ++c)
      labels[c] = V(T(c, 0), 0) < 1 ? 1 : 2;

    const L4::Tetrahedral_mesh_3 mesh =
        L4::make_tetrahedral_mesh_from_matrices(V, T, P::cell_labels(labels));
    L4::Lens_set_3 lenses;
    lenses.add(L4::Sphere_lens_3({0.6, 0.5, 0.5}, 0.3))
        .add(L4::Sphere_lens_3({1.4, 0.5, 0.5}, 0.3));
    const L4::Magnification_result r = L4::magnify(mesh, lenses, P::lens_height(0.3));

    Eigen::MatrixXd U; // the magnified positions, row i = vertex i of V
    L4::magnification_to_matrix(r, U);
    std::cout << V.rows() << " vertices, " << T.rows() << " tetrahedra; centre magnifications "
              << r.centre_magnification(0) << " and " << r.centre_magnification(1)
              << ", inverted cells " << r.distortion.inverted_in_output << ", largest vertex move "
              << (U - V).rowwise().norm().maxCoeff() << "\n";
    return EXIT_SUCCESS;
  } catch (const std::exception& e) {
    std::cerr << "interop_eigen: " << e.what() << "\n";
    return EXIT_FAILURE;
  }
}
