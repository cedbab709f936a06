// lens4d magnify: the classical lenses (--method) and the comparison of the 4D lens with them at
// the same measured zoom (--compare). The library computes; this file runs it and puts the
// figures together.
#ifndef LENS4D_COMPARE_H
#define LENS4D_COMPARE_H

#include "lens4d_common.h"

#include <CGAL_Lens4D/IO/pictures.h>
#include <CGAL_Lens4D/internal/options.h>
#include <CGAL_Lens4D/volume_lens.h>

#include <array>
#include <string>
#include <vector>

namespace lens4d {

/// What compare.png draws of a magnification, without the fields' volumes: the slices through
/// `voxel` (no minima) of the lens distance of what each voxel shows and of the s1/s3 of its
/// cell, computed at the voxels of those slices only.
CGAL::Lens4D::Deformed_field_views figure_fields(const CGAL::Lens4D::Volume_3& volume,
                                                 const CGAL::Lens4D::Lens_set_3& lenses,
                                                 const CGAL::Lens4D::Volume_magnification& m,
                                                 const std::array<int, 3>& voxel);

/// A classical lens on the grid mesh of the volume (o.mesh_resolution) and the volume resampled
/// through it (o.interpolation, o.background_value).
struct Classical_magnification {
  CGAL::Lens4D::Volume_magnification magnification;
  std::string parameter_name; ///< "m" or "d"
  double parameter = 0;
  int evaluations = 0; ///< lens applications of the parameter search
};

/// `method` (lamar | lamar_cubic | fisheye) on `sphere` (LaMar: focus radius
/// o.lamar_focus_radius_fraction r, outer radius r), its parameter found so that the measured
/// centre zoom is `target` within o.magnification_tolerance; the fisheye with
/// o.fisheye_distortion > 0 is that d, with no search (`target` unused). Throws CGAL::Lens4D::Error
/// (INVALID_PARAMETER) when the lens cannot reach `target`.
Classical_magnification classical_magnification(const CGAL::Lens4D::Volume_3& volume,
                                                const CGAL::Lens4D::Lens_3& sphere,
                                                const std::string& method, double target,
                                                const CGAL::Lens4D::internal::Options& o);

/// The outcome of --compare.
struct Comparison {
  std::string section_json;           ///< the "compare" object of report.json
  std::string best;                   ///< the classical method chosen
  CGAL::Lens4D::Volume_3 best_output; ///< its magnified volume
  CGAL::Lens4D::Rgb_image figure;     ///< compare.png (empty with --no-pictures)
  std::string summary;                ///< lines for the end-of-run summary
};

/// Runs each classical lens at the measured centre zoom of the 4D result `m4d` on the same sphere
/// (the only lens of `lenses`), measures every method with the same regions, chooses the best
/// classical lens (lowest mean s1/s3 inside the lens) and, when `with_figure`, draws the
/// side-by-side figure (from figure_fields() of both lenses: no field volume). `title_4d` names
/// the 4D lens in the figure. Throws Usage_error when no classical lens reaches the zoom.
Comparison compare_methods(const CGAL::Lens4D::Volume_3& volume,
                           const CGAL::Lens4D::Lens_set_3& lenses,
                           const Eigen::Vector3d& centre_voxel,
                           const CGAL::Lens4D::Volume_magnification& m4d,
                           const std::string& title_4d, bool with_figure,
                           const CGAL::Lens4D::internal::Options& o, Progress& progress);

/// `report_json` (report.json's text) with `c.section_json` added under "compare", before
/// "outputs"; every other key and value unchanged.
std::string report_with_comparison(const std::string& report_json, const Comparison& c);

} // namespace lens4d

#endif
