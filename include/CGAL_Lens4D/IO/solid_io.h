// Copyright (c) 2026 CGAL_Lens4D developers.
// SPDX-License-Identifier: LGPL-3.0-or-later
//
// Outputs of solid textured models (issue 11): the texture coordinates of a Medit mesh as a
// companion solution file (.sol), TetGen .node/.ele, and cut-plane pictures of a solid texture
// seen through a (magnified) mesh. Every file is written atomically.

#ifndef CGAL_LENS4D_IO_SOLID_IO_H
#define CGAL_LENS4D_IO_SOLID_IO_H

#include <CGAL_Lens4D/IO/pictures.h>
#include <CGAL_Lens4D/Lens_3.h>
#include <CGAL_Lens4D/solid_texture.h>

#include <string>
#include <vector>

/// \file
/// \ingroup PkgLens4DIO
/// \brief Outputs of solid textured models (issue 11): the texture coordinates of a Medit mesh as a
/// companion solution file (.sol), TetGen .node/.ele, and cut-plane pictures of a solid texture
/// seen through a (magnified) mesh.

namespace CGAL {
namespace Lens4D {
/// \addtogroup PkgLens4DIO
/// @{

/// Writes a Medit solution file (ASCII .sol: MeshVersionFormatted 2, Dimension 3,
/// SolAtVertices with one vector (type 2) per vertex, End), e.g. the texture coordinates phi
/// of the vertices of a .mesh written by `write_medit_mesh()` (same vertex order).
/// Throws NON_FINITE_INPUT for NaN, IO_ERROR when writing fails (nothing left behind).
void write_medit_solution(const std::vector<Point_3>& vectors, const std::string& path);

/// Reads the vectors of a .sol file written by `write_medit_solution()`. Throws IO_ERROR or
/// MALFORMED_FILE.
std::vector<Point_3> read_medit_solution(const std::string& path);

/// Writes `mesh` as TetGen's `base.node` (index, x, y, z, boundary marker) and `base.ele`
/// (index, four vertex indices, label when the mesh has labels), indices from 0.
void write_tetgen_mesh(const Tetrahedral_mesh_3& mesh, const std::string& base);

/// A mesh seen in a picture: the cells at their positions `points` showing texture `phi`.
struct Textured_cells {
  const std::vector<Cell>* cells = nullptr;
  const std::vector<Point_3>* points = nullptr;
  const std::vector<Point_3>* phi = nullptr;
  const std::vector<double>* cell_values = nullptr; ///< optional (heat map), one per cell
  /// optional: the rest-space position per vertex at which the lens outlines are measured
  /// (default: `phi`; differs from it when phi is a model's own texture coordinates)
  const std::vector<Point_3>* lens_space = nullptr;
};

/// The cut of a textured mesh by the plane through `centre` perpendicular to `axis`
/// (0 = x: y right, z up; 1 = y: x right, z up; 2 = z: x right, y up), over the box [lo, hi]
/// projected on the plane, `pixels` along its longer side: each pixel shows the texture colour
/// at the phi interpolated there, or the heat colour of `cell_values` (from `vmin` to `vmax`)
/// when `heat` is true; pixels outside every cell are dark gray. When `lenses` is given, the
/// curves where the lens distance of phi is 1 (yellow) and 0.5 (cyan) are drawn.
Rgb_image render_textured_cut(const Solid_texture_3& texture, const Textured_cells& mesh, int axis,
                              const Point_3& centre, const Point_3& lo, const Point_3& hi,
                              int pixels, const Lens_set_3* lenses, bool heat = false,
                              double vmin = 1.0, double vmax = 2.0);

/// The figure of the three orthogonal cuts through `centre`: rows "before" (the rest mesh:
/// points = phi = `rest`), "after" (`out`, `phi_out`), and when `cell_distortion` is not empty a
/// third row with the distortion sigma1/sigma3 heat map of the after cuts (1 to 2, colour bar).
Rgb_image solid_cuts_before_after(const Solid_texture_3& texture, const std::vector<Cell>& cells,
                                  const std::vector<Point_3>& rest, const std::vector<Point_3>& out,
                                  const std::vector<Point_3>& phi_out,
                                  const std::vector<double>& cell_distortion,
                                  const Lens_set_3& lenses, const Point_3& centre,
                                  int pixels = 300);

/// The same figure for meshes given whole: `before` (rest points, the model's rest phi) and
/// `after` (output points, output phi, optional per-cell distortion for the heat-map row; set
/// `lens_space` of both when phi is not the rest position, so the lens outlines stay right).
Rgb_image solid_cuts_before_after(const Solid_texture_3& texture, const Textured_cells& before,
                                  const Textured_cells& after, const Lens_set_3& lenses,
                                  const Point_3& centre, int pixels = 300);


/// \var Textured_cells::cells
/// The cells.
/// \var Textured_cells::points
/// The positions drawn (rest or deformed).
/// \var Textured_cells::phi
/// The texture position of each vertex.
/// @}
} // namespace Lens4D
} // namespace CGAL

#endif // CGAL_LENS4D_IO_SOLID_IO_H
