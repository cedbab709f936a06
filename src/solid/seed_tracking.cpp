// Copyright (c) 2026 CGAL_Lens4D developers.
// SPDX-License-Identifier: LGPL-3.0-or-later
//
// Where the seeds of a procedural texture end up after a magnification (paper Fig. 5).

#include <CGAL_Lens4D/solid_mesh.h>
#include <CGAL_Lens4D/solid_texture.h>
#include <CGAL_Lens4D/volume_lens.h>

#include <Eigen/Dense>

namespace CGAL {
namespace Lens4D {
namespace {

// The phi-cell containing p and its barycentric coordinates.
bool locate(const std::vector<Cell>& cells, const std::vector<Point_3>& x, const Point_3& p,
            std::size_t* cell, Eigen::Vector4d* bary) {
  for (std::size_t c = 0; c < cells.size(); ++c) {
    const Cell& k = cells[c];
    Eigen::Matrix3d a;
    for (int j = 0; j < 3; ++j)
      a.col(j) = x[k[j + 1]] - x[k[0]];
    const Eigen::Vector3d b = a.partialPivLu().solve(p - x[k[0]]);
    if (b.minCoeff() >= -1e-12 && b.sum() <= 1 + 1e-12) {
      *cell = c;
      *bary << 1 - b.sum(), b[0], b[1], b[2];
      return true;
    }
  }
  return false;
}

// 6-connected components of the set voxels of an n^3 grid.
std::size_t components(const std::vector<char>& in, int n) {
  std::vector<char> seen(in.size(), 0);
  std::size_t count = 0;
  std::vector<int> stack;
  for (int start = 0; start < int(in.size()); ++start) {
    if (!in[start] || seen[start]) continue;
    ++count;
    stack.assign(1, start);
    seen[start] = 1;
    while (!stack.empty()) {
      const int v = stack.back();
      stack.pop_back();
      const int i = v % n, j = (v / n) % n, k = v / (n * n);
      const int nb[6][3] = {{i - 1, j, k}, {i + 1, j, k}, {i, j - 1, k},
                            {i, j + 1, k}, {i, j, k - 1}, {i, j, k + 1}};
      for (const auto& q : nb) {
        if (q[0] < 0 || q[1] < 0 || q[2] < 0 || q[0] >= n || q[1] >= n || q[2] >= n) continue;
        const int w = q[0] + n * (q[1] + n * q[2]);
        if (in[w] && !seen[w]) {
          seen[w] = 1;
          stack.push_back(w);
        }
      }
    }
  }
  return count;
}

} // namespace

std::vector<Seed_track> track_seeds(const Solid_texture_3& texture, const std::vector<Cell>& cells,
                                    const std::vector<Point_3>& phi,
                                    const std::vector<Point_3>& out, double zoom, int n) {
  if (phi.size() != out.size())
    throw Error(Error_code::INVALID_MESH, "track_seeds: phi and out differ in size");
  if (n < 2 || !(zoom > 0)) throw Error(Error_code::INVALID_PARAMETER, "track_seeds: n or zoom");
  for (const Cell& c : cells)
    for (Index i : c)
      if (i >= phi.size()) throw Error(Error_code::INVALID_MESH, "track_seeds: bad cell index");
  Deformation_3 d;
  d.cells = cells;
  d.points = out;
  d.texture = phi;
  d.dims = {{n, n, n}};
  std::vector<Seed_track> tracks;
  for (std::size_t s = 0; s < texture.seeds().size(); ++s) {
    const Solid_seed& seed = texture.seeds()[s];
    Seed_track t;
    t.seed = s;
    t.before = seed.centre;
    std::size_t cell = 0;
    Eigen::Vector4d b;
    t.located = locate(cells, phi, seed.centre, &cell, &b);
    if (t.located) {
      t.after = Point_3::Zero();
      for (int k = 0; k < 4; ++k)
        t.after += b[k] * out[cells[cell][k]];
      const double side = 4 * zoom * seed.largest_semi_axis(), h = side / (n - 1);
      d.voxel_to_world = Eigen::Matrix4d::Identity();
      d.voxel_to_world.topLeftCorner<3, 3>() *= h;
      d.voxel_to_world.topRightCorner<3, 1>() = t.after - Point_3::Constant(0.5 * side);
      std::vector<char> in(std::size_t(n) * n * n, 0);
      const Eigen::Matrix3d inverse = seed.axes.inverse(); // as Solid_seed::contains
      for_each_deformed_voxel(d, [&](std::size_t v, int, const Point_3& p) {
        in[v] = (inverse * (p - seed.centre)).squaredNorm() <= 1.0;
      });
      for (char c : in)
        t.samples += c != 0;
      t.components = components(in, n);
    }
    tracks.push_back(t);
  }
  return tracks;
}

} // namespace Lens4D
} // namespace CGAL
