// Bit-exact digests of a skeleton lens and of a tet mesh, and heap "noise", shared by the
// determinism checks (test_skeleton_lens.cpp in process, skeleton_digest.cpp across processes).
#ifndef CGAL_LENS4D_TEST_SKELETON_DIGEST_H
#define CGAL_LENS4D_TEST_SKELETON_DIGEST_H

#include <CGAL_Lens4D/Skeleton_lens_3.h>
#include <CGAL_Lens4D/segmentation.h>

#include <cstdint>
#include <cstdio>
#include <cstring>
#include <memory>
#include <string>
#include <vector>

namespace segmentation_test {

/// FNV-1a: folds n bytes at p into the hash h.
inline void fnv1a(std::uint64_t& h, const void* p, std::size_t n) {
  const unsigned char* c = static_cast<const unsigned char*>(p);
  for (std::size_t i = 0; i < n; ++i) {
    h ^= c[i];
    h *= 1099511628211ull;
  }
}

/// Polylines, their point counts, every coordinate (FNV-1a of the bits) and d_m (hexfloat).
inline std::string skeleton_digest(const CGAL::Lens4D::Skeleton_lens_result& s) {
  std::uint64_t h = 1469598103934665603ull;
  auto add = [&](const void* p, std::size_t n) { fnv1a(h, p, n); };
  std::size_t points = 0;
  for (const auto& pl : s.lens.polylines()) {
    const std::uint64_t n = pl.size();
    add(&n, sizeof n);
    for (const auto& p : pl) {
      const double x[3] = {p[0], p[1], p[2]};
      add(x, sizeof x);
    }
    points += pl.size();
  }
  char buf[160];
  std::snprintf(buf, sizeof buf, "%zu polylines, %zu points, d_m %a mm, digest %016llx",
                s.lens.polylines().size(), points, s.lens.radius(), (unsigned long long)h);
  return buf;
}

/// Points, cells and labels of a tet mesh (FNV-1a of the bits).
inline std::string mesh_digest(const CGAL::Lens4D::Tetrahedral_mesh_3& m) {
  std::uint64_t h = 1469598103934665603ull;
  auto add = [&](const void* p, std::size_t n) { fnv1a(h, p, n); };
  for (const auto& p : m.points) {
    const double x[3] = {p[0], p[1], p[2]};
    add(x, sizeof x);
  }
  for (const auto& c : m.cells)
    for (const auto i : c) {
      const std::uint64_t j = i;
      add(&j, sizeof j);
    }
  for (const int l : m.labels)
    add(&l, sizeof l);
  char buf[160];
  std::snprintf(buf, sizeof buf, "%zu points, %zu cells, digest %016llx", m.points.size(),
                m.cells.size(), (unsigned long long)h);
  return buf;
}

/// Heap blocks of sizes and lifetimes that depend on `seed`, kept alive by the caller: what
/// follows is allocated on a heap laid out differently for each seed.
inline std::vector<std::unique_ptr<char[]>> heap_noise(int seed) {
  std::vector<std::unique_ptr<char[]>> keep;
  std::uint32_t x = 2463534242u + 7919u * std::uint32_t(seed);
  for (int i = 0; i < 200 * seed; ++i) {
    x ^= x << 13;
    x ^= x >> 17;
    x ^= x << 5;
    std::unique_ptr<char[]> b(new char[16 + x % 400]);
    std::memset(b.get(), 0, 16);
    if (x % 3) keep.push_back(std::move(b)); // the others leave holes
  }
  return keep;
}

} // namespace segmentation_test

#endif
