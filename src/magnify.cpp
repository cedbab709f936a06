// Copyright (c) 2026 CGAL_Lens4D developers.
// SPDX-License-Identifier: LGPL-3.0-or-later

#include <CGAL_Lens4D/internal/dirichlet.h>
#include <CGAL_Lens4D/magnify.h>

#include <chrono>
#include <cmath>
#include <iomanip>
#include <ostream>

namespace CGAL {
namespace Lens4D {
namespace internal {

namespace {
class Stage_clock {
public:
  explicit Stage_clock(std::ostream* out) : out_(out), t0_(now()), last_(t0_) {}
  double lap(const char* stage) {
    const auto t = now();
    const double s = std::chrono::duration<double>(t - last_).count();
    last_ = t;
    if (out_)
      *out_ << "[lens4d] " << std::left << std::setw(12) << stage << std::right << std::fixed
            << std::setprecision(3) << s << " s" << std::endl;
    return s;
  }
  double total() const { return std::chrono::duration<double>(now() - t0_).count(); }

private:
  static std::chrono::steady_clock::time_point now() { return std::chrono::steady_clock::now(); }
  std::ostream* out_;
  std::chrono::steady_clock::time_point t0_, last_;
};
} // namespace

Magnification_result magnify(const Tetrahedral_mesh_3& mesh, const Lens_set_3& lenses,
                             const Options& o) {
  Stage_clock clock(o.progress);
  Magnification_result res;
  if (lenses.empty()) throw Error(Error_code::INVALID_LENS, "magnify: no lens given");
  require_valid_tetrahedral_mesh(mesh, /*check_conformity=*/false);
  const Tetrahedral_mesh_3* m = &mesh;
  std::vector<char> fixed = boundary_flags_or_compute(mesh); // NO_FIXED_VERTEX when none
  res.times.check = clock.lap("check");

  res.heights = compute_lens_heights(m->points, lenses, o.profile, o.lens_height, o.shape);
  res.lens_height_used = o.lens_height < 0 ? lenses[0].lens->radius() : o.lens_height;
  const std::vector<Point_4> p4 = lift_to_4d(m->points, res.heights);
  res.times.lift = clock.lap("lift");

  // Isometric copies and FEM weights of the 4D cells, and the sparsity pattern of the
  // systems: computed once, shared by the transfer and the flattening.
  const Lifted_geometry geometry = compute_lifted_geometry(m->cells, p4);
  Dirichlet_laplacian laplacian(m->points.size(), m->cells, std::move(fixed));
  res.times.weights = clock.lap("weights");

  if (o.texture_transfer)
    res.texture = harmonic_texture_transfer(*m, p4, o, &res.transfer_solve, &geometry, &laplacian);
  else
    res.texture = m->texture;
  res.times.transfer = clock.lap("transfer");

  res.flattening = flatten_4d_mesh(*m, p4, o, &geometry, &laplacian);
  res.points = std::move(res.flattening.points);
  res.flattening.points.clear();
  res.times.flatten = clock.lap("flatten");

  res.distortion =
      measure_distortion(m->cells, res.texture, res.points, lenses, o.centre_radius_fraction);
  res.times.distortion = clock.lap("distortion");
  res.times.total = clock.total();
  for (const Point_3& p : res.points)
    if (!p.allFinite())
      throw Error(Error_code::SOLVER_FAILED, "magnify produced non-finite positions");
  for (const Point_3& p : res.texture)
    if (!p.allFinite())
      throw Error(Error_code::SOLVER_FAILED, "magnify produced non-finite texture");
  return res;
}

} // namespace internal
} // namespace Lens4D
} // namespace CGAL
