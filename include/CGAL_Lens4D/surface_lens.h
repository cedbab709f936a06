// Copyright (c) 2026 CGAL_Lens4D developers.
// SPDX-License-Identifier: LGPL-3.0-or-later
//
// The 4D lens on a surface-only triangle mesh (paper Sec. 6, Fig. 12): the core's magnification
// of the surface's polycube cover, restricted to the cells near the lenses, carries the surface
// by the barycentric coordinates of its vertices; the result is measured on the surface.

#ifndef CGAL_LENS4D_SURFACE_LENS_H
#define CGAL_LENS4D_SURFACE_LENS_H

#include <CGAL_Lens4D/magnify.h>
#include <CGAL_Lens4D/polycube_cover.h>

#include <functional>

/// \file
/// \ingroup PkgLens4DSurfaces
/// \brief The 4D lens on a surface-only triangle mesh (paper Sec. 6, Fig. 12): the core's
/// magnification of the surface's polycube cover, restricted to the cells near the lenses, carries
/// the surface by the barycentric coordinates of its vertices; the result is measured on the
/// surface.

namespace CGAL {
namespace Lens4D {
/// \addtogroup PkgLens4DSurfaces
/// @{

/// A sphere lens centred on vertex `vertex` of `s`. Throws INVALID_PARAMETER for a vertex out
/// of range and INVALID_LENS for a radius that is not finite and > 0.
Sphere_lens_3 surface_vertex_lens(const Triangle_surface_3& s, std::size_t vertex, double radius);

/// A sphere lens on the top of a standing model (the head of man.off): the longest axis of the
/// bounding box is the height; the centre is the mean of the vertices in its top `top_fraction`
/// (default 0.07), the radius `radius_fraction` (default 0.12) of the height.
Sphere_lens_3 top_of_surface_lens(const Triangle_surface_3& s, double top_fraction = 0.07,
                                  double radius_fraction = 0.12);

/// The landmark rule for global proportions. Axis a is the longest axis of the input surface's
/// bounding box (the standing height of a human model), axis b the second longest (its width).
/// Among the vertices outside every lens (normalized distance >= 1 in the input), `bottom` and
/// `top` have the smallest and largest coordinate a; among those whose coordinate a lies in the
/// shoulder band, 75% to 85% of the bounding box's extent along a from its bottom, `left` and
/// `right` have the smallest and largest coordinate b. The proportion is |top - bottom| /
/// |right - left| (for man.off, whose head is at the top of z: standing height up to the neck
/// over shoulder width), measured with the same four vertices before and after.
struct Surface_landmarks {
  int height_axis = 2, width_axis = 0;
  Index bottom = 0, top = 0, left = 0, right = 0;
  double height_before = 0, width_before = 0, height_after = 0, width_after = 0;
  double ratio_before = 0, ratio_after = 0;
  double ratio_change() const { return ratio_after / ratio_before - 1.0; } ///< relative
};

/// What a deformation of a surface did, measured on the surface itself.
struct Surface_measures {
  std::vector<double> triangle_distortion; ///< sigma1/sigma2 of the affine map, per triangle
  std::vector<char> triangle_region;       ///< 0 focus, 1 rest of the lens, 2 context (input)
  std::size_t focus_triangles = 0;
  /// sqrt(area after / area before) of the focus patch: the triangles whose input centroid has
  /// normalized lens distance < focus_fraction (default 0.3).
  double focus_area_zoom = 0;
  double focus_distortion_mean = 0;
  double context_distortion_mean = 0, context_distortion_max = 0; ///< triangles outside the lens
  std::size_t flipped_triangles = 0;    ///< normal after . normal before < 0
  std::size_t degenerate_triangles = 0; ///< zero area after (left out of the means)
  /// pairs of intersecting triangles (PMP::self_intersections) before and after; -1 when the
  /// surface is not a valid CGAL face graph (non-manifold) and was not tested.
  long self_intersections_before = -1, self_intersections_after = -1;
  double max_displacement_beyond_lens = 0; ///< of the vertices outside every lens (d >= 1)
  double bbox_diagonal = 0;                ///< of the input surface
  Surface_landmarks landmarks;
};

/// Measures the deformation `after` (one position per vertex) of `s`.
Surface_measures measure_surface_deformation(const Triangle_surface_3& s,
                                             const std::vector<Point_3>& after,
                                             const Lens_set_3& lenses, double focus_fraction = 0.3);

struct Surface_stage_times {
  double restrict = 0, magnify = 0, carry = 0, measure = 0, total = 0;
};

struct Surface_magnification_result {
  std::vector<Point_3> points;       ///< the magnified surface, one position per vertex
  Tetrahedral_mesh_3 support_mesh;   ///< the cover cells near the lenses (input positions)
  std::vector<Index> support_vertex; ///< cover vertex of each support-mesh vertex
  Magnification_result cover;        ///< the core's result on `support_mesh`
  std::vector<char> carried;         ///< per surface vertex: 1 if in the support (may move)
  std::size_t outside_texture_cells =
      0;                         ///< carried vertices found in no texture cell (nearest used)
  double core_magnification = 0; ///< the core's `magnification` target used (0: none)
  int zoom_evaluations = 0;      ///< core runs of the focus-zoom search
  Surface_measures measures;
  Surface_stage_times times;
};

namespace internal {
struct Surface_lens_options {
  /// cover cells with a vertex at normalized distance < this move
  double lens_support = defaults::lens_support;
  double focus_fraction = defaults::focus_fraction; ///< focus patch: normalized distance < this
  double focus_zoom = defaults::focus_zoom; ///< target area zoom of the focus patch (0: off)
  double zoom_tolerance = 0.01;
};
typedef std::function<Magnification_result(const Tetrahedral_mesh_3&, const Lens_set_3&, double)>
    Core_magnifier;
Surface_magnification_result magnify_surface(const Triangle_surface_3& s,
                                             const Polycube_cover_3& cover,
                                             const Lens_set_3& lenses,
                                             const Surface_lens_options& o,
                                             const Core_magnifier& core);
} // namespace internal

/// Magnifies `surface` through its `cover` (made by `make_polycube_cover()` or
/// `make_bounding_box_cover()` of the same surface).
///
/// The cells of the cover with a vertex at normalized lens distance < `lens_support(double)`
/// (default 1.5) form the support mesh, whose outer faces are fixed; `magnify()` deforms it with
/// every named parameter of the core (profile, lens height, `magnification(m)`, ...). A surface
/// vertex whose cover cell is in the support is located in the support's texture mesh (the cell
/// whose phi contains it; barycentric coordinates) and moved to the same barycentric combination
/// of the output points; the others are not touched (bit-exact).
/// `focus_zoom(double z)` (z >= 1): the core's `magnification` target is searched so that the
/// focus patch's area zoom (`Surface_measures::focus_area_zoom`, focus patch by
/// `focus_fraction(double)`, default 0.3) is within 1% of z.
///
/// \cgalNamedParamsBegin
///   \np_lens_support
///   \np_focus_fraction
///   \np_focus_zoom
///   \np_core
/// \cgalNamedParamsEnd
/// \cgalThrows{INVALID_PARAMETER} for a cover not of this surface or a bad parameter
/// \cgalThrows{MAGNIFICATION_OUT_OF_REACH} when the zoom needs folds
/// \exception Error the errors of <code>magnify()</code>
template <typename NP = parameters::Default_named_parameters>
Surface_magnification_result
magnify_surface(const Triangle_surface_3& surface, const Polycube_cover_3& cover,
                const Lens_set_3& lenses, const NP& np = parameters::default_values()) {
  using parameters::choose_parameter;
  using parameters::get_parameter;
  internal::Surface_lens_options o;
  o.lens_support = choose_parameter(get_parameter(np, internal_np::lens_support),
                                    internal::defaults::lens_support);
  o.focus_fraction = choose_parameter(get_parameter(np, internal_np::focus_fraction),
                                      internal::defaults::focus_fraction);
  o.focus_zoom =
      choose_parameter(get_parameter(np, internal_np::focus_zoom), internal::defaults::focus_zoom);
  internal::Core_magnifier core = [&np](const Tetrahedral_mesh_3& m, const Lens_set_3& l,
                                        double target) {
    // a tight core tolerance keeps the area zoom a smooth function of the target
    return target > 0 ? magnify(m, l, np.magnification(target).magnification_tolerance(0.002))
                      : magnify(m, l, np);
  };
  return internal::magnify_surface(surface, cover, lenses, o, core);
}

/// \var Surface_landmarks::height_axis
/// The longest box axis.
/// \var Surface_landmarks::width_axis
/// The second longest box axis.
/// \var Surface_landmarks::bottom
/// The lowest vertex outside the lens.
/// \var Surface_landmarks::top
/// The highest vertex outside the lens.
/// \var Surface_landmarks::left
/// The leftmost vertex of the shoulder band.
/// \var Surface_landmarks::right
/// The rightmost vertex of the shoulder band.
/// \var Surface_landmarks::height_before
/// |top - bottom| before.
/// \var Surface_landmarks::width_before
/// |right - left| before.
/// \var Surface_landmarks::height_after
/// |top - bottom| after.
/// \var Surface_landmarks::width_after
/// |right - left| after.
/// \var Surface_landmarks::ratio_before
/// Height / width before.
/// \var Surface_landmarks::ratio_after
/// Height / width after.
/// \var Surface_measures::focus_triangles
/// Triangles of the focus patch.
/// \var Surface_measures::focus_distortion_mean
/// Mean sigma1/sigma2 of the focus patch.
/// \var Surface_measures::context_distortion_mean
/// Mean sigma1/sigma2 of the triangles outside the lens.
/// \var Surface_measures::context_distortion_max
/// Largest sigma1/sigma2 of the triangles outside the lens.
/// \var Surface_measures::self_intersections_before
/// See `self_intersections_after`.
/// \var Surface_measures::self_intersections_after
/// Pairs of intersecting triangles after (-1: not tested).
/// \var Surface_measures::landmarks
/// The landmark proportion before and after.
/// \struct Surface_stage_times
/// Wall-clock seconds of the stages of `magnify_surface()`.
/// \var Surface_stage_times::restrict
/// The support mesh (cover cells near the lenses).
/// \var Surface_stage_times::magnify
/// The core on the support mesh (every run of the zoom search).
/// \var Surface_stage_times::carry
/// Moving the surface vertices through the deformed cells.
/// \var Surface_stage_times::measure
/// The surface measures.
/// \var Surface_stage_times::total
/// The whole call.
/// \struct Surface_magnification_result
/// What `magnify_surface()` returns.
/// \var Surface_magnification_result::measures
/// The surface measures of the result.
/// \var Surface_magnification_result::times
/// Seconds per stage.
/// @}
} // namespace Lens4D
} // namespace CGAL

#endif
