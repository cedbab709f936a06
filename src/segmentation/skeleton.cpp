// Copyright (c) 2026 CGAL_Lens4D developers.
// SPDX-License-Identifier: LGPL-3.0-or-later
//
// The mean curvature flow skeleton (CGAL Surface_mesh_skeletonization): the package's only
// translation unit that includes it.

// Determinism. Mean_curvature_flow_skeletonization works on its own Polyhedron_3 (and a
// Delaunay_triangulation_3 for the poles) and orders work by handle, i.e. by address:
// `std::set<edge_descriptor>` of the edges to collapse, `std::set<vertex_descriptor>` in the
// degeneracy test, handle comparisons in the triangulation. With the default allocator these
// addresses depend on the heap's history, so the same surface gave different skeletons from one
// process (or one call) to the next (hippocampus: d_m 14-16 mm, 1 or 3 polylines). Every CGAL
// container of this translation unit therefore allocates through `Arena_allocator`: during a
// skeletonization its nodes come from one contiguous block, handed out in allocation order and
// recycled last-in first-out per size, so that addresses, hence all pointer orders, are a
// function of the input only. Outside a skeletonization (no arena active) it is plain
// ::operator new / delete. It must be defined before any CGAL header (CGAL/memory.h).

#include <cstddef>
#include <memory>
#include <new>
#include <utility>
#include <vector>

namespace CGAL {
namespace Lens4D {
namespace internal {
namespace {

class Arena {
public:
  explicit Arena(std::size_t bytes) : block_(bytes), used_(0) {}
  void* allocate(std::size_t bytes) {
    bytes = round(bytes);
    for (auto& f : free_)
      if (f.first == bytes && !f.second.empty()) {
        void* p = f.second.back();
        f.second.pop_back();
        return p;
      }
    if (bytes > block_.size() - used_) {
      // full: the heap, and the caller runs again with a larger arena (CGAL's containers are
      // not all exception safe, so no exception is thrown through them)
      overflowed_ = true;
      return ::operator new(bytes);
    }
    void* p = block_.data() + used_;
    used_ += bytes;
    return p;
  }
  bool owns(const void* p) const {
    const unsigned char* c = static_cast<const unsigned char*>(p);
    return c >= block_.data() && c < block_.data() + block_.size();
  }
  void deallocate(void* p, std::size_t bytes) {
    bytes = round(bytes);
    for (auto& f : free_)
      if (f.first == bytes) {
        f.second.push_back(p);
        return;
      }
    free_.emplace_back(bytes, std::vector<void*>(1, p));
  }
  bool overflowed() const { return overflowed_; }

private:
  static std::size_t round(std::size_t b) {
    const std::size_t a = alignof(std::max_align_t);
    return (b + a - 1) / a * a;
  }
  struct alignas(std::max_align_t) Unit {
    unsigned char c[alignof(std::max_align_t)];
  };
  // raw storage, max_align_t aligned, left uninitialised (pages never used cost nothing)
  struct Block {
    explicit Block(std::size_t bytes)
        : n((bytes + sizeof(Unit) - 1) / sizeof(Unit)), units(new Unit[n]) {}
    unsigned char* data() { return units[0].c; }
    const unsigned char* data() const { return units[0].c; }
    std::size_t size() const { return n * sizeof(Unit); }
    std::size_t n;
    std::unique_ptr<Unit[]> units;
  } block_;
  std::size_t used_;
  bool overflowed_ = false;
  std::vector<std::pair<std::size_t, std::vector<void*>>> free_;
};

Arena*& active_arena() {
  static thread_local Arena* a = nullptr;
  return a;
}

template <typename T>
struct Arena_allocator {
  typedef T value_type;
  template <typename U>
  struct rebind {
    typedef Arena_allocator<U> other;
  };
  Arena_allocator() noexcept {}
  template <typename U>
  Arena_allocator(const Arena_allocator<U>&) noexcept {}
  T* allocate(std::size_t n) {
    if (Arena* a = active_arena()) return static_cast<T*>(a->allocate(n * sizeof(T)));
    return static_cast<T*>(::operator new(n * sizeof(T)));
  }
  void deallocate(T* p, std::size_t n) noexcept {
    Arena* a = active_arena();
    if (a && a->owns(p))
      a->deallocate(p, n * sizeof(T));
    else
      ::operator delete(p);
  }
  template <typename U, typename... A>
  void construct(U* p, A&&... args) {
    ::new (static_cast<void*>(p)) U(std::forward<A>(args)...);
  }
  template <typename U>
  void destroy(U* p) {
    p->~U();
  }
  template <typename U>
  bool operator==(const Arena_allocator<U>&) const noexcept {
    return true;
  }
  template <typename U>
  bool operator!=(const Arena_allocator<U>&) const noexcept {
    return false;
  }
};

} // namespace
} // namespace internal
} // namespace Lens4D
} // namespace CGAL

#include "segmentation_internal.h"

#include <CGAL/Exact_predicates_exact_constructions_kernel.h>
#include <CGAL/Handle_for.h>
#include <CGAL/Random.h>
#include <CGAL/Simple_cartesian.h>
#include <CGAL/Surface_mesh.h>

// Only the containers of the skeletonization get the arena: number types (Handle_for, lazy
// kernel caches) can outlive a skeletonization and keep the default allocator.
#undef CGAL_ALLOCATOR
#define CGAL_ALLOCATOR(T) ::CGAL::Lens4D::internal::Arena_allocator<T>

// GCC 12 reports a false -Wmaybe-uninitialized inside Boost.Graph's adjacency_list copy, which
// split_graph_into_polylines makes (edge descriptors of a listS edge list): not our code.
#if defined(__GNUC__) && !defined(__clang__)
#pragma GCC diagnostic ignored "-Wmaybe-uninitialized"
#endif

#include <CGAL/Compact_container.h>
#include <CGAL/Mean_curvature_flow_skeletonization.h>
#include <CGAL/Polyhedron_3.h>
#include <CGAL/boost/graph/split_graph_into_polylines.h>

#include <string>
#include <type_traits>

namespace CGAL {
namespace Lens4D {
namespace internal {

namespace {

typedef CGAL::Simple_cartesian<double> K;
typedef CGAL::Surface_mesh<K::Point_3> Mesh;
typedef CGAL::Mean_curvature_flow_skeletonization<Mesh> Skeletonization;
typedef Skeletonization::Skeleton Skeleton;

struct Polyline_visitor {
  const Skeleton& g;
  std::vector<std::vector<Point_3>>& out;
  void start_new_polyline() { out.emplace_back(); }
  void add_node(boost::graph_traits<Skeleton>::vertex_descriptor v) {
    const K::Point_3& p = g[v].point;
    out.back().push_back(Point_3(p.x(), p.y(), p.z()));
  }
  void end_polyline() {
    if (out.back().size() < 2) out.pop_back();
  }
};

// The arena is active for the lifetime of a scope.
struct Arena_scope {
  explicit Arena_scope(Arena* a) : previous(active_arena()) { active_arena() = a; }
  ~Arena_scope() { active_arena() = previous; }
  Arena_scope(const Arena_scope&) = delete;
  Arena_scope& operator=(const Arena_scope&) = delete;
  Arena* previous;
};

// The containers whose handles the skeletonization orders must come from the arena.
static_assert(
    std::is_same<CGAL::Compact_container<int>::allocator_type, Arena_allocator<int>>::value,
    "CGAL/Compact_container.h was included before CGAL_ALLOCATOR was redefined");
static_assert(std::is_same<CGAL::Polyhedron_3<K>,
                           CGAL::Polyhedron_3<K, CGAL::Polyhedron_items_3, CGAL::HalfedgeDS_default,
                                              Arena_allocator<int>>>::value,
              "CGAL/Polyhedron_3.h was included before CGAL_ALLOCATOR was redefined");

} // namespace

std::vector<std::vector<Point_3>>
mcf_skeleton_polylines(const Triangle_surface_3& s, std::size_t* vertices, std::size_t* edges) {
  Mesh mesh;
  std::vector<Mesh::Vertex_index> vi;
  vi.reserve(s.points.size());
  for (const Point_3& p : s.points)
    vi.push_back(mesh.add_vertex(K::Point_3(p[0], p[1], p[2])));
  for (const auto& t : s.triangles)
    if (mesh.add_face(vi[t[0]], vi[t[1]], vi[t[2]]) == Mesh::null_face())
      throw Error(Error_code::INVALID_PARAMETER,
                  "the surface cannot be built as a manifold triangle mesh");
  std::vector<std::vector<Point_3>> polylines;
  // a first guess of the arena's size (about 400 bytes per surface element are used: hippocampus,
  // liver), doubled until the skeletonization fits; the run is then repeated: same input, same
  // result
  std::size_t bytes = 512 * (s.points.size() + s.triangles.size()) + (std::size_t(1) << 20);
  for (;;) {
    Arena arena(bytes);
    polylines.clear();
    try {
      const Arena_scope scope(&arena);
      const Seeded_default_random seeded(0);
      Skeleton skeleton;
      {
        Skeletonization mcs(mesh);
        // CGAL's defaults. The flow shortcuts bends (quarter torus, R/r = 4: 2.3 mm = 0.46 r
        // towards the bend's centre; w_M = 1.0 did not fix it): compute_skeleton() centres
        // the polylines afterwards (skeleton_lens.cpp, centre_polylines).
        mcs.contract_until_convergence();
        mcs.convert_to_skeleton(skeleton);
      }
      if (vertices) *vertices = boost::num_vertices(skeleton);
      if (edges) *edges = boost::num_edges(skeleton);
      Polyline_visitor visitor{skeleton, polylines};
      CGAL::split_graph_into_polylines(skeleton, visitor);
    } catch (const std::exception& e) {
      throw Error(Error_code::INVALID_LENS,
                  std::string("the mean curvature flow skeletonization failed: ") + e.what());
    }
    if (!arena.overflowed()) break;
    bytes *= 2;
  }
  return polylines;
}

} // namespace internal
} // namespace Lens4D
} // namespace CGAL
