// Copyright (c) 2026 CGAL_Lens4D developers.
// SPDX-License-Identifier: LGPL-3.0-or-later
//
// The one exception type of CGAL_Lens4D: every failure (bad input, a solver that fails, an
// unreadable file) is reported by throwing `CGAL::Lens4D::Error` with a code and a sentence
// that names the problem. No function of the package returns NaN or a half-written file.

#ifndef CGAL_LENS4D_ERROR_H
#define CGAL_LENS4D_ERROR_H

#include <stdexcept>
#include <string>

/// \file
/// \ingroup PkgLens4DErrors
/// \brief The one exception type of CGAL_Lens4D: every failure (bad input, a solver that fails, an
/// unreadable file) is reported by throwing `CGAL::Lens4D::Error` with a code and a sentence that
/// names the problem.

namespace CGAL {
namespace Lens4D {
/// \addtogroup PkgLens4DErrors
/// @{

/// What went wrong, for programs that react to the cause rather than print the message.
enum class Error_code {
  EMPTY_MESH,          ///< no vertex or no cell
  INVALID_MESH,        ///< sizes do not match, an index is out of range, a cell repeats a vertex
  NON_FINITE_INPUT,    ///< NaN or infinity in positions, texture or parameters
  DEGENERATE_CELL,     ///< an input cell has (almost) zero volume
  INVERTED_CELL,       ///< an input cell has negative orientation
  NON_CONFORMING_MESH, ///< a face is shared by more than two cells or with the same orientation
  INVALID_LENS,        ///< radius <= 0 or NaN, lens outside the domain, empty skeleton, ...
  INVALID_PARAMETER,   ///< a parameter out of its range (h0 < 0, threshold <= 0, ...)
  NO_FIXED_VERTEX,     ///< no outer-boundary vertex to fix: the solve would be singular
  SOLVER_FAILED,       ///< a sparse solver did not converge or the factorization failed
  IO_ERROR,            ///< a file cannot be opened, read or written
  MALFORMED_FILE,      ///< a file is read but its content is wrong or truncated
  UNSUPPORTED_FORMAT,  ///< a format, data type or layout that the package does not handle
  MAGNIFICATION_OUT_OF_REACH, ///< a requested zoom needs inverted cells (or absurd heights)
  // ---- solid models (closed surfaces, issue 11) ----
  SURFACE_NOT_CLOSED,      ///< a closed surface has a border edge (an edge of one triangle)
  SURFACE_NOT_MANIFOLD,    ///< an edge of three or more triangles, or a pinched vertex
  SURFACE_NOT_ORIENTED,    ///< two triangles run through their common edge in the same direction
  SURFACE_SELF_INTERSECTS, ///< two triangles of a closed surface intersect
  SURFACE_ZERO_VOLUME,     ///< a closed surface encloses (almost) no volume
  MESHER_FAILED            ///< TetGen or Mesh_3 failed or made no cell
};

/// The name of a code, as printed in messages ("INVALID_LENS").
inline const char* error_code_name(Error_code c) {
  switch (c) {
  case Error_code::EMPTY_MESH:
    return "EMPTY_MESH";
  case Error_code::INVALID_MESH:
    return "INVALID_MESH";
  case Error_code::NON_FINITE_INPUT:
    return "NON_FINITE_INPUT";
  case Error_code::DEGENERATE_CELL:
    return "DEGENERATE_CELL";
  case Error_code::INVERTED_CELL:
    return "INVERTED_CELL";
  case Error_code::NON_CONFORMING_MESH:
    return "NON_CONFORMING_MESH";
  case Error_code::INVALID_LENS:
    return "INVALID_LENS";
  case Error_code::INVALID_PARAMETER:
    return "INVALID_PARAMETER";
  case Error_code::NO_FIXED_VERTEX:
    return "NO_FIXED_VERTEX";
  case Error_code::SOLVER_FAILED:
    return "SOLVER_FAILED";
  case Error_code::IO_ERROR:
    return "IO_ERROR";
  case Error_code::MALFORMED_FILE:
    return "MALFORMED_FILE";
  case Error_code::UNSUPPORTED_FORMAT:
    return "UNSUPPORTED_FORMAT";
  case Error_code::MAGNIFICATION_OUT_OF_REACH:
    return "MAGNIFICATION_OUT_OF_REACH";
  // ---- solid models ----
  case Error_code::SURFACE_NOT_CLOSED:
    return "SURFACE_NOT_CLOSED";
  case Error_code::SURFACE_NOT_MANIFOLD:
    return "SURFACE_NOT_MANIFOLD";
  case Error_code::SURFACE_NOT_ORIENTED:
    return "SURFACE_NOT_ORIENTED";
  case Error_code::SURFACE_SELF_INTERSECTS:
    return "SURFACE_SELF_INTERSECTS";
  case Error_code::SURFACE_ZERO_VOLUME:
    return "SURFACE_ZERO_VOLUME";
  case Error_code::MESHER_FAILED:
    return "MESHER_FAILED";
  }
  return "UNKNOWN";
}

/// The exception thrown by every function of the package.
class Error : public std::runtime_error {
public:
  Error(Error_code code, const std::string& what) : std::runtime_error(what), code_(code) {}
  Error_code code() const noexcept { return code_; }

private:
  Error_code code_;
};


/// \var Error::Error
/// An error of code `code` and one-line message `what`.
/// \var Error::code
/// The cause, for programs that react to it.
/// @}
} // namespace Lens4D
} // namespace CGAL

#endif // CGAL_LENS4D_ERROR_H
