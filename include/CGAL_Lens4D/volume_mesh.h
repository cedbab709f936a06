// Copyright (c) 2026 CGAL_Lens4D developers.
// SPDX-License-Identifier: LGPL-3.0-or-later
//
// The grid mesh source of a volume: a Kuhn tetrahedralization of the volume's extent.

#ifndef CGAL_LENS4D_VOLUME_MESH_H
#define CGAL_LENS4D_VOLUME_MESH_H

#include <CGAL_Lens4D/Tetrahedral_mesh_3.h>
#include <CGAL_Lens4D/Volume_3.h>
#include <CGAL_Lens4D/named_parameters.h>

/// \file
/// \ingroup PkgLens4DMeshes
/// \brief The grid mesh source of a volume: a Kuhn tetrahedralization of the volume's extent.

namespace CGAL {
namespace Lens4D {
/// \addtogroup PkgLens4DMeshes
/// @{

namespace internal {
Tetrahedral_mesh_3 make_volume_mesh(const Volume_3& volume, int resolution);
}

/// The mesh of a volume: a grid tetrahedralization of the volume's extent (voxel centres of the
/// first and last voxels on each axis), mapped to world coordinates (mm; oblique grids keep
/// positive cells). texture == points, the outer boundary flagged.
///
/// The longest axis of the extent (in mm) gets `mesh_resolution` vertices, the other axes
/// proportionally fewer (at least 2).
///
/// \cgalNamedParamsBegin
///   \np_mesh_resolution
/// \cgalNamedParamsEnd
/// \cgalThrows{INVALID_PARAMETER} for a resolution < 2 or a volume with fewer than 2 voxels on
/// an axis
template <typename NP = parameters::Default_named_parameters>
Tetrahedral_mesh_3 make_volume_mesh(const Volume_3& volume,
                                    const NP& np = parameters::default_values()) {
  return internal::make_volume_mesh(
      volume, parameters::choose_parameter(
                  parameters::get_parameter(np, internal_np::mesh_resolution), 40));
}

/// @}
} // namespace Lens4D
} // namespace CGAL

#endif
