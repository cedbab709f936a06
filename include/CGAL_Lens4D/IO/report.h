// Copyright (c) 2026 CGAL_Lens4D developers.
// SPDX-License-Identifier: LGPL-3.0-or-later
//
// The JSON report of a volume magnification (report.json of `lens4d magnify`), built from the
// result types and the named parameters of the run, written atomically.
//
// Layout (one object): program; input {path, dims, spacing_mm, type, labels}; lens {kind,
// objects (skeleton lenses), centre_voxel, centre_mm, radius_mm, height_mm, profile};
// parameters (each named parameter once, under its name, with the value the run used);
// mesh {kind, vertices, cells, mesh_3 statistics}; results (zoom, regions, inverted cells,
// flattening); times_s; outputs.

#ifndef CGAL_LENS4D_IO_REPORT_H
#define CGAL_LENS4D_IO_REPORT_H

#include <CGAL_Lens4D/Skeleton_lens_3.h>
#include <CGAL_Lens4D/internal/options.h>
#include <CGAL_Lens4D/internal/segmentation_options.h>
#include <CGAL_Lens4D/segmentation.h>
#include <CGAL_Lens4D/volume_lens.h>

#include <string>
#include <vector>

/// \file
/// \ingroup PkgLens4DIO
/// \brief The JSON report of a volume magnification (report.json of `lens4d magnify`), built from
/// the result types and the named parameters of the run, written atomically.

namespace CGAL {
namespace Lens4D {
/// \addtogroup PkgLens4DIO
/// @{

/// One skeleton lens of a segmented object and the zoom measured on it.
struct Object_lens_report {
  int label = 0;
  Skeleton_lens_statistics statistics;
  double object_zoom = 0;      ///< (volume of the image / volume)^(1/3) over the deformation
  double voxels_before = 0;    ///< voxels of the label before
  double voxels_after = 0;     ///< and after the lens (label map resampled, nearest)
  double voxel_count_zoom = 0; ///< cbrt(voxels_after / voxels_before)
  // object lenses (issue 13): the lens kind and the object's shape after it
  std::string lens = "skeleton";                         ///< skeleton | gauge | shape | offset
  Eigen::Vector3d axis_ratios = Eigen::Vector3d::Zero(); ///< moment ellipsoid semi-axes after /
                                                         ///< before, largest first
  double axis_spread = 0;     ///< max / min of `axis_ratios` (1: a scaled copy)
  double similarity_zoom = 0; ///< similarity: the linear zoom s of the object (0: other lens)
};

/// What a report is made of besides the named parameters: the run's inputs and results.
struct Volume_report {
  std::string program = "lens4d magnify";
  std::string input_path;
  const Volume_3* input = nullptr;                        ///< required
  std::string labels_path;                                ///< empty: no label volume
  const Lens_set_3* lenses = nullptr;                     ///< required, at least one lens
  Eigen::Vector3d centre_voxel = Eigen::Vector3d::Zero(); ///< of the first lens
  std::vector<Object_lens_report> objects;                ///< empty: a sphere lens
  /// 4d, or a comparison lens (comparison_lens_name) with its parameter m or d
  std::string method = "4d";
  std::string method_parameter_name;
  double method_parameter = 0;
  std::string mesh_kind = "grid";                      ///< grid | mesh3
  double mesh_size = -1;                               ///< mesh3: the Mesh_3 cell size (mm)
  const Labeled_mesh_statistics* mesh_3 = nullptr;     ///< mesh3 only
  const Volume_magnification* magnification = nullptr; ///< required
  std::vector<std::string> outputs;                    ///< files written next to the report
};

/// The figures of one region of a distortion report (`Region_statistics`: the focus, transition
/// or context cells of a lens) as one JSON object with the six keys that report.json writes for
/// each region, in this order: `cells`, `distortion_mean`, `distortion_max`,
/// `magnification_mean`, `magnification_min`, `magnification_max`. The report of
/// `volume_report_json()` and the `compare` section of `lens4d magnify --compare` both write
/// their regions with it.
///
/// \tparam Json a JSON type of nlohmann-json (`nlohmann::ordered_json` keeps the key order
///   above); the library does not depend on nlohmann-json in its interface, the caller includes
///   it
/// \param r the region's figures
template <typename Json>
Json region_json(const Region_statistics& r) {
  return Json{{"cells", r.cells},
              {"distortion_mean", r.distortion_mean},
              {"distortion_max", r.distortion_max},
              {"magnification_mean", r.magnification_mean},
              {"magnification_min", r.magnification_min},
              {"magnification_max", r.magnification_max}};
}

namespace internal {
/// The report as JSON text (2-space indentation, keys in the order above).
std::string volume_report_json(const Volume_report& report, const Options& o,
                               const Segmentation_options& s);
void write_volume_report(const std::string& path, const Volume_report& report, const Options& o,
                         const Segmentation_options& s);
/// The named parameters `names` (rows of internal/parameter_list.h) with their values in `o` and
/// `s`, as one JSON object (text), each written as report.json's "parameters" writes it: the
/// "parameters" of the reports of `lens4d solid` and `lens4d surface`. Throws INVALID_PARAMETER
/// for a name the report does not write.
std::string parameters_json(const Options& o, const Segmentation_options& s,
                            const std::vector<std::string>& names);
} // namespace internal

/// The report as JSON text. Named parameters: those given to `magnify_volume()` and
/// `make_skeleton_lens()` for the run (each is written with the value the run used: the given
/// one or the default).
///
/// \cgalNamedParamsBegin
///   \np_core
///   \np_mesh_resolution
///   \np_interpolation
///   \np_background_value
///   \np_segmentation
/// \cgalNamedParamsEnd
/// \cgalThrows{INVALID_PARAMETER} when a required pointer is null
template <typename NP = parameters::Default_named_parameters>
std::string volume_report_json(const Volume_report& report,
                               const NP& np = parameters::default_values()) {
  return internal::volume_report_json(report, internal::read_options(np),
                                      internal::read_segmentation_options(np));
}

/// Writes `volume_report_json()` to `path` completely or not at all.
///
/// \cgalNamedParamsBegin
///   \np_core
///   \np_mesh_resolution
///   \np_interpolation
///   \np_background_value
///   \np_segmentation
/// \cgalNamedParamsEnd
/// \cgalThrows{IO_ERROR} naming <code>path</code> when it cannot be written
template <typename NP = parameters::Default_named_parameters>
void write_volume_report(const std::string& path, const Volume_report& report,
                         const NP& np = parameters::default_values()) {
  internal::write_volume_report(path, report, internal::read_options(np),
                                internal::read_segmentation_options(np));
}

/// \var Object_lens_report::label
/// The label ids of the object.
/// \var Object_lens_report::statistics
/// What making its skeleton lens did.
/// \var Volume_report::program
/// The program that wrote the report ("lens4d magnify").
/// \var Volume_report::input_path
/// The input volume file.
/// \var Volume_report::method_parameter_name
/// The name of the method's own strength parameter.
/// \var Volume_report::method_parameter
/// Its value.
/// @}
} // namespace Lens4D
} // namespace CGAL

#endif
