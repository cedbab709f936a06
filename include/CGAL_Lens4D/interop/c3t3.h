// Copyright (c) 2026 CGAL_Lens4D developers.
// SPDX-License-Identifier: LGPL-3.0-or-later
//
// CGAL Mesh_3 interop: a `Mesh_complex_3_in_triangulation_3` (C3T3) to the package's
// `Tetrahedral_mesh_3` and back. Header-only templates; include this header only where a C3T3
// is at hand (it pulls in CGAL's triangulation headers).

#ifndef CGAL_LENS4D_INTEROP_C3T3_H
#define CGAL_LENS4D_INTEROP_C3T3_H

#include <CGAL_Lens4D/Error.h>
#include <CGAL_Lens4D/Tetrahedral_mesh_3.h>
#include <CGAL_Lens4D/magnify.h>
#include <CGAL_Lens4D/named_parameters.h>

// CGAL 5.5's tet_soup_to_c3t3.h calls CGAL::orientation in an assertion without including it
#include <CGAL/Kernel/global_functions.h>
#include <CGAL/Mesh_3/tet_soup_to_c3t3.h>
#include <CGAL/number_utils.h>

#include <algorithm>
#include <array>
#include <map>
#include <string>
#include <type_traits>
#include <unordered_map>
#include <utility>
#include <vector>

/// \file
/// \ingroup PkgLens4DInterop
/// \brief CGAL Mesh_3 interop: a `Mesh_complex_3_in_triangulation_3` (C3T3) to the package's
/// `Tetrahedral_mesh_3` and back.

namespace CGAL {
namespace Lens4D {
/// \addtogroup PkgLens4DInterop
/// @{
namespace internal {

/// The default `point_transform`: a CGAL point to (x, y, z) in double.
struct Point_to_eigen {
  template <typename P>
  Point_3 operator()(const P& p) const {
    return Point_3(CGAL::to_double(p.x()), CGAL::to_double(p.y()), CGAL::to_double(p.z()));
  }
};

/// The default `subdomain_to_label`: the subdomain index itself.
struct Subdomain_as_label {
  template <typename S>
  int operator()(const S& s) const {
    return static_cast<int>(s);
  }
};

/// A surface patch index for the face between subdomains a and b (b = 0 for the outside):
/// the ordered pair (min, max) when the patch index is a pair (`Labeled_mesh_domain_3`),
/// else 1.
template <typename Patch, typename S>
Patch make_surface_patch_index(const S& a, const S& b) {
  if constexpr (std::is_constructible<Patch, S, S>::value)
    return Patch((std::min)(a, b), (std::max)(a, b));
  else {
    static_assert(std::is_constructible<Patch, int>::value,
                  "make_c3t3: the C3T3's Surface_patch_index is neither a pair of subdomain "
                  "indices nor constructible from int");
    return Patch(1);
  }
}

/// The complex of a C3T3 numbered as `make_tetrahedral_mesh_from_c3t3()` numbers it: the cells
/// in `cells_in_complex` order, their vertices in the order the cells first name them, and
/// each cell's four indices (before any re-orientation).
template <typename C3T3>
struct C3t3_numbering {
  std::vector<typename C3T3::Triangulation::Vertex_handle> vertices;
  std::vector<typename C3T3::Triangulation::Cell_handle> cells;
  std::vector<Cell> cell_vertices;
  explicit C3t3_numbering(const C3T3& c3t3) {
    std::unordered_map<typename C3T3::Triangulation::Vertex_handle, Index> index;
    for (auto it = c3t3.cells_in_complex_begin(); it != c3t3.cells_in_complex_end(); ++it) {
      const typename C3T3::Triangulation::Cell_handle ch = it;
      Cell cell;
      for (int k = 0; k < 4; ++k) {
        auto vit = index.find(ch->vertex(k));
        if (vit == index.end()) {
          vit = index.emplace(ch->vertex(k), Index(vertices.size())).first;
          vertices.push_back(ch->vertex(k));
        }
        cell[k] = vit->second;
      }
      cells.push_back(ch);
      cell_vertices.push_back(cell);
    }
  }
};

} // namespace internal

/// The cells of the complex of `c3t3` (any `CGAL::Mesh_complex_3_in_triangulation_3`) as a
/// `Tetrahedral_mesh_3`: the vertices of those cells (in the order the cells first name them;
/// no vertex of the triangulation outside the complex, so no isolated vertex), one cell per
/// cell of the complex in `cells_in_complex` order, positively oriented (a cell whose vertex
/// order is negative in the transformed points has its vertices 2 and 3 swapped), `labels[c]`
/// the label of its subdomain, texture = points, outer-boundary flags computed.
///
/// \cgalNamedParamsBegin
///   \np_point_transform
///   \np_subdomain_to_label
///   \np_flipped_cell_count
/// \cgalNamedParamsEnd
/// \cgalThrows{EMPTY_MESH} when the complex has no cell
template <typename C3T3, typename NP = parameters::Default_named_parameters>
Tetrahedral_mesh_3 make_tetrahedral_mesh_from_c3t3(const C3T3& c3t3,
                                                   const NP& np = parameters::default_values()) {
  using parameters::choose_parameter;
  using parameters::get_parameter;
  const auto to_point =
      choose_parameter(get_parameter(np, internal_np::point_transform), internal::Point_to_eigen());
  const auto to_label = choose_parameter(get_parameter(np, internal_np::subdomain_to_label),
                                         internal::Subdomain_as_label());
  std::size_t* const flipped_out =
      choose_parameter(get_parameter(np, internal_np::flipped_cell_count), nullptr);
  if (c3t3.number_of_cells_in_complex() == 0)
    throw Error(Error_code::EMPTY_MESH, "the C3T3 has no cell in its complex");

  Tetrahedral_mesh_3 m;
  const auto cp = c3t3.triangulation().geom_traits().construct_point_3_object();
  const internal::C3t3_numbering<C3T3> numbering(c3t3);
  m.points.reserve(numbering.vertices.size());
  for (const auto& v : numbering.vertices)
    m.points.push_back(to_point(cp(v->point())));
  std::size_t flipped = 0;
  m.cells = numbering.cell_vertices;
  for (Cell& cell : m.cells)
    if (signed_volume(m.points[cell[0]], m.points[cell[1]], m.points[cell[2]], m.points[cell[3]]) <
        0) {
      std::swap(cell[2], cell[3]);
      ++flipped;
    }
  for (const auto& ch : numbering.cells)
    m.labels.push_back(to_label(c3t3.subdomain_index(ch)));
  m.texture = m.points;
  m.is_boundary = compute_boundary_vertices(m);
  if (flipped_out) *flipped_out = flipped;
  return m;
}

/// The cells of `mesh`, with `points` as positions (one per vertex of `mesh`; e.g. the output
/// positions of a `Magnification_result`), as a C3T3 of type `C3T3` (e.g.
/// `Mesh_complex_3_in_triangulation_3<Mesh_triangulation_3<Domain>::type>`): every cell of
/// `mesh` is a cell of the complex, with the subdomain index of its label; the faces between
/// two subdomains and the faces of the outer boundary are the surface facets (patch index
/// (min, max) of the two subdomain indices, the outside being 0, when the patch index is a
/// pair; else 1), their vertices of dimension 2, the others of dimension 3. Vertices of no
/// cell are left out (the others keep their relative order). There are no curves or corners.
///
/// The triangulation holds exactly the cells of `mesh` plus the infinite cells over its outer
/// boundary, so that boundary must be one closed surface of genus 0 (a ball, as Mesh_3's
/// output and the grid); other topologies throw NON_CONFORMING_MESH.
///
/// The default label-to-subdomain map turns label 0 into the largest label + 1, as CGAL's
/// Medit reader does.
///
/// \cgalNamedParamsBegin
///   \np_label_to_subdomain
/// \cgalNamedParamsEnd
/// \cgalThrows{EMPTY_MESH}, <code>INVALID_MESH</code>, <code>INVERTED_CELL</code>, <code>DEGENERATE_CELL</code> or
/// <code>NON_CONFORMING_MESH</code> for a mesh that is not a valid, conforming, positively oriented mesh
/// (orientation by CGAL's exact predicate)
/// \cgalThrows{INVALID_PARAMETER} when a label maps to the "outside" subdomain index
template <typename C3T3, typename NP = parameters::Default_named_parameters>
C3T3 make_c3t3(const Tetrahedral_mesh_3& mesh, const std::vector<Point_3>& points,
               const NP& np = parameters::default_values());

/// The same with the positions of `mesh` itself.
///
/// \cgalNamedParamsBegin
///   \np_label_to_subdomain
/// \cgalNamedParamsEnd
template <typename C3T3, typename NP = parameters::Default_named_parameters>
C3T3 make_c3t3(const Tetrahedral_mesh_3& mesh, const NP& np = parameters::default_values()) {
  return make_c3t3<C3T3>(mesh, mesh.points, np);
}

/// The magnified mesh (`mesh` with the output positions of `result`) as a C3T3: `make_c3t3()`.
///
/// \cgalNamedParamsBegin
///   \np_label_to_subdomain
/// \cgalNamedParamsEnd
template <typename C3T3, typename NP = parameters::Default_named_parameters>
C3T3 make_deformed_c3t3(const Tetrahedral_mesh_3& mesh, const Magnification_result& result,
                        const NP& np = parameters::default_values()) {
  return make_c3t3<C3T3>(mesh, result.points, np);
}

namespace internal {

/// The subdomain index of every cell of `mesh` (see `make_c3t3()`).
template <typename S, typename F>
std::vector<S> subdomains_of_labels(const Tetrahedral_mesh_3& mesh, const F& label_to_subdomain,
                                    bool custom) {
  std::vector<S> sd(mesh.cells.size(), S(1));
  if (!mesh.has_labels()) return sd;
  const int replacement = *std::max_element(mesh.labels.begin(), mesh.labels.end()) + 1;
  for (std::size_t c = 0; c < sd.size(); ++c) {
    const int l = mesh.labels[c];
    sd[c] = custom ? S(label_to_subdomain(l)) : S(l == 0 ? replacement : l);
    if (sd[c] == S())
      throw Error(Error_code::INVALID_PARAMETER,
                  "make_c3t3: label " + std::to_string(l) + " of cell " + std::to_string(c) +
                      " maps to the subdomain index of 'outside the complex'");
  }
  return sd;
}

/// Sets subdomains, surface patches and vertex dimensions on a freshly built triangulation
/// whose finite cells carry their position in `sd` as subdomain index.
template <typename C3T3>
void mark_c3t3_complex(C3T3& c3t3, const std::vector<typename C3T3::Subdomain_index>& sd) {
  typedef typename C3T3::Triangulation Tr;
  typedef typename C3T3::Subdomain_index Subdomain;
  typedef typename C3T3::Surface_patch_index Patch;
  Tr& tr = c3t3.triangulation();
  std::vector<typename Tr::Cell_handle> cells;
  cells.reserve(sd.size());
  for (auto c = tr.finite_cells_begin(); c != tr.finite_cells_end(); ++c)
    cells.push_back(c);
  for (const auto& c : cells)
    c->set_subdomain_index(sd.at(std::size_t(static_cast<int>(c->subdomain_index()))));
  for (auto v = tr.finite_vertices_begin(); v != tr.finite_vertices_end(); ++v) {
    c3t3.set_dimension(v, 3);
    c3t3.set_index(v, typename C3T3::Index(v->cell()->subdomain_index()));
  }
  const Subdomain outside = Subdomain();
  for (const auto& c : cells)
    for (int i = 0; i < 4; ++i) {
      const typename Tr::Cell_handle n = c->neighbor(i);
      const Subdomain a = c->subdomain_index(),
                      b = tr.is_infinite(n) ? outside : n->subdomain_index();
      if (a == b || (!tr.is_infinite(n) && n < c)) continue; // inner face, or seen from n
      const Patch patch = make_surface_patch_index<Patch>(a, b);
      c3t3.set_surface_patch_index(c, i, patch);
      c3t3.set_surface_patch_index(n, n->index(c), patch);
      for (int k = 1; k < 4; ++k) {
        const typename Tr::Vertex_handle v = c->vertex((i + k) % 4);
        c3t3.set_dimension(v, 2);
        c3t3.set_index(v, typename C3T3::Index(patch));
      }
    }
  c3t3.rescan_after_load_of_triangulation();
}

} // namespace internal

template <typename C3T3, typename NP>
C3T3 make_c3t3(const Tetrahedral_mesh_3& mesh, const std::vector<Point_3>& points, const NP& np) {
  using parameters::get_parameter;
  using parameters::is_default_parameter;
  typedef typename C3T3::Triangulation Tr;
  typedef typename Tr::Geom_traits::Point_3 Bare_point;
  typedef typename C3T3::Subdomain_index Subdomain;
  if (points.size() != mesh.points.size())
    throw Error(Error_code::INVALID_MESH, "make_c3t3: " + std::to_string(points.size()) +
                                              " positions for a mesh of " +
                                              std::to_string(mesh.points.size()) + " vertices");
  // all flagged fixed: vertices of no cell are not an error here, they are left out below
  const Tetrahedral_mesh_3 check{points, mesh.cells, points, mesh.labels,
                                 std::vector<char>(points.size(), 1)};
  require_valid_tetrahedral_mesh(check, true);
  const bool custom = !is_default_parameter<NP, internal_np::label_to_subdomain_t>::value;
  const auto to_sd = get_parameter(np, internal_np::label_to_subdomain);
  const std::vector<Subdomain> sd = internal::subdomains_of_labels<Subdomain>(
      mesh,
      [&](int l) {
        if constexpr (std::is_invocable<decltype(to_sd), int>::value)
          return Subdomain(to_sd(l));
        else
          return Subdomain(l);
      },
      custom);

  // vertices of cells only (build_triangulation wants every vertex in a cell)
  std::vector<int> new_index(points.size(), -1);
  for (const Cell& c : mesh.cells)
    for (Index v : c)
      new_index[v] = 0;
  std::vector<typename Tr::Point> tr_points;
  for (std::size_t i = 0; i < points.size(); ++i)
    if (new_index[i] == 0) {
      new_index[i] = int(tr_points.size());
      tr_points.push_back(typename Tr::Point(Bare_point(points[i][0], points[i][1], points[i][2])));
    }
  std::vector<std::array<int, 5>> tets(mesh.cells.size());
  const auto orientation = typename Tr::Geom_traits().orientation_3_object();
  for (std::size_t c = 0; c < tets.size(); ++c) {
    for (int k = 0; k < 4; ++k)
      tets[c][k] = new_index[mesh.cells[c][k]];
    tets[c][4] = int(c); // replaced by the subdomain index in mark_c3t3_complex
    const auto p = [&](int k) {
      return Bare_point(points[mesh.cells[c][k]][0], points[mesh.cells[c][k]][1],
                        points[mesh.cells[c][k]][2]);
    };
    if (orientation(p(0), p(1), p(2), p(3)) != CGAL::POSITIVE)
      throw Error(Error_code::INVERTED_CELL, "make_c3t3: cell " + std::to_string(c) +
                                                 " is not positively oriented (exact predicate)");
  }
  C3T3 c3t3;
  std::vector<typename Tr::Vertex_handle> handles;
  const std::map<std::array<int, 3>, typename Tr::Cell::Surface_patch_index> no_facets;
  if (!CGAL::build_triangulation<Tr, false>(c3t3.triangulation(), tr_points, tets, no_facets,
                                            handles))
    throw Error(Error_code::NON_CONFORMING_MESH,
                "make_c3t3: the cells do not form a Triangulation_3 (the outer boundary of the "
                "mesh must be one closed surface of genus 0)");
  internal::mark_c3t3_complex(c3t3, sd);
  return c3t3;
}

/// Writes `points` (one per vertex of `mesh`, e.g. a `Magnification_result`'s output positions,
/// in the C3T3's frame) into `c3t3`, the C3T3 that `mesh` was made from by
/// `make_tetrahedral_mesh_from_c3t3()` (without `point_transform`): vertex i of `mesh` is the
/// i-th vertex of the complex in that function's numbering; weights are kept. Unlike
/// `make_c3t3()`, this works for any topology (the triangulation's cells outside the complex
/// stay): with the mesh's outer boundary fixed, as `magnify()` does, those cells do not move.
///
/// Throws `Error`: INVALID_MESH when `mesh` is not numbered as this C3T3's complex (sizes or
/// cells differ), INVERTED_CELL, before writing anything, when a finite cell of the
/// triangulation would not be positively oriented (exact predicate).
template <typename C3T3>
void copy_points_to_c3t3(const Tetrahedral_mesh_3& mesh, const std::vector<Point_3>& points,
                         C3T3& c3t3) {
  typedef typename C3T3::Triangulation Tr;
  typedef typename Tr::Geom_traits::Point_3 Bare_point;
  const internal::C3t3_numbering<C3T3> n(c3t3);
  bool same = n.vertices.size() == mesh.points.size() && points.size() == mesh.points.size() &&
              n.cells.size() == mesh.cells.size();
  for (std::size_t c = 0; same && c < n.cells.size(); ++c) {
    Cell a = n.cell_vertices[c], b = mesh.cells[c];
    std::sort(a.begin(), a.end());
    std::sort(b.begin(), b.end());
    same = a == b;
  }
  if (!same)
    throw Error(
        Error_code::INVALID_MESH,
        "copy_points_to_c3t3: the mesh (" + std::to_string(mesh.points.size()) + " vertices, " +
            std::to_string(mesh.cells.size()) + " cells, " + std::to_string(points.size()) +
            " positions) is not the complex of this C3T3 (" + std::to_string(n.vertices.size()) +
            " vertices, " + std::to_string(n.cells.size()) + " cells)");
  Tr& tr = c3t3.triangulation();
  const auto cp = tr.geom_traits().construct_point_3_object();
  std::unordered_map<typename Tr::Vertex_handle, Bare_point> moved;
  for (std::size_t i = 0; i < n.vertices.size(); ++i)
    moved.emplace(n.vertices[i], Bare_point(points[i][0], points[i][1], points[i][2]));
  const auto point = [&](typename Tr::Vertex_handle v) {
    const auto it = moved.find(v);
    return it == moved.end() ? cp(v->point()) : it->second;
  };
  const auto orientation = tr.geom_traits().orientation_3_object();
  for (auto c = tr.finite_cells_begin(); c != tr.finite_cells_end(); ++c)
    if (orientation(point(c->vertex(0)), point(c->vertex(1)), point(c->vertex(2)),
                    point(c->vertex(3))) != CGAL::POSITIVE)
      throw Error(Error_code::INVERTED_CELL, std::string("copy_points_to_c3t3: a ") +
                                                 (c3t3.is_in_complex(c) ? "" : "non-complex ") +
                                                 "cell of the triangulation would be inverted");
  for (const auto& v : n.vertices) {
    if constexpr (std::is_same<typename Tr::Point, Bare_point>::value)
      v->set_point(moved.at(v));
    else
      v->set_point(typename Tr::Point(moved.at(v), v->point().weight()));
  }
}

/// The magnified mesh as a copy of `original`, the C3T3 `mesh` was made from, with the output
/// positions of `result`: `copy_points_to_c3t3()` on a copy (any topology; curves, corners and
/// surface patches of `original` kept).
template <typename C3T3>
C3T3 make_deformed_c3t3(const C3T3& original, const Tetrahedral_mesh_3& mesh,
                        const Magnification_result& result) {
  C3T3 out(original);
  copy_points_to_c3t3(mesh, result.points, out);
  return out;
}

/// @}
} // namespace Lens4D
} // namespace CGAL

#endif // CGAL_LENS4D_INTEROP_C3T3_H
