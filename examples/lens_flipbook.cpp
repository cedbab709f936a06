// A flip-book of a moving lens: a sphere lens slides across the Colin27 brain (ch2.nii.gz from
// mricron-data) in STEPS steps; the mesh is precomputed once and each step is re-solved warm
// from the previous one (Magnification_precomputation). One PNG of the axial slice through the
// lens per step, the lens border (yellow) where it ended up: OUTDIR/step_00.png, ...
//
//   lens_flipbook [OUTDIR] [STEPS] [VOLUME] [RESOLUTION]
#include <CGAL_Lens4D/IO/pictures.h>
#include <CGAL_Lens4D/volume_lens.h>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <iostream>

namespace L4 = CGAL::Lens4D;
namespace P = CGAL::Lens4D::parameters;

int main(int argc, char** argv) {
  const std::string out = argc > 1 ? argv[1] : "flipbook";
  const int steps = argc > 2 ? std::atoi(argv[2]) : 8;
  const std::string path = argc > 3 ? argv[3] : "/usr/share/mricron/templates/ch2.nii.gz";
  const int resolution = argc > 4 ? std::atoi(argv[4]) : 30;
  try {
    const L4::Volume_3 volume = L4::read_volume(path);
    //! [precompute]
    L4::Magnification_precomputation pre(
        L4::make_volume_mesh(volume, P::mesh_resolution(resolution)));
    //! [precompute]
    std::filesystem::create_directories(out);
    const auto [lo, hi] = L4::percentile_window(volume);
    const int k = volume.dims[2] / 2; // the lens moves in this axial slice
    for (int s = 0; s < steps; ++s) {
      const double t = steps > 1 ? double(s) / (steps - 1) : 0.5;
      const Eigen::Vector3d centre = volume.world_of_voxel((0.3 + 0.4 * t) * (volume.dims[0] - 1),
                                                           0.55 * (volume.dims[1] - 1), k);
      const L4::Sphere_lens_3 lens = L4::sphere_lens_in_mm(volume, centre, 25.0);
      //! [re-solve]
      const L4::Volume_magnification m = L4::magnify_volume(volume, pre, lens);
      //! [re-solve]
      char name[32];
      std::snprintf(name, sizeof name, "/step_%02d.png", s);
      L4::Rgb_image image = L4::render_slice(m.output, 2, k, lo, hi);
      const L4::Volume_3 border = L4::deformed_lens_distance(volume, m.deformation, lens);
      L4::draw_contour(image, border, 2, k, 1.0, L4::Rgb_colour{255, 220, 0}); // where d = r went
      L4::write_png(image, out + name);
      std::cout << "step " << s << ": zoom " << m.result.centre_magnification() << ", "
                << m.result.flattening.iterations << " flattening iterations"
                << (m.result.warm_start ? " (warm)" : " (cold)") << ", " << m.result.times.total
                << " s -> " << out + name << "\n";
    }
  } catch (const L4::Error& e) {
    std::cerr << "lens_flipbook: " << e.what() << "\n";
    return 1;
  }
  return 0;
}
