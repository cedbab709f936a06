// Copyright (c) 2026 CGAL_Lens4D developers.
// SPDX-License-Identifier: LGPL-3.0-or-later
//
// CGAL Mesh_3 on the polyhedral domain of a closed surface: the only file of src/solid/ that
// includes Mesh_3 (compile time, DESIGN.md 4).

#include "solid_internal.h"

#include <CGAL_Lens4D/internal/seeded_random.h>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Mesh_complex_3_in_triangulation_3.h>
#include <CGAL/Mesh_criteria_3.h>
#include <CGAL/Mesh_triangulation_3.h>
#include <CGAL/Polyhedral_mesh_domain_3.h>
#include <CGAL/Random.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/make_mesh_3.h>

#include <unordered_map>

namespace CGAL {
namespace Lens4D {
namespace internal {
namespace {

typedef CGAL::Exact_predicates_inexact_constructions_kernel K;
typedef CGAL::Surface_mesh<K::Point_3> Surface;
typedef CGAL::Polyhedral_mesh_domain_3<Surface, K> Mesh_domain;
typedef CGAL::Mesh_triangulation_3<Mesh_domain, CGAL::Default, CGAL::Sequential_tag>::type Tr;
typedef CGAL::Mesh_complex_3_in_triangulation_3<Tr> C3t3;
typedef CGAL::Mesh_criteria_3<Tr> Mesh_criteria;

} // namespace

Raw_tetrahedra mesh_3_tetrahedralize(const Triangle_surface_3& s, const Solid_mesh_options& o) {
  Surface sm;
  std::vector<Surface::Vertex_index> v;
  for (const Point_3& p : s.points)
    v.push_back(sm.add_vertex(K::Point_3(p[0], p[1], p[2])));
  for (const auto& t : s.triangles)
    sm.add_face(v[t[0]], v[t[1]], v[t[2]]);
  CGAL::Random rng(o.random_seed);
  const Seeded_default_random seeded(o.random_seed); // parts of Mesh_3 draw from it
  Mesh_domain domain(sm, &rng);
  namespace p = CGAL::parameters;
  const Mesh_criteria criteria(p::facet_angle = o.facet_angle, p::facet_size = o.facet_size,
                               p::facet_distance = o.facet_distance,
                               p::cell_radius_edge_ratio = o.radius_edge_ratio,
                               p::cell_size = o.cell_size);
  // Without time limits the perturbation and the exudation are deterministic (see the
  // segmentation area: with the default limits the mesh depended on the machine's load).
  const C3t3 c3t3 = CGAL::make_mesh_3<C3t3>(domain, criteria, p::perturb(p::time_limit = 0),
                                            p::exude(p::time_limit = 0, p::sliver_bound = 25));
  if (c3t3.number_of_cells_in_complex() == 0)
    throw Error(Error_code::MESHER_FAILED, "Mesh_3 made no cell of the closed surface");
  Raw_tetrahedra r;
  const Tr& tr = c3t3.triangulation();
  const auto cp = tr.geom_traits().construct_point_3_object();
  std::unordered_map<Tr::Vertex_handle, Index> index;
  for (auto it = c3t3.cells_in_complex_begin(); it != c3t3.cells_in_complex_end(); ++it) {
    Cell cell;
    for (int k = 0; k < 4; ++k) {
      const Tr::Vertex_handle vh = it->vertex(k);
      auto vit = index.find(vh);
      if (vit == index.end()) {
        vit = index.emplace(vh, Index(r.points.size())).first;
        const K::Point_3 q = cp(vh->point());
        r.points.push_back(Point_3(q.x(), q.y(), q.z()));
      }
      cell[k] = vit->second;
    }
    r.cells.push_back(cell);
  }
  return r;
}

} // namespace internal
} // namespace Lens4D
} // namespace CGAL
