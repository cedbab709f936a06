// Copyright (c) 2026 CGAL_Lens4D developers.
// SPDX-License-Identifier: LGPL-3.0-or-later
//
// Private to the object lenses (object_lens*.cpp): the per-axis calibration's quadratic form.

#ifndef CGAL_LENS4D_SRC_SEGMENTATION_OBJECT_LENS_COMMON_H
#define CGAL_LENS4D_SRC_SEGMENTATION_OBJECT_LENS_COMMON_H

#include "segmentation_common.h"

#include <Eigen/Dense>

#include <cmath>
#include <string>
#include <vector>

namespace CGAL {
namespace Lens4D {
namespace internal {

/// Returns `w`, the axis weights of the lens named `lens`; throws `Error` (INVALID_PARAMETER)
/// unless the lens's mode allows them (`allowed`; `need` names that mode) and the three weights are
/// finite and > 0.
inline Eigen::Vector3d checked_axis_weights(const Eigen::Vector3d& w, const std::string& lens,
                                            bool allowed, const std::string& need) {
  if (!allowed) fail(Error_code::INVALID_PARAMETER, "the " + lens + "'s axis weights need " + need);
  for (int a = 0; a < 3; ++a)
    if (!(w[a] > 0) || !std::isfinite(w[a]))
      fail(Error_code::INVALID_PARAMETER, "the " + lens + "'s axis weights must be finite and > 0");
  return w;
}

/// "label ID" for the object of `ids` (ids joined by commas): the name of the object lenses
/// made from named parameters.
inline std::string object_lens_name(const std::vector<int>& ids) {
  std::string name = "label";
  for (std::size_t i = 0; i < ids.size(); ++i)
    name += (i ? "," : " ") + std::to_string(ids[i]);
  return name;
}

/// q(u) = sum_i w_i (u . e_i)^2 / max_i w_i for the unit direction u of `v`, e_i the columns of
/// `frame` (the object's moment axes).
inline double axis_form(const Eigen::Matrix3d& frame, const Eigen::Vector3d& w,
                        const Eigen::Vector3d& v) {
  const Eigen::Vector3d c = frame.transpose() * v.normalized();
  return c.cwiseProduct(c).dot(w) / w.maxCoeff();
}

} // namespace internal
} // namespace Lens4D
} // namespace CGAL

#endif
