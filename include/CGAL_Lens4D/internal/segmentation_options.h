// Copyright (c) 2026 CGAL_Lens4D developers.
// SPDX-License-Identifier: LGPL-3.0-or-later
//
// Internal: the defaults of the named parameters of the segmentation area (object boundaries,
// skeletons, skeleton lenses, Mesh_3 meshes of labelled volumes) and the function that reads
// them from a pack. Lengths are in millimetres; a value <= 0 means "relative to the mean voxel
// spacing s of the volume" with the factor given below.

#ifndef CGAL_LENS4D_INTERNAL_SEGMENTATION_OPTIONS_H
#define CGAL_LENS4D_INTERNAL_SEGMENTATION_OPTIONS_H

#include <CGAL_Lens4D/named_parameters.h>
#include <CGAL_Lens4D/options_enums.h>

#include <iosfwd>
#include <vector>

namespace CGAL {
namespace Lens4D {
namespace internal {

struct Segmentation_options {
  double lens_margin = 0.0;        ///< mm added to d_m (>= 0)
  bool extend_skeleton = true;     ///< extend skeleton ends along their tangent to the boundary
  bool centre_skeleton = true;     ///< move the flow's skeleton onto the medial ridge
  double object_band_width = 12.0; ///< mm: the offset object lens's fall-off band (> 0)
  // offset object lens (issue 13, cliwork): its core margin and per-axis band weights
  double object_core_margin = 0.0; ///< mm added around the object for its flat top (>= 0)
  Axis_weights_3 object_band_axis_weights{{1.0, 1.0, 1.0}}; ///< finite, > 0; ones: none
  // the gauge, shape and offset lenses' entry points (objnp): support scale, band coordinate
  double object_lens_scale = 2.0;                  ///< the lens border: the object scaled (> 1)
  Object_band object_band = Object_band::DISTANCE; ///< offset lens: the band's coordinate
  // similarity object lens (simparams): its rings, its lift's height factor, the volume ratio
  int object_similarity_rings = 1;        ///< rings of cells with phi fixed, in [0, 16]
  double object_lift_height_factor = 0.0; ///< the lift's height over the lens height (>= 0)
  double object_magnification = 0.0;      ///< the objects' volume ratio V > 1 (0: none)
  double facet_angle = -1;                ///< degrees; default 25 (boundary) / 30 (tet mesh)
  double facet_size = -1;                 ///< mm; default 2 s (boundary) / 6 s (tet mesh)
  double facet_distance = -1;             ///< mm; default 0.5 s (boundary) / 1.5 s (tet mesh)
  double cell_size = -1;                  ///< mm; default 12 s (tet mesh only)
  double cell_radius_edge_ratio = -1;     ///< default 3 (tet mesh only)
  bool mesh_background = true;            ///< tet mesh: label 0 is a subdomain (the whole box)
  std::vector<int> mesh_label_ids;        ///< tet mesh: labels kept (empty: all); others -> 0
  unsigned random_seed = 0;               ///< Mesh_3's random generator
  std::ostream* progress = nullptr;

  /// Throws `Error` (INVALID_PARAMETER) naming a bad value.
  void validate() const;
};

template <typename NP>
Segmentation_options read_segmentation_options(const NP& np) {
  using parameters::choose_parameter;
  using parameters::get_parameter;
  const Segmentation_options d;
  Segmentation_options o;
  o.lens_margin = choose_parameter(get_parameter(np, internal_np::lens_margin), d.lens_margin);
  o.extend_skeleton =
      choose_parameter(get_parameter(np, internal_np::extend_skeleton), d.extend_skeleton);
  o.centre_skeleton =
      choose_parameter(get_parameter(np, internal_np::centre_skeleton), d.centre_skeleton);
  o.object_band_width =
      choose_parameter(get_parameter(np, internal_np::object_band_width), d.object_band_width);
  o.object_core_margin =
      choose_parameter(get_parameter(np, internal_np::object_core_margin), d.object_core_margin);
  o.object_band_axis_weights = choose_parameter(
      get_parameter(np, internal_np::object_band_axis_weights), d.object_band_axis_weights);
  o.object_lens_scale =
      choose_parameter(get_parameter(np, internal_np::object_lens_scale), d.object_lens_scale);
  o.object_band = choose_parameter(get_parameter(np, internal_np::object_band), d.object_band);
  o.object_similarity_rings = choose_parameter(
      get_parameter(np, internal_np::object_similarity_rings), d.object_similarity_rings);
  o.object_lift_height_factor = choose_parameter(
      get_parameter(np, internal_np::object_lift_height_factor), d.object_lift_height_factor);
  o.object_magnification = choose_parameter(get_parameter(np, internal_np::object_magnification),
                                            d.object_magnification);
  o.facet_angle = choose_parameter(get_parameter(np, internal_np::mesh_facet_angle), d.facet_angle);
  o.facet_size = choose_parameter(get_parameter(np, internal_np::mesh_facet_size), d.facet_size);
  o.facet_distance =
      choose_parameter(get_parameter(np, internal_np::mesh_facet_distance), d.facet_distance);
  o.cell_size = choose_parameter(get_parameter(np, internal_np::mesh_cell_size), d.cell_size);
  o.cell_radius_edge_ratio = choose_parameter(
      get_parameter(np, internal_np::mesh_cell_radius_edge_ratio), d.cell_radius_edge_ratio);
  o.mesh_background =
      choose_parameter(get_parameter(np, internal_np::mesh_background), d.mesh_background);
  o.mesh_label_ids =
      choose_parameter(get_parameter(np, internal_np::mesh_label_ids), d.mesh_label_ids);
  o.random_seed = unsigned(
      choose_parameter(get_parameter(np, CGAL::internal_np::random_seed), int(d.random_seed)));
  o.progress = choose_parameter(get_parameter(np, internal_np::progress_stream), d.progress);
  o.validate();
  return o;
}

} // namespace internal
} // namespace Lens4D
} // namespace CGAL

#endif
