// Copyright (c) 2026 CGAL_Lens4D developers.
// SPDX-License-Identifier: LGPL-3.0-or-later
//
// The grid mesh source of a volume: a Kuhn tetrahedralization of the volume's extent.

#ifndef CGAL_LENS4D_VOLUME_MESH_H
#define CGAL_LENS4D_VOLUME_MESH_H

#include <CGAL_Lens4D/Tetrahedral_mesh_3.h>
#include <CGAL_Lens4D/Volume_3.h>
#include <CGAL_Lens4D/named_parameters.h>

#include <array>
#include <cstdint>

/// \file
/// \ingroup PkgLens4DMeshes
/// \brief The grid mesh source of a volume: a Kuhn tetrahedralization of the volume's extent.

namespace CGAL {
namespace Lens4D {
/// \addtogroup PkgLens4DMeshes
/// @{

namespace internal {
Tetrahedral_mesh_3 make_volume_mesh(const Volume_3& volume, int resolution,
                                    std::uint64_t maximum_memory = 0);
}

/// The vertex counts along each axis of the grid `make_volume_mesh(volume, resolution)` makes:
/// `resolution` along the longest axis of the extent (mm), the others proportionally fewer (at
/// least 2). Throws INVALID_PARAMETER for a resolution < 2 or fewer than 2 voxels on an axis.
std::array<int, 3> volume_mesh_grid_size(const Volume_3& volume, int resolution);

/// Throws INVALID_PARAMETER when the magnification of the grid mesh `make_volume_mesh(volume,
/// resolution)` would need more than `maximum_memory` bytes (0: `default_maximum_memory()`),
/// about 3 KB per grid vertex; the message gives the grid, what it needs and the budget.
/// `make_volume_mesh()` calls it; a program can call it before its other work.
void check_volume_mesh_memory(const Volume_3& volume, int resolution,
                              std::uint64_t maximum_memory = 0);

/// The mesh of a volume: a grid tetrahedralization of the volume's extent (voxel centres of the
/// first and last voxels on each axis), mapped to world coordinates (mm; oblique grids keep
/// positive cells). texture == points, the outer boundary flagged.
///
/// The longest axis of the extent (in mm) gets `mesh_resolution` vertices, the other axes
/// proportionally fewer (at least 2).
///
/// \cgalNamedParamsBegin
///   \np_mesh_resolution
///   \cgalParamNBegin{maximum_memory}
///     \cgalParamDescription{the memory budget in bytes: a grid whose magnification needs more
///       (`check_volume_mesh_memory()`) is refused before it is made}
///     \cgalParamType{`std::uint64_t`}
///     \cgalParamDefault{`default_maximum_memory()` (half the physical memory)}
///   \cgalParamNEnd
/// \cgalNamedParamsEnd
/// \cgalThrows{INVALID_PARAMETER} for a resolution < 2, a volume with fewer than 2 voxels on
/// an axis, or a grid beyond the memory budget
template <typename NP = parameters::Default_named_parameters>
Tetrahedral_mesh_3 make_volume_mesh(const Volume_3& volume,
                                    const NP& np = parameters::default_values()) {
  using parameters::choose_parameter;
  using parameters::get_parameter;
  return internal::make_volume_mesh(
      volume, choose_parameter(get_parameter(np, internal_np::mesh_resolution), 40),
      choose_parameter(get_parameter(np, internal_np::maximum_memory), std::uint64_t(0)));
}

/// @}
} // namespace Lens4D
} // namespace CGAL

#endif
