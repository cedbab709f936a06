// lens4d magnify: the command line read into a plain request (no data is read here).
#ifndef LENS4D_OPTIONS_H
#define LENS4D_OPTIONS_H

#include "lens4d_common.h"

#include <CGAL_Lens4D/IO/volume_io.h>
#include <CGAL_Lens4D/Lens_3.h>
#include <CGAL_Lens4D/internal/options.h>
#include <CGAL_Lens4D/internal/segmentation_options.h>

#include <string>
#include <vector>

namespace lens4d {

/// Every choice of `lens4d magnify`, as given (defaults: the library's, internal::Options).
/// A length of -1 means "not given".
struct Magnify_request {
  std::string input; ///< empty: the default ch2 volume and region
  bool default_input = false;
  std::string outdir = "lens4d_output", labels_path, format, lens_labels;
  std::vector<double> raw_dims, raw_spacing = {1, 1, 1};
  std::string raw_type;
  std::vector<double> centre_voxel, centre_mm;
  double radius_mm = -1, radius_voxels = -1, height_rel = 1.0, height_mm = -1;
  bool no_pictures = false, no_mesh = false, quiet = false;
  std::string method = "4d";      ///< 4d | lamar | lamar_cubic | fisheye
  std::string mesh_kind = "grid"; ///< grid | mesh3
  double mesh_size = -1;          ///< mm; -1: 12 voxel spacings
  bool mesh_resolution_given = false;
  bool background_given = false; ///< mesh3: voxels in no cell keep their value unless given
  /// the library's named parameters, with the library's defaults
  CGAL::Lens4D::internal::Options library;
  CGAL::Lens4D::internal::Segmentation_options segmentation;
  /// --max-memory, --allow-external-data (reader hardening, issue 14)
  CGAL::Lens4D::Volume_read_limits read_limits;

  bool mesh3() const { return mesh_kind == "mesh3"; }
};

/// Reads `args` (after `magnify`) and checks what can be checked without the data.
/// Throws Usage_error naming the option.
Magnify_request parse_magnify_request(const std::vector<std::string>& args);

/// The text of `lens4d --help`.
const char* lens4d_help();

} // namespace lens4d

#endif
