// Copyright (c) 2026 CGAL_Lens4D developers.
// SPDX-License-Identifier: LGPL-3.0-or-later
//
// The zoom of a region of a volume under a deformation, measured from the deformation alone
// (an object of a label volume, or any predicate on world positions).

#ifndef CGAL_LENS4D_REGION_MAGNIFICATION_H
#define CGAL_LENS4D_REGION_MAGNIFICATION_H

#include <CGAL_Lens4D/Deformation_3.h>
#include <CGAL_Lens4D/Volume_3.h>

#include <functional>
#include <vector>

/// \file
/// \ingroup PkgLens4DSegmentation
/// \brief The zoom of a region of a volume under a deformation, measured from the deformation alone
/// (an object of a label volume, or any predicate on world positions).

namespace CGAL {
namespace Lens4D {
/// \addtogroup PkgLens4DSegmentation
/// @{

/// The zoom of a region of the texture (the input volume): the region R is given by a predicate
/// on world positions; `input_volume` = |R| and `output_volume` = |image of R in the output|,
/// both in mm^3, integrated cell by cell over the deformation with n^3 sample points per cell
/// (barycentric grid, n = `samples_per_axis`). `linear()` = (output / input)^(1/3): the mean
/// linear magnification of the region.
struct Region_magnification {
  double input_volume = 0, output_volume = 0;
  std::size_t cells = 0; ///< cells with at least one sample in R
  double volume_ratio() const { return input_volume > 0 ? output_volume / input_volume : 0.0; }
  double linear() const;
};

/// See `Region_magnification`. Throws `Error` (INVALID_PARAMETER) for samples_per_axis < 1,
/// (INVALID_MESH) for an empty deformation.
Region_magnification measure_region_magnification(const Deformation_3& d,
                                                  const std::function<bool(const Point_3&)>& inside,
                                                  int samples_per_axis = 4);

/// The region of the voxels of `labels` (nearest voxel) whose value is one of `label_ids`.
Region_magnification measure_object_magnification(const Deformation_3& d, const Volume_3& labels,
                                                  const std::vector<int>& label_ids,
                                                  int samples_per_axis = 4);

/// The number of voxels of `labels` whose value is one of `label_ids`.
std::size_t count_label_voxels(const Volume_3& labels, const std::vector<int>& label_ids);


/// \var Region_magnification::input_volume
/// |R|, mm^3.
/// \var Region_magnification::output_volume
/// |image of R|, mm^3.
/// \var Region_magnification::volume_ratio
/// Output / input volume (0 for an empty region).
/// \var Region_magnification::linear
/// (output / input)^(1/3): the mean linear magnification.
/// @}
} // namespace Lens4D
} // namespace CGAL

#endif
