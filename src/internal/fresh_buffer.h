// Copyright (c) 2026 CGAL_Lens4D developers.
// SPDX-License-Identifier: LGPL-3.0-or-later
//
// Internal: volume-sized buffers asked for on transparent huge pages (the resampler, the
// pictures' fields, the volume readers' decoded values).

#ifndef CGAL_LENS4D_SRC_INTERNAL_FRESH_BUFFER_H
#define CGAL_LENS4D_SRC_INTERNAL_FRESH_BUFFER_H

#ifdef __linux__
#include <sys/mman.h>
#endif

#include <cstdint>
#include <vector>

namespace CGAL {
namespace Lens4D {

namespace {

// Reserves room for n values in an empty vector; on Linux, asks for transparent huge pages on the
// new buffer before it is first written. A 56 MB volume is otherwise 14 000 page faults when it
// is first written, which on a virtual machine cost more than the pass that writes it (the
// default ch2 run spent a fifth of its time in them). Only a hint: nothing changes if the kernel
// does not take it, and memory already faulted in (a reused heap block) is unaffected.
// CGAL_LENS4D_NO_HUGE_PAGES turns it off.
template <typename T>
void reserve_fresh(std::vector<T>& v, std::size_t n) {
  v.clear();
  v.reserve(n);
#if defined(__linux__) && !defined(CGAL_LENS4D_NO_HUGE_PAGES)
  const std::uintptr_t huge = std::uintptr_t(2) << 20;
  const std::uintptr_t begin = (std::uintptr_t(v.data()) + huge - 1) & ~(huge - 1);
  const std::uintptr_t end = (std::uintptr_t(v.data() + n)) & ~(huge - 1);
  if (end > begin) madvise(reinterpret_cast<void*>(begin), end - begin, MADV_HUGEPAGE);
#endif
}

// v = n copies of x, in a fresh buffer (reserve_fresh).
template <typename T>
void assign_fresh(std::vector<T>& v, std::size_t n, const T& x) {
  reserve_fresh(v, n);
  v.assign(n, x);
}

} // namespace

} // namespace Lens4D
} // namespace CGAL

#endif // CGAL_LENS4D_SRC_INTERNAL_FRESH_BUFFER_H
