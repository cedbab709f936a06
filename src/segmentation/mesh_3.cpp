// Copyright (c) 2026 CGAL_Lens4D developers.
// SPDX-License-Identifier: LGPL-3.0-or-later
//
// Every CGAL Mesh_3 call of the package (one translation unit: it compiles in about a minute).
//
// Mesh_3 works in "scaled voxel space": the voxel (i, j, k) centre is at (i sx, j sy, k sz)
// (CGAL::Image_3 has no direction cosines); every point is then mapped to world mm by
// voxel_to_world * diag(1/sx, 1/sy, 1/sz), so criteria are in mm on any grid. The domains are
// given by functions (Labeled_mesh_domain_3's constructor from a function and a box) that do
// what create_labeled_image_mesh_domain does with an image (labellized trilinear interpolation),
// on our own arrays, without the ImageIO word-type dispatch.

#include "segmentation_internal.h"

#include <CGAL_Lens4D/interop/c3t3.h>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Labeled_mesh_domain_3.h>
#include <CGAL/Mesh_complex_3_in_triangulation_3.h>
#include <CGAL/Mesh_criteria_3.h>
#include <CGAL/Mesh_error_code.h>
#include <CGAL/Mesh_triangulation_3.h>
#include <CGAL/Polygon_mesh_processing/connected_components.h>
#include <CGAL/Random.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/facets_in_complex_3_to_triangle_mesh.h>
#include <CGAL/make_mesh_3.h>

#include <algorithm>
#include <chrono>
#include <cmath>

namespace CGAL {
namespace Lens4D {
namespace internal {

namespace {

typedef CGAL::Exact_predicates_inexact_constructions_kernel K;
typedef CGAL::Labeled_mesh_domain_3<K> Mesh_domain;
typedef CGAL::Mesh_triangulation_3<Mesh_domain, CGAL::Default, CGAL::Sequential_tag>::type Tr;
typedef CGAL::Mesh_complex_3_in_triangulation_3<Tr> C3t3;
typedef CGAL::Mesh_criteria_3<Tr> Mesh_criteria;
typedef CGAL::Surface_mesh<K::Point_3> Surface_mesh;

double seconds_since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

// Scaled voxel space -> world mm.
struct To_world {
  Eigen::Matrix3d L;
  Eigen::Vector3d t;
  explicit To_world(const Volume_3& g) {
    L = g.voxel_to_world.topLeftCorner<3, 3>() *
        Eigen::Vector3d(1.0 / g.spacing[0], 1.0 / g.spacing[1], 1.0 / g.spacing[2]).asDiagonal();
    t = g.voxel_to_world.block<3, 1>(0, 3);
  }
  Point_3 operator()(const K::Point_3& p) const {
    return L * Eigen::Vector3d(p.x(), p.y(), p.z()) + t;
  }
};

Mesh_criteria make_criteria(const Mesh_3_criteria& c) {
  namespace p = CGAL::parameters;
  if (c.cell_size > 0)
    return Mesh_criteria(p::facet_angle = c.facet_angle, p::facet_size = c.facet_size,
                         p::facet_distance = c.facet_distance,
                         p::cell_radius_edge_ratio = c.cell_radius_edge_ratio,
                         p::cell_size = c.cell_size);
  return Mesh_criteria(p::facet_angle = c.facet_angle, p::facet_size = c.facet_size,
                       p::facet_distance = c.facet_distance);
}

// The trilinear interpolation of a binary box, thresholded at 1/2: 1 inside, 0 outside.
struct Binary_function {
  const Binary_box* box;
  double sx, sy, sz;
  int operator()(const K::Point_3& p) const {
    const double u = p.x() / sx - box->lo[0], v = p.y() / sy - box->lo[1],
                 w = p.z() / sz - box->lo[2];
    const int nx = box->n[0], ny = box->n[1], nz = box->n[2];
    if (!(u >= 0 && v >= 0 && w >= 0 && u <= nx - 1 && v <= ny - 1 && w <= nz - 1)) return 0;
    const int i = std::min(int(u), nx - 2), j = std::min(int(v), ny - 2),
              k = std::min(int(w), nz - 2);
    const double fx = u - i, fy = v - j, fz = w - k;
    const unsigned char* m = box->mask.data();
    const std::size_t sxy = std::size_t(nx) * ny;
    const std::size_t o = std::size_t(i) + std::size_t(nx) * j + sxy * k;
    auto at = [&](std::size_t off) { return double(m[o + off]); };
    const double c00 = (1 - fx) * at(0) + fx * at(1);
    const double c10 = (1 - fx) * at(nx) + fx * at(nx + 1);
    const double c01 = (1 - fx) * at(sxy) + fx * at(sxy + 1);
    const double c11 = (1 - fx) * at(sxy + nx) + fx * at(sxy + nx + 1);
    const double val = (1 - fz) * ((1 - fy) * c00 + fy * c10) + fz * ((1 - fy) * c01 + fy * c11);
    // not 1/2: where two voxels touch along an edge only (a face with the diagonal pattern
    // 1 0 / 0 1), the bilinear saddle value is exactly 1/2 and the iso-surface 1/2 has a
    // singular point there, which Mesh_3's manifold refinement chases forever
    return val > kIso ? 1 : 0;
  }
  static constexpr double kIso = 0.4;
};

// Labellized trilinear interpolation (as CGAL::Image_3::labellized_trilinear_interpolation):
// the label whose indicator has the largest trilinear interpolation; 0 outside the grid.
struct Label_function {
  const std::uint16_t* index;
  int nx, ny, nz;
  double sx, sy, sz;
  int operator()(const K::Point_3& p) const {
    const double u = p.x() / sx, v = p.y() / sy, w = p.z() / sz;
    const double e = 1e-9;
    if (!(u >= -e && v >= -e && w >= -e && u <= nx - 1 + e && v <= ny - 1 + e && w <= nz - 1 + e))
      return 0;
    const int i = std::max(0, std::min(int(u), nx - 2)), j = std::max(0, std::min(int(v), ny - 2)),
              k = std::max(0, std::min(int(w), nz - 2));
    const double fx = std::min(1.0, std::max(0.0, u - i)), fy = std::min(1.0, std::max(0.0, v - j)),
                 fz = std::min(1.0, std::max(0.0, w - k));
    const std::size_t sxy = std::size_t(nx) * ny;
    const std::size_t o = std::size_t(i) + std::size_t(nx) * j + sxy * k;
    std::uint16_t lab[8];
    double wt[8];
    int n = 0;
    for (int c = 0; c < 8; ++c) {
      const int dx = c & 1, dy = (c >> 1) & 1, dz = (c >> 2) & 1;
      const std::uint16_t l = index[o + dx + std::size_t(nx) * dy + sxy * dz];
      const double wc = (dx ? fx : 1 - fx) * (dy ? fy : 1 - fy) * (dz ? fz : 1 - fz);
      int m = 0;
      while (m < n && lab[m] != l)
        ++m;
      if (m == n) {
        lab[n] = l;
        wt[n++] = 0;
      }
      wt[m] += wc;
    }
    int best = 0;
    for (int m = 1; m < n; ++m)
      if (wt[m] > wt[best]) best = m;
    return int(lab[best]);
  }
};

} // namespace

Triangle_surface_3 mesh_binary_boundary(const Volume_3& grid, const Binary_box& box,
                                        const Mesh_3_criteria& c, Boundary_statistics* stats) {
  const auto t0 = std::chrono::steady_clock::now();
  const double sx = grid.spacing[0], sy = grid.spacing[1], sz = grid.spacing[2];
  const Binary_function f{&box, sx, sy, sz};
  const CGAL::Bbox_3 bbox(box.lo[0] * sx, box.lo[1] * sy, box.lo[2] * sz,
                          (box.lo[0] + box.n[0] - 1) * sx, (box.lo[1] + box.n[1] - 1) * sy,
                          (box.lo[2] + box.n[2] - 1) * sz);
  CGAL::Random rng(c.seed);
  const Seeded_default_random seeded(c.seed); // parts of Mesh_3 draw from it: reproducible
  Mesh_domain domain(Mesh_domain::Fct(f), bbox, 1e-4, CGAL::Null_subdomain_index(), &rng);
  const Mesh_criteria criteria = make_criteria(c);
  namespace p = CGAL::parameters;
  // a bound on the refinement: a surface this fine would take many times the object's voxels
  std::size_t voxels = 0;
  for (unsigned char v : box.mask)
    voxels += v;
  const std::size_t cap = std::max<std::size_t>(50000, 20 * voxels);
  CGAL::Mesh_error_code err = CGAL::CGAL_MESH_3_NO_ERROR;
  const C3t3 c3t3 = CGAL::make_mesh_3<C3t3>(
      domain, criteria, p::no_perturb(), p::no_exude(), p::manifold(),
      p::mesh_3_options(p::maximal_number_of_vertices = cap, p::pointer_to_error_code = &err));
  if (err != CGAL::CGAL_MESH_3_NO_ERROR)
    throw Error(Error_code::INVALID_LENS,
                "Mesh_3 did not reach a manifold boundary surface of the object within " +
                    std::to_string(cap) + " vertices (facet criteria too fine for the object?)");
  if (c3t3.number_of_facets_in_complex() == 0)
    throw Error(Error_code::INVALID_LENS,
                "Mesh_3 found no boundary surface of the object (too thin or too small)");
  Surface_mesh sm;
  CGAL::facets_in_complex_3_to_triangle_mesh(c3t3, sm);
  const std::size_t v_all = sm.number_of_vertices(), f_all = sm.number_of_faces();
  namespace PMP = CGAL::Polygon_mesh_processing;
  auto fcc = sm.add_property_map<Surface_mesh::Face_index, std::size_t>("f:lens4d_cc").first;
  const std::size_t components = PMP::connected_components(sm, fcc);
  sm.remove_property_map(fcc);
  if (components > 1) {
    PMP::keep_largest_connected_components(sm, 1);
    sm.collect_garbage();
  }
  Triangle_surface_3 s;
  const To_world to_world(grid);
  s.points.reserve(sm.number_of_vertices());
  for (Surface_mesh::Vertex_index v : sm.vertices())
    s.points.push_back(to_world(sm.point(v)));
  s.triangles.reserve(sm.number_of_faces());
  for (Surface_mesh::Face_index fi : sm.faces()) {
    std::array<Index, 3> t;
    int k = 0;
    for (Surface_mesh::Vertex_index v : CGAL::vertices_around_face(sm.halfedge(fi), sm))
      if (k < 3) t[k++] = Index(v.idx());
    if (k == 3) s.triangles.push_back(t);
  }
  // orient outwards: positive enclosed volume
  double vol = 0;
  for (const auto& t : s.triangles)
    vol += s.points[t[0]].dot(s.points[t[1]].cross(s.points[t[2]]));
  if (vol < 0)
    for (auto& t : s.triangles)
      std::swap(t[1], t[2]);
  if (stats) {
    stats->vertices = s.points.size();
    stats->faces = s.triangles.size();
    stats->components = components;
    stats->dropped_vertices = v_all - s.points.size();
    stats->dropped_faces = f_all - s.triangles.size();
    stats->seconds = seconds_since(t0);
  }
  return s;
}

Tetrahedral_mesh_3 mesh_labeled_image(const Volume_3& grid, const std::vector<std::uint16_t>& index,
                                      const std::vector<int>& index_label, const Mesh_3_criteria& c,
                                      Labeled_mesh_statistics* stats) {
  const auto t0 = std::chrono::steady_clock::now();
  const double sx = grid.spacing[0], sy = grid.spacing[1], sz = grid.spacing[2];
  const int nx = grid.dims[0], ny = grid.dims[1], nz = grid.dims[2];
  const Label_function f{index.data(), nx, ny, nz, sx, sy, sz};
  const CGAL::Bbox_3 bbox(-sx, -sy, -sz, nx * sx, ny * sy, nz * sz);
  CGAL::Random rng(c.seed);
  const Seeded_default_random seeded(c.seed); // parts of Mesh_3 draw from it: reproducible
  Mesh_domain domain(Mesh_domain::Fct(f), bbox, 1e-4, CGAL::Null_subdomain_index(), &rng);
  const Mesh_criteria criteria = make_criteria(c);
  namespace p = CGAL::parameters;
  // Mesh_3's default perturbation and exudation stop after as long as the refinement took: a
  // wall-clock limit, so the mesh depended on the machine's load (liver: 100177-100329 cells
  // from one run to the next). Without time limit both are deterministic; the exudation then
  // runs to a sliver bound of 25 degrees (liver: 1.4 s, as the time-limited one; bound 0 takes
  // 8 s).
  const C3t3 c3t3 = CGAL::make_mesh_3<C3t3>(domain, criteria, p::perturb(p::time_limit = 0),
                                            p::exude(p::time_limit = 0, p::sliver_bound = 25));
  const double mesh_seconds = seconds_since(t0);
  const auto t1 = std::chrono::steady_clock::now();
  if (c3t3.number_of_cells_in_complex() == 0)
    throw Error(Error_code::INVALID_MESH, "Mesh_3 made no cell of the labelled volume");

  std::size_t flipped = 0;
  const auto label_of = [&index_label](int sd) {
    return sd >= 0 && std::size_t(sd) < index_label.size() ? index_label[sd] : sd;
  };
  Tetrahedral_mesh_3 m =
      make_tetrahedral_mesh_from_c3t3(c3t3, parameters::point_transform(To_world(grid))
                                                .subdomain_to_label(label_of)
                                                .flipped_cell_count(&flipped));
  if (stats) {
    stats->vertices = m.points.size();
    stats->cells = m.cells.size();
    stats->facets = c3t3.number_of_facets_in_complex();
    stats->flipped_cells = flipped;
    stats->seconds = mesh_seconds;
    stats->conversion_seconds = seconds_since(t1);
  }
  return m;
}

} // namespace internal
} // namespace Lens4D
} // namespace CGAL
