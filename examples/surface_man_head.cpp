// The polycube 4D lens on a surface-only mesh (paper Fig. 12): the head of CGAL's man.off
// magnified to an area zoom of 1.5 while the body keeps its proportions.
//   surface_man_head [man.off] [OUTPUT.off]
// man.off is in CGAL's demo data: tar xzf /usr/share/doc/libcgal-dev/data.tar.gz
// data/meshes/man.off
#include <CGAL_Lens4D/IO/surface_io.h>
#include <CGAL_Lens4D/surface_lens.h>

#include <cstdlib>
#include <iostream>

namespace L4 = CGAL::Lens4D;

int main(int argc, char** argv) {
  const std::string input = argc > 1 ? argv[1] : "data/meshes/man.off";
  const std::string output = argc > 2 ? argv[2] : "man_head_magnified.off";
  try {
    const L4::Surface_file_3 file = L4::Surface_file_3::read(input);
    const L4::Triangle_surface_3& man = file.surface();
    // the head: the top 7% of the height (z), radius 0.12 of the height
    const L4::Sphere_lens_3 head = L4::top_of_surface_lens(man);
    const L4::Polycube_cover_3 cover =
        L4::make_polycube_cover(man, L4::parameters::polycube_resolution(48).polycube_layers(4));
    const L4::Surface_magnification_result r =
        L4::magnify_surface(man, cover, head,
                            L4::parameters::focus_zoom(1.5).focus_fraction(0.5).lens_profile(
                                L4::Lens_profile::PLATEAU));
    file.write(r.points, output);
    const L4::Surface_measures& m = r.measures;
    std::cout << "cover: " << cover.cubes.size() << " cubes, " << cover.mesh.cells.size()
              << " cells\nhead area zoom " << m.focus_area_zoom << ", height/shoulder ratio "
              << m.landmarks.ratio_before << " -> " << m.landmarks.ratio_after
              << "\nflipped triangles " << m.flipped_triangles << ", written " << output << "\n";
    return std::abs(m.landmarks.ratio_change()) < 0.02 ? EXIT_SUCCESS : EXIT_FAILURE;
  } catch (const L4::Error& e) {
    std::cerr << "error: " << e.what() << "\n";
    return EXIT_FAILURE;
  }
}
