// Copyright (c) 2026 CGAL_Lens4D developers.
// SPDX-License-Identifier: LGPL-3.0-or-later

#include <CGAL_Lens4D/IO/volume_io.h>
#include <CGAL_Lens4D/grid_tetrahedralization.h>
#include <CGAL_Lens4D/volume_mesh.h>

#include <Eigen/Dense>

#include <algorithm>
#include <array>
#include <cmath>
#include <string>

namespace CGAL {
namespace Lens4D {

std::array<int, 3> volume_mesh_grid_size(const Volume_3& v, int resolution) {
  if (resolution < 2)
    throw Error(Error_code::INVALID_PARAMETER,
                "mesh resolution must be >= 2, got " + std::to_string(resolution));
  for (int a = 0; a < 3; ++a)
    if (v.dims[a] < 2)
      throw Error(Error_code::INVALID_PARAMETER,
                  "the volume needs at least 2 voxels on each axis to be meshed");
  double ext[3], ext_max = 0;
  for (int a = 0; a < 3; ++a) {
    ext[a] = (v.dims[a] - 1) * v.spacing[a];
    ext_max = std::max(ext_max, ext[a]);
  }
  std::array<int, 3> n;
  for (int a = 0; a < 3; ++a)
    n[a] = std::max(2, int(std::lround((resolution - 1) * ext[a] / ext_max)) + 1);
  return n;
}

void check_volume_mesh_memory(const Volume_3& v, int resolution, std::uint64_t maximum_memory) {
  const std::array<int, 3> n = volume_mesh_grid_size(v, resolution);
  // The magnification pipeline takes about 3 KB per grid vertex (mesh, 4D flattening, solver;
  // resolution 150, 3.4 million vertices, took 10 GB): refuse a grid the memory cannot hold.
  const double vertices = double(n[0]) * double(n[1]) * double(n[2]);
  const double budget = double(maximum_memory ? maximum_memory : default_maximum_memory());
  if (vertices * 3000.0 > budget)
    throw Error(Error_code::INVALID_PARAMETER,
                "mesh resolution " + std::to_string(resolution) + " makes a " +
                    std::to_string(n[0]) + " x " + std::to_string(n[1]) + " x " +
                    std::to_string(n[2]) + " grid, which needs about " +
                    memory_size_string(std::uint64_t(vertices * 3000.0)) +
                    "; the memory budget is " + memory_size_string(std::uint64_t(budget)) +
                    " (lower the mesh resolution or raise --max-memory)");
}

namespace internal {

Tetrahedral_mesh_3 make_volume_mesh(const Volume_3& v, int resolution,
                                    std::uint64_t maximum_memory) {
  check_volume_mesh_memory(v, resolution, maximum_memory);
  const std::array<int, 3> n = volume_mesh_grid_size(v, resolution);
  // the grid in continuous voxel-index space, then mapped to world mm
  Tetrahedral_mesh_3 m = make_grid_tetrahedral_mesh(
      Point_3(0, 0, 0), Point_3(v.dims[0] - 1, v.dims[1] - 1, v.dims[2] - 1), n[0], n[1], n[2]);
  const Eigen::Matrix3d L = v.voxel_to_world.topLeftCorner<3, 3>();
  const Eigen::Vector3d t = v.voxel_to_world.block<3, 1>(0, 3);
  for (Point_3& p : m.points)
    p = L * p + t;
  if (L.determinant() < 0)
    for (Cell& c : m.cells)
      std::swap(c[2], c[3]); // keep positive orientation
  m.texture = m.points;
  return m;
}

} // namespace internal

} // namespace Lens4D
} // namespace CGAL
