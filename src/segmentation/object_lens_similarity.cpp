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
                                                   const std::string& name,
                                                   double lift_height_factor)
    : lift_(std::move(lift)), world_to_voxel_(labels.world_to_voxel()), dims_(labels.dims),
      zoom_(zoom), rings_(rings), where_(centre), name_(name), lift_factor_(lift_height_factor) {
  if (!lift_) fail(Error_code::INVALID_PARAMETER, "the similarity lens needs a lift lens");
  if (!(zoom >= 1) || !std::isfinite(zoom))
    fail(Error_code::INVALID_PARAMETER, "the similarity lens's zoom must be finite and >= 1");
  if (rings < 0) fail(Error_code::INVALID_PARAMETER, "the similarity lens's rings must be >= 0");
  if (!(lift_height_factor >= 0) || !std::isfinite(lift_height_factor))
    fail(Error_code::INVALID_PARAMETER,
         "the similarity lens's lift height factor must be finite and >= 0");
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

namespace internal {

// s = cbrt(V) of object_magnification V, else M of magnification M, else cbrt(2); the lift is
// the objects' offset lens of band object_band_width (validated by read_segmentation_options).
Object_similarity_lens_3 make_object_similarity_lens(const Volume_3& labels,
                                                     const std::vector<int>& ids,
                                                     const Segmentation_options& s,
                                                     double magnification,
                                                     double plateau_fraction) {
  auto bad = [](const std::string& what) { fail(Error_code::INVALID_PARAMETER, what); };
  std::ostringstream v;
  v << magnification;
  if (magnification != -1 && (!(magnification >= 1) || !std::isfinite(magnification)))
    bad("named parameter magnification = " + v.str() + ": must be >= 1 (or omitted)");
  if (s.object_magnification > 0 && magnification != -1)
    bad("named parameters object_magnification and magnification = " + v.str() +
        ": give one (both set the similarity lens's zoom)");
  if (!(plateau_fraction > 0 && plateau_fraction < 1)) {
    std::ostringstream f;
    f << "named parameter plateau_fraction = " << plateau_fraction
      << ": must be in (0, 1) for the similarity lens's lift";
    bad(f.str());
  }
  const double zoom = s.object_magnification > 0 ? std::cbrt(s.object_magnification)
                      : magnification != -1      ? magnification
                                                 : std::cbrt(2.0);
  const std::string name = object_lens_name(ids);
  return Object_similarity_lens_3(
      labels, ids,
      std::make_shared<Object_offset_lens_3>(labels, ids, s.object_band_width, plateau_fraction),
      zoom, s.object_similarity_rings, Similarity_centre::FLATTENED, name,
      s.object_lift_height_factor);
}

} // namespace internal

} // namespace Lens4D
} // namespace CGAL
