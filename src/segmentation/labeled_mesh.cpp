// Copyright (c) 2026 CGAL_Lens4D developers.
// SPDX-License-Identifier: LGPL-3.0-or-later
//
// Mesh_3 meshes of labelled volumes: criteria, set-up and the checks of the conversion.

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

namespace internal {

// ---- Mesh_3 meshes of labelled volumes ---------------------------------------------------------

Mesh_3_criteria resolve_mesh_3_criteria(const Segmentation_options& o, double spacing,
                                        const Mesh_3_criteria_defaults& d) {
  auto given_or = [](double v, double fallback) { return v > 0 ? v : fallback; };
  Mesh_3_criteria c;
  c.facet_angle = given_or(o.facet_angle, d.facet_angle);
  c.facet_size = given_or(o.facet_size, d.facet_size * spacing);
  c.facet_distance = given_or(o.facet_distance, d.facet_distance * spacing);
  c.cell_size = d.surface_only ? 0.0 : given_or(o.cell_size, d.cell_size * spacing);
  c.cell_radius_edge_ratio = given_or(o.cell_radius_edge_ratio, d.cell_radius_edge_ratio);
  c.seed = o.random_seed;
  return c;
}

Labeled_tetrahedral_mesh make_labeled_tetrahedral_mesh(const Volume_3& labels,
                                                       const Segmentation_options& o) {
  check_volume(labels);
  for (int a = 0; a < 3; ++a)
    if (labels.dims[a] < 2)
      fail(Error_code::INVALID_PARAMETER, "the label volume needs at least 2 voxels on each axis");
  std::set<int> present;
  for (double v : labels.data) {
    const double r = std::round(v);
    if (std::abs(v - r) > 1e-6 || std::abs(r) > 1e9)
      fail(Error_code::INVALID_PARAMETER,
           "the label volume has a non-integer value; it is not a label image");
    present.insert(int(r));
  }
  present.erase(0);
  std::vector<int> keep;
  if (o.mesh_label_ids.empty())
    keep.assign(present.begin(), present.end());
  else {
    const std::set<int> want(o.mesh_label_ids.begin(), o.mesh_label_ids.end());
    for (int id : want) {
      if (id != 0 && !present.count(id))
        fail(Error_code::INVALID_PARAMETER,
             "label " + std::to_string(id) + " (mesh_label_ids) is absent from the label volume");
      if (id != 0) keep.push_back(id);
    }
  }
  if (keep.empty() && !o.mesh_background)
    fail(Error_code::INVALID_PARAMETER, "no label to mesh (the volume has only label 0 and "
                                        "mesh_background is false)");
  const int first = o.mesh_background ? 2 : 1;
  if (keep.size() + first > 65535)
    fail(Error_code::INVALID_PARAMETER, "too many labels to mesh (more than 65533)");
  std::map<int, std::uint16_t> to_index;
  std::vector<int> index_label(keep.size() + first, 0);
  for (std::size_t i = 0; i < keep.size(); ++i) {
    to_index[keep[i]] = std::uint16_t(i + first);
    index_label[i + first] = keep[i];
  }
  std::vector<std::uint16_t> index(labels.number_of_voxels());
  const std::uint16_t bg = o.mesh_background ? 1 : 0;
  for (std::size_t i = 0; i < index.size(); ++i) {
    auto it = to_index.find(int(std::lround(labels.data[i])));
    index[i] = it == to_index.end() ? bg : it->second;
  }
  const Mesh_3_criteria c =
      resolve_mesh_3_criteria(o, mean_spacing(labels), labeled_mesh_criteria_defaults);
  Labeled_tetrahedral_mesh r;
  r.mesh = mesh_labeled_image(labels, index, index_label, c, &r.statistics);
  std::map<int, std::size_t> used;
  for (int l : r.mesh.labels)
    ++used[l];
  for (const auto& lc : used) {
    r.statistics.labels.push_back(lc.first);
    r.statistics.cells_per_label.push_back(lc.second);
  }
  r.statistics.criteria = Labeled_mesh_criteria{c.facet_angle, c.facet_size, c.facet_distance,
                                                c.cell_size, c.cell_radius_edge_ratio};
  // voxel centres covered by no cell
  const Deformation_3 id = make_deformation(labels, r.mesh, nullptr);
  const std::size_t covered = for_each_deformed_voxel(id, [](std::size_t, int, const Point_3&) {});
  r.statistics.outside_voxels = labels.number_of_voxels() - covered;
  if (o.progress)
    *o.progress << "[lens4d] mesh_3      " << std::fixed << std::setprecision(3)
                << r.statistics.seconds << " s  " << r.statistics.vertices << " vertices, "
                << r.statistics.cells << " cells, " << r.statistics.labels.size() << " labels, "
                << r.statistics.outside_voxels << " voxels in no cell" << std::endl;
  return r;
}

} // namespace internal

bool Skeleton_lens_3::support_box(Point_3& lo, Point_3& hi) const {
  lo = Point_3::Constant(std::numeric_limits<double>::infinity());
  hi = -lo;
  for (const auto& line : polylines())
    for (const Point_3& p : line) {
      lo = lo.cwiseMin(p);
      hi = hi.cwiseMax(p);
    }
  if (!(lo[0] <= hi[0])) return false;
  lo -= Point_3::Constant(dm_);
  hi += Point_3::Constant(dm_);
  return true;
}

} // namespace Lens4D
} // namespace CGAL
