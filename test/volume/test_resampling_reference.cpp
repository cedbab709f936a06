// The scanline resampler against a brute-force reference written here: for a sample of voxels,
// every cell is tested with its barycentric coordinates computed directly, and the voxel's value
// is the trilinear sample of the input at the barycentric mix of the texture. Also: the .nii.gz
// writer (run-length deflate) reads back the values it was given.
#include "common/scratch_dir.h"
#include "volume_test_support.h"

#include <CGAL_Lens4D/grid_tetrahedralization.h>

#include <Eigen/Dense>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstring>
#include <limits>
#include <fstream>
#include <random>
#include <vector>

using namespace volume_test;
namespace P = CGAL::Lens4D::parameters;

namespace {

// Trilinear sample of v at continuous voxel coordinates u, clamped to the volume.
double reference_trilinear(const L4::Volume_3& v, const Eigen::Vector3d& u) {
  int i0[3];
  double f[3];
  for (int a = 0; a < 3; ++a) {
    const double x = std::clamp(u[a], 0.0, double(v.dims[a] - 1));
    i0[a] = std::min(int(std::floor(x)), std::max(0, v.dims[a] - 2));
    f[a] = v.dims[a] > 1 ? x - i0[a] : 0.0;
  }
  double sum = 0;
  for (int c = 0; c < 8; ++c) {
    const int di = c & 1, dj = (c >> 1) & 1, dk = (c >> 2) & 1;
    const double w = (di ? f[0] : 1 - f[0]) * (dj ? f[1] : 1 - f[1]) * (dk ? f[2] : 1 - f[2]);
    if (w == 0) continue;
    sum += w * v(std::min(i0[0] + di, v.dims[0] - 1), std::min(i0[1] + dj, v.dims[1] - 1),
                 std::min(i0[2] + dk, v.dims[2] - 1));
  }
  return sum;
}

// The barycentrics of x in cell t of d's points; false when the cell is flat.
bool barycentrics(const L4::Deformation_3& d, const L4::Cell& t, const Eigen::Vector3d& x,
                  Eigen::Vector4d& lambda) {
  Eigen::Matrix3d D;
  D << d.points[t[1]] - d.points[t[0]], d.points[t[2]] - d.points[t[0]],
      d.points[t[3]] - d.points[t[0]];
  if (std::abs(D.determinant()) < 1e-12) return false;
  const Eigen::Vector3d l = D.partialPivLu().solve(x - d.points[t[0]]);
  lambda = Eigen::Vector4d(1 - l.sum(), l[0], l[1], l[2]);
  return true;
}

struct Reference_voxel {
  std::vector<int> cells; ///< every cell containing the voxel centre (barycentrics >= -1e-7)
  bool clear = false;     ///< exactly one cell, with every barycentric >= 1e-6
  double value = 0;       ///< the reference value in that cell
};

// Brute force over all cells for voxel (i, j, k) of `in`.
Reference_voxel reference_voxel(const L4::Volume_3& in, const L4::Deformation_3& d, int i, int j,
                                int k) {
  Reference_voxel r;
  const Eigen::Vector3d x = in.world_of_voxel(i, j, k);
  double best_margin = -1;
  Eigen::Vector4d best_lambda;
  int best = -1;
  for (std::size_t c = 0; c < d.cells.size(); ++c) {
    const L4::Cell& t = d.cells[c];
    Eigen::Vector3d lo = d.points[t[0]], hi = lo;
    for (int m = 1; m < 4; ++m) {
      lo = lo.cwiseMin(d.points[t[m]]);
      hi = hi.cwiseMax(d.points[t[m]]);
    }
    if ((x.array() < lo.array() - 1e-6).any() || (x.array() > hi.array() + 1e-6).any()) continue;
    Eigen::Vector4d lambda;
    if (!barycentrics(d, t, x, lambda)) continue;
    if (lambda.minCoeff() < -1e-7) continue;
    r.cells.push_back(int(c));
    if (lambda.minCoeff() > best_margin) {
      best_margin = lambda.minCoeff();
      best_lambda = lambda;
      best = int(c);
    }
  }
  if (r.cells.size() == 1 && best_margin >= 1e-6) {
    r.clear = true;
    const L4::Cell& t = d.cells[std::size_t(best)];
    Eigen::Vector3d phi = Eigen::Vector3d::Zero();
    for (int m = 0; m < 4; ++m)
      phi += best_lambda[m] * d.texture[t[m]];
    r.value = reference_trilinear(in, in.voxel_of_world(phi));
  }
  return r;
}

// Checks `n` random voxels of the resampling of `in` through `d` against the brute force, and
// returns how many were checked against a value (not on a face shared by two cells).
int check_against_reference(const L4::Volume_3& in, const L4::Deformation_3& d, int n,
                            unsigned seed) {
  std::vector<int> cell_of_voxel;
  const L4::Volume_3 out = L4::resample_volume(in, d,
                                               P::interpolation(L4::Interpolation::TRILINEAR)
                                                   .background_value(-1.0)
                                                   .voxel_cells(&cell_of_voxel));
  std::mt19937 rng(seed);
  int valued = 0;
  double range = 0;
  for (double x : in.data)
    range = std::max(range, std::abs(x));
  for (int s = 0; s < n; ++s) {
    const int i = int(rng() % unsigned(in.dims[0])), j = int(rng() % unsigned(in.dims[1])),
              k = int(rng() % unsigned(in.dims[2]));
    const std::size_t idx = in.index(i, j, k);
    const Reference_voxel r = reference_voxel(in, d, i, j, k);
    if (r.cells.empty()) { // in no cell: the background, and no cell
      BOOST_TEST(out.data[idx] == -1.0);
      BOOST_TEST(cell_of_voxel[idx] == -1);
      continue;
    }
    // the resampler's cell is one that contains the voxel (the first, on a shared face)
    BOOST_TEST((std::find(r.cells.begin(), r.cells.end(), cell_of_voxel[idx]) != r.cells.end()),
               "voxel " << i << "," << j << "," << k << " cell " << cell_of_voxel[idx]);
    if (!r.clear) continue;
    BOOST_TEST(cell_of_voxel[idx] == r.cells.front());
    BOOST_TEST(std::abs(out.data[idx] - r.value) <= 1e-9 * (1 + range),
               "voxel " << i << "," << j << "," << k << ": " << out.data[idx] << " vs " << r.value);
    ++valued;
  }
  return valued;
}

// A volume of random values on an oblique grid, and a grid mesh in its voxel space from
// (1, 1, 1) to (dims - 2) (the outer voxels are in no cell) whose deformed points and texture
// are jittered independently (interior vertices by up to `jitter_step` of a cell).
// (`dims` voxels, n[0] x n[1] x n[2] vertices.)
std::pair<L4::Volume_3, L4::Deformation_3>
jittered_deformation(double jitter_step, const std::array<int, 3>& dims = {{23, 19, 17}},
                     const std::array<int, 3>& n = {{6, 5, 5}}) {
  L4::Volume_3 v =
      L4::make_volume(dims, {{1.0, 1.2, 0.9}}, Eigen::Vector3d(3, -2, 5), L4::Voxel_type::FLOAT64);
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> value(0, 50), jitter(-jitter_step, jitter_step);
  for (double& x : v.data)
    x = value(rng);
  L4::Tetrahedral_mesh_3 mesh = L4::make_grid_tetrahedral_mesh(
      L4::Point_3(1, 1, 1), L4::Point_3(v.dims[0] - 2, v.dims[1] - 2, v.dims[2] - 2), n[0], n[1],
      n[2]);
  L4::Deformation_3 d;
  d.dims = v.dims;
  d.voxel_to_world = v.voxel_to_world;
  d.cells = mesh.cells;
  const double step[3] = {(v.dims[0] - 3.0) / (n[0] - 1), (v.dims[1] - 3.0) / (n[1] - 1),
                          (v.dims[2] - 3.0) / (n[2] - 1)};
  for (int k = 0; k < n[2]; ++k)
    for (int j = 0; j < n[1]; ++j)
      for (int i = 0; i < n[0]; ++i) {
        const bool inner = i > 0 && j > 0 && k > 0 && i + 1 < n[0] && j + 1 < n[1] && k + 1 < n[2];
        const L4::Point_3 p = mesh.points[std::size_t(i + n[0] * (j + n[1] * k))];
        L4::Point_3 a = p, b = p;
        if (inner)
          for (int c = 0; c < 3; ++c) {
            const double ja = jitter(rng), jb = jitter(rng); // drawn in a fixed order
            a[c] += ja * step[c];
            b[c] += jb * step[c];
          }
        d.points.push_back(v.world_of_voxel(a[0], a[1], a[2]));
        d.texture.push_back(v.world_of_voxel(b[0], b[1], b[2]));
      }
  return {std::move(v), std::move(d)};
}

bool same_bits(const std::vector<double>& a, const std::vector<double>& b) {
  return a.size() == b.size() && std::memcmp(a.data(), b.data(), a.size() * sizeof(double)) == 0;
}

// Brute-force point location of voxel (i, j, k): the barycentrics of its centre in every cell
// whose points are finite; `inside` lists the cells with all of them >= -1e-7, `margin` is the
// largest smallest barycentric over the cells (negative: outside every cell).
struct Located {
  std::vector<int> inside;
  double margin = -std::numeric_limits<double>::infinity();
  Eigen::Vector4d lambda; ///< in the cell of the largest margin
  int cell = -1;          ///< that cell
};
Located locate(const L4::Volume_3& in, const L4::Deformation_3& d, int i, int j, int k) {
  Located r;
  const Eigen::Vector3d x = in.world_of_voxel(i, j, k);
  for (std::size_t c = 0; c < d.cells.size(); ++c) {
    const L4::Cell& t = d.cells[c];
    bool finite = true;
    for (int m = 0; m < 4; ++m)
      finite = finite && d.points[t[m]].allFinite();
    if (!finite) continue;
    Eigen::Vector4d lambda;
    if (!barycentrics(d, t, x, lambda)) continue;
    if (lambda.minCoeff() >= -1e-7) r.inside.push_back(int(c));
    if (lambda.minCoeff() > r.margin) {
      r.margin = lambda.minCoeff();
      r.lambda = lambda;
      r.cell = int(c);
    }
  }
  return r;
}

} // namespace

BOOST_AUTO_TEST_SUITE(resampling_reference)

BOOST_AUTO_TEST_CASE(resampler_agrees_with_brute_force_on_a_jittered_mesh) {
  const auto [v, d] = jittered_deformation(0.15);
  const int valued = check_against_reference(v, d, 600, 3);
  BOOST_TEST(valued > 250); // 292 of 600 with this seed: the others are outside or on faces
}

// The texture scaled by 1.6 about the volume's centre and tilted: cells whose texture leaves
// the volume (the sampler's clamped path) next to cells inside it (its interior path), and
// strongly jittered points (cells of every orientation, the rows and slices of each found from
// its sorted vertices).
BOOST_AUTO_TEST_CASE(resampler_agrees_with_brute_force_where_the_texture_leaves_the_volume) {
  auto [v, d] = jittered_deformation(0.3);
  const Eigen::Vector3d centre = v.world_of_voxel(11, 9, 8);
  Eigen::Matrix3d A;
  A << 1.6, 0.2, 0.0, -0.1, 1.6, 0.15, 0.05, 0.0, 1.6;
  int outside = 0;
  for (L4::Point_3& t : d.texture) {
    t = centre + A * (t - centre);
    const Eigen::Vector3d u = v.voxel_of_world(t);
    for (int a = 0; a < 3; ++a)
      outside += u[a] < 0 || u[a] > v.dims[a] - 1;
  }
  BOOST_TEST(outside > 50);                                   // the clamped path is exercised
  const int valued = check_against_reference(v, d, 20000, 5); // about every voxel, 3 times
  BOOST_TEST(valued > 5000);
}

// ch2 through a real magnification (mesh resolution 24): a few hundred voxels.
BOOST_AUTO_TEST_CASE(resampler_agrees_with_brute_force_on_ch2) {
  const L4::Sphere_lens_3 lens = L4::sphere_lens_in_mm(ch2(), {20.0, -20.0, 10.0}, 25.0);
  const L4::Volume_magnification m = L4::magnify_volume(ch2(), lens, P::mesh_resolution(24));
  const int valued = check_against_reference(ch2(), m.deformation, 300, 7);
  BOOST_TEST(valued > 200);
}

// The plain trilinear pass (no cells, no views asked for: rows queued and sampled by batches)
// against the per-voxel pass (voxel cells asked for), on 1 and 3 threads, and both against a
// brute-force point location, on a volume large enough for 3 slabs (2^18 voxels) whose mesh has
// every kind of cell: jittered, a texture leaving the volume (the sampler's clamped path next to
// its interior one), a NaN texture vertex, a NaN point (its cells cover nothing), and voxels in
// no cell (the background). Nearest interpolation too (its own pass: threads, brute force).
BOOST_AUTO_TEST_CASE(batched_trilinear_rows_agree_with_the_per_voxel_pass_and_brute_force) {
  auto [v, d] = jittered_deformation(0.3, {{70, 64, 60}}, {{12, 11, 10}});
  const Eigen::Vector3d centre = v.world_of_voxel(35, 32, 30);
  for (L4::Point_3& t : d.texture)
    t = centre + 1.3 * (t - centre);
  const std::size_t nan_texture = 5 + 12 * (5 + 11 * 4), nan_point = 7 + 12 * (3 + 11 * 6);
  d.texture[nan_texture] = L4::Point_3::Constant(std::numeric_limits<double>::quiet_NaN());
  d.points[nan_point][1] = std::numeric_limits<double>::quiet_NaN();
  BOOST_TEST_REQUIRE(v.number_of_voxels() >= (std::size_t(1) << 18));
  std::vector<L4::Volume_3> out[2]; // [interpolation][threads 1, 3]
  for (int threads : {1, 3}) {
    L4::internal::set_maximum_volume_threads(threads);
    for (int nearest = 0; nearest < 2; ++nearest) {
      const auto np =
          P::interpolation(nearest ? L4::Interpolation::NEAREST : L4::Interpolation::TRILINEAR)
              .background_value(-1.0);
      L4::Volume_3 rows = L4::resample_volume(v, d, np);
      std::vector<int> cells;
      const L4::Volume_3 voxels = L4::resample_volume(v, d, np.voxel_cells(&cells));
      BOOST_TEST(same_bits(rows.data, voxels.data),
                 "threads " << threads << " nearest " << nearest);
      out[nearest].push_back(std::move(rows));
    }
  }
  L4::internal::set_maximum_volume_threads(0);
  BOOST_TEST(same_bits(out[0][0].data, out[0][1].data));
  BOOST_TEST(same_bits(out[1][0].data, out[1][1].data));
  double range = 0;
  for (double x : v.data)
    range = std::max(range, std::abs(x));
  std::mt19937 rng(17);
  int valued = 0, outside = 0, clamped = 0, in_nan = 0;
  for (int s = 0; s < 1500; ++s) {
    const int i = int(rng() % unsigned(v.dims[0])), j = int(rng() % unsigned(v.dims[1])),
              k = int(rng() % unsigned(v.dims[2]));
    const std::size_t idx = v.index(i, j, k);
    const Located r = locate(v, d, i, j, k);
    if (r.margin < -1e-6) { // in no cell
      BOOST_TEST(out[0][0].data[idx] == -1.0);
      BOOST_TEST(out[1][0].data[idx] == -1.0);
      ++outside;
      continue;
    }
    if (r.inside.size() != 1 || r.margin < 1e-6) continue; // on a face: either cell
    const L4::Cell& t = d.cells[std::size_t(r.cell)];
    Eigen::Vector3d phi = Eigen::Vector3d::Zero();
    for (int m = 0; m < 4; ++m)
      phi += r.lambda[m] * d.texture[t[m]];
    if (!phi.allFinite()) { // a cell of the NaN texture vertex: both passes agree (above)
      ++in_nan;
      continue;
    }
    const Eigen::Vector3d u = v.voxel_of_world(phi);
    clamped += (u.array() < 0).any() || (u.array() > (Eigen::Array3d(69, 63, 59))).any();
    BOOST_TEST(std::abs(out[0][0].data[idx] - reference_trilinear(v, u)) <= 1e-9 * (1 + range),
               "voxel " << i << "," << j << "," << k);
    int nearest[3];
    bool tie = false;
    for (int a = 0; a < 3; ++a) {
      const double x = std::clamp(u[a], 0.0, double(v.dims[a] - 1));
      tie = tie || std::abs(x - std::floor(x) - 0.5) < 1e-6;
      nearest[a] = int(std::lround(x));
    }
    if (!tie) BOOST_TEST(out[1][0].data[idx] == v(nearest[0], nearest[1], nearest[2]));
    ++valued;
  }
  BOOST_TEST(valued > 1000); // 1226 of 1500 with these seeds; 129 outside, 613 clamped, 5 NaN
  BOOST_TEST(outside > 50);
  BOOST_TEST(clamped > 200);
  BOOST_TEST(in_nan > 0);
}

// The .nii.gz writer deflates with zlib's run-length strategy: still a gzip file, and it reads
// back to the values written (ch2 is uint8: exact).
BOOST_AUTO_TEST_CASE(nifti_gz_written_fast_reads_back_identically) {
  const std::string dir = lens4d_test::make_scratch_dir(".", "nifti_gz_rle");
  const std::string path = dir + "/ch2.nii.gz";
  L4::write_volume(ch2(), path);
  std::ifstream f(path, std::ios::binary);
  unsigned char magic[2] = {0, 0};
  f.read(reinterpret_cast<char*>(magic), 2);
  BOOST_TEST((magic[0] == 0x1f && magic[1] == 0x8b));
  const L4::Volume_3 back = L4::read_volume(path);
  BOOST_TEST((back.dims == ch2().dims));
  BOOST_TEST((back.type == ch2().type));
  BOOST_TEST((back.voxel_to_world == ch2().voxel_to_world));
  BOOST_TEST((back.data == ch2().data));
}

BOOST_AUTO_TEST_SUITE_END()
