// Copyright (c) 2026 CGAL_Lens4D developers.
// SPDX-License-Identifier: LGPL-3.0-or-later
//
// The pre-scan of surface files (issue 14): the checks OpenMesh 9 does not make, done before
// OpenMesh sees the file. Used by surface_io.cpp only.

#ifndef CGAL_LENS4D_SURFACE_SURFACE_SCAN_H
#define CGAL_LENS4D_SURFACE_SURFACE_SCAN_H

#include <string>

namespace CGAL {
namespace Lens4D {
namespace internal {

/// Throws `Error` (MALFORMED_FILE, UNSUPPORTED_FORMAT, NON_FINITE_INPUT or IO_ERROR, one line
/// naming `path` and the problem) for a file of `format` ("off", "obj", "ply", "stl") that
/// OpenMesh would mishandle: counts beyond what the file's bytes can hold, headers its readers
/// crash or loop on, face sizes and indices it trusts, tokens its streams stop at.
void prescan_surface_file(const std::string& path, const std::string& format);

} // namespace internal
} // namespace Lens4D
} // namespace CGAL

#endif // CGAL_LENS4D_SURFACE_SURFACE_SCAN_H
