// A watermelon (paper Fig. 5): the closed surface ellipsoid.off of CGAL's demo data meshed by
// TetGen (surface kept), a procedural watermelon texture with seeds, a plateau lens on the
// flesh; writes the three cuts before | after and the distortion heat map to watermelon.png.
//
// usage: solid_watermelon [surface.off] [output.png]
#include <CGAL_Lens4D/IO/solid_io.h>
#include <CGAL_Lens4D/magnify.h>
#include <CGAL_Lens4D/solid_mesh.h>
#include <CGAL_Lens4D/solid_texture.h>

#include <cstdlib>
#include <iostream>

namespace L4 = CGAL::Lens4D;
namespace P = CGAL::Lens4D::parameters;

int main(int argc, char** argv) {
  try {
    const std::string input = argc > 1 ? argv[1] : LENS4D_DEMO_MESH_DIR "/ellipsoid.off";
    const L4::Triangle_surface_3 surface = L4::read_closed_surface(input);
    const auto box = L4::bounding_box(surface.points);
    const L4::Point_3 size = box.second - box.first;

    L4::Solid_mesh_statistics stats;
    const L4::Tetrahedral_mesh_3 mesh = L4::make_solid_tetrahedral_mesh(
        surface, P::mesher(L4::Solid_mesher::TETGEN).mesh_cell_size(size.norm() / 28), &stats);
    const L4::Watermelon_texture_3 melon(box.first, box.second, /* seed value */ 1);

    const L4::Sphere_lens_3 lens(box.first + L4::Point_3(0.5, 0.68, 0.5).cwiseProduct(size),
                                 0.35 * size.minCoeff());
    L4::require_lenses_inside(mesh, lens);
    const L4::Magnification_result r = L4::magnify(
        mesh, lens, P::lens_profile(L4::Lens_profile::PLATEAU).lens_height(lens.radius()));

    const L4::Rgb_image cuts =
        L4::solid_cuts_before_after(melon, mesh.cells, mesh.points, r.points, r.texture,
                                    r.distortion.distortion, lens, lens.centre());
    L4::write_png(cuts, argc > 2 ? argv[2] : "watermelon.png");
    std::cout << "watermelon: " << stats.vertices << " vertices, " << stats.cells << " cells ("
              << stats.seconds << " s TetGen), " << melon.seeds().size() << " seeds\n"
              << "centre zoom " << r.centre_magnification() << ", focus s1/s3 "
              << r.distortion.lenses[0].focus.distortion_mean << ", mean s1/s3 "
              << r.distortion.all.distortion_mean << ", inverted cells "
              << r.distortion.inverted_in_output << ", " << r.times.total << " s\n";
    return EXIT_SUCCESS;
  } catch (const L4::Error& e) {
    std::cerr << "solid_watermelon: " << e.what() << "\n";
    return EXIT_FAILURE;
  }
}
