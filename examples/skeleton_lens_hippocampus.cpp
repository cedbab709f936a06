// The skeleton lens of a segmented object on real data: the left hippocampus of the Colin27
// brain. Labels from the AAL atlas (aal.nii.gz, label 37 = Hippocampus_L, aal.nii.txt), the
// intensity volume ch2.nii.gz, both from the Debian package mricron-data, on the same grid.
//
//   skeleton_lens_hippocampus [AAL] [CH2] [LABEL] [HEIGHT] [PROFILE] [RESOLUTION]
//
// Steps: boundary surface of the label (Mesh_3), mean curvature flow skeleton, skeleton lens
// (d = distance to the skeleton, d_m = largest distance over the object), magnify_volume on
// ch2 with lens height HEIGHT (relative to d_m; default 1.5), profile PROFILE (default plateau:
// the object lies at d in [0, 1], so a flat top magnifies all of it), grid mesh resolution
// RESOLUTION (default 40), the same deformation applied to the labels (nearest). Prints the
// object's volume before/after, counted in voxels and integrated over the deformed mesh (the zoom
// the pipeline reports for the object).
#include <CGAL_Lens4D/Skeleton_lens_3.h>

#include <cstdlib>
#include <iomanip>
#include <iostream>

namespace L4 = CGAL::Lens4D;
namespace P = CGAL::Lens4D::parameters;

int main(int argc, char** argv) {
  const std::string aal = argc > 1 ? argv[1] : "/usr/share/mricron/templates/aal.nii.gz";
  const std::string ch2 = argc > 2 ? argv[2] : "/usr/share/mricron/templates/ch2.nii.gz";
  const int label = argc > 3 ? std::atoi(argv[3]) : 37;
  const double height = argc > 4 ? std::atof(argv[4]) : 1.5;
  const std::string profile = argc > 5 ? argv[5] : "plateau";
  const int resolution = argc > 6 ? std::atoi(argv[6]) : 40;
  try {
    const L4::Volume_3 labels = L4::read_volume(aal);
    const L4::Volume_3 volume = L4::read_volume(ch2);
    L4::require_same_grid(volume, labels, "skeleton_lens_hippocampus");
    const L4::Skeleton_lens_result s = L4::make_skeleton_lens(labels, {label});
    const auto& st = s.statistics;
    std::cout << std::fixed << std::setprecision(3) << "object: label " << label << ", "
              << st.boundary.object_voxels << " voxels (" << st.object_volume << " mm^3)\n"
              << "surface: " << st.boundary.vertices << " vertices, " << st.boundary.faces
              << " faces, " << st.boundary.components << " component(s), "
              << st.boundary.dropped_faces << " faces dropped, " << st.boundary.seconds << " s\n"
              << "skeleton: " << st.skeleton.vertices << " vertices, " << st.skeleton.edges
              << " edges, " << st.skeleton.polylines << " polylines, " << st.skeleton.extended_ends
              << " ends extended, " << st.skeleton.seconds << " s\n"
              << "lens: d_m " << st.d_m << " mm (boundary " << st.max_boundary_distance
              << ", voxels " << st.max_voxel_distance << "), " << st.lens_seconds << " s, total "
              << st.total_seconds << " s\n  " << s.lens.description() << "\n";

    const double H = height * s.lens.radius();
    const L4::Volume_magnification m = L4::magnify_volume(
        volume, s.lens,
        P::lens_height(H).lens_profile(L4::profile_from_name(profile)).mesh_resolution(resolution));
    const L4::Volume_3 labels_out =
        L4::resample_volume(labels, m.deformation, P::interpolation(L4::Interpolation::NEAREST));
    const std::size_t before = L4::count_label_voxels(labels, {label});
    const std::size_t after = L4::count_label_voxels(labels_out, {label});
    const L4::Region_magnification z =
        L4::measure_object_magnification(m.deformation, labels, {label});
    std::cout << "magnify_volume (H = " << H << " mm, " << profile << ", mesh resolution "
              << resolution << "): " << m.result.times.total << " s + resampling "
              << m.resampling.seconds << " s\n"
              << "  object voxels " << before << " -> " << after << " (x"
              << double(after) / double(before) << ")\n"
              << "  object zoom (pipeline, mesh-integrated): volume x" << z.volume_ratio()
              << ", mean linear magnification " << z.linear() << "\n"
              << "  centre zoom " << m.result.centre_magnification() << ", inverted cells "
              << m.result.distortion.inverted_in_texture << " / "
              << m.result.distortion.inverted_in_output << ", context s1/s3 mean "
              << m.result.distortion.context.distortion_mean << "\n";
    // the checks that make this example a test (ctest example_skeleton_lens_hippocampus): the
    // object grows, counted in voxels and integrated over the mesh, with no inverted cell
    const bool grows = after > before && z.volume_ratio() > 1.1;
    const bool unfolded =
        m.result.distortion.inverted_in_texture + m.result.distortion.inverted_in_output == 0;
    if (!grows || !unfolded) {
      std::cerr << "skeleton_lens_hippocampus: check failed: "
                << (!grows ? "the object does not grow" : "inverted cells") << "\n";
      return 1;
    }
  } catch (const L4::Error& e) {
    std::cerr << "error: " << e.what() << "\n";
    return 1;
  }
  return 0;
}
