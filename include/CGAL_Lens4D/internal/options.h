// Copyright (c) 2026 CGAL_Lens4D developers.
// SPDX-License-Identifier: LGPL-3.0-or-later
//
// Internal: the one place where the default of every named parameter is set, and the one
// function that reads a named-parameter pack into it (at the top of every public function).

#ifndef CGAL_LENS4D_INTERNAL_OPTIONS_H
#define CGAL_LENS4D_INTERNAL_OPTIONS_H

#include <CGAL_Lens4D/named_parameters.h>
#include <CGAL_Lens4D/Lens_3.h>
#include <CGAL_Lens4D/options_enums.h>

#include <iosfwd>

namespace CGAL {
namespace Lens4D {
namespace internal {

struct Options {
  Lens_profile profile = Lens_profile::CUT_GAUSSIAN; // chosen by bench_distortion_bar
  double lens_height = -1.0;                         // < 0: each lens's radius
  Profile_shape shape;
  Laplacian_weights laplacian_weights = Laplacian_weights::FEM;
  Flattening_weights flattening_weights = Flattening_weights::COTANGENT;
  Linear_solver linear_solver = Linear_solver::AUTOMATIC;
  double solver_tolerance = 1e-8;
  double convergence_threshold = 1e-4;
  int number_of_iterations = 100;
  bool texture_transfer = true;
  double centre_radius_fraction = 0.1;
  double magnification = -1.0; // <= 0: not asked, use lens_height
  double magnification_tolerance = 0.02;
  std::ostream* progress = nullptr;
  bool warm_start = true; // magnify(precomputation, ...) only
  int mesh_resolution = 40;
  Interpolation interpolation = Interpolation::AUTOMATIC;
  double background_value = 0.0;
  bool has_background_value = false; // not given: voxels in no cell keep their input value
  // ---- refinement of over-stretched cells (refinement.h, issue 13) ----
  double refinement_stretch_ratio = 0.0;    // 0: off; else > 1 (4D length / rest length)
  std::size_t refinement_maximum_cells = 0; // 0: 4 times the input's cells
  // ---- refinement where the lift is curved (refine2, issue 13 item 2) ----
  double refinement_curvature = 0.0; // 0: off; else > 0 (midpoint deviation / edge length)

  // ---- slice-preserving mode (issue 13): the transfer and the flattening keep this
  // coordinate of every vertex at its rest value; the distortion adds in-plane measures.
  Preserved_axis preserved_axis = Preserved_axis::NONE;

  // ---- the comparison lenses' own parameters (cliwork2, issue 10 item 3; `lens4d magnify
  // --method`): LaMar's focus radius over its outer radius; the fisheye's d (0: searched)
  double lamar_focus_radius_fraction = 0.5;
  double fisheye_distortion = 0.0;

  /// Throws `Error` (INVALID_PARAMETER or NON_FINITE_INPUT) naming the bad parameter.
  void validate() const;
};

/// The parameters of the lens heights alone (compute_lens_heights), defaults from `Options`.
struct Lens_height_options {
  Lens_profile profile;
  double lens_height;
  Profile_shape shape;
};

template <typename NP>
Lens_height_options read_lens_height_options(const NP& np) {
  using parameters::choose_parameter;
  using parameters::get_parameter;
  const Options d;
  Options o;
  o.profile = choose_parameter(get_parameter(np, internal_np::lens_profile), d.profile);
  o.lens_height = choose_parameter(get_parameter(np, internal_np::lens_height), d.lens_height);
  o.shape.gaussian_width =
      choose_parameter(get_parameter(np, internal_np::gaussian_width), d.shape.gaussian_width);
  o.shape.plateau_fraction =
      choose_parameter(get_parameter(np, internal_np::plateau_fraction), d.shape.plateau_fraction);
  o.validate();
  return {o.profile, o.lens_height, o.shape};
}

/// Throws INVALID_PARAMETER for a value that is not one of the enumerators (slice mode, issue 13).
inline void check_preserved_axis(Preserved_axis a) {
  if (int(a) < -1 || int(a) > 2)
    throw Error(Error_code::INVALID_PARAMETER,
                "parameter preserved_axis = " + std::to_string(int(a)) +
                    " must be NONE, X, Y or Z");
}

template <typename NP>
Options read_options(const NP& np) {
  using parameters::choose_parameter;
  using parameters::get_parameter;
  const Options d;
  Options o;
  const Lens_height_options h = read_lens_height_options(np);
  o.profile = h.profile;
  o.lens_height = h.lens_height;
  o.shape = h.shape;
  o.laplacian_weights =
      choose_parameter(get_parameter(np, internal_np::laplacian_weights), d.laplacian_weights);
  o.flattening_weights =
      choose_parameter(get_parameter(np, internal_np::flattening_weights), d.flattening_weights);
  o.linear_solver =
      choose_parameter(get_parameter(np, internal_np::linear_solver), d.linear_solver);
  o.solver_tolerance =
      choose_parameter(get_parameter(np, internal_np::solver_tolerance), d.solver_tolerance);
  o.convergence_threshold = choose_parameter(get_parameter(np, internal_np::convergence_threshold),
                                             d.convergence_threshold);
  o.number_of_iterations = choose_parameter(
      get_parameter(np, CGAL::internal_np::number_of_iterations), d.number_of_iterations);
  o.texture_transfer =
      choose_parameter(get_parameter(np, internal_np::texture_transfer), d.texture_transfer);
  o.centre_radius_fraction = choose_parameter(
      get_parameter(np, internal_np::centre_radius_fraction), d.centre_radius_fraction);
  o.magnification =
      choose_parameter(get_parameter(np, internal_np::magnification), d.magnification);
  o.magnification_tolerance = choose_parameter(
      get_parameter(np, internal_np::magnification_tolerance), d.magnification_tolerance);
  o.progress = choose_parameter(get_parameter(np, internal_np::progress_stream), d.progress);
  o.warm_start = choose_parameter(get_parameter(np, internal_np::warm_start), d.warm_start);
  o.mesh_resolution =
      choose_parameter(get_parameter(np, internal_np::mesh_resolution), d.mesh_resolution);
  o.interpolation =
      choose_parameter(get_parameter(np, internal_np::interpolation), d.interpolation);
  o.background_value =
      choose_parameter(get_parameter(np, internal_np::background_value), d.background_value);
  o.has_background_value =
      !parameters::is_default_parameter<NP, internal_np::background_value_t>::value;
  // ---- refinement of over-stretched cells (refinement.h, issue 13) ----
  o.refinement_stretch_ratio = choose_parameter(
      get_parameter(np, internal_np::refinement_stretch_ratio), d.refinement_stretch_ratio);
  o.refinement_maximum_cells = choose_parameter(
      get_parameter(np, internal_np::refinement_maximum_cells), d.refinement_maximum_cells);
  // ---- refinement where the lift is curved (refine2, issue 13 item 2) ----
  o.refinement_curvature = choose_parameter(get_parameter(np, internal_np::refinement_curvature),
                                            d.refinement_curvature);
  // slice-preserving mode (issue 13)
  o.preserved_axis =
      choose_parameter(get_parameter(np, internal_np::preserved_axis), d.preserved_axis);
  check_preserved_axis(o.preserved_axis);
  // the comparison lenses' own parameters (cliwork2, issue 10 item 3)
  o.lamar_focus_radius_fraction = choose_parameter(
      get_parameter(np, internal_np::lamar_focus_radius_fraction), d.lamar_focus_radius_fraction);
  o.fisheye_distortion =
      choose_parameter(get_parameter(np, internal_np::fisheye_distortion), d.fisheye_distortion);
  o.validate();
  return o;
}

} // namespace internal
} // namespace Lens4D
} // namespace CGAL

#endif
