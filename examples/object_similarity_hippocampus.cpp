// A segmented object that keeps its shape: the left hippocampus of the Colin27 brain (AAL label
// 37, Hippocampus_L) magnified as a scaled copy of itself by the similarity object lens. Labels
// from the AAL atlas (aal.nii.gz), intensities from ch2.nii.gz, both from the Debian package
// mricron-data, on the same grid.
//
//   object_similarity_hippocampus [AAL] [CH2] [LABEL] [VOLUME_RATIO] [OUTPUT]
//
// Steps: make_object_similarity_lens() from named parameters (the volume ratio V: linear zoom
// cbrt(V), phi fixed to that similarity on the object and one ring of cells around it, no lift),
// magnify_volume() on ch2, the same deformation applied to the labels (nearest). Prints the
// object's growth counted in voxels, its moment ellipsoid's axis ratios (a scaled copy has three
// equal ratios: spread 1), the s1/s3 of the cells in the object (1 for a similarity) and around
// the lens, and writes the magnified volume to OUTPUT when given.
#include <CGAL_Lens4D/Object_lens_3.h>
#include <CGAL_Lens4D/region_magnification.h>
#include <CGAL_Lens4D/segmentation.h>
#include <CGAL_Lens4D/volume_lens.h>

#include <cmath>
#include <exception>
#include <stdexcept>
#include <iomanip>
#include <iostream>
#include <string>

namespace L4 = CGAL::Lens4D;
namespace P = CGAL::Lens4D::parameters;

// argument i, or `fallback` when it is not given
static std::string argument(int argc, char** argv, int i, const char* fallback) {
  return i < argc ? argv[i] : fallback;
}

// the number that all of `text` spells, or an error naming the argument
static double number(const std::string& text, const char* name) {
  std::size_t used = 0;
  double v = 0;
  try {
    v = std::stod(text, &used);
  } catch (const std::exception&) {
    used = 0;
  }
  if (used == 0 || used != text.size())
    throw std::invalid_argument(std::string(name) + " '" + text + "' is not a number");
  return v;
}

int main(int argc, char** argv) {
  try {
    // the atlas and the brain of the Debian package mricron-data, on the same grid
    const std::string aal = argument(argc, argv, 1, "/usr/share/mricron/templates/aal.nii.gz");
    const std::string ch2 = argument(argc, argv, 2, "/usr/share/mricron/templates/ch2.nii.gz");
    const double label_value = number(argument(argc, argv, 3, "37"), "LABEL");
    const int label = int(label_value);
    if (label != label_value) throw std::invalid_argument("LABEL must be an integer");
    const double ratio = number(argument(argc, argv, 4, "2"), "VOLUME_RATIO");
    const std::string output = argument(argc, argv, 5, "");
    const L4::Volume_3 labels = L4::read_volume(aal);
    const L4::Volume_3 volume = L4::read_volume(ch2);
    L4::require_same_grid(volume, labels, "object_similarity_hippocampus");

    // the lens: the object scaled by cbrt(ratio) about its centre, phi fixed on it and on one
    // ring of cells around it; its strength is its lift's (0 here: the lens lifts nothing)
    const L4::Object_similarity_lens_3 lens = L4::make_object_similarity_lens(
        labels, {label}, P::object_magnification(ratio).object_similarity_rings(1));
    L4::Lens_set_3 lenses;
    lenses.add(lens);
    lenses.set_strength(0, lens.lift_height_factor());
    std::cout << std::fixed << std::setprecision(3) << lens.description() << "\n";

    const L4::Volume_magnification m = L4::magnify_volume(volume, lenses);
    const L4::Volume_3 labels_out =
        L4::resample_volume(labels, m.deformation, P::interpolation(L4::Interpolation::NEAREST));

    const std::size_t before = L4::count_label_voxels(labels, {label});
    const std::size_t after = L4::count_label_voxels(labels_out, {label});
    const L4::Object_shape_change shape =
        L4::object_shape_change(L4::measure_object_moments(labels, {label}),
                                L4::measure_object_moments(labels_out, {label}));
    const L4::Object_cell_distortion cells =
        L4::measure_object_cell_distortion(m.deformation, labels, {label});
    const L4::Distortion_report& d = m.result.distortion;
    std::cout << "magnify_volume: " << m.result.times.total << " s + resampling "
              << m.resampling.seconds << " s\n"
              << "  object voxels " << before << " -> " << after << " (x"
              << double(after) / double(before) << ", asked x" << ratio << ")\n"
              << "  moment axes x" << shape.axis_ratios[0] << ", x" << shape.axis_ratios[1] << ", x"
              << shape.axis_ratios[2] << " (spread " << shape.spread << "; cbrt "
              << std::cbrt(ratio) << " each for a scaled copy)\n"
              << "  s1/s3 of the " << cells.cells << " cells in the object: mean " << cells.mean
              << ", max " << cells.max << "\n"
              << "  context s1/s3 mean " << d.context.distortion_mean << ", inverted cells "
              << d.inverted_in_texture << " / " << d.inverted_in_output << "\n";
    if (!output.empty()) {
      L4::write_volume(m.output, output);
      std::cout << "  written: " << output << "\n";
    }
    // the checks that make this example a test (ctest example_object_similarity_hippocampus):
    // the object grows by the ratio asked (voxel rounding: 3%) as a scaled copy (spread <= 1.05,
    // its cells undistorted), with no inverted cell
    const double growth = double(after) / double(before);
    const bool grows = std::abs(growth / ratio - 1) <= 0.03;
    const bool keeps_shape = shape.spread <= 1.05 && cells.mean <= 1.05;
    const bool unfolded = d.inverted_in_texture + d.inverted_in_output == 0;
    if (!grows || !keeps_shape || !unfolded) {
      std::cerr << "object_similarity_hippocampus: check failed: "
                << (!grows         ? "the object does not grow by the ratio asked"
                    : !keeps_shape ? "the object does not keep its shape"
                                   : "inverted cells")
                << "\n";
      return 1;
    }
  } catch (const std::exception& e) { // a library Error, or an argument that is no number
    std::cerr << "object_similarity_hippocampus: " << e.what() << "\n";
    return 1;
  }
  return 0;
}
