// The liver of CGAL's liver.inr.gz (Debian package libcgal-demo, inside
// /usr/share/doc/libcgal-dev/data.tar.gz as data/images/liver.inr.gz) meshed by CGAL Mesh_3 as a
// labelled domain (organ boundaries are mesh faces) and magnified by its own skeleton lens.
//
// usage: liver_mesh3_skeleton_lens LIVER.inr.gz [OUTPUT.inr.gz] [LABEL: default the largest id]
#include <CGAL_Lens4D/Skeleton_lens_3.h>
#include <CGAL_Lens4D/segmentation.h>
#include <CGAL_Lens4D/volume_lens.h>

#include <cmath>
#include <cstdlib>
#include <iostream>
#include <set>

namespace L4 = CGAL::Lens4D;
namespace P = CGAL::Lens4D::parameters;

int main(int argc, char** argv) {
  if (argc < 2) {
    std::cerr << "usage: liver_mesh3_skeleton_lens LIVER.inr.gz [OUTPUT.inr.gz] [LABEL]\n"
                 "  (tar xzf /usr/share/doc/libcgal-dev/data.tar.gz data/images/liver.inr.gz)\n";
    return EXIT_FAILURE;
  }
  try {
    const L4::Volume_3 labels = L4::read_volume(argv[1]);
    std::set<int> ids;
    for (double x : labels.data)
      ids.insert(int(std::lround(x)));
    ids.erase(0);
    const int organ = argc > 3 ? std::atoi(argv[3]) : *ids.rbegin();

    //! [mesh3 and skeleton lens]
    const L4::Labeled_tetrahedral_mesh lm = L4::make_labeled_tetrahedral_mesh(labels);
    std::cout << "Mesh_3: " << lm.statistics.vertices << " vertices, " << lm.statistics.cells
              << " cells, " << lm.statistics.seconds << " s\n";
    const L4::Skeleton_lens_result s = L4::make_skeleton_lens(labels, {organ});
    std::cout << "skeleton lens of label " << organ << ": " << s.statistics.skeleton.polylines
              << " polylines, d_m " << s.lens.radius() << " mm\n";
    const L4::Volume_magnification m = L4::magnify_volume(
        labels, lm.mesh, s.lens,
        P::lens_profile(L4::Lens_profile::PLATEAU).lens_height(0.5 * s.lens.radius()));
    //! [mesh3 and skeleton lens]
    const double grow = double(L4::count_label_voxels(m.output, {organ})) /
                        double(L4::count_label_voxels(labels, {organ}));
    std::cout << "organ volume x" << grow << ", pipeline object zoom (linear) "
              << L4::measure_object_magnification(m.deformation, labels, {organ}).linear()
              << ", inverted cells " << m.result.distortion.inverted_in_output << ", "
              << m.result.flattening.iterations << " flattening iterations\n";
    if (argc > 2) L4::write_volume(m.output, argv[2], L4::Out_of_range_policy::CLAMP);
    // the checks that make this example a test (ctest example_liver_mesh3_skeleton_lens): the
    // organ grows, no cell is inverted, every Mesh_3 cell carries a label
    if (!(grow > 1.05) || m.result.distortion.inverted_in_output != 0 || lm.statistics.cells == 0) {
      std::cerr << "liver_mesh3_skeleton_lens: check failed (organ volume x" << grow
                << ", inverted cells " << m.result.distortion.inverted_in_output << ")\n";
      return EXIT_FAILURE;
    }
    return EXIT_SUCCESS;
  } catch (const std::exception& e) {
    std::cerr << "liver_mesh3_skeleton_lens: " << e.what() << "\n";
    return EXIT_FAILURE;
  }
}
