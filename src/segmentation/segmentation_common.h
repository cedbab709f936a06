// Copyright (c) 2026 CGAL_Lens4D developers.
// SPDX-License-Identifier: LGPL-3.0-or-later
//
// Private to src/segmentation/: the helpers its files share, named once for all of them.

#ifndef CGAL_LENS4D_SRC_SEGMENTATION_COMMON_H
#define CGAL_LENS4D_SRC_SEGMENTATION_COMMON_H

#include "../internal/common.h"

namespace CGAL {
namespace Lens4D {

using internal::fail;
using internal::seconds_since;
using internal::str;

} // namespace Lens4D
} // namespace CGAL

#endif
