// Copyright (c) 2026 CGAL_Lens4D developers.
// SPDX-License-Identifier: LGPL-3.0-or-later
//
// A computed lens deformation of a volume's grid: the cells, their deformed positions and the
// texture phi they show. Written and read by IO/deformation_io.h, applied by
// volume_resampling.h.

#ifndef CGAL_LENS4D_DEFORMATION_3_H
#define CGAL_LENS4D_DEFORMATION_3_H

#include <CGAL_Lens4D/Volume_3.h>
#include <CGAL_Lens4D/magnify.h>

#include <array>
#include <vector>

/// \file
/// \ingroup PkgLens4DVolumes
/// \brief A computed lens deformation of a volume's grid: the cells, their deformed positions and
/// the texture phi they show.

namespace CGAL {
namespace Lens4D {
/// \addtogroup PkgLens4DVolumes
/// @{

/// A computed lens deformation: everything needed to resample volumes on the grid it was
/// computed for (the paper: "pre-compute magnification and flattening ... and later use it on
/// different volumes by just changing textures").
struct Deformation_3 {
  std::array<int, 3> dims{{0, 0, 0}};                           ///< the grid it applies to
  Eigen::Matrix4d voxel_to_world = Eigen::Matrix4d::Identity(); ///< of that grid
  std::vector<Cell> cells;
  std::vector<Point_3> points;            ///< deformed (output) positions, world mm
  std::vector<Point_3> texture;           ///< phi: world position shown at each vertex
  std::vector<double> cell_distortion;    ///< s1/s3 per cell (optional, for pictures)
  std::vector<double> cell_magnification; ///< det(A)^(1/3) per cell (optional)
};

/// The deformation of `mesh` (made for `grid`) by a magnification `result`; with a null
/// `result`, the identity (points = texture = mesh.points).
Deformation_3 make_deformation(const Volume_3& grid, const Tetrahedral_mesh_3& mesh,
                               const Magnification_result* result);


/// \var Deformation_3::cells
/// The cells of the mesh, indices into `points` and `texture`.
/// @}
} // namespace Lens4D
} // namespace CGAL

#endif
