// Copyright (c) 2026 CGAL_Lens4D developers.
// SPDX-License-Identifier: LGPL-3.0-or-later
//
// The boundary surface of a labelled object and the skeleton lens made from it.

#include "segmentation_common.h"
#include "segmentation_internal.h"

#include <CGAL_Lens4D/Skeleton_lens_3.h>

#include <Eigen/Dense>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <iomanip>
#include <limits>
#include <map>
#include <ostream>
#include <set>
#include <sstream>

namespace CGAL {
namespace Lens4D {

// ---- object boundary ---------------------------------------------------------------------------

namespace internal {

namespace {

struct Object_mask {
  std::vector<unsigned char> in; // per voxel of the volume
  std::array<int, 3> lo{{0, 0, 0}}, hi{{-1, -1, -1}};
  std::size_t count = 0;
  Point_3 centroid = Point_3::Zero();
};

Object_mask object_mask(const Volume_3& labels, const std::vector<int>& ids) {
  check_volume(labels);
  if (ids.empty()) fail(Error_code::INVALID_PARAMETER, "no label id given for the object");
  for (int a = 0; a < 3; ++a)
    if (labels.dims[a] < 2)
      fail(Error_code::INVALID_PARAMETER, "the label volume needs at least 2 voxels on each axis");
  const std::set<int> want(ids.begin(), ids.end());
  std::map<int, std::size_t> count;
  Object_mask m;
  m.in.assign(labels.number_of_voxels(), 0);
  m.lo = labels.dims;
  Eigen::Vector3d sum = Eigen::Vector3d::Zero();
  for (int k = 0; k < labels.dims[2]; ++k)
    for (int j = 0; j < labels.dims[1]; ++j)
      for (int i = 0; i < labels.dims[0]; ++i) {
        const std::size_t idx = labels.index(i, j, k);
        const int l = int(std::lround(labels.data[idx]));
        if (!want.count(l)) continue;
        ++count[l];
        m.in[idx] = 1;
        ++m.count;
        sum += Eigen::Vector3d(i, j, k);
        const int c[3] = {i, j, k};
        for (int a = 0; a < 3; ++a) {
          m.lo[a] = std::min(m.lo[a], c[a]);
          m.hi[a] = std::max(m.hi[a], c[a]);
        }
      }
  for (int id : want)
    if (!count.count(id)) {
      std::ostringstream s;
      s << "label " << id << " is absent from the label volume (" << labels.dims[0] << "x"
        << labels.dims[1] << "x" << labels.dims[2] << " voxels)";
      fail(Error_code::INVALID_PARAMETER, s.str());
    }
  sum /= double(m.count);
  m.centroid = labels.world_of_voxel(sum[0], sum[1], sum[2]);
  return m;
}

// The object must have a voxel whose 6 neighbours are in it (a core one voxel thick at least).
void require_thick(const Volume_3& labels, const Object_mask& m) {
  const int nx = labels.dims[0], ny = labels.dims[1], nz = labels.dims[2];
  for (int k = std::max(1, m.lo[2]); k <= std::min(nz - 2, m.hi[2]); ++k)
    for (int j = std::max(1, m.lo[1]); j <= std::min(ny - 2, m.hi[1]); ++j)
      for (int i = std::max(1, m.lo[0]); i <= std::min(nx - 2, m.hi[0]); ++i) {
        const std::size_t x = labels.index(i, j, k);
        if (m.in[x] && m.in[x - 1] && m.in[x + 1] && m.in[x - nx] && m.in[x + nx] &&
            m.in[x - std::size_t(nx) * ny] && m.in[x + std::size_t(nx) * ny])
          return;
      }
  std::ostringstream s;
  s << "the object (" << m.count
    << " voxels) is too thin to mesh and skeletonize: no voxel has its 6 neighbours in it";
  fail(Error_code::INVALID_LENS, s.str());
}

Triangle_surface_3 boundary_of_mask(const Volume_3& labels, const Object_mask& m,
                                    const Segmentation_options& o, Boundary_statistics* stats) {
  require_thick(labels, m);
  Binary_box box;
  const int pad = 2;
  for (int a = 0; a < 3; ++a) {
    box.lo[a] = m.lo[a] - pad;
    box.n[a] = m.hi[a] - m.lo[a] + 1 + 2 * pad;
  }
  box.mask.assign(std::size_t(box.n[0]) * box.n[1] * box.n[2], 0);
  for (int k = 0; k < box.n[2]; ++k)
    for (int j = 0; j < box.n[1]; ++j)
      for (int i = 0; i < box.n[0]; ++i) {
        const int I = i + box.lo[0], J = j + box.lo[1], K = k + box.lo[2];
        if (I < 0 || J < 0 || K < 0 || I >= labels.dims[0] || J >= labels.dims[1] ||
            K >= labels.dims[2])
          continue;
        box.mask[std::size_t(i) + std::size_t(box.n[0]) * (j + std::size_t(box.n[1]) * k)] =
            m.in[labels.index(I, J, K)];
      }
  const Mesh_3_criteria c =
      resolve_mesh_3_criteria(o, mean_spacing(labels), object_boundary_criteria_defaults);
  Boundary_statistics st;
  Triangle_surface_3 surface = mesh_binary_boundary(labels, box, c, &st);
  st.object_voxels = m.count;
  if (stats) *stats = st;
  return surface;
}

} // namespace

Triangle_surface_3 extract_object_boundary(const Volume_3& labels, const std::vector<int>& ids,
                                           const Segmentation_options& o,
                                           Boundary_statistics* stats) {
  const Object_mask m = object_mask(labels, ids);
  return boundary_of_mask(labels, m, o, stats);
}

namespace {

// Volume and centroid enclosed by a closed outward surface.
std::pair<double, Point_3> enclosed_volume(const Triangle_surface_3& s) {
  double v = 0;
  Point_3 c = Point_3::Zero();
  for (const auto& t : s.triangles) {
    const Point_3 &a = s.points[t[0]], &b = s.points[t[1]], &d = s.points[t[2]];
    const double vt = a.dot(b.cross(d)) / 6.0;
    v += vt;
    c += vt * (a + b + d) / 4.0;
  }
  return {v, std::abs(v) > 0 ? Point_3(c / v) : Point_3(c)};
}

Skeleton_lens_result finish_lens(Triangle_surface_3 surface, Skeleton_3 skeleton,
                                 Skeleton_lens_statistics st, const std::vector<Point_3>& voxels,
                                 const Segmentation_options& o,
                                 std::chrono::steady_clock::time_point t0,
                                 const std::string& name) {
  const auto t1 = std::chrono::steady_clock::now();
  // a first lens with a provisional radius gives the distances; d_m follows
  double bmax = 0;
  {
    const Skeleton_lens_3 probe(skeleton.polylines, 1.0, st.object_centroid);
    for (const Point_3& p : surface.points)
      bmax = std::max(bmax, probe.distance(p));
    for (const Point_3& p : voxels)
      st.max_voxel_distance = std::max(st.max_voxel_distance, probe.distance(p));
  }
  st.max_boundary_distance = bmax;
  st.margin = o.lens_margin;
  st.d_m = std::max(bmax, st.max_voxel_distance) + o.lens_margin;
  if (!(st.d_m > 0))
    fail(Error_code::INVALID_LENS, "the object has no extent around its skeleton (d_m = 0)");
  Skeleton_lens_3 lens(skeleton.polylines, st.d_m, st.object_centroid, name);
  st.lens_seconds = seconds_since(t1);
  st.total_seconds = seconds_since(t0);
  if (o.progress)
    *o.progress << "[lens4d] skeleton lens " << std::fixed << std::setprecision(3)
                << st.total_seconds << " s  surface " << st.boundary.vertices << " v / "
                << st.boundary.faces << " f (" << st.boundary.dropped_faces
                << " faces dropped), skeleton " << st.skeleton.vertices << " v / "
                << st.skeleton.polylines << " polylines, d_m " << st.d_m << " mm" << std::endl;
  return Skeleton_lens_result{std::move(lens), st, std::move(surface), std::move(skeleton)};
}

} // namespace

Skeleton_lens_result make_skeleton_lens(const Volume_3& labels, const std::vector<int>& ids,
                                        const Segmentation_options& o) {
  const auto t0 = std::chrono::steady_clock::now();
  const Object_mask m = object_mask(labels, ids);
  Skeleton_lens_statistics st;
  Triangle_surface_3 surface = boundary_of_mask(labels, m, o, &st.boundary);
  Skeleton_3 skeleton =
      compute_skeleton(surface, o.extend_skeleton, &st.skeleton, o.centre_skeleton);
  st.object_centroid = m.centroid;
  st.object_volume =
      double(m.count) * std::abs(labels.voxel_to_world.topLeftCorner<3, 3>().determinant());
  std::vector<Point_3> voxels;
  voxels.reserve(m.count);
  for (int k = m.lo[2]; k <= m.hi[2]; ++k)
    for (int j = m.lo[1]; j <= m.hi[1]; ++j)
      for (int i = m.lo[0]; i <= m.hi[0]; ++i)
        if (m.in[labels.index(i, j, k)]) voxels.push_back(labels.world_of_voxel(i, j, k));
  std::ostringstream name;
  name << "label";
  for (std::size_t i = 0; i < ids.size(); ++i)
    name << (i == 0 ? " " : ",") << ids[i];
  return finish_lens(std::move(surface), std::move(skeleton), st, voxels, o, t0, name.str());
}

Skeleton_lens_result make_skeleton_lens(const Triangle_surface_3& surface,
                                        const Segmentation_options& o) {
  const auto t0 = std::chrono::steady_clock::now();
  Skeleton_lens_statistics st;
  Skeleton_3 skeleton =
      compute_skeleton(surface, o.extend_skeleton, &st.skeleton, o.centre_skeleton);
  st.boundary.vertices = surface.points.size();
  st.boundary.faces = surface.triangles.size();
  st.boundary.components = 1;
  const auto vc = enclosed_volume(surface);
  st.object_volume = std::abs(vc.first);
  st.object_centroid = vc.second;
  return finish_lens(surface, std::move(skeleton), st, {}, o, t0, "surface");
}

} // namespace internal

} // namespace Lens4D
} // namespace CGAL
