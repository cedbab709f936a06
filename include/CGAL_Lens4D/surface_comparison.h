// Copyright (c) 2026 CGAL_Lens4D developers.
// SPDX-License-Identifier: LGPL-3.0-or-later
//
// What the polycube lens is compared with on the same surface at the same focus zoom.

#ifndef CGAL_LENS4D_SURFACE_COMPARISON_H
#define CGAL_LENS4D_SURFACE_COMPARISON_H

#include <CGAL_Lens4D/surface_lens.h>

namespace CGAL {
namespace Lens4D {} // namespace Lens4D
} // namespace CGAL

#endif
