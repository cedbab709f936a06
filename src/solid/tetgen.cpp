// Copyright (c) 2026 CGAL_Lens4D developers.
// SPDX-License-Identifier: LGPL-3.0-or-later
//
// TetGen 1.5 (AGPL-3+, Debian libtet1.5-dev): the only file of the package that includes
// tetgen.h. Compiled only with the CMake option CGAL_LENS4D_WITH_TETGEN. The switches are built
// here from typed options, never taken from a user string.

#include "solid_internal.h"

#define TETLIBRARY // Debian's libtet is built with it: errors are thrown, not exit()
#include <tetgen.h>

#include <locale>
#include <sstream>

namespace CGAL {
namespace Lens4D {
namespace internal {
namespace {

// p: a piecewise linear complex (the closed surface); q: quality bounds; a: volume bound;
// Y: no Steiner point on the surface (it stays as given); z: indices from 0; Q: quiet.
std::string tetgen_switches(const Solid_mesh_options& o) {
  std::ostringstream s;
  s.imbue(std::locale::classic());
  s.precision(17);
  s << "pzQ";
  // q ratio/angle: the radius-edge bound and a minimum dihedral angle of 10 degrees (TetGen's
  // default is none: slivers, whose sigma1/sigma3 under a lens reaches 100).
  s << "q" << o.radius_edge_ratio << "/10";
  if (o.max_cell_volume > 0) s << "a" << o.max_cell_volume;
  if (o.keep_surface_vertices == 1) s << "Y";
  return s.str();
}

const char* tetgen_error_name(int code) {
  switch (code) {
  case 1:
    return "out of memory";
  case 2:
    return "internal error (please report to TetGen)";
  case 3:
    return "a self-intersection was found";
  case 4:
    return "a very small input feature size was found";
  case 5:
    return "two very close input facets were found";
  case 10:
    return "an input error was found";
  default:
    return "unknown error";
  }
}

} // namespace

Raw_tetrahedra tetgen_tetrahedralize(const Triangle_surface_3& s, const Solid_mesh_options& o) {
  tetgenio in, out;
  in.firstnumber = 0;
  in.numberofpoints = int(s.points.size());
  in.pointlist = new REAL[3 * s.points.size()];
  for (std::size_t i = 0; i < s.points.size(); ++i)
    for (int k = 0; k < 3; ++k)
      in.pointlist[3 * i + k] = s.points[i][k];
  in.numberoffacets = int(s.triangles.size());
  in.facetlist = new tetgenio::facet[s.triangles.size()];
  for (std::size_t f = 0; f < s.triangles.size(); ++f) {
    tetgenio::facet& facet = in.facetlist[f];
    tetgenio::init(&facet);
    facet.numberofpolygons = 1;
    facet.polygonlist = new tetgenio::polygon[1];
    tetgenio::init(&facet.polygonlist[0]);
    facet.polygonlist[0].numberofvertices = 3;
    facet.polygonlist[0].vertexlist = new int[3];
    for (int k = 0; k < 3; ++k)
      facet.polygonlist[0].vertexlist[k] = int(s.triangles[f][k]);
  }
  std::string sw = tetgen_switches(o);
  tetgenbehavior b;
  if (!b.parse_commandline(&sw[0]))
    throw Error(Error_code::MESHER_FAILED, "TetGen refused its switches '" + sw + "'");
  try {
    tetrahedralize(&b, &in, &out);
  } catch (int code) {
    throw Error(Error_code::MESHER_FAILED, std::string("TetGen failed: ") +
                                               tetgen_error_name(code) + " (code " +
                                               std::to_string(code) + ", switches " + sw + ")");
  }
  if (out.numberoftetrahedra <= 0 || out.numberofcorners < 4)
    throw Error(Error_code::MESHER_FAILED, "TetGen made no tetrahedron");
  Raw_tetrahedra r;
  r.points.resize(std::size_t(out.numberofpoints));
  for (std::size_t i = 0; i < r.points.size(); ++i)
    r.points[i] = Point_3(out.pointlist[3 * i], out.pointlist[3 * i + 1], out.pointlist[3 * i + 2]);
  r.cells.resize(std::size_t(out.numberoftetrahedra));
  const int nc = out.numberofcorners;
  for (std::size_t c = 0; c < r.cells.size(); ++c)
    for (int k = 0; k < 4; ++k)
      r.cells[c][k] = Index(out.tetrahedronlist[std::size_t(nc) * c + k] - out.firstnumber);
  return r;
}

} // namespace internal
} // namespace Lens4D
} // namespace CGAL
