// Copyright (c) 2026 CGAL_Lens4D developers.
// SPDX-License-Identifier: LGPL-3.0-or-later
//
// CGAL FaceGraph interop: any model of CGAL's `FaceGraph` (`CGAL::Surface_mesh`,
// `CGAL::Polyhedron_3`, OpenMesh's `PolyMesh_ArrayKernelT` / `TriMesh_ArrayKernelT` through
// <CGAL/boost/graph/graph_traits_PolyMesh_ArrayKernelT.h> / ..._TriMesh_ArrayKernelT.h, ...) to
// the package's `Triangle_surface_3`, and deformed points back into the same face graph.
// Header-only templates; include the graph traits header of your mesh type first.

#ifndef CGAL_LENS4D_INTEROP_FACE_GRAPH_H
#define CGAL_LENS4D_INTEROP_FACE_GRAPH_H

#include <CGAL_Lens4D/Error.h>
#include <CGAL_Lens4D/Triangle_surface_3.h>
#include <CGAL_Lens4D/named_parameters.h>

#include <CGAL/boost/graph/helpers.h>
#include <CGAL/boost/graph/iterator.h>
#include <CGAL/boost/graph/named_params_helper.h>
#include <CGAL/boost/graph/properties.h>
#include <CGAL/number_utils.h>

#include <boost/graph/graph_traits.hpp>

#include <array>
#include <limits>
#include <string>
#include <vector>

/// \file
/// \ingroup PkgLens4DInterop
/// \brief CGAL FaceGraph interop: any model of CGAL's `FaceGraph` (`CGAL::Surface_mesh`,
/// `CGAL::Polyhedron_3`, OpenMesh's `PolyMesh_ArrayKernelT` / `TriMesh_ArrayKernelT` through
/// <CGAL/boost/graph/graph_traits_PolyMesh_ArrayKernelT.h> / ..._TriMesh_ArrayKernelT.h, ...) to
/// the package's `Triangle_surface_3`, and deformed points back into the same face graph.

namespace CGAL {
namespace Lens4D {
/// \addtogroup PkgLens4DInterop
/// @{
namespace internal {

/// The numbering of a face graph's vertices in a `Triangle_surface_3`: the vertices of at least
/// one face, in `vertices(g)` order, get 0, 1, 2, ...; the others (isolated vertices) none.
/// `triangles` are the faces in `faces(g)` order, each from `halfedge(f, g)` on.
struct Face_graph_numbering {
  static constexpr Index none = std::numeric_limits<Index>::max();
  std::vector<Index> index; ///< by the graph's vertex index: surface index or `none`
  std::size_t used = 0;     ///< vertices of at least one face
  std::vector<std::array<Index, 3>> triangles;
};

template <typename FaceGraph, typename VIM>
Face_graph_numbering number_face_graph(const FaceGraph& g, const VIM& vim, const char* caller) {
  Face_graph_numbering n;
  std::size_t size = 0;
  for (const auto v : vertices(g))
    size = (std::max)(size, std::size_t(get(vim, v)) + 1);
  n.index.assign(size, 0);
  std::size_t f_number = 0;
  n.triangles.reserve(std::size_t(num_faces(g)));
  for (const auto f : faces(g)) {
    std::array<Index, 3> t;
    std::size_t k = 0;
    for (const auto v : CGAL::vertices_around_face(halfedge(f, g), g)) {
      if (k < 3) t[k] = Index(get(vim, v)); // the graph's index for now
      ++k;
    }
    if (k != 3)
      throw Error(Error_code::INVALID_MESH,
                  std::string(caller) + ": face " + std::to_string(f_number) + " of the face " +
                      "graph has " + std::to_string(k) + " vertices; a Triangle_surface_3 takes " +
                      "triangles only (CGAL::Polygon_mesh_processing::triangulate_faces first)");
    for (Index v : t)
      n.index[v] = 1;
    n.triangles.push_back(t);
    ++f_number;
  }
  if (f_number == 0)
    throw Error(Error_code::EMPTY_MESH, std::string(caller) + ": the face graph has no face");
  for (const auto v : vertices(g)) {
    Index& i = n.index[std::size_t(get(vim, v))];
    i = i ? Index(n.used++) : Face_graph_numbering::none;
  }
  for (auto& t : n.triangles)
    for (Index& v : t)
      v = n.index[v];
  return n;
}

} // namespace internal

/// The triangle surface of the face graph `g`: one point per vertex of at least one face, in
/// `vertices(g)` order (isolated vertices are left out), one triangle per face, in `faces(g)`
/// order, its vertices in the order of the face's halfedges from `halfedge(f, g)` (so the
/// orientation is the face's).
///
/// \cgalNamedParamsBegin
///   \np_vertex_point_map
///   \np_vertex_index_map
/// \cgalNamedParamsEnd
/// \cgalThrows{INVALID_MESH} naming the first face that is not a triangle
/// \cgalThrows{EMPTY_MESH} when <code>g</code> has no face
template <typename FaceGraph, typename NP = parameters::Default_named_parameters>
Triangle_surface_3
make_triangle_surface_from_face_graph(const FaceGraph& g,
                                      const NP& np = parameters::default_values()) {
  using parameters::choose_parameter;
  using parameters::get_parameter;
  const auto vpm = choose_parameter(get_parameter(np, CGAL::internal_np::vertex_point),
                                    get_const_property_map(CGAL::vertex_point, g));
  const auto vim = CGAL::get_initialized_vertex_index_map(g, np);
  internal::Face_graph_numbering n =
      internal::number_face_graph(g, vim, "make_triangle_surface_from_face_graph");
  Triangle_surface_3 s;
  s.points.reserve(n.used);
  for (const auto v : vertices(g))
    if (n.index[std::size_t(get(vim, v))] != internal::Face_graph_numbering::none) {
      const auto& p = get(vpm, v);
      s.points.emplace_back(CGAL::to_double(p.x()), CGAL::to_double(p.y()), CGAL::to_double(p.z()));
    }
  s.triangles = std::move(n.triangles);
  return s;
}

/// Writes the points of `s` into the face graph `g` that `s` was made from (by
/// `make_triangle_surface_from_face_graph()`, same numbering): point i of `s` goes to the i-th
/// vertex of `g` that has a face; isolated vertices keep their points. E.g. `s` is a deformed
/// copy of the surface of `g`.
///
/// \cgalNamedParamsBegin
///   \np_vertex_point_map
///   \np_vertex_index_map
/// \cgalNamedParamsEnd
/// \cgalThrows{INVALID_MESH} unless <code>s</code> has the connectivity of <code>g</code> (as many points as
/// vertices with a face, the same triangles), or for a face that is not a triangle
template <typename FaceGraph, typename NP = parameters::Default_named_parameters>
void copy_points_to_face_graph(const Triangle_surface_3& s, FaceGraph& g,
                               const NP& np = parameters::default_values()) {
  using parameters::choose_parameter;
  using parameters::get_parameter;
  const auto vpm = choose_parameter(get_parameter(np, CGAL::internal_np::vertex_point),
                                    get_property_map(CGAL::vertex_point, g));
  typedef typename boost::property_traits<std::remove_const_t<decltype(vpm)>>::value_type Point;
  const auto vim = CGAL::get_initialized_vertex_index_map(g, np);
  const internal::Face_graph_numbering n =
      internal::number_face_graph(g, vim, "copy_points_to_face_graph");
  if (s.points.size() != n.used || s.triangles != n.triangles)
    throw Error(Error_code::INVALID_MESH,
                "copy_points_to_face_graph: the surface (" + std::to_string(s.points.size()) +
                    " points, " + std::to_string(s.triangles.size()) +
                    " triangles) does not have the connectivity of the face graph (" +
                    std::to_string(n.used) + " vertices with a face, " +
                    std::to_string(n.triangles.size()) + " faces)");
  for (const auto v : vertices(g)) {
    const Index i = n.index[std::size_t(get(vim, v))];
    if (i != internal::Face_graph_numbering::none)
      put(vpm, v, Point(s.points[i][0], s.points[i][1], s.points[i][2]));
  }
}

/// A copy of `g` (same type, same connectivity and properties) with the points of `deformed`
/// (see `copy_points_to_face_graph()`), written through the copy's internal vertex points.
template <typename FaceGraph>
FaceGraph make_deformed_face_graph(const FaceGraph& g, const Triangle_surface_3& deformed) {
  FaceGraph out(g);
  copy_points_to_face_graph(deformed, out);
  return out;
}

/// @}
} // namespace Lens4D
} // namespace CGAL

#endif // CGAL_LENS4D_INTEROP_FACE_GRAPH_H
