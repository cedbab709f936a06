// Copyright (c) 2026 CGAL_Lens4D developers.
// SPDX-License-Identifier: LGPL-3.0-or-later

#include "../internal/common.h"

#include <CGAL_Lens4D/internal/folded_views.h>
#include <CGAL_Lens4D/volume_lens.h>

#include <cmath>
#include <iomanip>
#include <sstream>

namespace CGAL {
namespace Lens4D {

namespace {
void require_inside(const Volume_3& v, const Point_3& centre_mm) {
  const Eigen::Vector3d u = v.voxel_of_world(centre_mm);
  for (int a = 0; a < 3; ++a)
    if (!(u[a] >= -0.5 && u[a] <= v.dims[a] - 0.5)) {
      std::ostringstream s;
      s << "the lens centre (" << centre_mm[0] << ", " << centre_mm[1] << ", " << centre_mm[2]
        << ") mm = voxel (" << u[0] << ", " << u[1] << ", " << u[2] << ") lies outside the volume ("
        << v.dims[0] << "x" << v.dims[1] << "x" << v.dims[2] << " voxels)";
      throw Error(Error_code::INVALID_LENS, s.str());
    }
}
} // namespace

Sphere_lens_3 sphere_lens_in_mm(const Volume_3& v, const Point_3& centre_mm, double radius_mm) {
  if (!centre_mm.allFinite())
    throw Error(Error_code::INVALID_LENS, "the lens centre is not finite");
  require_inside(v, centre_mm);
  return Sphere_lens_3(centre_mm, radius_mm);
}

Sphere_lens_3 sphere_lens_in_voxels(const Volume_3& v, const Point_3& centre_voxel,
                                    double radius_voxels) {
  if (!centre_voxel.allFinite())
    throw Error(Error_code::INVALID_LENS, "the lens centre is not finite");
  return sphere_lens_in_mm(v, v.world_of_voxel(centre_voxel[0], centre_voxel[1], centre_voxel[2]),
                           radius_voxels * mean_spacing(v));
}

namespace internal {

namespace {
// The volume pipeline on a checked volume.
Volume_magnification magnify_checked_volume(const Volume_3& volume, const Tetrahedral_mesh_3& mesh,
                                            Magnification_precomputation* pre,
                                            const Lens_set_3& lenses, const Options& o) {
  if (lenses.empty()) throw Error(Error_code::INVALID_LENS, "magnify_volume: no lens given");
  for (const auto& e : lenses.entries())
    require_inside(volume, e.lens->centre());
  Volume_magnification r;
  r.mesh = mesh;
  r.result = pre ? magnify(*pre, lenses, o) : magnify(mesh, lenses, o);
  // refinement of stretched cells (issue 13): the deformation and outputs use the refined mesh
  if (r.result.refined_mesh) r.mesh = *r.result.refined_mesh;
  r.deformation = make_deformation(volume, r.mesh, &r.result);
  const double* background = o.has_background_value ? &o.background_value : nullptr;
  // the lens4d program's pictures' views, made in the resampling pass (internal hook)
  Folded_views_request* views = folded_views_request();
  r.output = views ? resample_volume_with_views(volume, r.deformation, o.interpolation, background,
                                                &r.resampling, lenses, *views)
                   : resample_volume(volume, r.deformation, o.interpolation, background,
                                     &r.resampling, nullptr);
  if (o.progress)
    *o.progress << "[lens4d] resample    " << std::fixed << std::setprecision(3)
                << r.resampling.seconds << " s (" << r.resampling.outside_voxels
                << " voxels in no cell"
                << (background ? " get the background value)" : " keep their value)") << std::endl;
  return r;
}

} // namespace

Volume_magnification magnify_volume(const Volume_3& volume, const Tetrahedral_mesh_3& mesh,
                                    Magnification_precomputation* pre, const Lens_set_3& lenses,
                                    const Options& o) {
  check_volume(volume);
  return magnify_checked_volume(volume, mesh, pre, lenses, o);
}

Volume_magnification magnify_volume(const Volume_3& volume, const Lens_set_3& lenses,
                                    const Options& o) {
  check_volume(volume); // once: the grid source needs a valid grid, the pipeline a valid volume
  return magnify_checked_volume(volume, make_volume_mesh(volume, o.mesh_resolution), nullptr,
                                lenses, o);
}

} // namespace internal

} // namespace Lens4D
} // namespace CGAL
