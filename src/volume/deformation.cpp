// Copyright (c) 2026 CGAL_Lens4D developers.
// SPDX-License-Identifier: LGPL-3.0-or-later

#include "deformation_binary.h"

#include <CGAL_Lens4D/Deformation_3.h>
#include <CGAL_Lens4D/IO/deformation_io.h>
#include <CGAL_Lens4D/internal/atomic_file.h>

#include <CGAL_Lens4D/IO/volume_io.h>

#include <filesystem>
#include <fstream>
#include <iomanip>
#include <limits>
#include <sstream>

namespace CGAL {
namespace Lens4D {

Deformation_3 make_deformation(const Volume_3& grid, const Tetrahedral_mesh_3& mesh,
                               const Magnification_result* r) {
  Deformation_3 d;
  d.dims = grid.dims;
  d.voxel_to_world = grid.voxel_to_world;
  d.cells = mesh.cells;
  if (r) {
    if (r->points.size() != mesh.points.size() || r->texture.size() != mesh.points.size())
      throw Error(Error_code::INVALID_MESH, "make_deformation: the result is not of this mesh");
    d.points = r->points;
    d.texture = r->texture;
    d.cell_distortion = r->distortion.distortion;
    d.cell_magnification = r->distortion.magnification;
  } else {
    d.points = mesh.points;
    d.texture = mesh.points;
  }
  return d;
}

// ---- deformation files -----------------------------------------------------------------------

static const char* kMagic = "CGAL_Lens4D deformation 1";

void internal::write_text_deformation(const Deformation_3& d, const std::string& path) {
  if (d.points.size() != d.texture.size())
    throw Error(Error_code::INVALID_MESH, "write_deformation: points and texture sizes differ");
  internal::Atomic_output_file file(path);
  std::ostream& o = file.stream();
  o << std::setprecision(17) << kMagic << "\n";
  o << "dims " << d.dims[0] << ' ' << d.dims[1] << ' ' << d.dims[2] << "\nvoxel_to_world";
  for (int i = 0; i < 4; ++i)
    for (int j = 0; j < 4; ++j)
      o << ' ' << d.voxel_to_world(i, j);
  o << "\nvertices " << d.points.size() << "\n";
  for (std::size_t i = 0; i < d.points.size(); ++i)
    o << d.points[i][0] << ' ' << d.points[i][1] << ' ' << d.points[i][2] << ' ' << d.texture[i][0]
      << ' ' << d.texture[i][1] << ' ' << d.texture[i][2] << '\n';
  const bool has_cd =
      d.cell_distortion.size() == d.cells.size() && d.cell_magnification.size() == d.cells.size();
  o << "cells " << d.cells.size() << ' ' << (has_cd ? 1 : 0) << "\n";
  for (std::size_t c = 0; c < d.cells.size(); ++c) {
    o << d.cells[c][0] << ' ' << d.cells[c][1] << ' ' << d.cells[c][2] << ' ' << d.cells[c][3];
    if (has_cd) o << ' ' << d.cell_distortion[c] << ' ' << d.cell_magnification[c];
    o << '\n';
  }
  o << "end\n";
  file.commit();
}

Deformation_3 read_deformation(const std::string& path) {
  return internal::read_deformation(path, 0);
}

Deformation_3 internal::read_deformation(const std::string& path, std::uint64_t maximum_memory) {
  if (internal::is_binary_deformation_file(path))
    return internal::read_binary_deformation(path, maximum_memory);
  std::ifstream in(path);
  if (!in) throw Error(Error_code::IO_ERROR, "cannot open deformation file '" + path + "'");
  auto bad = [&](const std::string& what) {
    throw Error(Error_code::MALFORMED_FILE, "deformation file '" + path + "': " + what);
  };
  // A value that does not parse ("nan", "1e999", "x") is not a truncation.
  auto unreadable = [&](const std::string& where) {
    bad((in.eof() ? "truncated at " : "unreadable number at ") + where);
  };
  // Counts are checked against the file size (each vertex needs >= 12 characters, each cell
  // >= 8) and the memory budget (the vertices and the cells together) before anything is
  // allocated.
  std::error_code size_error;
  const std::uint64_t file_bytes = std::filesystem::file_size(path, size_error);
  const std::uint64_t budget = maximum_memory ? maximum_memory : default_maximum_memory();
  std::uint64_t claimed = 0; // bytes of what the counts read so far need
  auto check_count = [&](std::uint64_t count, std::uint64_t min_chars, std::uint64_t bytes_each,
                         const char* what) {
    std::uint64_t chars = 0, bytes = 0;
    const bool wraps = __builtin_mul_overflow(count, min_chars, &chars) ||
                       __builtin_mul_overflow(count, bytes_each, &bytes) ||
                       __builtin_add_overflow(claimed, bytes, &claimed);
    if (wraps || (!size_error && chars > file_bytes))
      bad("claims " + std::to_string(count) + " " + what + ", more than its " +
          std::to_string(file_bytes) + " bytes can hold");
    if (claimed > budget)
      throw Error(Error_code::UNSUPPORTED_FORMAT,
                  "deformation file '" + path + "': " + std::to_string(count) + " " + what +
                      " need " + memory_size_string(claimed) + " (with what is read before); " +
                      "the memory budget is " + memory_size_string(budget) + " (--max-memory)");
  };
  std::string line, word;
  if (!std::getline(in, line) || line != kMagic)
    bad("not a CGAL_Lens4D deformation (bad first line)");
  Deformation_3 d;
  if (!(in >> word) || word != "dims" || !(in >> d.dims[0] >> d.dims[1] >> d.dims[2]))
    bad("missing dims");
  if (!(in >> word) || word != "voxel_to_world") bad("missing voxel_to_world");
  for (int i = 0; i < 4; ++i)
    for (int j = 0; j < 4; ++j)
      if (!(in >> d.voxel_to_world(i, j))) bad("truncated voxel_to_world");
  std::size_t nv = 0, nc = 0;
  int has_cd = 0;
  if (!(in >> word) || word != "vertices" || !(in >> nv) || nv == 0 || nv > (std::size_t(1) << 31))
    bad("bad vertex count");
  check_count(nv, 12, sizeof(Point_3) * 2, "vertices");
  d.points.resize(nv);
  d.texture.resize(nv);
  for (std::size_t i = 0; i < nv; ++i)
    if (!(in >> d.points[i][0] >> d.points[i][1] >> d.points[i][2] >> d.texture[i][0] >>
          d.texture[i][1] >> d.texture[i][2]))
      unreadable("vertex " + std::to_string(i));
  if (!(in >> word) || word != "cells" || !(in >> nc >> has_cd) || nc == 0 ||
      nc > (std::size_t(1) << 32))
    bad("bad cell count");
  check_count(nc, has_cd ? 12 : 8, sizeof(d.cells[0]) + (has_cd ? 2 * sizeof(double) : 0), "cells");
  d.cells.resize(nc);
  if (has_cd) {
    d.cell_distortion.resize(nc);
    d.cell_magnification.resize(nc);
  }
  for (std::size_t c = 0; c < nc; ++c) {
    for (int k = 0; k < 4; ++k) {
      long long x;
      if (!(in >> x)) unreadable("cell " + std::to_string(c));
      if (x < 0 || std::size_t(x) >= nv)
        bad("cell " + std::to_string(c) + " has a vertex index out of range");
      d.cells[c][k] = Index(x);
    }
    if (has_cd && !(in >> d.cell_distortion[c] >> d.cell_magnification[c]))
      unreadable("cell " + std::to_string(c));
  }
  if (!(in >> word) || word != "end") bad("missing 'end' (truncated file)");
  for (std::size_t i = 0; i < nv; ++i)
    if (!d.points[i].allFinite() || !d.texture[i].allFinite())
      bad("non-finite vertex " + std::to_string(i));
  return d;
}

} // namespace Lens4D
} // namespace CGAL
