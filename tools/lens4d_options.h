// lens4d magnify: the command line read into a plain request (no data is read here).
#ifndef LENS4D_OPTIONS_H
#define LENS4D_OPTIONS_H

#include "lens4d_cli.h"

#include <CGAL_Lens4D/IO/volume_io.h>
#include <CGAL_Lens4D/Lens_3.h>
#include <CGAL_Lens4D/internal/options.h>
#include <CGAL_Lens4D/internal/segmentation_options.h>

#include <optional>
#include <string>
#include <vector>

namespace lens4d {

/// Every choice of `lens4d magnify`, as given (defaults: the library's, internal::Options; the
/// library's named parameters, the height and zoom, the output folder: Lens_request).
/// An option not given is an empty std::optional.
struct Magnify_request : Lens_request {
  Magnify_request() { outdir = "lens4d_output"; }
  std::string input; ///< not given: the default ch2 volume and region
  bool default_input = false;
  std::string labels_path, format, lens_labels;
  std::vector<double> raw_dims, raw_spacing = {1, 1, 1};
  std::string raw_type;
  std::vector<double> centre_voxel, centre_mm;
  std::optional<double> radius_mm, radius_voxels;
  bool no_pictures = false, no_mesh = false;
  /// --compare (issue 10, compare helper): the 4D lens against the classical lenses at its zoom
  bool compare = false;
  /// binary | text: the form of deformation.l4d
  std::string deformation_format = "binary";
  std::string method = "4d";       ///< 4d | lamar | lamar_cubic | fisheye
  std::string mesh_kind = "grid";  ///< grid | mesh3
  std::optional<double> mesh_size; ///< mm; not given: 12 voxel spacings
  bool mesh_resolution_given = false;
  bool background_given = false; ///< mesh3: voxels in no cell keep their value unless given
  /// --object-lens (object lenses, issue 13; --object-lens-scale and --object-band are named
  /// parameters: `segmentation`)
  std::string object_lens = "similarity"; ///< similarity | skeleton | gauge | shape | offset
  bool object_band_given = false;         ///< --object-band-width or --object-band given
  /// --object-core-margin or --object-band-axis-weights given (cliwork); the weights given
  bool object_offset_given = false, object_band_axis_weights_given = false;
  /// --object-similarity-rings or --object-lift-height-factor given (their values, and
  /// --object-magnification's: `segmentation`, named parameters of the one list)
  bool object_similarity_given = false;

  bool mesh3() const { return mesh_kind == "mesh3"; }
};

/// Reads `args` (after `magnify`) and checks what can be checked without the data.
/// Throws Usage_error naming the option.
Magnify_request parse_magnify_request(const std::vector<std::string>& args);

/// The text of `lens4d --help`.
const char* lens4d_help();

} // namespace lens4d

#endif
