// CGAL Mesh_3's C3T3 of a labelled image (CGAL's liver.inr.gz) through the lens: C3T3 -> mesh
// (subdomains as labels) -> magnify -> C3T3 of the magnified mesh -> Medit file.
// usage: interop_c3t3 [IN.inr.gz = CGAL's data/images/liver.inr.gz] [OUT.mesh]
#include <CGAL_Lens4D/interop/c3t3.h>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Image_3.h>
#include <CGAL/Labeled_mesh_domain_3.h>
#include <CGAL/Mesh_complex_3_in_triangulation_3.h>
#include <CGAL/Mesh_criteria_3.h>
#include <CGAL/Mesh_triangulation_3.h>
#include <CGAL/make_mesh_3.h>

#include <fstream>
#include <iostream>

namespace L4 = CGAL::Lens4D;
typedef CGAL::Exact_predicates_inexact_constructions_kernel K;
typedef CGAL::Labeled_mesh_domain_3<K> Domain;
typedef CGAL::Mesh_triangulation_3<Domain, CGAL::Default, CGAL::Sequential_tag>::type Tr;
typedef CGAL::Mesh_complex_3_in_triangulation_3<Tr> C3t3;

int main(int argc, char** argv) {
  const char* in = argc > 1 ? argv[1] : "data/images/liver.inr.gz";
  CGAL::Image_3 image;
  if (!image.read(in)) {
    std::cerr << "interop_c3t3: cannot read " << in << "\n";
    return EXIT_FAILURE;
  }
  namespace p = CGAL::parameters;
  const Domain domain = Domain::create_labeled_image_mesh_domain(image);
  const CGAL::Mesh_criteria_3<Tr> criteria(p::facet_angle = 30, p::facet_size = 6,
                                           p::facet_distance = 2, p::cell_size = 8);
  const C3t3 c3t3 = CGAL::make_mesh_3<C3t3>(domain, criteria, p::no_perturb(), p::no_exude());
  try {
    const L4::Tetrahedral_mesh_3 mesh = L4::make_tetrahedral_mesh_from_c3t3(c3t3);
    // the lens at the vertex nearest the centroid, radius a quarter of the smallest extent
    L4::Point_3 g = L4::Point_3::Zero(), c = mesh.points[0];
    for (const L4::Point_3& q : mesh.points)
      g += q / double(mesh.points.size());
    for (const L4::Point_3& q : mesh.points)
      c = (q - g).norm() < (c - g).norm() ? q : c;
    const auto box = L4::bounding_box(mesh.points);
    const L4::Sphere_lens_3 lens(c, 0.25 * (box.second - box.first).minCoeff());
    const L4::Magnification_result r = L4::magnify(mesh, lens);
    const C3t3 out = L4::make_deformed_c3t3(c3t3, mesh, r); // c3t3 with moved vertices
    std::cout << in << ": " << c3t3.number_of_cells_in_complex() << " cells, lens "
              << lens.description() << ", centre magnification " << r.centre_magnification()
              << "; magnified C3T3: " << out.number_of_cells_in_complex() << " cells, "
              << out.number_of_facets_in_complex() << " surface facets\n";
    std::ofstream os(argc > 2 ? argv[2] : "/dev/null");
    out.output_to_medit(os);
    if (!os) throw L4::Error(L4::Error_code::IO_ERROR, "cannot write the Medit file");
    return EXIT_SUCCESS;
  } catch (const std::exception& e) {
    std::cerr << "interop_c3t3: " << e.what() << "\n";
    return EXIT_FAILURE;
  }
}
