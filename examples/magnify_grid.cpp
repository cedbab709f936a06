// Magnifies the centre of a unit box meshed as a 30^3 grid with a sphere lens of radius 0.3
// and prints what the lens did: centre magnification, distortion per region, inverted cells.
//
// usage: magnify_grid [resolution=30] [lens_height=0.3] [profile=cut_gaussian]
#include <CGAL_Lens4D/grid_tetrahedralization.h>
#include <CGAL_Lens4D/magnify.h>

#include <cstdlib>
#include <iostream>
#include <string>

namespace L4 = CGAL::Lens4D;

int main(int argc, char** argv) {
  try {
    const int n = argc > 1 ? std::stoi(argv[1]) : 30;
    const double h0 = argc > 2 ? std::stod(argv[2]) : 0.3;
    const L4::Lens_profile profile = L4::profile_from_name(argc > 3 ? argv[3] : "cut_gaussian");

    //! [magnify]
    L4::Tetrahedral_mesh_3 mesh = L4::make_grid_tetrahedral_mesh({0, 0, 0}, {1, 1, 1}, n, n, n);
    L4::Sphere_lens_3 lens({0.5, 0.5, 0.5}, 0.3);

    L4::Magnification_result r = L4::magnify(
        mesh, lens,
        L4::parameters::lens_height(h0).lens_profile(profile).progress_stream(&std::cerr));
    //! [magnify]

    std::cout << n << "^3 grid, " << mesh.number_of_cells() << " cells, lens " << lens.description()
              << ", profile " << L4::profile_name(profile) << ", h0 = " << h0 << "\n"
              << "flattening: " << r.flattening.iterations << " iterations"
              << (r.flattening.converged ? "" : " (not converged)") << ", total " << r.times.total
              << " s\n"
              << r.distortion.to_string();
    return EXIT_SUCCESS;
  } catch (const std::exception& e) {
    std::cerr << "magnify_grid: " << e.what() << "\n";
    return EXIT_FAILURE;
  }
}
