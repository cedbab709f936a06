// Copyright (c) 2026 CGAL_Lens4D developers.
// SPDX-License-Identifier: LGPL-3.0-or-later
//
// Deformation files: a computed lens kept to resample other volumes on the same grid later.

#ifndef CGAL_LENS4D_IO_DEFORMATION_IO_H
#define CGAL_LENS4D_IO_DEFORMATION_IO_H

#include <CGAL_Lens4D/Deformation_3.h>

#include <string>

/// \file
/// \ingroup PkgLens4DIO
/// \brief Deformation files: a computed lens kept to resample other volumes on the same grid later.

namespace CGAL {
namespace Lens4D {
/// \addtogroup PkgLens4DIO
/// @{

/// Writes / reads a deformation (text, full double precision). Written completely or not at
/// all. Reading throws IO_ERROR (missing file) or MALFORMED_FILE (bad magic, truncated, sizes).
void write_deformation(const Deformation_3& d, const std::string& path);
/// Reads a deformation written by `write_deformation()` (see there for the errors thrown).
Deformation_3 read_deformation(const std::string& path);

/// @}
} // namespace Lens4D
} // namespace CGAL

#endif
