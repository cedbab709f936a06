// A kiwi (paper Fig. 6): the closed surface ellipsoid.off of CGAL's demo data meshed by CGAL
// Mesh_3, a procedural kiwi texture (skin, flesh, white core, a ring of seeds), two lenses on
// the ring of seeds; writes the cuts before | after and the distortion heat map to kiwi.png.
//
// usage: solid_kiwi [surface.off] [output.png]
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
    const L4::Point_3 size = box.second - box.first, mid = 0.5 * (box.first + box.second);

    L4::Solid_mesh_statistics stats;
    const L4::Tetrahedral_mesh_3 mesh =
        L4::make_solid_tetrahedral_mesh(surface,
                                        P::mesher(L4::Solid_mesher::MESH_3)
                                            .mesh_cell_size(size.norm() / 30)
                                            .mesh_facet_distance(size.norm() / 300),
                                        &stats);
    const L4::Kiwi_texture_3 kiwi(box.first, box.second, /* seed value */ 1);

    // Two lenses on the ring of seeds, on either side of the core.
    const double r = 0.2 * size.minCoeff();
    L4::Lens_set_3 lenses;
    lenses.add(L4::Sphere_lens_3(mid + L4::Point_3(0, 0.18 * size[1], 0), r));
    lenses.add(L4::Sphere_lens_3(mid - L4::Point_3(0, 0.18 * size[1], 0), r));
    L4::require_lenses_inside(mesh, lenses);
    const L4::Magnification_result m = L4::magnify(mesh, lenses, P::lens_height(1.5 * r));

    const L4::Rgb_image cuts = L4::solid_cuts_before_after(
        kiwi, mesh.cells, mesh.points, m.points, m.texture, m.distortion.distortion, lenses, mid);
    L4::write_png(cuts, argc > 2 ? argv[2] : "kiwi.png");
    std::cout << "kiwi: " << stats.vertices << " vertices, " << stats.cells << " cells ("
              << stats.seconds << " s Mesh_3), " << kiwi.seeds().size() << " seeds\n"
              << "centre zooms " << m.centre_magnification(0) << ", " << m.centre_magnification(1)
              << ", mean s1/s3 " << m.distortion.all.distortion_mean << ", inverted cells "
              << m.distortion.inverted_in_output << ", " << m.times.total << " s\n";
    return EXIT_SUCCESS;
  } catch (const L4::Error& e) {
    std::cerr << "solid_kiwi: " << e.what() << "\n";
    return EXIT_FAILURE;
  }
}
