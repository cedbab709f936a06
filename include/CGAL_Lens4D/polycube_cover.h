// Copyright (c) 2026 CGAL_Lens4D developers.
// SPDX-License-Identifier: LGPL-3.0-or-later
//
// The polycube cover of a surface-only triangle mesh (paper Sec. 6, Fig. 12): the cubes of a
// regular grid that meet the surface or lie inside it, dilated by a few layers, split into
// tetrahedra (the Kuhn split of the volume grids), outer faces fixed. The surface is carried
// through a deformation of the cover by the barycentric coordinates of its vertices.

#ifndef CGAL_LENS4D_POLYCUBE_COVER_H
#define CGAL_LENS4D_POLYCUBE_COVER_H

#include <CGAL_Lens4D/Triangle_surface_3.h>
#include <CGAL_Lens4D/internal/parameter_list.h>
#include <CGAL_Lens4D/named_parameters.h>

#include <array>
#include <vector>

/// \file
/// \ingroup PkgLens4DSurfaces
/// \brief The polycube cover of a surface-only triangle mesh (paper Sec. 6, Fig. 12): the cubes of
/// a regular grid that meet the surface or lie inside it, dilated by a few layers, split into
/// tetrahedra (the Kuhn split of the volume grids), outer faces fixed.

namespace CGAL {
namespace Lens4D {
/// \addtogroup PkgLens4DSurfaces
/// @{

/// A cover mesh of a surface and where the surface's vertices lie in it.
struct Polycube_cover_3 {
  Tetrahedral_mesh_3 mesh;               ///< Kuhn-split cubes, texture == points, is_boundary set
  Point_3 origin = Point_3::Zero();      ///< min corner of grid cube (0, 0, 0)
  double cube_size = 0;                  ///< edge length of a grid cube
  std::array<int, 3> grid{{0, 0, 0}};    ///< cubes of the grid along x, y, z
  std::vector<std::array<int, 3>> cubes; ///< the cubes of the cover; cube c has cells 6c..6c+5
  std::size_t surface_cubes = 0;         ///< cubes that meet the surface
  std::size_t inside_cubes = 0;          ///< further cubes inside a closed surface
  bool closed_surface = false;           ///< whether the inside test was used
  std::vector<Index> vertex_cell;        ///< per surface vertex: the cover cell containing it
  std::vector<std::array<double, 4>> vertex_barycentric; ///< its coordinates in that cell
  double max_vertex_cell_distance = 0; ///< largest distance of a surface vertex to its cell
};

namespace internal {
struct Cover_options {
  /// cubes along the longest axis of the surface's bounding box
  int resolution = defaults::polycube_resolution;
  int layers = defaults::polycube_layers; ///< dilation by 26-neighbourhood layers
};
Polycube_cover_3 make_polycube_cover(const Triangle_surface_3& s, const Cover_options& o);
Polycube_cover_3 make_bounding_box_cover(const Triangle_surface_3& s, const Cover_options& o);
template <typename NP>
Cover_options read_cover_options(const NP& np) {
  using parameters::choose_parameter;
  using parameters::get_parameter;
  Cover_options o;
  o.resolution = choose_parameter(get_parameter(np, internal_np::polycube_resolution),
                                  defaults::polycube_resolution);
  o.layers =
      choose_parameter(get_parameter(np, internal_np::polycube_layers), defaults::polycube_layers);
  return o;
}
} // namespace internal

/// Maximum of `polycube_resolution`: larger grids are refused as absurd.
constexpr int max_polycube_resolution = 1024;

/// The polycube cover of `surface`.
///
/// The grid has cubic cells; `polycube_resolution(int)` (default 32, in [1, 1024]) of them span
/// the longest axis of the surface's bounding box. A cube belongs to the cover when it meets a
/// triangle (exact triangle/box test) or, for a closed manifold surface, when its centre is
/// inside (CGAL `Side_of_triangle_mesh`); the set is dilated `polycube_layers(int)` times
/// (default 1, in [0, 64]) by the 26 neighbours of each cube. Open surfaces, several
/// components and non-manifold vertices are accepted (no inside test then).
/// Each surface vertex is located in its grid cube and the Kuhn tetrahedron there (barycentric
/// coordinates in [0, 1], distance 0).
///
/// \cgalNamedParamsBegin
///   \np_polycube_resolution
///   \np_polycube_layers
/// \cgalNamedParamsEnd
/// \cgalThrows{INVALID_PARAMETER} for a bad resolution or number of layers or a cover too
/// large for 32-bit indices
/// \exception Error the errors of <code>check_triangle_surface()</code>
template <typename NP = parameters::Default_named_parameters>
Polycube_cover_3 make_polycube_cover(const Triangle_surface_3& surface,
                                     const NP& np = parameters::default_values()) {
  return internal::make_polycube_cover(surface, internal::read_cover_options(np));
}

/// The same for every cube of the grid of the (dilated) bounding box: the cover the paper says
/// hides the distortion in empty space. Same errors.
///
/// \cgalNamedParamsBegin
///   \np_polycube_resolution
///   \np_polycube_layers
/// \cgalNamedParamsEnd
template <typename NP = parameters::Default_named_parameters>
Polycube_cover_3 make_bounding_box_cover(const Triangle_surface_3& surface,
                                         const NP& np = parameters::default_values()) {
  return internal::make_bounding_box_cover(surface, internal::read_cover_options(np));
}

/// Position of surface vertex `v` interpolated in `cover.mesh` at `points` (one per cover
/// vertex) with its stored barycentric coordinates.
Point_3 carried_position(const Polycube_cover_3& cover, const std::vector<Point_3>& points,
                         std::size_t v);

/// @}
} // namespace Lens4D
} // namespace CGAL

#endif
