// Copyright (c) 2026 CGAL_Lens4D developers.
// SPDX-License-Identifier: LGPL-3.0-or-later
//
// The byte order of the machine, in one place (volume raw files, VTU headers).

#ifndef CGAL_LENS4D_INTERNAL_BYTE_ORDER_H
#define CGAL_LENS4D_INTERNAL_BYTE_ORDER_H

#include <cstdint>
#include <cstring>

namespace CGAL {
namespace Lens4D {
namespace internal {

/// True on a little-endian machine (the least significant byte of a word comes first).
inline bool host_is_little_endian() {
  const std::uint16_t one = 1;
  unsigned char first;
  std::memcpy(&first, &one, 1);
  return first == 1;
}

} // namespace internal
} // namespace Lens4D
} // namespace CGAL

#endif // CGAL_LENS4D_INTERNAL_BYTE_ORDER_H
