// Copyright (c) 2026 CGAL_Lens4D developers.
// SPDX-License-Identifier: LGPL-3.0-or-later

#include <CGAL_Lens4D/grid_tetrahedralization.h>
#include <CGAL_Lens4D/internal/atomic_file.h>
#include <CGAL_Lens4D/volume_lens.h>

#include <Eigen/Dense>

#include <chrono>
#include <cmath>
#include <fstream>
#include <iomanip>
#include <limits>
#include <sstream>

namespace CGAL {
namespace Lens4D {

Tetrahedral_mesh_3 make_volume_mesh(const Volume_3& v, int resolution) {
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
  int n[3];
  for (int a = 0; a < 3; ++a)
    n[a] = std::max(2, int(std::lround((resolution - 1) * ext[a] / ext_max)) + 1);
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

Deformation_3 make_deformation(const Volume_3& grid, const Tetrahedral_mesh_3& mesh,
                               const Magnification_result* r) {
  Deformation_3 d;
  d.dims = grid.dims;
  d.voxel_to_world = grid.voxel_to_world;
  d.cells = mesh.cells;
  if (r) {
    if (r->points.size() != mesh.points.size() || r->texture.size() != mesh.points.size())
      throw Error(Error_code::INVALID_MESH, "make_deformation: the result is not of this mesh");
    d.points = r->points;
    d.texture = r->texture;
    d.cell_distortion = r->distortion.distortion;
    d.cell_magnification = r->distortion.magnification;
  } else {
    d.points = mesh.points;
    d.texture = mesh.points;
  }
  return d;
}

// ---- deformation files -----------------------------------------------------------------------

static const char* kMagic = "CGAL_Lens4D deformation 1";

void write_deformation(const Deformation_3& d, const std::string& path) {
  if (d.points.size() != d.texture.size())
    throw Error(Error_code::INVALID_MESH, "write_deformation: points and texture sizes differ");
  internal::Atomic_output_file file(path);
  std::ostream& o = file.stream();
  o << std::setprecision(17) << kMagic << "\n";
  o << "dims " << d.dims[0] << ' ' << d.dims[1] << ' ' << d.dims[2] << "\nvoxel_to_world";
  for (int i = 0; i < 4; ++i)
    for (int j = 0; j < 4; ++j)
      o << ' ' << d.voxel_to_world(i, j);
  o << "\nvertices " << d.points.size() << "\n";
  for (std::size_t i = 0; i < d.points.size(); ++i)
    o << d.points[i][0] << ' ' << d.points[i][1] << ' ' << d.points[i][2] << ' ' << d.texture[i][0]
      << ' ' << d.texture[i][1] << ' ' << d.texture[i][2] << '\n';
  const bool has_cd =
      d.cell_distortion.size() == d.cells.size() && d.cell_magnification.size() == d.cells.size();
  o << "cells " << d.cells.size() << ' ' << (has_cd ? 1 : 0) << "\n";
  for (std::size_t c = 0; c < d.cells.size(); ++c) {
    o << d.cells[c][0] << ' ' << d.cells[c][1] << ' ' << d.cells[c][2] << ' ' << d.cells[c][3];
    if (has_cd) o << ' ' << d.cell_distortion[c] << ' ' << d.cell_magnification[c];
    o << '\n';
  }
  o << "end\n";
  file.commit();
}

Deformation_3 read_deformation(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw Error(Error_code::IO_ERROR, "cannot open deformation file '" + path + "'");
  auto bad = [&](const std::string& what) {
    throw Error(Error_code::MALFORMED_FILE, "deformation file '" + path + "': " + what);
  };
  std::string line, word;
  if (!std::getline(in, line) || line != kMagic)
    bad("not a CGAL_Lens4D deformation (bad first line)");
  Deformation_3 d;
  if (!(in >> word) || word != "dims" || !(in >> d.dims[0] >> d.dims[1] >> d.dims[2]))
    bad("missing dims");
  if (!(in >> word) || word != "voxel_to_world") bad("missing voxel_to_world");
  for (int i = 0; i < 4; ++i)
    for (int j = 0; j < 4; ++j)
      if (!(in >> d.voxel_to_world(i, j))) bad("truncated voxel_to_world");
  std::size_t nv = 0, nc = 0;
  int has_cd = 0;
  if (!(in >> word) || word != "vertices" || !(in >> nv) || nv == 0 || nv > (std::size_t(1) << 31))
    bad("bad vertex count");
  d.points.resize(nv);
  d.texture.resize(nv);
  for (std::size_t i = 0; i < nv; ++i)
    if (!(in >> d.points[i][0] >> d.points[i][1] >> d.points[i][2] >> d.texture[i][0] >>
          d.texture[i][1] >> d.texture[i][2]))
      bad("truncated at vertex " + std::to_string(i));
  if (!(in >> word) || word != "cells" || !(in >> nc >> has_cd) || nc == 0 ||
      nc > (std::size_t(1) << 32))
    bad("bad cell count");
  d.cells.resize(nc);
  if (has_cd) {
    d.cell_distortion.resize(nc);
    d.cell_magnification.resize(nc);
  }
  for (std::size_t c = 0; c < nc; ++c) {
    for (int k = 0; k < 4; ++k) {
      long long x;
      if (!(in >> x)) bad("truncated at cell " + std::to_string(c));
      if (x < 0 || std::size_t(x) >= nv)
        bad("cell " + std::to_string(c) + " has a vertex index out of range");
      d.cells[c][k] = Index(x);
    }
    if (has_cd && !(in >> d.cell_distortion[c] >> d.cell_magnification[c]))
      bad("truncated at cell " + std::to_string(c));
  }
  if (!(in >> word) || word != "end") bad("missing 'end' (truncated file)");
  for (std::size_t i = 0; i < nv; ++i)
    if (!d.points[i].allFinite() || !d.texture[i].allFinite())
      bad("non-finite vertex " + std::to_string(i));
  return d;
}

// ---- rasterization ---------------------------------------------------------------------------

namespace {

void check_grid(const Deformation_3& d) {
  if (d.points.size() != d.texture.size() || d.points.empty() || d.cells.empty())
    throw Error(Error_code::INVALID_MESH,
                "the deformation is empty or its points and texture differ in size");
  for (int a = 0; a < 3; ++a)
    if (d.dims[a] < 1)
      throw Error(Error_code::INVALID_PARAMETER, "the deformation's grid has no voxel");
}

// Visits every voxel centre in a deformed cell once; `attr` is a per-vertex 3-vector that is
// interpolated barycentrically and handed to f together with the voxel index and the cell.
template <typename F>
std::size_t rasterize(const Deformation_3& d, const std::vector<Point_3>& attr, F&& f) {
  check_grid(d);
  const Eigen::Matrix4d W = d.voxel_to_world.inverse();
  std::vector<Point_3> q(d.points.size());
  for (std::size_t i = 0; i < q.size(); ++i)
    q[i] = (W * d.points[i].homogeneous()).head<3>();
  const int nx = d.dims[0], ny = d.dims[1], nz = d.dims[2];
  std::vector<char> done(std::size_t(nx) * ny * nz, 0);
  std::size_t visited = 0;
  const double eps = 1e-9;
  for (std::size_t ci = 0; ci < d.cells.size(); ++ci) {
    const Cell& c = d.cells[ci];
    Eigen::Matrix3d D;
    D << q[c[1]] - q[c[0]], q[c[2]] - q[c[0]], q[c[3]] - q[c[0]];
    const double det = D.determinant();
    if (!(std::abs(det) > 1e-14 * D.colwise().norm().prod()))
      continue; // flat cell: covers no volume
    const Eigen::Matrix3d T = D.inverse();
    Point_3 lo = q[c[0]], hi = q[c[0]];
    for (int k = 1; k < 4; ++k) {
      lo = lo.cwiseMin(q[c[k]]);
      hi = hi.cwiseMax(q[c[k]]);
    }
    const int j0 = std::max(0, int(std::ceil(lo[1] - eps))),
              j1 = std::min(ny - 1, int(std::floor(hi[1] + eps)));
    const int k0 = std::max(0, int(std::ceil(lo[2] - eps))),
              k1 = std::min(nz - 1, int(std::floor(hi[2] + eps)));
    const int i0 = std::max(0, int(std::ceil(lo[0] - eps))),
              i1 = std::min(nx - 1, int(std::floor(hi[0] + eps)));
    if (i0 > i1) continue;
    // lambda_m(i, j, k) = a_m + b_m i + c_m j + e_m k for m = 1..3, lambda_0 = 1 - sum
    const Eigen::Vector3d b = T.col(0), cj = T.col(1), ck = T.col(2);
    const Eigen::Vector3d base = -(T * q[c[0]]);
    const double b0 = -b.sum();
    double inv_b[4];
    for (int m = 0; m < 4; ++m) {
      const double bm = m < 3 ? b[m] : b0;
      inv_b[m] = bm != 0 ? 1.0 / bm : 0.0;
    }
    const Point_3 A0 = attr[c[0]], A1 = attr[c[1]], A2 = attr[c[2]], A3 = attr[c[3]];
    static const int edge[6][2] = {{0, 1}, {0, 2}, {0, 3}, {1, 2}, {1, 3}, {2, 3}};
    for (int k = k0; k <= k1; ++k) {
      // rows of this slice: the y-range of the cross-section (its vertices lie on the edges)
      double ylo = std::numeric_limits<double>::infinity(), yhi = -ylo;
      for (const auto& e : edge) {
        const Point_3 &p = q[c[e[0]]], &r = q[c[e[1]]];
        const double dz = r[2] - p[2];
        if (std::abs(dz) < 1e-300) {
          if (std::abs(p[2] - k) <= eps) {
            ylo = std::min({ylo, p[1], r[1]});
            yhi = std::max({yhi, p[1], r[1]});
          }
          continue;
        }
        const double t = (k - p[2]) / dz;
        if (t < -eps || t > 1 + eps) continue;
        const double y = p[1] + std::min(1.0, std::max(0.0, t)) * (r[1] - p[1]);
        ylo = std::min(ylo, y);
        yhi = std::max(yhi, y);
      }
      const int jb = std::max(j0, int(std::ceil(ylo - eps))),
                je = std::min(j1, int(std::floor(yhi + eps)));
      const Eigen::Vector3d ak = base + double(k) * ck;
      for (int j = jb; j <= je; ++j) {
        const Eigen::Vector3d a = ak + double(j) * cj;
        const double a0 = 1.0 - a.sum();
        double from = i0, to = i1;
        const double am[4] = {a[0], a[1], a[2], a0}, bm[4] = {b[0], b[1], b[2], b0};
        for (int m = 0; m < 4; ++m) {
          if (bm[m] > 0)
            from = std::max(from, (-eps - am[m]) * inv_b[m]);
          else if (bm[m] < 0)
            to = std::min(to, (-eps - am[m]) * inv_b[m]);
          else if (am[m] < -eps)
            to = -1;
        }
        const int ib = std::max(i0, int(std::ceil(from))), ie = std::min(i1, int(std::floor(to)));
        std::size_t idx =
            std::size_t(ib) + std::size_t(nx) * (std::size_t(j) + std::size_t(ny) * k);
        for (int i = ib; i <= ie; ++i, ++idx) {
          if (done[idx]) continue;
          done[idx] = 1;
          ++visited;
          const double l1 = a[0] + b[0] * i, l2 = a[1] + b[1] * i, l3 = a[2] + b[2] * i;
          const double l0 = 1.0 - l1 - l2 - l3;
          f(idx, int(ci), Point_3(l0 * A0 + l1 * A1 + l2 * A2 + l3 * A3));
        }
      }
    }
  }
  return visited;
}

bool same_grid(const Volume_3& v, const Deformation_3& d) {
  if (v.dims != d.dims) return false;
  const double scale =
      v.voxel_to_world.topLeftCorner<3, 3>().norm() + v.voxel_to_world.col(3).head<3>().norm();
  return (v.voxel_to_world - d.voxel_to_world).norm() <= 1e-6 * (1.0 + scale);
}

inline double snap(double u) {
  const double r = std::round(u);
  return std::abs(u - r) < 1e-9 ? r : u;
}

} // namespace

std::size_t
for_each_deformed_voxel(const Deformation_3& d,
                        const std::function<void(std::size_t, int, const Point_3&)>& f) {
  return rasterize(d, d.texture, f);
}

Volume_3 resample_volume(const Volume_3& in, const Deformation_3& d, Interpolation interp,
                         double background, Resampling_statistics* stats,
                         std::vector<int>* cell_of_voxel) {
  const auto t0 = std::chrono::steady_clock::now();
  if (!same_grid(in, d))
    throw Error(Error_code::INVALID_PARAMETER, "the volume is not on the grid the deformation was "
                                               "computed for (dims or voxel-to-world differ)");
  if (!std::isfinite(background))
    throw Error(Error_code::NON_FINITE_INPUT, "background value is not finite");
  if (in.data.size() != in.number_of_voxels())
    throw Error(Error_code::INVALID_PARAMETER,
                "the volume's data size does not match its dimensions");
  if (interp == Interpolation::AUTOMATIC)
    interp = in.is_label_image ? Interpolation::NEAREST : Interpolation::TRILINEAR;
  Volume_3 out = in;
  out.data.assign(in.number_of_voxels(), background);
  if (cell_of_voxel) cell_of_voxel->assign(in.number_of_voxels(), -1);
  // phi in input voxel-index coordinates, interpolated directly
  const Eigen::Matrix4d W = in.world_to_voxel();
  std::vector<Point_3> phi_idx(d.texture.size());
  for (std::size_t i = 0; i < phi_idx.size(); ++i)
    phi_idx[i] = (W * d.texture[i].homogeneous()).head<3>();
  const int nx = in.dims[0], ny = in.dims[1], nz = in.dims[2];
  const double* src = in.data.data();
  double* dst = out.data.data();
  std::size_t visited;
  if (interp == Interpolation::NEAREST) {
    visited = rasterize(d, phi_idx, [&](std::size_t idx, int cell, const Point_3& u) {
      const int i = std::min(nx - 1, std::max(0, int(std::lround(u[0]))));
      const int j = std::min(ny - 1, std::max(0, int(std::lround(u[1]))));
      const int k = std::min(nz - 1, std::max(0, int(std::lround(u[2]))));
      dst[idx] = src[std::size_t(i) + std::size_t(nx) * (std::size_t(j) + std::size_t(ny) * k)];
      if (cell_of_voxel) (*cell_of_voxel)[idx] = cell;
    });
  } else {
    const std::size_t sx = 1, sy = std::size_t(nx), sz = std::size_t(nx) * ny;
    visited = rasterize(d, phi_idx, [&](std::size_t idx, int cell, const Point_3& u) {
      const double x = std::min(double(nx - 1), std::max(0.0, snap(u[0])));
      const double y = std::min(double(ny - 1), std::max(0.0, snap(u[1])));
      const double z = std::min(double(nz - 1), std::max(0.0, snap(u[2])));
      const int i = std::min(nx - 2 < 0 ? 0 : nx - 2, int(x)),
                j = std::min(ny - 2 < 0 ? 0 : ny - 2, int(y)),
                k = std::min(nz - 2 < 0 ? 0 : nz - 2, int(z));
      const double fx = nx > 1 ? x - i : 0, fy = ny > 1 ? y - j : 0, fz = nz > 1 ? z - k : 0;
      const std::size_t o = std::size_t(i) + sy * j + sz * k;
      const std::size_t ox = nx > 1 ? sx : 0, oy = ny > 1 ? sy : 0, oz = nz > 1 ? sz : 0;
      // (1 - f) a + f b is exact at f = 0 and f = 1 (a + f (b - a) is not at f = 1)
      auto lerp = [](double a, double b, double f) { return (1.0 - f) * a + f * b; };
      const double c00 = lerp(src[o], src[o + ox], fx);
      const double c10 = lerp(src[o + oy], src[o + oy + ox], fx);
      const double c01 = lerp(src[o + oz], src[o + oz + ox], fx);
      const double c11 = lerp(src[o + oz + oy], src[o + oz + oy + ox], fx);
      dst[idx] = lerp(lerp(c00, c10, fy), lerp(c01, c11, fy), fz);
      if (cell_of_voxel) (*cell_of_voxel)[idx] = cell;
    });
  }
  if (stats) {
    stats->voxels = in.number_of_voxels();
    stats->outside_voxels = stats->voxels - visited;
    stats->seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  }
  return out;
}

Volume_3 make_field_volume(const Volume_3& grid, const std::function<double(const Point_3&)>& f) {
  Volume_3 out = grid;
  out.type = Voxel_type::FLOAT32;
  out.is_label_image = false;
  out.nifti.reset();
  out.data.resize(grid.number_of_voxels());
  for (int k = 0; k < grid.dims[2]; ++k)
    for (int j = 0; j < grid.dims[1]; ++j)
      for (int i = 0; i < grid.dims[0]; ++i)
        out.data[grid.index(i, j, k)] = f(grid.world_of_voxel(i, j, k));
  return out;
}

Volume_3 deformed_lens_distance(const Volume_3& grid, const Deformation_3& d,
                                const Lens_set_3& lenses) {
  Volume_3 out = make_field_volume(
      grid, [](const Point_3&) { return std::numeric_limits<double>::quiet_NaN(); });
  rasterize(d, d.texture, [&](std::size_t idx, int, const Point_3& phi) {
    out.data[idx] = lenses.normalized_distance(phi);
  });
  return out;
}

Volume_3 cell_values_volume(const Volume_3& grid, const Deformation_3& d,
                            const std::vector<double>& values) {
  if (values.size() != d.cells.size())
    throw Error(Error_code::INVALID_PARAMETER, "one value per deformed cell is needed");
  Volume_3 out = make_field_volume(
      grid, [](const Point_3&) { return std::numeric_limits<double>::quiet_NaN(); });
  rasterize(d, d.texture, [&](std::size_t idx, int cell, const Point_3&) {
    out.data[idx] = values[std::size_t(cell)];
  });
  return out;
}

} // namespace Lens4D
} // namespace CGAL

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
  const double mean_spacing = std::cbrt(v.spacing[0] * v.spacing[1] * v.spacing[2]);
  return sphere_lens_in_mm(v, v.world_of_voxel(centre_voxel[0], centre_voxel[1], centre_voxel[2]),
                           radius_voxels * mean_spacing);
}

namespace internal {

Volume_magnification magnify_volume(const Volume_3& volume, const Lens_set_3& lenses,
                                    const Options& o) {
  check_volume(volume);
  if (lenses.empty()) throw Error(Error_code::INVALID_LENS, "magnify_volume: no lens given");
  for (const auto& e : lenses.entries())
    require_inside(volume, e.lens->centre());
  Volume_magnification r;
  r.mesh = make_volume_mesh(volume, o.mesh_resolution);
  r.result = magnify(r.mesh, lenses, o);
  r.deformation = make_deformation(volume, r.mesh, &r.result);
  r.output =
      resample_volume(volume, r.deformation, o.interpolation, o.background_value, &r.resampling);
  if (o.progress)
    *o.progress << "[lens4d] resample    " << std::fixed << std::setprecision(3)
                << r.resampling.seconds << " s (" << r.resampling.outside_voxels
                << " voxels outside every cell)" << std::endl;
  return r;
}

} // namespace internal
} // namespace Lens4D
} // namespace CGAL
