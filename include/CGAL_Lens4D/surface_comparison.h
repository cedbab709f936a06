// Copyright (c) 2026 CGAL_Lens4D developers.
// SPDX-License-Identifier: LGPL-3.0-or-later
//
// What the polycube lens is compared with on the same surface at the same focus zoom (issue 12,
// paper Sec. 6): a radial fisheye applied to the vertices directly, and mesh editing with CGAL's
// Surface_mesh_deformation (ARAP) with the focus patch scaled as the handle.

#ifndef CGAL_LENS4D_SURFACE_COMPARISON_H
#define CGAL_LENS4D_SURFACE_COMPARISON_H

#include <CGAL_Lens4D/surface_lens.h>

/// \file
/// \ingroup PkgLens4DSurfaces
/// \brief What the polycube lens is compared with on the same surface at the same focus zoom (issue
/// 12, paper Sec. 6): a radial fisheye applied to the vertices directly, and mesh editing with
/// CGAL's Surface_mesh_deformation (ARAP) with the focus patch scaled as the handle.

namespace CGAL {
namespace Lens4D {
/// \addtogroup PkgLens4DSurfaces
/// @{

/// The radial (Sarkar-Brown) fisheye of the vertices: a vertex at normalized distance d < 1 from
/// the centre c of a sphere lens of radius r moves to c + (p - c) g(d) / d with
/// g(d) = (k + 1) d / (k d + 1) (g(1) = 1, zoom k + 1 at the centre); the others stay.
std::vector<Point_3> radial_fisheye(const Triangle_surface_3& s, const Sphere_lens_3& lens,
                                    double k);

/// A deformation of a surface with the surface measures.
struct Surface_comparison_result {
  std::vector<Point_3> points;
  Surface_measures measures;
  double parameter = 0; ///< the fisheye's k, the ARAP handle's scale
  int evaluations = 0;
  double seconds = 0;
};

/// The fisheye whose focus patch (`focus_fraction`) has area zoom `focus_zoom` (within 1%).
/// Throws MAGNIFICATION_OUT_OF_REACH when the search fails.
Surface_comparison_result fisheye_at_focus_zoom(const Triangle_surface_3& s,
                                                const Sphere_lens_3& lens, double focus_zoom,
                                                double focus_fraction = 0.3);

/// Mesh editing: CGAL `Surface_mesh_deformation` (SRE_ARAP, 10 iterations) on the surface with
/// the vertices at normalized distance < `focus_fraction` as the handle, moved to
/// c + z (p - c), the ring up to `free_ring` (default 1.5) lens radii free, the rest fixed; z is
/// searched so that the focus patch's area zoom is `focus_zoom` (within 1%). Throws
/// INVALID_MESH when the surface is not a valid CGAL face graph (non-manifold), SOLVER_FAILED
/// when CGAL's preprocessing fails.
Surface_comparison_result arap_at_focus_zoom(const Triangle_surface_3& s, const Sphere_lens_3& lens,
                                             double focus_zoom, double focus_fraction = 0.3,
                                             double free_ring = 1.5);


/// \var Surface_comparison_result::points
/// The deformed surface, one position per vertex.
/// \var Surface_comparison_result::measures
/// Its measures.
/// \var Surface_comparison_result::evaluations
/// Deformations tried by the search.
/// \var Surface_comparison_result::seconds
/// Time of the search.
/// @}
} // namespace Lens4D
} // namespace CGAL

#endif
