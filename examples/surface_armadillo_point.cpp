// A lens at a point of CGAL's armadillo.off (the top of its ear, as a point in model units):
// the surface is carried through its polycube cover, compared with a radial fisheye at the
// same focus zoom.
//   surface_armadillo_point [armadillo.off] [OUTPUT.off]
#include <CGAL_Lens4D/IO/surface_io.h>
#include <CGAL_Lens4D/surface_comparison.h>

#include <cstdlib>
#include <iostream>

namespace L4 = CGAL::Lens4D;

int main(int argc, char** argv) {
  const std::string input = argc > 1 ? argv[1] : "data/meshes/armadillo.off";
  const std::string output = argc > 2 ? argv[2] : "armadillo_magnified.off";
  try {
    const L4::Surface_file_3 file = L4::Surface_file_3::read(input);
    const L4::Triangle_surface_3& s = file.surface();
    L4::Point_3 top = s.points[0]; // the highest point along y
    for (const L4::Point_3& p : s.points)
      if (p[1] > top[1]) top = p;
    const L4::Sphere_lens_3 lens(top - L4::Point_3(0, 10, 0), 30.0);
    const L4::Polycube_cover_3 cover =
        L4::make_polycube_cover(s, L4::parameters::polycube_resolution(48).polycube_layers(6));
    const L4::Surface_magnification_result r =
        L4::magnify_surface(s, cover, lens,
                            L4::parameters::focus_zoom(1.5).focus_fraction(0.5).lens_profile(
                                L4::Lens_profile::PLATEAU));
    file.write(r.points, output);
    const L4::Surface_comparison_result fish = L4::fisheye_at_focus_zoom(s, lens, 1.5, 0.5);
    std::cout << "polycube: area zoom " << r.measures.focus_area_zoom << ", focus s1/s2 "
              << r.measures.focus_distortion_mean << ", context max "
              << r.measures.context_distortion_max << ", flipped " << r.measures.flipped_triangles
              << "\nfisheye:  area zoom " << fish.measures.focus_area_zoom << ", focus s1/s2 "
              << fish.measures.focus_distortion_mean << ", context max "
              << fish.measures.context_distortion_max << ", flipped "
              << fish.measures.flipped_triangles << "\nwritten " << output << "\n";
    return EXIT_SUCCESS;
  } catch (const L4::Error& e) {
    std::cerr << "error: " << e.what() << "\n";
    return EXIT_FAILURE;
  }
}
