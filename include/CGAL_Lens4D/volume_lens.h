// Copyright (c) 2026 CGAL_Lens4D developers.
// SPDX-License-Identifier: LGPL-3.0-or-later
//
// The lens on volumes: a tetrahedral mesh of a volume's extent, the deformation that the lens
// computes on it, and the resampling of any volume on that grid through the deformation.
//
// Coordinates: the mesh lives in world millimetres (the volume's voxel_to_world, so oblique
// NIfTI sforms are honoured); the texture phi of a vertex is the world position whose input
// value the vertex shows. Resampling an output voxel centre x: find the deformed cell that
// contains x, interpolate phi(x) barycentrically, sample the input at phi(x).

#ifndef CGAL_LENS4D_VOLUME_LENS_H
#define CGAL_LENS4D_VOLUME_LENS_H

#include <CGAL_Lens4D/IO/volume_io.h>
#include <CGAL_Lens4D/magnify.h>

#include <functional>
#include <string>

namespace CGAL {
namespace Lens4D {

/// The mesh of a volume: a grid tetrahedralization of the volume's extent (voxel centres of the
/// first and last voxels on each axis) with `resolution` vertices along the longest axis (in mm)
/// and proportionally fewer along the others (at least 2), mapped to world coordinates.
/// texture == points (world mm). Throws INVALID_PARAMETER for resolution < 2 or a volume
/// with fewer than 2 voxels on an axis.
Tetrahedral_mesh_3 make_volume_mesh(const Volume_3& volume, int resolution = 40);

/// A computed lens deformation: everything needed to resample volumes on the grid it was
/// computed for (the paper: "pre-compute magnification and flattening ... and later use it on
/// different volumes by just changing textures").
struct Deformation_3 {
  std::array<int, 3> dims{{0, 0, 0}};                           ///< the grid it applies to
  Eigen::Matrix4d voxel_to_world = Eigen::Matrix4d::Identity(); ///< of that grid
  std::vector<Cell> cells;
  std::vector<Point_3> points;            ///< deformed (output) positions, world mm
  std::vector<Point_3> texture;           ///< phi: world position shown at each vertex
  std::vector<double> cell_distortion;    ///< s1/s3 per cell (optional, for pictures)
  std::vector<double> cell_magnification; ///< det(A)^(1/3) per cell (optional)
};

/// Writes / reads a deformation (text, full double precision). Written completely or not at
/// all. Reading throws IO_ERROR (missing file) or MALFORMED_FILE (bad magic, truncated, sizes).
void write_deformation(const Deformation_3& d, const std::string& path);
Deformation_3 read_deformation(const std::string& path);

/// The deformation of `mesh` (made for `grid`) by a magnification `result`; with a null
/// `result`, the identity (points = texture = mesh.points).
Deformation_3 make_deformation(const Volume_3& grid, const Tetrahedral_mesh_3& mesh,
                               const Magnification_result* result);

struct Resampling_statistics {
  std::size_t voxels = 0;         ///< output voxels
  std::size_t outside_voxels = 0; ///< voxels in no deformed cell (given the background value)
  double seconds = 0;
};

/// Resamples `input` through `d` onto `input`'s own grid (which must be `d`'s grid: same dims
/// and voxel_to_world, else INVALID_PARAMETER). Output voxels outside every deformed cell get
/// `background` (there are none when the outer boundary was fixed: they are counted).
/// `cell_of_voxel`, when given, receives the deformed cell containing each voxel (-1 outside).
Volume_3 resample_volume(const Volume_3& input, const Deformation_3& d,
                         Interpolation interpolation = Interpolation::AUTOMATIC,
                         double background = 0.0, Resampling_statistics* stats = nullptr,
                         std::vector<int>* cell_of_voxel = nullptr);

/// Calls `f(voxel linear index, cell, phi)` for every voxel centre of `d`'s grid that lies in a
/// deformed cell, phi being the interpolated texture position (world mm). The engine of
/// `resample_volume()`: each deformed cell is rasterized by scanlines of its voxel box.
/// Returns the number of voxels visited (each voxel once).
std::size_t for_each_deformed_voxel(const Deformation_3& d,
                                    const std::function<void(std::size_t, int, const Point_3&)>& f);

/// A volume on `grid` whose voxel value is f(world position of the voxel centre).
Volume_3 make_field_volume(const Volume_3& grid, const std::function<double(const Point_3&)>& f);

/// The lens region seen in the output: voxel value = normalized lens distance of phi(x)
/// (NaN outside every cell). Its level-1 contour is where the lens border ended up.
Volume_3 deformed_lens_distance(const Volume_3& grid, const Deformation_3& d,
                                const Lens_set_3& lenses);

/// Per-voxel value of a per-cell quantity (e.g. `d.cell_distortion`), NaN outside every cell.
Volume_3 cell_values_volume(const Volume_3& grid, const Deformation_3& d,
                            const std::vector<double>& cell_values);

/// What `magnify_volume()` returns.
struct Volume_magnification {
  Volume_3 output;             ///< the magnified volume, on the input's grid and header
  Tetrahedral_mesh_3 mesh;     ///< the mesh of the input's extent (before the lens)
  Magnification_result result; ///< the lens on that mesh (zoom, distortion, iterations, times)
  Deformation_3 deformation;   ///< reusable for other volumes on the same grid
  Resampling_statistics resampling;
};

namespace internal {
Volume_magnification magnify_volume(const Volume_3& volume, const Lens_set_3& lenses,
                                    const Options& o);
}

/// Magnifies the lens region(s) of a volume: mesh of its extent (`make_volume_mesh`), the 4D
/// lens (`magnify`), resampling of the volume through the deformation (`resample_volume`).
/// Lens geometry in world millimetres.
///
/// Named parameters: those of `magnify()`, and
/// - `mesh_resolution(int)`: vertices along the longest axis, default 40;
/// - `interpolation(Interpolation)`: default AUTOMATIC (nearest for label images);
/// - `background_value(double)`: value of output voxels outside every cell, default 0.
///
/// Throws `Error`: INVALID_LENS when a lens core lies outside the volume, and the errors of
/// the stages.
template <typename NP = parameters::Default_named_parameters>
Volume_magnification magnify_volume(const Volume_3& volume, const Lens_set_3& lenses,
                                    const NP& np = parameters::default_values()) {
  return internal::magnify_volume(volume, lenses, internal::read_options(np));
}

/// A sphere lens from voxel coordinates and a radius in voxels (times the geometric mean of
/// the spacing). Throws INVALID_LENS for a centre outside the volume or a radius <= 0.
Sphere_lens_3 sphere_lens_in_voxels(const Volume_3& volume, const Point_3& centre_voxel,
                                    double radius_voxels);
/// The same with the centre in world mm and the radius in mm.
Sphere_lens_3 sphere_lens_in_mm(const Volume_3& volume, const Point_3& centre_mm, double radius_mm);

} // namespace Lens4D
} // namespace CGAL

#endif
