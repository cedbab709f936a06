// Copyright (c) 2026 CGAL_Lens4D developers.
// SPDX-License-Identifier: LGPL-3.0-or-later
//
// libigl-style matrices: V (#V by 3, double: one vertex position per row) and T (#T by 4,
// integer: one tetrahedron per row, 0-based vertex indices) to `Tetrahedral_mesh_3` and back,
// and a `Magnification_result` as V. Header-only.

#ifndef CGAL_LENS4D_INTEROP_EIGEN_MATRICES_H
#define CGAL_LENS4D_INTEROP_EIGEN_MATRICES_H

#include <CGAL_Lens4D/Error.h>
#include <CGAL_Lens4D/Tetrahedral_mesh_3.h>
#include <CGAL_Lens4D/magnify.h>
#include <CGAL_Lens4D/named_parameters.h>

#include <Eigen/Core>

#include <limits>
#include <string>
#include <utility>
#include <vector>

/// \file
/// \ingroup PkgLens4DInterop
/// \brief libigl-style matrices: V (\#V by 3, double: one vertex position per row) and T (\#T by 4,
/// integer: one tetrahedron per row, 0-based vertex indices) to `Tetrahedral_mesh_3` and back, and
/// a `Magnification_result` as V.

namespace CGAL {
namespace Lens4D {
/// \addtogroup PkgLens4DInterop
/// @{

/// The mesh of the tetrahedra `T` (\#T by 4, integer; row c = the 0-based rows of `V` of cell c)
/// over the vertices `V` (\#V by 3, positions). The vertices of no tetrahedron are left out (the
/// others keep their relative order), so the mesh has no isolated vertex; a tetrahedron whose
/// signed volume det(p1 - p0, p2 - p0, p3 - p0) / 6 is negative (the sign of libigl's
/// `igl::volume`) has its vertices 2 and 3 swapped; the other rows are kept as they are. Outer
/// boundary flags are computed; texture = points unless given.
///
/// \cgalNamedParamsBegin
///   \np_cell_labels
///   \np_vertex_texture
///   \np_kept_vertices
///   \np_flipped_cell_count
/// \cgalNamedParamsEnd
/// \cgalThrows{INVALID_MESH} for wrong column counts, an index out of range, label or texture
/// sizes that do not match
/// \cgalThrows{EMPTY_MESH} when T has no row
template <typename DerivedV, typename DerivedT, typename NP = parameters::Default_named_parameters>
Tetrahedral_mesh_3 make_tetrahedral_mesh_from_matrices(const Eigen::MatrixBase<DerivedV>& V,
                                                       const Eigen::MatrixBase<DerivedT>& T,
                                                       const NP& np = parameters::default_values());

/// The mesh as libigl matrices: V (\#V by 3) the positions, T (\#T by 4) the cells, as stored
/// (positively oriented). With `make_tetrahedral_mesh_from_matrices()` this is an exact round
/// trip for matrices with positively oriented rows and no unreferenced vertex.
template <typename DerivedV, typename DerivedT>
void tetrahedral_mesh_to_matrices(const Tetrahedral_mesh_3& mesh,
                                  Eigen::PlainObjectBase<DerivedV>& V,
                                  Eigen::PlainObjectBase<DerivedT>& T) {
  V.resize(Eigen::Index(mesh.points.size()), 3);
  for (std::size_t i = 0; i < mesh.points.size(); ++i)
    for (int a = 0; a < 3; ++a)
      V(Eigen::Index(i), a) = typename DerivedV::Scalar(mesh.points[i][a]);
  T.resize(Eigen::Index(mesh.cells.size()), 4);
  for (std::size_t c = 0; c < mesh.cells.size(); ++c)
    for (int k = 0; k < 4; ++k)
      T(Eigen::Index(c), k) = typename DerivedT::Scalar(mesh.cells[c][k]);
}

/// The output positions of a magnification as V (\#V by 3); the cells are the input mesh's
/// (`tetrahedral_mesh_to_matrices(mesh, ...)`'s T).
template <typename DerivedV>
void magnification_to_matrix(const Magnification_result& result,
                             Eigen::PlainObjectBase<DerivedV>& V) {
  V.resize(Eigen::Index(result.points.size()), 3);
  for (std::size_t i = 0; i < result.points.size(); ++i)
    for (int a = 0; a < 3; ++a)
      V(Eigen::Index(i), a) = typename DerivedV::Scalar(result.points[i][a]);
}

template <typename DerivedV, typename DerivedT, typename NP>
Tetrahedral_mesh_3 make_tetrahedral_mesh_from_matrices(const Eigen::MatrixBase<DerivedV>& V,
                                                       const Eigen::MatrixBase<DerivedT>& T,
                                                       const NP& np) {
  using parameters::choose_parameter;
  using parameters::get_parameter;
  using parameters::is_default_parameter;
  const char* const me = "make_tetrahedral_mesh_from_matrices: ";
  if (V.cols() != 3 || T.cols() != 4)
    throw Error(Error_code::INVALID_MESH,
                std::string(me) + "V must be #V by 3 and T #T by 4, got " +
                    std::to_string(V.cols()) + " and " + std::to_string(T.cols()) + " columns");
  if (T.rows() == 0) throw Error(Error_code::EMPTY_MESH, std::string(me) + "T has no row");
  const std::size_t nv = std::size_t(V.rows()), nc = std::size_t(T.rows());
  if (nv > std::numeric_limits<Index>::max())
    throw Error(Error_code::INVALID_MESH, std::string(me) + "too many vertices for 32-bit indices");
  // vertices of at least one cell, renumbered in row order
  std::vector<Index> row_to_vertex(nv, 0);
  for (std::size_t c = 0; c < nc; ++c)
    for (int k = 0; k < 4; ++k) {
      const auto i = T(Eigen::Index(c), k);
      if (!(i >= 0 && std::size_t(i) < nv))
        throw Error(Error_code::INVALID_MESH, std::string(me) + "T(" + std::to_string(c) + ", " +
                                                  std::to_string(k) + ") = " + std::to_string(i) +
                                                  " is not a row of V");
      row_to_vertex[std::size_t(i)] = 1;
    }
  Tetrahedral_mesh_3 m;
  std::vector<Index> kept;
  for (std::size_t i = 0; i < nv; ++i)
    if (row_to_vertex[i]) {
      row_to_vertex[i] = Index(kept.size());
      kept.push_back(Index(i));
      m.points.emplace_back(double(V(Eigen::Index(i), 0)), double(V(Eigen::Index(i), 1)),
                            double(V(Eigen::Index(i), 2)));
    }
  std::size_t flipped = 0;
  m.cells.resize(nc);
  for (std::size_t c = 0; c < nc; ++c) {
    Cell& cell = m.cells[c];
    for (int k = 0; k < 4; ++k)
      cell[k] = row_to_vertex[std::size_t(T(Eigen::Index(c), k))];
    if (signed_volume(m.points[cell[0]], m.points[cell[1]], m.points[cell[2]], m.points[cell[3]]) <
        0) {
      std::swap(cell[2], cell[3]);
      ++flipped;
    }
  }
  const auto labels = get_parameter(np, internal_np::cell_labels);
  if constexpr (!is_default_parameter<NP, internal_np::cell_labels_t>::value) {
    if (std::size_t(labels.size()) != nc)
      throw Error(Error_code::INVALID_MESH, std::string(me) + std::to_string(labels.size()) +
                                                " labels for " + std::to_string(nc) + " cells");
    m.labels.resize(nc);
    for (std::size_t c = 0; c < nc; ++c)
      m.labels[c] = int(labels[c]);
  }
  const auto W = get_parameter(np, internal_np::vertex_texture);
  if constexpr (!is_default_parameter<NP, internal_np::vertex_texture_t>::value) {
    if (std::size_t(W.rows()) != nv || W.cols() != 3)
      throw Error(Error_code::INVALID_MESH, std::string(me) + "the texture must be #V by 3");
    for (Index i : kept)
      m.texture.emplace_back(double(W(Eigen::Index(i), 0)), double(W(Eigen::Index(i), 1)),
                             double(W(Eigen::Index(i), 2)));
  } else
    m.texture = m.points;
  m.is_boundary = compute_boundary_vertices(m);
  std::vector<Index>* const kept_out =
      choose_parameter(get_parameter(np, internal_np::kept_vertices), nullptr);
  std::size_t* const flipped_out =
      choose_parameter(get_parameter(np, internal_np::flipped_cell_count), nullptr);
  if (kept_out) *kept_out = std::move(kept);
  if (flipped_out) *flipped_out = flipped;
  return m;
}

/// @}
} // namespace Lens4D
} // namespace CGAL

#endif // CGAL_LENS4D_INTEROP_EIGEN_MATRICES_H
