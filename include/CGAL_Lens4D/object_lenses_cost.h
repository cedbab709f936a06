// Copyright (c) 2026 CGAL_Lens4D developers.
// SPDX-License-Identifier: LGPL-3.0-or-later
//
// The cost of one lens per segmented object (lens4d magnify --lens-labels), checked before any
// is made (issue 14: all 116 AAL labels as object lenses timed out).

#ifndef CGAL_LENS4D_OBJECT_LENSES_COST_H
#define CGAL_LENS4D_OBJECT_LENSES_COST_H

#include <CGAL_Lens4D/IO/volume_io.h>
#include <CGAL_Lens4D/Volume_3.h>

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

namespace CGAL {
namespace Lens4D {

/// Per-object costs measured on the AAL atlas (1 mm, 181x217x181; lens4d magnify
/// --lens-labels, Release): the Mesh_3 boundary and the skeleton of an object take about 0.1 ms
/// of processor time per boundary voxel face (8 labels of 91 150 faces: 12.4 s in all, 1 label of
/// 4 762: 2.9 s), and the run keeps about 3.2 bytes per voxel of the grid per object (23 MB each).
constexpr std::size_t object_lenses_maximum_boundary_faces = 200000; ///< about 20 s of skeletons
constexpr std::uint64_t object_lens_bytes_per_voxel =
    4; ///< budgeted bytes per grid voxel per object

/// Checks one lens per object of `label_ids` in `labels` against those costs, before any is
/// made: throws `Error` (INVALID_PARAMETER) when the objects need more than
/// `limits.maximum_memory` bytes (0: `default_maximum_memory()`), and returns a one-line reason
/// ("--lens-labels: ...", what was asked, what is allowed) when their boundary voxel faces
/// exceed `object_lenses_maximum_boundary_faces` (an empty string when they fit). One pass over
/// the voxels.
std::string check_object_lenses_cost(const Volume_3& labels, const std::vector<int>& label_ids,
                                     const Volume_read_limits& limits);
} // namespace Lens4D
} // namespace CGAL

#endif // CGAL_LENS4D_OBJECT_LENSES_COST_H
