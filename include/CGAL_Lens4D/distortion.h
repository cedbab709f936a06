// Copyright (c) 2026 CGAL_Lens4D developers.
// SPDX-License-Identifier: LGPL-3.0-or-later
//
// Distortion of a magnification (paper Sec. 6).
//
// Per cell, A = d p_out / d phi (3 x 3) maps the texture to the output. Its singular values
// s1 >= s2 >= s3 give the conformal distortion s1 / s3 (1 for a similarity) and the local
// linear magnification det(A)^(1/3) (negative for an inverted cell).
//
// Regions of each lens, by the normalized distance d of a cell's centroid: focus d < 0.5,
// transition 0.5 <= d < 1, context d >= 1 for every lens. They are computed twice: by where the
// cell ends up in the output (what a viewer sees, the primary figures) and by its texture
// position phi (which part of the data it shows).
//
// Cells inverted in the texture (folds of the harmonic map) or in the output are counted and
// kept out of the region statistics, whose means would otherwise be meaningless; their
// per-cell values are still reported.

#ifndef CGAL_LENS4D_DISTORTION_H
#define CGAL_LENS4D_DISTORTION_H

#include <CGAL_Lens4D/Lens_3.h>
#include <CGAL_Lens4D/internal/options.h>

#include <string>

/// \file
/// \ingroup PkgLens4DDistortion
/// \brief Distortion of a magnification (paper Sec. 6).

namespace CGAL {
namespace Lens4D {
/// \addtogroup PkgLens4DDistortion
/// @{

/// Statistics of the cells of one region (folded cells left out).
struct Region_statistics {
  std::size_t cells = 0;                          ///< cells in the region
  double distortion_mean = 0, distortion_max = 0; ///< of s1/s3
  double magnification_mean = 0;                  ///< of det(A)^(1/3), volume-weighted in phi
  double magnification_min = 0, magnification_max = 0;
};
/// \var Region_statistics::distortion_mean
/// mean of s1/s3
/// \var Region_statistics::distortion_max
/// largest s1/s3
/// \var Region_statistics::magnification_min
/// smallest det(A)^(1/3)
/// \var Region_statistics::magnification_max
/// largest det(A)^(1/3)

/// The regions and the centre zoom of one lens.
struct Lens_statistics {
  Region_statistics focus, transition; ///< by output position
  Region_statistics focus_by_texture, transition_by_texture;
  /// The zoom of the lens centre: for the texture region B = {d < f} (f = centre_radius_fraction,
  /// default 0.1: the ball of radius 0.1 r around a sphere lens's centre), (volume of B in the
  /// output / volume of B)^(1/3), integrated exactly cell by cell (125 fixed sample points per
  /// cell that can reach B). It is what a viewer measures by comparing the size of a small
  /// structure at the centre before and after, and it does not depend on the mesh resolution.
  double centre_magnification = 0;
  /// The literal definition: mean det(A)^(1/3) over the cells whose phi-centroid has d < f
  /// (or the closest cell when none does). On coarse meshes (cells larger than the ball) it
  /// reflects the few cells at the peak of a fisheye-like profile.
  double centre_cell_average = 0;
  std::size_t centre_cells = 0;          ///< cells of the literal average
  std::size_t centre_inverted_cells = 0; ///< folded cells near the core, left out of the mean

  // ---- slice-preserving mode (issue 13): filled when a preserved axis is given ----
  /// In-plane figures by output position: s1/s2 of the 2 x 2 block of A in the plane of the
  /// two other axes (the distortion within a slice), and the in-plane linear zoom
  /// sqrt(det of that block).
  Region_statistics focus_in_plane;      ///< in-plane figures of the focus
  Region_statistics transition_in_plane; ///< in-plane figures of the transition
  /// The in-plane zoom of the lens centre: on the ball of `centre_magnification`, the square
  /// root of the mean area ratio det(block) (volume-weighted in phi). With a preserved axis it
  /// is centre_magnification^(3/2) exactly; for a 3D lens, about centre_magnification.
  double centre_in_plane_magnification = 0;
};
/// \var Lens_statistics::focus
/// d < 0.5, by output position
/// \var Lens_statistics::transition
/// 0.5 <= d < 1, by output position
/// \var Lens_statistics::focus_by_texture
/// d < 0.5, by texture position
/// \var Lens_statistics::transition_by_texture
/// 0.5 <= d < 1, by texture position

/// What `measure_distortion()` returns: per-cell values and region summaries.
struct Distortion_report {
  // per cell
  std::vector<double> distortion;    ///< s1/s3 (0 for a cell degenerate in phi)
  std::vector<double> magnification; ///< det(A)^(1/3), signed
  std::vector<signed char> region;   ///< 0 focus, 1 transition, 2 context (output position)
  // summaries
  std::vector<Lens_statistics> lenses; ///< one per lens, in the order of the lens set
  Region_statistics context, context_by_texture, all;
  std::size_t inverted_in_texture =
      0;                              ///< cells with det(phi edges) <= 0: folds of the harmonic map
  std::size_t inverted_in_output = 0; ///< cells with det(output edges) <= 0
  std::size_t degenerate_in_texture =
      0; ///< |det(phi edges)| ~ 0 or s1/s3 > 1e6: excluded from the statistics
  /// max |p_out(v) - phi(v)| over vertices whose phi lies in the context: how far context
  /// content moved on screen (0 for a lens that is the identity outside its border).
  double max_context_displacement = 0;
  double bbox_diagonal = 0; ///< of the output points, for relative figures

  // ---- slice-preserving mode (issue 13): filled when a preserved axis is given ----
  int preserved_axis = -1;                 ///< the axis of the in-plane figures (0, 1, 2), -1: none
  std::vector<double> in_plane_distortion; ///< per cell s1/s2 of the in-plane block
  Region_statistics context_in_plane;      ///< in-plane figures of the context, by output position
  Region_statistics all_in_plane;          ///< in-plane figures of every cell

  std::string to_string() const; ///< a readable multi-line summary
};
/// \var Distortion_report::context
/// d >= 1 for every lens, by output position
/// \var Distortion_report::context_by_texture
/// d >= 1 for every lens, by texture position
/// \var Distortion_report::all
/// every cell

namespace internal {
Distortion_report measure_distortion(const std::vector<Cell>& cells,
                                     const std::vector<Point_3>& phi,
                                     const std::vector<Point_3>& out, const Lens_set_3& lenses,
                                     double centre_radius_fraction, int preserved_axis = -1);
} // namespace internal

/// Measures the distortion of the map phi -> out over `cells`.
///
/// \param cells the cells (positively oriented in phi for a fold-free map)
/// \param phi the texture position of each vertex (the map's domain)
/// \param out the output position of each vertex (same unit as `phi`)
/// \param lenses the lenses whose regions are measured (their normalized distance)
/// \param np the named parameters below
///
/// \cgalNamedParamsBegin
///   \np_centre_radius_fraction
///   \np_preserved_axis
/// \cgalNamedParamsEnd
/// \cgalThrows{INVALID_MESH} when sizes disagree
/// \cgalThrows{INVALID_LENS} for an empty lens set
/// \cgalThrows{INVALID_PARAMETER} for a fraction outside (0, 1]
template <typename NP = parameters::Default_named_parameters>
Distortion_report measure_distortion(const std::vector<Cell>& cells,
                                     const std::vector<Point_3>& phi,
                                     const std::vector<Point_3>& out, const Lens_set_3& lenses,
                                     const NP& np = parameters::default_values()) {
  const double f = parameters::choose_parameter(
      parameters::get_parameter(np, internal_np::centre_radius_fraction),
      internal::Options().centre_radius_fraction);
  if (!(f > 0 && f <= 1))
    throw Error(Error_code::INVALID_PARAMETER,
                "parameter centre_radius_fraction = " + std::to_string(f) + " must be in (0, 1]");
  const Preserved_axis a = parameters::choose_parameter(
      parameters::get_parameter(np, internal_np::preserved_axis), Preserved_axis::NONE);
  internal::check_preserved_axis(a);
  return internal::measure_distortion(cells, phi, out, lenses, f, int(a));
}

/// @}
} // namespace Lens4D
} // namespace CGAL

#endif
