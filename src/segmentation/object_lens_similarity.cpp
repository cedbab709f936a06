// Copyright (c) 2026 CGAL_Lens4D developers.
// SPDX-License-Identifier: LGPL-3.0-or-later
//
// The similarity lens of a segmented object (issue 13): a lift lens for the heights, and the
// harmonic transfer constrained to an exact similarity on the object's image.

#include "object_lens_common.h"

#include <CGAL_Lens4D/Object_lens_3.h>

#include <cmath>
#include <set>
#include <sstream>

namespace CGAL {
namespace Lens4D {

Object_similarity_lens_3::Object_similarity_lens_3(const Volume_3& labels,
                                                   const std::vector<int>& ids,
                                                   std::shared_ptr<const Lens_3> lift, double zoom,
                                                   int rings, Similarity_centre centre,
                                                   const std::string& name)
    : lift_(std::move(lift)), world_to_voxel_(labels.world_to_voxel()), dims_(labels.dims),
      zoom_(zoom), rings_(rings), where_(centre), name_(name) {
  if (!lift_) fail(Error_code::INVALID_PARAMETER, "the similarity lens needs a lift lens");
  if (!(zoom >= 1) || !std::isfinite(zoom))
    fail(Error_code::INVALID_PARAMETER, "the similarity lens's zoom must be finite and >= 1");
  if (rings < 0) fail(Error_code::INVALID_PARAMETER, "the similarity lens's rings must be >= 0");
  if (ids.empty()) fail(Error_code::INVALID_PARAMETER, "no label id given for the similarity lens");
  centroid_ = measure_object_moments(labels, ids).centroid; // throws for an absent label
  const std::set<int> want(ids.begin(), ids.end());
  auto mask = std::make_shared<std::vector<char>>(labels.data.size(), 0);
  for (std::size_t x = 0; x < labels.data.size(); ++x)
    (*mask)[x] = want.count(int(std::lround(labels.data[x]))) ? 1 : 0;
  mask_ = mask;
}

double Object_similarity_lens_3::normalized_distance(const Point_3& p) const {
  return lift_->normalized_distance(p);
}

double Object_similarity_lens_3::radius() const {
  return lift_->radius();
}

bool Object_similarity_lens_3::support_box(Point_3& lo, Point_3& hi) const {
  return lift_->support_box(lo, hi);
}

std::string Object_similarity_lens_3::description() const {
  std::ostringstream s;
  s << "object" << (name_.empty() ? "" : " " + name_) << ": similarity x" << zoom_ << " about "
    << str(centroid_) << ", " << rings_ << " ring(s), centre "
    << (where_ == Similarity_centre::REST ? "rest" : "flattened")
    << "; lift: " << lift_->description();
  return s.str();
}

Object_similarity_lens_3 Object_similarity_lens_3::with_zoom(double s) const {
  if (!(s >= 1) || !std::isfinite(s))
    fail(Error_code::INVALID_PARAMETER, "the similarity lens's zoom must be finite and >= 1");
  Object_similarity_lens_3 copy = *this;
  copy.zoom_ = s;
  return copy;
}

bool Object_similarity_lens_3::in_object(const Point_3& p) const {
  const Eigen::Vector3d u = (world_to_voxel_ * p.homogeneous()).head<3>();
  int q[3];
  for (int a = 0; a < 3; ++a) {
    if (!(u[a] > -0.5 && u[a] < dims_[a] - 0.5)) return false;
    q[a] = int(std::lround(u[a]));
  }
  return (*mask_)[q[0] + std::size_t(dims_[0]) * (q[1] + std::size_t(dims_[1]) * q[2])] != 0;
}

Point_3 Object_similarity_lens_3::output_centre(const Tetrahedral_mesh_3& mesh,
                                                const std::vector<Point_3>& flattened) const {
  if (where_ == Similarity_centre::REST) return centroid_;
  Point_3 shift = Point_3::Zero();
  std::size_t count = 0;
  for (std::size_t v = 0; v < mesh.points.size(); ++v)
    if (in_object(mesh.points[v])) {
      shift += flattened[v] - mesh.points[v];
      ++count;
    }
  return count ? Point_3(centroid_ + shift / double(count)) : centroid_;
}

// phi(v) = c + (p'(v) - c') / s on the vertices whose phi so defined is in the object, then on
// `rings_` rings of cells around them.
void Object_similarity_lens_3::texture_constraints(const Tetrahedral_mesh_3& mesh,
                                                   const std::vector<Point_3>& flattened,
                                                   std::vector<Index>& vertices,
                                                   std::vector<Point_3>& values) const {
  const std::size_t n = mesh.points.size();
  if (flattened.size() != n)
    fail(Error_code::INVALID_MESH, "the similarity lens needs one flattened position per vertex");
  const Point_3 c2 = output_centre(mesh, flattened);
  auto similarity = [&](Index v) -> Point_3 { return centroid_ + (flattened[v] - c2) / zoom_; };
  std::vector<char> on(n, 0);
  for (Index v = 0; v < n; ++v)
    on[v] = in_object(similarity(v));
  for (int r = 0; r < rings_; ++r) {
    std::vector<char> next = on;
    for (const Cell& c : mesh.cells)
      if (on[c[0]] || on[c[1]] || on[c[2]] || on[c[3]])
        for (Index v : c)
          next[v] = 1;
    on.swap(next);
  }
  for (Index v = 0; v < n; ++v)
    if (on[v]) {
      vertices.push_back(v);
      values.push_back(similarity(v));
    }
}

} // namespace Lens4D
} // namespace CGAL
