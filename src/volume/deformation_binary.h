// Copyright (c) 2026 CGAL_Lens4D developers.
// SPDX-License-Identifier: LGPL-3.0-or-later
//
// Internal: the binary deformation file (IO/deformation_io.h documents the layout) and the
// text writer it sits next to.

#ifndef CGAL_LENS4D_SRC_VOLUME_DEFORMATION_BINARY_H
#define CGAL_LENS4D_SRC_VOLUME_DEFORMATION_BINARY_H

#include <CGAL_Lens4D/Deformation_3.h>

#include <cstdint>
#include <string>

namespace CGAL {
namespace Lens4D {
namespace internal {

/// True when the file at `path` starts with the binary deformation magic (false if it cannot be
/// opened: the text reader then reports it).
bool is_binary_deformation_file(const std::string& path);
void write_binary_deformation(const Deformation_3& d, const std::string& path);
/// Reads a binary deformation; `maximum_memory` bytes at most (0: `default_maximum_memory()`).
Deformation_3 read_binary_deformation(const std::string& path, std::uint64_t maximum_memory);
void write_text_deformation(const Deformation_3& d, const std::string& path);

} // namespace internal
} // namespace Lens4D
} // namespace CGAL

#endif
