// Copyright (c) 2026 CGAL_Lens4D developers.
// SPDX-License-Identifier: LGPL-3.0-or-later
//
// Private to src/segmentation/: the entry points of the two heavy translation units
// (mesh_3.cpp: every CGAL Mesh_3 call; skeleton.cpp: the mean curvature flow skeleton), so
// that no other file of the package compiles those headers.

#ifndef CGAL_LENS4D_SRC_SEGMENTATION_INTERNAL_H
#define CGAL_LENS4D_SRC_SEGMENTATION_INTERNAL_H

#include <CGAL_Lens4D/internal/seeded_random.h>
#include <CGAL_Lens4D/segmentation.h>

#include <CGAL/Random.h>

#include <array>
#include <cstdint>
#include <vector>

namespace CGAL {
namespace Lens4D {
namespace internal {

/// Mesh_3 criteria, in mm and degrees (all set, > 0 except cell_size: <= 0 = none).
struct Mesh_3_criteria {
  double facet_angle = 30, facet_size = 4, facet_distance = 1;
  double cell_size = 0, cell_radius_edge_ratio = 3;
  unsigned seed = 0;
};

/// The defaults of the Mesh_3 criteria of one use, facet size, facet distance and cell size in
/// multiples of the mean voxel spacing. Every segmentation default is written here, once.
struct Mesh_3_criteria_defaults {
  double facet_angle, facet_size, facet_distance, cell_size, cell_radius_edge_ratio;
  bool surface_only; ///< the boundary surface only: no cell criteria are used
};
/// `make_labeled_tetrahedral_mesh`: a whole labelled volume, coarse.
constexpr Mesh_3_criteria_defaults labeled_mesh_criteria_defaults{30, 6, 1.5, 12, 3, false};
/// The boundary of one object (skeleton lenses): fine, surface only.
constexpr Mesh_3_criteria_defaults object_boundary_criteria_defaults{25, 2, 0.5, 0, 3, true};

/// The criteria for a grid of mean spacing `spacing`: each parameter given (> 0) in `o`, else
/// its default from `d`.
Mesh_3_criteria resolve_mesh_3_criteria(const Segmentation_options& o, double spacing,
                                        const Mesh_3_criteria_defaults& d);

/// A binary mask on the voxel box [lo, lo + n) of `grid` (it may reach outside the grid; the
/// mask is 0 there), x fastest.
struct Binary_box {
  std::array<int, 3> lo{{0, 0, 0}}, n{{0, 0, 0}};
  std::vector<unsigned char> mask;
};

/// mesh_3.cpp: the iso-surface 1/2 of the trilinear interpolation of `box` by Mesh_3 with
/// manifold criteria, in world mm, its largest connected component, outward oriented.
/// Throws INVALID_LENS when Mesh_3 finds no surface.
Triangle_surface_3 mesh_binary_boundary(const Volume_3& grid, const Binary_box& box,
                                        const Mesh_3_criteria& c, Boundary_statistics* stats);

/// mesh_3.cpp: a tet mesh of the labelled image `index` (one value per voxel of `grid`,
/// 0 = outside the domain, i >= 1 = subdomain i whose label is `index_label[i]`), world mm,
/// cells positively oriented, labels set. Throws INVALID_MESH when Mesh_3 makes no cell.
Tetrahedral_mesh_3 mesh_labeled_image(const Volume_3& grid, const std::vector<std::uint16_t>& index,
                                      const std::vector<int>& index_label, const Mesh_3_criteria& c,
                                      Labeled_mesh_statistics* stats);

/// skeleton.cpp: the mean curvature flow skeleton of a closed manifold, outward oriented surface
/// (checked by the caller), split into polylines; `vertices` / `edges` of the skeleton graph.
std::vector<std::vector<Point_3>> mcf_skeleton_polylines(const Triangle_surface_3& s,
                                                         std::size_t* vertices, std::size_t* edges);

} // namespace internal
} // namespace Lens4D
} // namespace CGAL

#endif
