// Copyright (c) 2026 CGAL_Lens4D developers.
// SPDX-License-Identifier: LGPL-3.0-or-later
//
// The lens on volumes: a tetrahedral mesh of a volume's extent, the deformation that the lens
// computes on it, and the resampling of any volume on that grid through the deformation.
//
// Coordinates: the mesh lives in world millimetres (the volume's voxel_to_world, so oblique
// NIfTI sforms are honoured); the texture phi of a vertex is the world position whose input
// value the vertex shows. Resampling an output voxel centre x: find the deformed cell that
// contains x, interpolate phi(x) barycentrically, sample the input at phi(x).

#ifndef CGAL_LENS4D_VOLUME_LENS_H
#define CGAL_LENS4D_VOLUME_LENS_H

#include <CGAL_Lens4D/Deformation_3.h>
#include <CGAL_Lens4D/IO/deformation_io.h>
#include <CGAL_Lens4D/IO/volume_io.h>
#include <CGAL_Lens4D/magnify.h>
#include <CGAL_Lens4D/volume_mesh.h>
#include <CGAL_Lens4D/volume_resampling.h>

#include <functional>
#include <string>

/// \file
/// \ingroup PkgLens4DVolumes
/// \brief The lens on volumes: a tetrahedral mesh of a volume's extent, the deformation that the
/// lens computes on it, and the resampling of any volume on that grid through the deformation.

namespace CGAL {
namespace Lens4D {
/// \addtogroup PkgLens4DVolumes
/// @{

/// What `magnify_volume()` returns.
struct Volume_magnification {
  Volume_3 output;             ///< the magnified volume, on the input's grid and header
  /// the mesh of the input's extent (before the lens); with `refinement_stretch_ratio`, the
  /// refined mesh the lens was computed on (`result.refined_mesh`), when it split cells
  Tetrahedral_mesh_3 mesh;
  Magnification_result result; ///< the lens on that mesh (zoom, distortion, iterations, times)
  Deformation_3 deformation;   ///< reusable for other volumes on the same grid
  Resampling_statistics resampling; ///< what the resampling did
};

namespace internal {
Volume_magnification magnify_volume(const Volume_3& volume, const Tetrahedral_mesh_3& mesh,
                                    Magnification_precomputation* precomputation,
                                    const Lens_set_3& lenses, const Options& o);
Volume_magnification magnify_volume(const Volume_3& volume, const Lens_set_3& lenses,
                                    const Options& o);
} // namespace internal

/// The volume pipeline, on any mesh of the volume's world space (a mesh source: the grid of
/// `make_volume_mesh`, the labelled Mesh_3 mesh of `make_labeled_tetrahedral_mesh`, ...): the
/// 4D lens (`magnify`) on `mesh`, then the resampling of `volume` through the deformation
/// (`resample_volume`). Lens geometry in world millimetres.
///
/// \param volume the input volume (checked by `check_volume()`)
/// \param mesh a mesh of the volume's world space (mm), `texture` = world positions
/// \param lenses the lenses, in world mm
/// \param np the named parameters below
///
/// \cgalNamedParamsBegin
///   \np_core
///   \np_interpolation
///   \np_background_value
/// \cgalNamedParamsEnd
/// \cgalThrows{INVALID_LENS} when a lens centre lies outside the volume
/// \exception Error the errors of <code>check_volume()</code>, <code>magnify()</code> and <code>resample_volume()</code>
template <typename NP = parameters::Default_named_parameters>
Volume_magnification magnify_volume(const Volume_3& volume, const Tetrahedral_mesh_3& mesh,
                                    const Lens_set_3& lenses,
                                    const NP& np = parameters::default_values()) {
  return internal::magnify_volume(volume, mesh, nullptr, lenses, internal::read_options(np));
}

/// The same on a precomputation of the mesh (re-solved warm when the lens moved; see
/// `magnify(precomputation, ...)`).
///
/// \cgalNamedParamsBegin
///   \np_core
///   \np_warm_start
///   \np_interpolation
///   \np_background_value
/// \cgalNamedParamsEnd
template <typename NP = parameters::Default_named_parameters>
Volume_magnification
magnify_volume(const Volume_3& volume, Magnification_precomputation& precomputation,
               const Lens_set_3& lenses, const NP& np = parameters::default_values()) {
  return internal::magnify_volume(volume, precomputation.mesh(), &precomputation, lenses,
                                  internal::read_options(np));
}

/// Magnifies the lens region(s) of a volume: `magnify_volume(volume, make_volume_mesh(volume,
/// np), lenses, np)`, the grid mesh source.
///
/// \code
/// Volume_3 v = read_volume("ch2.nii.gz");
/// Volume_magnification m = magnify_volume(v, sphere_lens_in_mm(v, Point_3(0, -20, 10), 30),
///                                         parameters::magnification(2.0));
/// write_volume(m.output, "magnified.nii.gz");
/// \endcode
///
/// \cgalNamedParamsBegin
///   \np_mesh_resolution
///   \np_core
///   \np_interpolation
///   \np_background_value
/// \cgalNamedParamsEnd
template <typename NP = parameters::Default_named_parameters>
Volume_magnification magnify_volume(const Volume_3& volume, const Lens_set_3& lenses,
                                    const NP& np = parameters::default_values()) {
  return internal::magnify_volume(volume, lenses, internal::read_options(np));
}

/// A sphere lens from voxel coordinates and a radius in voxels (times the geometric mean of
/// the spacing). Throws INVALID_LENS for a centre outside the volume or a radius <= 0.
Sphere_lens_3 sphere_lens_in_voxels(const Volume_3& volume, const Point_3& centre_voxel,
                                    double radius_voxels);
/// The same with the centre in world mm and the radius in mm.
Sphere_lens_3 sphere_lens_in_mm(const Volume_3& volume, const Point_3& centre_mm, double radius_mm);

/// @}
} // namespace Lens4D
} // namespace CGAL

#endif
