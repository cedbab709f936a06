// Copyright (c) 2026 CGAL_Lens4D developers.
// SPDX-License-Identifier: LGPL-3.0-or-later
//
// Internal: a scope in which CGAL's default random generator is seeded (shared by the Mesh_3
// calls of the segmentation and solid areas and by the skeletonization).

#ifndef CGAL_LENS4D_INTERNAL_SEEDED_RANDOM_H
#define CGAL_LENS4D_INTERNAL_SEEDED_RANDOM_H

#include <CGAL/Random.h>

namespace CGAL {
namespace Lens4D {
namespace internal {

/// Seeds CGAL's default random generator (parts of Mesh_3 and of the skeletonization draw from
/// it) for a reproducible result, and gives the caller's generator back afterwards.
class Seeded_default_random {
public:
  explicit Seeded_default_random(unsigned int seed) : saved_(CGAL::get_default_random()) {
    CGAL::get_default_random() = CGAL::Random(seed);
  }
  ~Seeded_default_random() { CGAL::get_default_random() = saved_; }
  Seeded_default_random(const Seeded_default_random&) = delete;
  Seeded_default_random& operator=(const Seeded_default_random&) = delete;

private:
  CGAL::Random saved_;
};

} // namespace internal
} // namespace Lens4D
} // namespace CGAL

#endif
