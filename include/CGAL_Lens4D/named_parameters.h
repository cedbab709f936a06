// Copyright (c) 2026 CGAL_Lens4D developers.
// SPDX-License-Identifier: LGPL-3.0-or-later
//
// Named parameters of CGAL_Lens4D, in CGAL's style.
//
// `CGAL::Lens4D::parameters::xxx(v)` starts a pack; packs chain in any order with CGAL's own
// named parameters (`lens_height(0.3).number_of_iterations(20)` and
// `number_of_iterations(20).lens_height(0.3)` are the same pack), and such a pack can be passed
// unchanged to CGAL functions, which ignore the parameters they do not know (and we ignore
// CGAL parameters that we do not use).
//
// How: our pack type derives from `CGAL::Named_function_parameters<T,Tag,Base>` (so CGAL's
// `get_parameter()` and every CGAL function accept it), re-declares CGAL's chaining members
// from CGAL's own X-macro list so that they return *our* type, and adds our own members.

#ifndef CGAL_LENS4D_NAMED_PARAMETERS_H
#define CGAL_LENS4D_NAMED_PARAMETERS_H

#include <CGAL/Named_function_parameters.h>

// ---- interop (include/CGAL_Lens4D/interop/: C3T3, FaceGraph, Eigen V/T adapters) ----------
#define CGAL_LENS4D_INTEROP_NAMED_PARAMETER_LIST(X)                                                \
  X(point_transform_t, point_transform, point_transform)                                           \
  X(subdomain_to_label_t, subdomain_to_label, subdomain_to_label)                                  \
  X(label_to_subdomain_t, label_to_subdomain, label_to_subdomain)                                  \
  X(flipped_cell_count_t, flipped_cell_count, flipped_cell_count)                                  \
  X(cell_labels_t, cell_labels, cell_labels)                                                       \
  X(vertex_texture_t, vertex_texture, vertex_texture)                                              \
  X(kept_vertices_t, kept_vertices, kept_vertices)

// ---- reader hardening (IO/volume_io.h, issue 14): memory budget, detached data files ------
#define CGAL_LENS4D_READER_NAMED_PARAMETER_LIST(X)                                                 \
  X(maximum_memory_t, maximum_memory, maximum_memory)                                              \
  X(allow_external_data_t, allow_external_data, allow_external_data)

// ---- refinement of over-stretched cells and where the lift is curved (refinement.h, issue 13) --
#define CGAL_LENS4D_REFINEMENT_NAMED_PARAMETER_LIST(X)                                             \
  X(refinement_stretch_ratio_t, refinement_stretch_ratio, refinement_stretch_ratio)                \
  X(refinement_maximum_cells_t, refinement_maximum_cells, refinement_maximum_cells)                \
  X(refinement_curvature_t, refinement_curvature, refinement_curvature)

// ---- slice-preserving mode (issue 13): flatten_4d_mesh.h, texture_transfer.h, distortion.h --
#define CGAL_LENS4D_SLICE_NAMED_PARAMETER_LIST(X)                                                  \
  X(preserved_axis_t, preserved_axis, preserved_axis)

// ---- object lenses of a label volume (Object_lens_3.h, issue 13): the offset lens's band width,
// core margin and per-axis band widths; the similarity lens's rings, lift and volume ratio
#define CGAL_LENS4D_OBJECT_LENS_NAMED_PARAMETER_LIST(X)                                            \
  X(object_band_width_t, object_band_width, object_band_width)                                     \
  X(object_core_margin_t, object_core_margin, object_core_margin)                                  \
  X(object_band_axis_weights_t, object_band_axis_weights, object_band_axis_weights)                \
  /* objnp: make_object_gauge_lens(), make_object_shape_lens(), make_object_offset_lens() */       \
  X(object_lens_scale_t, object_lens_scale, object_lens_scale)                                     \
  X(object_band_t, object_band, object_band)                                                       \
  /* simparams (issue 10 item 2): make_object_similarity_lens() */                                 \
  X(object_similarity_rings_t, object_similarity_rings, object_similarity_rings)                   \
  X(object_lift_height_factor_t, object_lift_height_factor, object_lift_height_factor)             \
  X(object_magnification_t, object_magnification, object_magnification)

// ---- the comparison lenses' own parameters (comparison_lenses.h, cliwork2: issue 10 item 3) --
#define CGAL_LENS4D_COMPARISON_NAMED_PARAMETER_LIST(X)                                             \
  X(lamar_focus_radius_fraction_t, lamar_focus_radius_fraction, lamar_focus_radius_fraction)       \
  X(fisheye_distortion_t, fisheye_distortion, fisheye_distortion)

// X-macro list of the parameters that CGAL_Lens4D adds: (tag type, tag value, function name).
#define CGAL_LENS4D_NAMED_PARAMETER_LIST(X)                                                        \
  X(lens_height_t, lens_height, lens_height)                                                       \
  X(lens_profile_t, lens_profile, lens_profile)                                                    \
  X(plateau_fraction_t, plateau_fraction, plateau_fraction)                                        \
  X(gaussian_width_t, gaussian_width, gaussian_width)                                              \
  X(laplacian_weights_t, laplacian_weights, laplacian_weights)                                     \
  X(flattening_weights_t, flattening_weights, flattening_weights)                                  \
  X(linear_solver_t, linear_solver, linear_solver)                                                 \
  X(solver_tolerance_t, solver_tolerance, solver_tolerance)                                        \
  X(convergence_threshold_t, convergence_threshold, convergence_threshold)                         \
  X(texture_transfer_t, texture_transfer, texture_transfer)                                        \
  X(centre_radius_fraction_t, centre_radius_fraction, centre_radius_fraction)                      \
  X(magnification_t, magnification, magnification)                                                 \
  X(magnification_tolerance_t, magnification_tolerance, magnification_tolerance)                   \
  X(progress_stream_t, progress_stream, progress_stream)                                           \
  X(warm_start_t, warm_start, warm_start)                                                          \
  X(solve_statistics_t, solve_statistics, solve_statistics)                                        \
  X(resampling_statistics_t, resampling_statistics, resampling_statistics)                         \
  X(voxel_cells_t, voxel_cells, voxel_cells)                                                       \
  X(skeleton_statistics_t, skeleton_statistics, skeleton_statistics)                               \
  X(mesh_resolution_t, mesh_resolution, mesh_resolution)                                           \
  X(interpolation_t, interpolation, interpolation)                                                 \
  X(background_value_t, background_value, background_value)                                        \
  X(lens_margin_t, lens_margin, lens_margin)                                                       \
  X(extend_skeleton_t, extend_skeleton, extend_skeleton)                                           \
  X(centre_skeleton_t, centre_skeleton, centre_skeleton)                                           \
  X(mesh_facet_angle_t, mesh_facet_angle, mesh_facet_angle)                                        \
  X(mesh_facet_size_t, mesh_facet_size, mesh_facet_size)                                           \
  X(mesh_facet_distance_t, mesh_facet_distance, mesh_facet_distance)                               \
  X(mesh_cell_size_t, mesh_cell_size, mesh_cell_size)                                              \
  X(mesh_cell_radius_edge_ratio_t, mesh_cell_radius_edge_ratio, mesh_cell_radius_edge_ratio)       \
  X(mesh_background_t, mesh_background, mesh_background)                                           \
  X(mesh_label_ids_t, mesh_label_ids, mesh_label_ids)                                              \
  /* surface area (polycube lens on surface meshes, issue 12) */                                   \
  X(polycube_resolution_t, polycube_resolution, polycube_resolution)                               \
  X(polycube_layers_t, polycube_layers, polycube_layers)                                           \
  X(lens_support_t, lens_support, lens_support)                                                    \
  X(focus_fraction_t, focus_fraction, focus_fraction)                                              \
  X(focus_zoom_t, focus_zoom, focus_zoom)                                                          \
  /* ---- solid models (closed surfaces, issue 11) ---- */                                         \
  X(mesher_t, mesher, mesher)                                                                      \
  X(mesh_max_cell_volume_t, mesh_max_cell_volume, mesh_max_cell_volume)                            \
  X(keep_surface_vertices_t, keep_surface_vertices, keep_surface_vertices)                         \
  CGAL_LENS4D_INTEROP_NAMED_PARAMETER_LIST(X)                                                      \
  CGAL_LENS4D_READER_NAMED_PARAMETER_LIST(X)                                                       \
  CGAL_LENS4D_REFINEMENT_NAMED_PARAMETER_LIST(X)                                                   \
  CGAL_LENS4D_SLICE_NAMED_PARAMETER_LIST(X)                                                        \
  CGAL_LENS4D_OBJECT_LENS_NAMED_PARAMETER_LIST(X)                                                  \
  CGAL_LENS4D_COMPARISON_NAMED_PARAMETER_LIST(X)

/// \file
/// \ingroup PkgLens4DErrors
/// \brief Named parameters of CGAL_Lens4D, in CGAL's style.

namespace CGAL {
namespace Lens4D {
/// \addtogroup PkgLens4DErrors
/// @{
namespace internal_np {
#define CGAL_LENS4D_DECLARE_TAG(X, Y, Z) enum X { Y };
CGAL_LENS4D_NAMED_PARAMETER_LIST(CGAL_LENS4D_DECLARE_TAG)
#undef CGAL_LENS4D_DECLARE_TAG
} // namespace internal_np

/// The named-parameter pack of CGAL_Lens4D: a `CGAL::Named_function_parameters` that also
/// knows the members of CGAL_Lens4D.
///
/// A pack is started by a free function of `CGAL::Lens4D::parameters` named after the
/// parameter (`parameters::lens_height(0.3)`) and extended by the member of the same name
/// (`.number_of_iterations(20)`); CGAL's own parameters chain the same way, in any order. Every
/// parameter, its type, default and unit is listed in \ref named_parameters_page; each
/// function lists those it reads in its "Named parameters" table.
/// \tparam T the value of the last parameter added
/// \tparam Tag its tag
/// \tparam Base the rest of the pack
template <typename T, typename Tag, typename Base = CGAL::internal_np::No_property>
struct Named_function_parameters : CGAL::Named_function_parameters<T, Tag, Base> {
  typedef CGAL::Named_function_parameters<T, Tag, Base> CGAL_pack; ///< the CGAL pack it is
  typedef Named_function_parameters<T, Tag, Base> self;            ///< this pack type

  /// The empty pack.
  Named_function_parameters() : CGAL_pack() {}
  /// A pack of one parameter of value `v`.
  explicit Named_function_parameters(const T& v) : CGAL_pack(v) {}
  /// The pack `b` extended by the parameter of value `v`.
  Named_function_parameters(const T& v, const Base& b) : CGAL_pack(v, b) {}

  /// \cond SKIP_IN_MANUAL (one chaining member per parameter, from the X-macro lists)

  // CGAL's own parameters, chaining into our pack type.
#define CGAL_add_named_parameter(X, Y, Z)                                                          \
  template <typename K>                                                                            \
  Named_function_parameters<K, CGAL::internal_np::X, self> Z(const K& k) const {                   \
    return Named_function_parameters<K, CGAL::internal_np::X, self>(k, *this);                     \
  }
#include <CGAL/STL_Extension/internal/parameters_interface.h>
#undef CGAL_add_named_parameter

  // Ours.
#define CGAL_LENS4D_MEMBER(X, Y, Z)                                                                \
  template <typename K>                                                                            \
  Named_function_parameters<K, internal_np::X, self> Z(const K& k) const {                         \
    return Named_function_parameters<K, internal_np::X, self>(k, *this);                           \
  }
  CGAL_LENS4D_NAMED_PARAMETER_LIST(CGAL_LENS4D_MEMBER)
#undef CGAL_LENS4D_MEMBER
  /// \endcond
};

/// The functions that start a named-parameter pack (one per parameter, see
/// \ref named_parameters_page), and CGAL's readers of a pack.
namespace parameters {

/// The type of the empty pack (the default `np` of every function).
typedef Named_function_parameters<bool, CGAL::internal_np::all_default_t> Default_named_parameters;

/// The empty pack: every parameter takes its documented default.
inline Default_named_parameters default_values() {
  return Default_named_parameters();
}

/// \cond SKIP_IN_MANUAL (one free function per parameter, from the X-macro lists)
#define CGAL_add_named_parameter(X, Y, Z)                                                          \
  template <typename K>                                                                            \
  Named_function_parameters<K, CGAL::internal_np::X> Z(const K& p) {                               \
    return Named_function_parameters<K, CGAL::internal_np::X>(p);                                  \
  }
#include <CGAL/STL_Extension/internal/parameters_interface.h>
#undef CGAL_add_named_parameter

#define CGAL_LENS4D_FREE_FUNCTION(X, Y, Z)                                                         \
  template <typename K>                                                                            \
  Named_function_parameters<K, internal_np::X> Z(const K& p) {                                     \
    return Named_function_parameters<K, internal_np::X>(p);                                        \
  }
CGAL_LENS4D_NAMED_PARAMETER_LIST(CGAL_LENS4D_FREE_FUNCTION)
#undef CGAL_LENS4D_FREE_FUNCTION
/// \endcond

using CGAL::parameters::choose_parameter;
using CGAL::parameters::get_parameter;
using CGAL::parameters::is_default_parameter;

} // namespace parameters
/// @}
} // namespace Lens4D
} // namespace CGAL

#endif // CGAL_LENS4D_NAMED_PARAMETERS_H
