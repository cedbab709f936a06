// Copyright (c) 2026 CGAL_Lens4D developers.
// SPDX-License-Identifier: LGPL-3.0-or-later
//
// The gauge lens of a segmented object: a lens whose level sets are scaled copies of the object
// about its centre, so that the object, on the flat top of a plateau profile, grows as a scaled
// copy of itself instead of getting fatter around a skeleton.
//
// For a point p = c + t u (u a unit direction from the object's centre c), R(u) is the distance
// from c to the object's farthest boundary point along u (the object's star hull about c when it
// is not star-shaped), sampled on a cube map of directions and interpolated bilinearly. The gauge
// g(p) = t / R(u) is 0 at c, 1 on the object's boundary, and its level set g = s is the object
// scaled by s about c. With support scale k > 1 and core fraction f (the plateau fraction of the
// profile), the normalized distance is
//   d = f g                              for g <= 1 (the object: the profile's flat top),
//   d = f + (1 - f) (t - R(u)) / w(u)    for g >  1 (the fall-off, of width w(u) along u),
// w(u) = (k - 1) R(u)^(1 - b) Rm^b, Rm the mean of R: with the fall-off exponent b = 0 (default)
// w = (k - 1) R(u) and the lens border is the object scaled by k (every level set is a scaled
// copy); with b = 1 the fall-off has the same width (k - 1) Rm in every direction; b > 1 makes it
// narrower (steeper) where the object is longer.
// Several objects are several lenses (max of their heights), as for skeleton lenses.

#ifndef CGAL_LENS4D_OBJECT_LENS_3_H
#define CGAL_LENS4D_OBJECT_LENS_3_H

#include <CGAL_Lens4D/Lens_3.h>
#include <CGAL_Lens4D/Deformation_3.h>
#include <CGAL_Lens4D/Volume_3.h>
#include <CGAL_Lens4D/internal/parameter_list.h>
#include <CGAL_Lens4D/internal/segmentation_options.h>
#include <CGAL_Lens4D/named_parameters.h>
#include <CGAL_Lens4D/texture_transfer.h>

#include <Eigen/Dense>

#include <array>

#include <functional>
#include <memory>
#include <string>
#include <vector>

/// \file
/// \ingroup PkgLens4DSegmentation
/// \brief The gauge lens of a segmented object: level sets are scaled copies of the object about
/// its centre, so the object grows as a scaled copy of itself.

namespace CGAL {
namespace Lens4D {
/// \addtogroup PkgLens4DSegmentation
/// @{

/// The gauge lens of a segmented object (see the file comment).
class Object_lens_3 : public Lens_3 {
public:
  /// The lens of the voxels of `labels` (world mm, nearest voxel) whose value is one of
  /// `label_ids`. `support_scale` k > 1: the lens border is the object scaled by k about its
  /// centre; `core_fraction` f in (0, 1): the normalized distance of the object's boundary (the
  /// plateau fraction of the profile, so that the flat top is the object); `directions`: cube-map
  /// nodes per face edge (>= 3). The centre is the voxels' centroid, or, when that is outside the
  /// object, the object voxel nearest to it. Throws `Error` (INVALID_PARAMETER) for an absent
  /// label or a parameter out of range.
  /// `falloff_exponent` b in [0, 4]: see the file comment. `core_margin` (mm, >= 0) is added to
  /// R(u): the flat top reaches that far beyond the object, so that the mesh cells straddling the
  /// object's boundary are on it too. `axial_slope` a in [0, 1): the flat top becomes a ridge,
  /// the relative height 1 - a |s| (s: the position along the object's longest moment axis over
  /// its moment semi-axis), for the plateau profile of fraction f only (the normalized distance is
  /// then the profile's inverse of the height wanted), so that the object's long axis is stretched
  /// in 4D too.
  /// `height_exponent` beta in [0, 2] (0: off; not with an axial slope): the shape-keeping mode,
  /// for the plateau profile of fraction f only (the normalized distance is the profile's inverse
  /// of the height wanted). The relative height on the object's boundary along u is
  /// (R(u) / Rmax)^beta, so that with beta = 1 the lift along every direction is the same profile
  /// scaled by R(u): a thin direction gets a lower drop, and the harmonic transfer compresses the
  /// texture by the same factor along every axis (a constant height compresses it most across
  /// the object, which gets fatter). Inside the object the relative height is
  /// (t^2 + (1 - g^2) Rmin^2)^(beta / 2) / Rmax^beta: R(u)^beta on the boundary, smooth at the
  /// centre (a shallow valley along the object's long axis).
  Object_lens_3(const Volume_3& labels, const std::vector<int>& label_ids,
                double support_scale = 2.0, double core_fraction = 0.5, int directions = 33,
                const std::string& name = "", double falloff_exponent = 0.0,
                double core_margin = 0.0, double axial_slope = 0.0, double height_exponent = 0.0);

  double normalized_distance(const Point_3& p) const override;
  /// k times the radius of the ball of the object's volume (mm).
  double radius() const override;
  Point_3 centre() const override { return centre_; }
  /// "object NAME: gauge about (..), V mm^3, R in [a, b] mm, k=.., f=..".
  std::string description() const override;
  bool support_box(Point_3& lo, Point_3& hi) const override;

  /// g(p): 0 at the centre, 1 on the object's (star hull's) boundary, s on the object scaled by s.
  double gauge(const Point_3& p) const;
  /// R(u) (mm) for a direction u (any length > 0).
  double boundary_distance(const Point_3& u) const;
  double support_scale() const { return k_; }
  double core_fraction() const { return f_; }
  /// beta: 0, or the shape-keeping mode's height exponent.
  double height_exponent() const { return beta_; }
  /// The object's volume (mm^3: voxels x voxel volume).
  double object_volume() const { return volume_; }

  /// The per-axis calibration of the shape-keeping mode (height exponent > 0): a copy whose drop
  /// along a unit direction u is also scaled by the quadratic form q(u) = sum_i w_i (u . e_i)^2 /
  /// max_i w_i, e_i the object's moment axes (largest semi-axis first, `moment_axes()`), so that
  /// an axis that grows too much gets a lower drop (see `calibrate_object_axis_weights`).
  /// Inside the object the factor is g^2 q(u) + (1 - g^2) mean(w) / max(w) (continuous at the
  /// centre). `weights`: three finite values > 0, in the order of the moment axes. Throws `Error`
  /// (INVALID_PARAMETER) for a weight out of range or when the height exponent is 0.
  Object_lens_3 with_axis_weights(const Eigen::Vector3d& weights) const;
  /// The weights w (1, 1, 1 unless calibrated).
  const Eigen::Vector3d& axis_weights() const { return weights_; }
  /// Column i: the object's moment axis i (largest semi-axis first).
  const Eigen::Matrix3d& moment_axes() const { return frame_; }

private:
  double width(double r) const;                                       // w for R(u) = r
  double shaped_distance(const Point_3& v, double t, double r) const; // beta > 0
  double axis_factor(const Point_3& v, double g) const; // the calibration's q (1 without)
  struct Table;
  std::shared_ptr<const Table> table_;
  Point_3 centre_;
  double k_, f_, b_, slope_, beta_, semi_axis_ = 1;
  Point_3 axis_ = Point_3::UnitX();
  Eigen::Matrix3d frame_ = Eigen::Matrix3d::Identity();
  Eigen::Vector3d weights_ = Eigen::Vector3d::Ones();
  double volume_ = 0, rmin_ = 0, rmax_ = 0, rmean_ = 0, reach_ = 0;
  std::string name_;
};

/// The offset lens of a segmented object: its flat top is the object (dilated by `core_margin`
/// mm) and its fall-off a band of constant width `width` (mm) around it, so that every boundary
/// point of a curved or non-convex object gets the same fall-off (the gauge lens's fall-off is
/// radial from one centre). The normalized distance is `core_fraction` f on the dilated object's
/// boundary and 1 at `width` beyond it; across the band it is f + (1 - f) x with x the distance
/// beyond the dilated boundary over the width (`harmonic` false) or the harmonic coordinate of the
/// band (`harmonic` true: Laplace's equation on the label grid, 0 on the dilated object, 1 at the
/// offset surface), trilinear between voxel centres. Distances: the Euclidean distance
/// transform of the voxel centres (half a voxel to the nearest-voxel boundary). Throws `Error`
/// (INVALID_PARAMETER) for an absent label or a parameter out of range.
class Object_offset_lens_3 : public Lens_3 {
public:
  /// The lens of the voxels of `labels` whose value is one of `label_ids`, band width `width`
  /// (mm, > 0), `core_fraction` in (0, 1), `core_margin` (mm, >= 0), `harmonic`: the band's
  /// harmonic coordinate instead of the distance (see the class comment).
  Object_offset_lens_3(const Volume_3& labels, const std::vector<int>& label_ids, double width,
                       double core_fraction = 0.5, double core_margin = 0.0, bool harmonic = false,
                       const std::string& name = "");
  double normalized_distance(const Point_3& p) const override;
  /// The radius of the ball of the object's volume plus the width (mm).
  double radius() const override;
  /// The object voxels' centroid.
  Point_3 centre() const override { return centre_; }
  /// "object NAME: offset band W mm (+ margin M mm), V mm^3, f=.., distance|harmonic".
  std::string description() const override;
  bool support_box(Point_3& lo, Point_3& hi) const override;
  /// The signed distance (mm) to the object's boundary, negative inside (trilinear between
  /// voxel centres; a large value beyond the band).
  double signed_distance(const Point_3& p) const;
  /// The per-axis calibration (distance band only): a copy whose band width at p is `width`
  /// times q(u) = sum_i w_i (u . e_i)^2 / max_i w_i, u the direction of p from the centre, e_i
  /// the object's moment axes (largest semi-axis first), so that the fall-off is wider where an
  /// axis must grow more (see `calibrate_object_axis_weights`). Throws `Error`
  /// (INVALID_PARAMETER) for a weight not finite or <= 0 or a harmonic band.
  Object_offset_lens_3 with_axis_weights(const Eigen::Vector3d& weights) const;
  /// The weights w (1, 1, 1 unless calibrated).
  const Eigen::Vector3d& axis_weights() const { return weights_; }

private:
  double trilinear(const std::vector<float>& f, const Point_3& p) const;
  Eigen::Matrix4d world_to_voxel_;
  std::array<int, 3> lo_{{0, 0, 0}}, n_{{0, 0, 0}}; // the field's sub-grid (label voxel indices)
  std::shared_ptr<const std::vector<float>> sd_, band_; // signed distance, band coordinate
  Point_3 centre_ = Point_3::Zero(), box_lo_, box_hi_;
  Eigen::Matrix3d frame_ = Eigen::Matrix3d::Identity();
  Eigen::Vector3d weights_ = Eigen::Vector3d::Ones();
  double width_, f_, margin_, depth_ = 1, volume_ = 0;
  bool harmonic_;
  std::string name_;
};

/// Where the similarity of an `Object_similarity_lens_3` is centred in the output.
enum class Similarity_centre {
  REST,     ///< at the object's centroid c: phi(v) = c + (p'(v) - c) / s
  FLATTENED ///< at c moved by the mean flattening displacement of the object's vertices
};

/// The similarity lens of a segmented object (issue 13): a lift lens (any `Lens_3`, e.g. the
/// object's offset or skeleton lens) shapes the heights, hence the flattening and the context,
/// and the harmonic transfer is also constrained on the object (`Texture_constraint_3`): with
/// c the object voxels' centroid, c' the output centre (`Similarity_centre`), s the linear zoom
/// and p'(v) the flattened position of vertex v, phi(v) = c + (p'(v) - c') / s on every vertex
/// whose phi so defined is in the object (nearest voxel), and on `rings` rings of cells around
/// them, so that every cell meeting the magnified object's image is an exact similarity (the
/// displayed object is the object scaled by s about c', its volume s^3 times the input's). The
/// transfer stays harmonic elsewhere. Several objects are several lenses (a vertex constrained
/// by two is given the first one's value). The zoom is the lens's own: a `magnification`
/// target of `magnify()` does not search the strength of a lens that fixes phi (the strength
/// only lifts the context). Throws `Error` (INVALID_PARAMETER) for an absent label, no lift
/// lens, a zoom not finite or < 1, rings < 0 or a lift height factor not finite or < 0.
/// `make_object_similarity_lens()` makes it from named parameters.
class Object_similarity_lens_3 : public Lens_3, public Texture_constraint_3 {
public:
  /// The lens of the voxels of `labels` whose value is one of `label_ids`, lifted by `lift`,
  /// magnified by the linear zoom `zoom` (e.g. cbrt(2) for an object volume x2);
  /// `lift_height_factor` (>= 0) is the strength it is meant to be added to a set with, relative
  /// to the set's other lenses (`Lens_set_3::set_strength()`; 0: no lift).
  Object_similarity_lens_3(const Volume_3& labels, const std::vector<int>& label_ids,
                           std::shared_ptr<const Lens_3> lift, double zoom, int rings = 1,
                           Similarity_centre centre = Similarity_centre::FLATTENED,
                           const std::string& name = "", double lift_height_factor = 0.0);
  /// The lift lens's.
  double normalized_distance(const Point_3& p) const override;
  /// The lift lens's.
  double radius() const override;
  /// The object voxels' centroid c.
  Point_3 centre() const override { return centroid_; }
  /// "object NAME: similarity x s about (..), R rings, centre rest|flattened; lift: ...".
  std::string description() const override;
  /// The lift lens's.
  bool support_box(Point_3& lo, Point_3& hi) const override;
  void texture_constraints(const Tetrahedral_mesh_3& mesh, const std::vector<Point_3>& flattened,
                           std::vector<Index>& vertices,
                           std::vector<Point_3>& values) const override;
  /// The linear zoom s.
  double zoom() const { return zoom_; }
  /// The rings of cells around the object's image on which phi is fixed too.
  int rings() const { return rings_; }
  /// Where the similarity is centred in the output.
  Similarity_centre similarity_centre() const { return where_; }
  /// The lift's strength relative to the set's lenses (0: no lift; see the constructor).
  double lift_height_factor() const { return lift_factor_; }
  /// A copy with the linear zoom `s` (>= 1).
  Object_similarity_lens_3 with_zoom(double s) const;
  /// True when the nearest voxel of `p` (world mm) is in the object.
  bool in_object(const Point_3& p) const;
  /// c' for the flattened positions `flattened` of `mesh` (see `Similarity_centre`; c when no
  /// vertex is in the object).
  Point_3 output_centre(const Tetrahedral_mesh_3& mesh,
                        const std::vector<Point_3>& flattened) const;
  /// The lens whose heights lift the mesh around the object (its strength is set in the lens
  /// set; 0: no lift, the program's default).
  const Lens_3& lift() const { return *lift_; }

private:
  std::shared_ptr<const Lens_3> lift_;
  std::shared_ptr<const std::vector<char>> mask_; // per voxel of the label grid
  Eigen::Matrix4d world_to_voxel_;
  std::array<int, 3> dims_{{0, 0, 0}};
  Point_3 centroid_ = Point_3::Zero();
  double zoom_;
  int rings_;
  Similarity_centre where_;
  std::string name_;
  double lift_factor_;
};

namespace internal {
/// make_object_similarity_lens() on the values read (`magnification`: -1 when not given).
Object_similarity_lens_3 make_object_similarity_lens(const Volume_3& labels,
                                                     const std::vector<int>& label_ids,
                                                     const Segmentation_options& s,
                                                     double magnification, double plateau_fraction);
/// `plateau_fraction` of `np` (the object lenses' core fraction), or its default.
template <typename NP>
double read_plateau_fraction(const NP& np) {
  return parameters::choose_parameter(parameters::get_parameter(np, internal_np::plateau_fraction),
                                      defaults::plateau_fraction);
}
} // namespace internal

/// The similarity lens (`Object_similarity_lens_3`) of the voxels of `labels` (world mm, nearest
/// voxel) whose value is one of `label_ids`, from named parameters: its linear zoom s is
/// cbrt(`object_magnification`) when that is given, else `magnification` when given, else
/// cbrt(2) (the object's volume x2), taken as is, without a search; its lift is the objects'
/// offset lens (`Object_offset_lens_3`, band `object_band_width`, core fraction
/// `plateau_fraction`), its strength `object_lift_height_factor` (add the lens to a set, then
/// `set_strength(i, lens.lift_height_factor() * strength)`); phi is fixed on the object's image
/// and `object_similarity_rings` rings of cells around it, about the flattened centre
/// (`Similarity_centre::FLATTENED`). The lens's name is "label ID" (ids joined by commas).
/// The same as the constructor with these values, bit for bit.
///
/// \param labels a label volume (any grid; values rounded to the nearest integer)
/// \param label_ids the labels of the object (one or more)
/// \param np the named parameters below
/// \return the lens
///
/// \cgalNamedParamsBegin
///   \np_object_magnification
///   \np_magnification
///   \np_object_similarity_rings
///   \np_object_lift_height_factor
///   \np_object_band_width
///   \np_plateau_fraction
/// \cgalNamedParamsEnd
/// \exception Error INVALID_PARAMETER, naming the parameter and its value, for a parameter out
/// of its range (`magnification` must be >= 1 or omitted; `object_magnification` and
/// `magnification` are not given together), an empty or absent label
template <typename NP = parameters::Default_named_parameters>
Object_similarity_lens_3 make_object_similarity_lens(const Volume_3& labels,
                                                     const std::vector<int>& label_ids,
                                                     const NP& np = parameters::default_values()) {
  using parameters::choose_parameter;
  using parameters::get_parameter;
  return internal::make_object_similarity_lens(
      labels, label_ids, internal::read_segmentation_options(np),
      choose_parameter(get_parameter(np, internal_np::magnification),
                       internal::defaults::magnification),
      internal::read_plateau_fraction(np));
}

namespace internal {
/// make_object_gauge_lens() / make_object_shape_lens() (`shape`) on the values read.
Object_lens_3 make_object_gauge_lens(const Volume_3& labels, const std::vector<int>& label_ids,
                                     const Segmentation_options& s, double plateau_fraction,
                                     bool shape);
/// make_object_offset_lens() on the values read.
Object_offset_lens_3 make_object_offset_lens(const Volume_3& labels,
                                             const std::vector<int>& label_ids,
                                             const Segmentation_options& s,
                                             double plateau_fraction);
} // namespace internal

/// The gauge lens (`Object_lens_3`) of the voxels of `labels` (world mm, nearest voxel) whose
/// value is one of `label_ids`, from named parameters: its border is the object scaled by
/// `object_lens_scale` about its centre, the object's boundary at the normalized distance
/// `plateau_fraction` (so that the plateau profile's flat top is the object), 33 cube-map nodes
/// per face edge, radial fall-off, no core margin. The lens's name is "label ID" (ids joined by
/// commas). The same as the constructor
/// `Object_lens_3(labels, label_ids, object_lens_scale, plateau_fraction, 33, name)`, bit for bit.
///
/// \param labels a label volume (any grid; values rounded to the nearest integer)
/// \param label_ids the labels of the object (one or more)
/// \param np the named parameters below
/// \return the lens
///
/// \cgalNamedParamsBegin
///   \np_object_lens_scale
///   \np_plateau_fraction
/// \cgalNamedParamsEnd
/// \exception Error INVALID_PARAMETER, naming the parameter and its value, for a parameter out
/// of its range, an empty or absent label
template <typename NP = parameters::Default_named_parameters>
Object_lens_3 make_object_gauge_lens(const Volume_3& labels, const std::vector<int>& label_ids,
                                     const NP& np = parameters::default_values()) {
  return internal::make_object_gauge_lens(labels, label_ids,
                                          internal::read_segmentation_options(np),
                                          internal::read_plateau_fraction(np), false);
}

/// The gauge lens in its shape-keeping mode (height exponent 1, see `Object_lens_3`), for the
/// plateau profile (`lens_profile` `Lens_profile::PLATEAU` of the magnification): along every
/// direction the lift is the same profile scaled by the object's extent, so that the object grows
/// as a scaled copy of itself. It is `make_object_gauge_lens()`'s lens with the constructor's
/// `height_exponent` 1, bit for bit, and takes the same arguments and named parameters
/// (`object_lens_scale`, `plateau_fraction`) and throws the same errors.
template <typename NP = parameters::Default_named_parameters>
Object_lens_3 make_object_shape_lens(const Volume_3& labels, const std::vector<int>& label_ids,
                                     const NP& np = parameters::default_values()) {
  const internal::Segmentation_options s = internal::read_segmentation_options(np);
  return internal::make_object_gauge_lens(labels, label_ids, s, internal::read_plateau_fraction(np),
                                          true);
}

/// The offset lens (`Object_offset_lens_3`) of the voxels of `labels` (world mm, nearest voxel)
/// whose value is one of `label_ids`, from named parameters: its flat top is the object dilated
/// by `object_core_margin`, its fall-off a band of width `object_band_width` around it, across
/// which the coordinate is the distance or the band's harmonic coordinate (`object_band`); with
/// `object_band_axis_weights` other than (1, 1, 1), the band's per-axis calibration
/// (`Object_offset_lens_3::with_axis_weights()`, distance band only). The lens's name is
/// "label ID" (ids joined by commas). The same as the constructor (then `with_axis_weights()`),
/// bit for bit.
///
/// \param labels a label volume (any grid; values rounded to the nearest integer)
/// \param label_ids the labels of the object (one or more)
/// \param np the named parameters below
/// \return the lens
///
/// \cgalNamedParamsBegin
///   \np_object_band_width
///   \np_object_core_margin
///   \np_object_band
///   \np_object_band_axis_weights
///   \np_plateau_fraction
/// \cgalNamedParamsEnd
/// \exception Error INVALID_PARAMETER, naming the parameter and its value, for a parameter out
/// of its range (axis weights with the harmonic band), an empty or absent label
template <typename NP = parameters::Default_named_parameters>
Object_offset_lens_3 make_object_offset_lens(const Volume_3& labels,
                                             const std::vector<int>& label_ids,
                                             const NP& np = parameters::default_values()) {
  return internal::make_object_offset_lens(labels, label_ids,
                                           internal::read_segmentation_options(np),
                                           internal::read_plateau_fraction(np));
}

// ---- the measures of an object's shape change (used by the object lens's tests, bench and tool)
/// The moment ellipsoid of an object of a label volume: the ellipsoid with the same volume
/// centroid and second moments (a solid ellipsoid has variance a^2 / 5 along a semi-axis a).
struct Object_moments {
  std::size_t voxels = 0;                              ///< voxels with one of the labels
  double volume = 0;                                   ///< mm^3
  Point_3 centroid = Point_3::Zero();                  ///< world mm
  Eigen::Vector3d semi_axes = Eigen::Vector3d::Zero(); ///< sqrt(5 lambda_i), largest first (mm)
  Eigen::Matrix3d axes = Eigen::Matrix3d::Identity();  ///< column i: the direction of semi-axis i
};

/// The moments of the voxels of `labels` whose value is one of `label_ids` (voxel centres, world
/// mm). Throws `Error` (INVALID_PARAMETER) when no voxel has one of the labels.
Object_moments measure_object_moments(const Volume_3& labels, const std::vector<int>& label_ids);

/// How an object's moment ellipsoid changed: the volume ratio, the ratios of its three
/// semi-axes (after / before, largest axis first: the axes are matched by their rank) and their
/// spread max / min (1 for a scaled copy).
struct Object_shape_change {
  double volume_ratio = 0;                               ///< volume after / before
  Eigen::Vector3d axis_ratios = Eigen::Vector3d::Zero(); ///< semi-axis i after / before
  double spread = 0;                                     ///< largest / smallest axis ratio
};
/// The change from `before` to `after` (see `Object_shape_change`); a ratio whose `before`
/// value is 0 is 0 (and so is the spread then).
Object_shape_change object_shape_change(const Object_moments& before, const Object_moments& after);

/// The s1/s3 of the cells of a deformation whose texture centroid (input position) is in the
/// object (nearest voxel of `labels`): their number, mean and largest value. Needs the
/// deformation's `cell_distortion`; throws `Error` (INVALID_MESH) without it.
struct Object_cell_distortion {
  std::size_t cells = 0; ///< cells whose texture centroid is in the object
  double mean = 0;       ///< mean s1/s3 of those cells
  double max = 0;        ///< largest s1/s3 of those cells
};
/// The s1/s3 statistics of the cells of `d` in the objects `label_ids` of `labels` (see
/// `Object_cell_distortion`).
Object_cell_distortion measure_object_cell_distortion(const Deformation_3& d,
                                                      const Volume_3& labels,
                                                      const std::vector<int>& label_ids);

/// A lens height H for which `ratio(H)` (a measured magnification, increasing with H, e.g. an
/// object's volume ratio) is within `tolerance` (relative) of `target` > 1: bracketing from
/// `first_height` > 0, then the secant method on log ratio, safeguarded by bisection, at most
/// `max_evaluations` calls. `evaluations` (if given) receives the number of calls, `reached` the
/// ratio at the height returned. Throws `Error` (MAGNIFICATION_OUT_OF_REACH) when the tolerance is
/// not met within the evaluations or `ratio` stops increasing.
double search_lens_height(const std::function<double(double)>& ratio, double target,
                          double first_height, double tolerance = 0.01, int max_evaluations = 16,
                          int* evaluations = nullptr, double* reached = nullptr);

/// One run of the per-axis calibration (`calibrate_object_axis_weights`).
struct Object_calibration_run {
  Eigen::Vector3d weights;   ///< the weights of this run
  Object_shape_change shape; ///< what `measure` returned for them
};
/// The fixed point of the per-axis calibration (see `Object_lens_3::with_axis_weights`):
/// `measure(w)` runs the pipeline with the weights w (its height searched to the wanted object
/// growth) and returns the object's shape change; each iteration moves log w by -dev / s, dev_i =
/// log a_i - mean_j log a_j (a_i the measured axis ratios), s the slope d dev / d log w (the
/// least-squares secant of the last two runs when it has the sign of `initial_slope` and at least
/// a tenth of its size, else `initial_slope`), a step at most a factor 3 on any weight, w scaled
/// to a largest value 1; after a run whose spread is larger than the best one's, the next
/// weights are half way (in log w) back to the best. Runs `measure` at most `iterations` + 1
/// times (the first with `start`) and stops early when the spread is <= `spread_tolerance`.
/// Returns the weights of the run with the smallest spread; `history` (if given) receives every
/// run's weights and shape change. Throws `Error` (INVALID_PARAMETER) for iterations < 0 or an
/// initial slope 0 or not finite.
Eigen::Vector3d calibrate_object_axis_weights(
    const std::function<Object_shape_change(const Eigen::Vector3d&)>& measure, int iterations = 3,
    double spread_tolerance = 1.01, double initial_slope = 0.3,
    const Eigen::Vector3d& start = Eigen::Vector3d::Ones(),
    std::vector<Object_calibration_run>* history = nullptr);

/// \fn Object_lens_3::support_scale
/// k: the lens border is the object scaled by k about its centre.
/// \fn Object_lens_3::core_fraction
/// f: the normalized distance on the object's boundary.
/// @}
} // namespace Lens4D
} // namespace CGAL

#endif
