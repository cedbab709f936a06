// Copyright (c) 2026 CGAL_Lens4D developers.
// SPDX-License-Identifier: LGPL-3.0-or-later
//
// The mean curvature flow skeleton (CGAL Surface_mesh_skeletonization): the package's only
// translation unit that includes it.

#include "segmentation_internal.h"

// GCC 12 reports a false -Wmaybe-uninitialized inside Boost.Graph's adjacency_list copy, which
// split_graph_into_polylines makes (edge descriptors of a listS edge list): not our code.
#if defined(__GNUC__) && !defined(__clang__)
#pragma GCC diagnostic ignored "-Wmaybe-uninitialized"
#endif

#include <CGAL/Mean_curvature_flow_skeletonization.h>
#include <CGAL/Simple_cartesian.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/boost/graph/split_graph_into_polylines.h>

#include <string>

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
  Skeleton skeleton;
  try {
    Skeletonization mcs(mesh);
    // CGAL's defaults. Known limitation: the flow shortcuts bends (quarter torus, R/r = 4:
    // 2.3 mm = 0.46 r towards the bend's centre); w_M = 1.0 did not fix it (tried).
    mcs.contract_until_convergence();
    mcs.convert_to_skeleton(skeleton);
  } catch (const std::exception& e) {
    throw Error(Error_code::INVALID_LENS,
                std::string("the mean curvature flow skeletonization failed: ") + e.what());
  }
  if (vertices) *vertices = boost::num_vertices(skeleton);
  if (edges) *edges = boost::num_edges(skeleton);
  std::vector<std::vector<Point_3>> polylines;
  Polyline_visitor visitor{skeleton, polylines};
  CGAL::split_graph_into_polylines(skeleton, visitor);
  return polylines;
}

} // namespace internal
} // namespace Lens4D
} // namespace CGAL
