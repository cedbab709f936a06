// The lens on volumes: meshes of volumes, resampling, reusable deformations, measured zoom.
#include "volume_test_support.h"

#include <Eigen/Geometry>

#include <cstdio>
#include <random>
#include <set>

using namespace volume_test;
namespace P = CGAL::Lens4D::parameters;

namespace {

// A small float volume with random values on an oblique, anisotropic grid.
L4::Volume_3 oblique_random_volume(unsigned seed = 5) {
  L4::Volume_3 v = L4::make_volume({{19, 16, 13}}, {{1.0, 1.5, 2.0}}, Eigen::Vector3d(-10, 4, 7),
                                   L4::Voxel_type::FLOAT64);
  Eigen::Matrix4d M = Eigen::Matrix4d::Identity();
  const Eigen::Matrix3d R =
      Eigen::AngleAxisd(0.4, Eigen::Vector3d(1, 2, 3).normalized()).toRotationMatrix();
  M.topLeftCorner<3, 3>() = R * Eigen::Vector3d(1.0, 1.5, 2.0).asDiagonal();
  M(0, 0) = -M(0, 0);
  M(1, 0) = -M(1, 0);
  M(2, 0) = -M(2, 0); // a left-handed (radiological) frame
  M.block<3, 1>(0, 3) = Eigen::Vector3d(-10, 4, 7);
  v.set_voxel_to_world(M);
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(0, 100);
  for (double& x : v.data)
    x = u(rng);
  return v;
}

Eigen::Vector3d volume_centre_mm(const L4::Volume_3& v) {
  return v.world_of_voxel((v.dims[0] - 1) / 2.0, (v.dims[1] - 1) / 2.0, (v.dims[2] - 1) / 2.0);
}

} // namespace

BOOST_AUTO_TEST_SUITE(volume_lens)

BOOST_AUTO_TEST_CASE(volume_mesh_is_valid_and_spans_the_extent) {
  const L4::Volume_3 v = oblique_random_volume();
  for (int res : {2, 7, 20}) {
    const L4::Tetrahedral_mesh_3 m = L4::make_volume_mesh(v, P::mesh_resolution(res));
    BOOST_TEST(L4::check_tetrahedral_mesh(m).is_valid(), L4::check_tetrahedral_mesh(m).to_string());
    // the 8 corner voxel centres are mesh vertices
    for (int c = 0; c < 8; ++c) {
      const Eigen::Vector3d p = v.world_of_voxel(
          c & 1 ? v.dims[0] - 1 : 0, c & 2 ? v.dims[1] - 1 : 0, c & 4 ? v.dims[2] - 1 : 0);
      double best = 1e9;
      for (const auto& q : m.points)
        best = std::min(best, (q - p).norm());
      BOOST_TEST(best < 1e-9);
    }
  }
  // longest axis in mm (the z axis here: 12 * 2 = 24 mm) gets the resolution
  const L4::Tetrahedral_mesh_3 m = L4::make_volume_mesh(v, P::mesh_resolution(13));
  BOOST_TEST(m.number_of_vertices() == std::size_t(10 * 12 * 13)); // 18/24*12+1, 22.5/24*12+1, 13
  check_error([&] { L4::make_volume_mesh(v, P::mesh_resolution(1)); },
              L4::Error_code::INVALID_PARAMETER);
}

BOOST_AUTO_TEST_CASE(zero_height_lens_resamples_the_input_to_itself) {
  const L4::Volume_3 o = oblique_random_volume();
  {
    for (const L4::Volume_3* vol : {&ch2(), &o}) {
      const L4::Sphere_lens_3 lens(volume_centre_mm(*vol), 5.0);
      for (L4::Interpolation interp : {L4::Interpolation::TRILINEAR, L4::Interpolation::NEAREST}) {
        L4::Volume_magnification m = L4::magnify_volume(
            *vol, lens, P::lens_height(0.0).mesh_resolution(12).interpolation(interp));
        BOOST_TEST(m.resampling.outside_voxels == 0u);
        std::size_t differ = 0;
        for (std::size_t i = 0; i < vol->data.size(); ++i)
          differ += m.output.data[i] != vol->data[i];
        BOOST_TEST(differ == 0u);
      }
    }
  }
}

BOOST_AUTO_TEST_CASE(resampled_labels_are_input_labels_and_stay_aligned) {
  const L4::Volume_3 aal = L4::read_volume(mricron("aal.nii.gz"));
  BOOST_TEST_REQUIRE((aal.dims == ch2().dims));
  // the lens on the intensity volume, deformation saved and read back
  const L4::Sphere_lens_3 lens = L4::sphere_lens_in_voxels(ch2(), {91, 116, 82}, 30);
  const L4::Volume_magnification m = L4::magnify_volume(ch2(), lens, P::mesh_resolution(24));
  const std::string path = "test_deformation.l4d";
  L4::write_deformation(m.deformation, path);
  const L4::Deformation_3 d = L4::read_deformation(path);
  std::remove(path.c_str());
  BOOST_TEST(d.points.size() == m.deformation.points.size());
  for (std::size_t i = 0; i < d.points.size(); ++i) {
    BOOST_TEST_REQUIRE((d.points[i] - m.deformation.points[i]).norm() == 0.0);
    BOOST_TEST_REQUIRE((d.texture[i] - m.deformation.texture[i]).norm() == 0.0);
  }
  // the saved deformation reproduces the intensity output exactly
  const L4::Volume_3 again = L4::resample_volume(ch2(), d);
  BOOST_TEST((again.data == m.output.data));
  // labels: nearest sampling keeps only input labels
  L4::Resampling_statistics st;
  const L4::Volume_3 lab = L4::resample_volume(aal, d,
                                               P::interpolation(L4::Interpolation::NEAREST)
                                                   .background_value(0.0)
                                                   .resampling_statistics(&st));
  BOOST_TEST(st.outside_voxels == 0u);
  const std::set<double> in_labels(aal.data.begin(), aal.data.end()),
      out_labels(lab.data.begin(), lab.data.end());
  for (double l : out_labels)
    BOOST_TEST(in_labels.count(l) == 1u);
  // alignment: the centroid of each label in the output equals the centroid of the voxels whose
  // intensity was sampled from that label (texture positions of the in-memory deformation)
  const Eigen::Matrix4d W = ch2().world_to_voxel();
  for (int label : {71, 77, 78, 37}) {
    Eigen::Vector3d c_lab = Eigen::Vector3d::Zero(), c_int = Eigen::Vector3d::Zero();
    double n_lab = 0, n_int = 0;
    for (std::size_t i = 0; i < lab.data.size(); ++i)
      if (lab.data[i] == label) {
        const int x = int(i % 181), y = int((i / 181) % 217), z = int(i / (181 * 217));
        c_lab += Eigen::Vector3d(x, y, z);
        ++n_lab;
      }
    L4::for_each_deformed_voxel(m.deformation, [&](std::size_t i, int, const L4::Point_3& phi) {
      const Eigen::Vector3d u = (W * phi.homogeneous()).head<3>();
      const int a = int(std::lround(u[0])), b = int(std::lround(u[1])), c = int(std::lround(u[2]));
      if (aal(a, b, c) == label) {
        c_int += Eigen::Vector3d(double(i % 181), double((i / 181) % 217), double(i / (181 * 217)));
        ++n_int;
      }
    });
    BOOST_TEST_REQUIRE(n_lab > 100);
    BOOST_TEST(n_lab == n_int);
    BOOST_TEST((c_lab / n_lab - c_int / n_int).norm() < 1e-9);
  }
  // a resampled label map of another grid is refused
  L4::Volume_3 other = aal;
  other.dims[0] -= 1;
  other.data.resize(other.number_of_voxels());
  check_error([&] { L4::resample_volume(other, d); }, L4::Error_code::INVALID_PARAMETER);
}

BOOST_AUTO_TEST_CASE(reported_zoom_agrees_with_the_zoom_measured_in_the_output) {
  // End to end on ch2. Independent measure from output volumes only: resample the world
  // coordinate ramps x, y, z through the deformation (trilinear reproduces them exactly), so
  // each output voxel knows which input point it shows; the ball of radius 0.1 r around the lens
  // centre in the input then occupies N output voxels, and its zoom is (N voxel volumes /
  // ball volume)^(1/3): the scale of a structure near the centre.
  const L4::Volume_3& v = ch2();
  const double r = 30.0;
  const L4::Sphere_lens_3 lens = L4::sphere_lens_in_voxels(v, {91, 116, 82}, r);
  for (L4::Lens_profile prof : {L4::Lens_profile::SMOOTH_BUMP, L4::Lens_profile::PLATEAU}) {
    const L4::Volume_magnification m = L4::magnify_volume(v, lens, P::lens_profile(prof));
    const double reported = m.result.centre_magnification();
    L4::Volume_3 ramp[3];
    for (int a = 0; a < 3; ++a) {
      L4::Volume_3 f = L4::make_field_volume(v, [a](const L4::Point_3& p) { return p[a]; });
      f.type = L4::Voxel_type::FLOAT64;
      ramp[a] =
          L4::resample_volume(f, m.deformation, P::interpolation(L4::Interpolation::TRILINEAR));
    }
    std::size_t inside = 0;
    double far_max_shift = 0, far_max_value_change = 0;
    for (int k = 0; k < v.dims[2]; ++k)
      for (int j = 0; j < v.dims[1]; ++j)
        for (int i = 0; i < v.dims[0]; ++i) {
          const Eigen::Vector3d phi(ramp[0](i, j, k), ramp[1](i, j, k), ramp[2](i, j, k));
          const double d = lens.normalized_distance(phi);
          if (d < 0.1) ++inside;
          if (lens.normalized_distance(v.world_of_voxel(i, j, k)) > 2.0) { // far from the lens
            far_max_shift = std::max(far_max_shift, (phi - v.world_of_voxel(i, j, k)).norm());
            far_max_value_change =
                std::max(far_max_value_change, std::abs(m.output(i, j, k) - v(i, j, k)));
          }
        }
    const double voxel_volume = std::abs(v.voxel_to_world.topLeftCorner<3, 3>().determinant());
    const double ball = 4.0 / 3.0 * M_PI * std::pow(0.1 * r, 3);
    const double measured = std::cbrt(double(inside) * voxel_volume / ball);
    BOOST_TEST_MESSAGE("ch2, " << L4::profile_name(prof)
                               << ", sphere r = 30 mm at voxel (91,116,82): reported centre zoom "
                               << reported << ", measured in the output " << measured << " ("
                               << inside << " voxels); beyond 2 r the content moves at most "
                               << far_max_shift << " mm and values change at most "
                               << far_max_value_change);
    BOOST_TEST(std::abs(measured - reported) <= 0.05 * reported);
    BOOST_TEST(reported > 1.5);
    // the default profile leaves the far context within half a voxel (interpolation error);
    // flat-topped profiles compress the context more (DESIGN.md 3): reported, not asserted
    if (prof == L4::Lens_profile::SMOOTH_BUMP) BOOST_TEST(far_max_shift < 0.5);
    BOOST_TEST(m.result.distortion.inverted_in_output == 0u);
  }
}

BOOST_AUTO_TEST_CASE(bad_lenses_and_grids) {
  const L4::Volume_3& v = ch2();
  check_error(
      [&] {
        L4::sphere_lens_in_voxels(v, {400, 10, 10}, 10);
      },
      L4::Error_code::INVALID_LENS);
  check_error(
      [&] {
        L4::sphere_lens_in_voxels(v, {-3, 10, 10}, 10);
      },
      L4::Error_code::INVALID_LENS);
  check_error(
      [&] {
        L4::sphere_lens_in_voxels(v, {90, 100, 90}, 0);
      },
      L4::Error_code::INVALID_LENS);
  check_error([&] { L4::sphere_lens_in_mm(v, {0, 0, 0}, -4); }, L4::Error_code::INVALID_LENS);
  check_error(
      [&] {
        L4::sphere_lens_in_mm(v, {std::nan(""), 0, 0}, 4);
      },
      L4::Error_code::INVALID_LENS);
  check_error(
      [&] {
        L4::magnify_volume(v, L4::Sphere_lens_3({1000, 0, 0}, 10));
      },
      L4::Error_code::INVALID_LENS);
  check_error(
      [&] {
        L4::magnify_volume(v, L4::Sphere_lens_3({0, 0, 0}, 10), P::mesh_resolution(1));
      },
      L4::Error_code::INVALID_PARAMETER);
  check_error([] { L4::read_deformation("/nonexistent/deformation.l4d"); },
              L4::Error_code::IO_ERROR);
  {
    std::ofstream f("bad.l4d");
    f << "CGAL_Lens4D deformation 1\ndims 2 2 2\nvoxel_to_world 1 0 0 0 0 1 0 0 0 0 1 0 0 0 0 "
         "1\nvertices 4\n0 0 0 0 0 0\n";
  }
  check_error([] { L4::read_deformation("bad.l4d"); }, L4::Error_code::MALFORMED_FILE);
  std::remove("bad.l4d");
}

BOOST_AUTO_TEST_SUITE_END()

namespace {
std::uint64_t fnv1a(const void* p, std::size_t n, std::uint64_t h = 1469598103934665603ull) {
  const unsigned char* c = static_cast<const unsigned char*>(p);
  for (std::size_t i = 0; i < n; ++i) {
    h ^= c[i];
    h *= 1099511628211ull;
  }
  return h;
}
} // namespace

// The redesign (one volume pipeline over mesh sources, the precompute/solve split) must not
// change a single bit of the grid-source volume path: the digests are those of the
// magnify_volume of main before it (commit 5a94984), same lens, same parameters.
BOOST_AUTO_TEST_CASE(grid_source_volume_path_is_bit_identical_to_the_reference) {
  const L4::Sphere_lens_3 lens = L4::sphere_lens_in_mm(ch2(), {20.0, -20.0, 10.0}, 25.0);
  const L4::Volume_magnification m = L4::magnify_volume(ch2(), lens, P::mesh_resolution(24));
  const std::uint64_t hv = fnv1a(m.output.data.data(), m.output.data.size() * sizeof(double));
  std::uint64_t hp = fnv1a(m.result.points.data(), m.result.points.size() * sizeof(L4::Point_3));
  hp = fnv1a(m.result.texture.data(), m.result.texture.size() * sizeof(L4::Point_3), hp);
  // Moved by the inexact inner solves of cold flattenings (perf, issue 9 item 3: the CG of a
  // step stops at 0.05 times its start residual; before 0x8c0b3010716fabc1, 0x9fd6d854ff6fe45a).
  // Measured on ch2 with the default `lens4d magnify`: output voxels max |difference| 1 (of
  // 255; 1.2% of the voxels), points 1.05e-2 mm (convergence rule: 1e-4 of the diagonal,
  // 0.035 mm), texture unchanged; centre zoom 1.8577 (+7.6e-6 relative), focus s1/s3 mean
  // +4.9e-5, context s1/s3 mean -2.9e-5 relative.
  // hv moved by the affine rasterizer (resamp, issue 10 item 5: phi = u + g i along a row of a
  // cell instead of barycentric mixes, face bounds and edge crossings pre-divided per cell, the
  // trilinear snap by one truncation and a + f (b - a) inside the volume; before
  // 0xb9ea1cd96f3a8dd4): voxel values max |difference| 1.5e-11 (of 255) on ch2 with the
  // default `lens4d magnify` (same lens and mesh as bench_volume's ch2 row), whose
  // written outputs (uint8 volume, deformation, mesh, pictures) are byte-identical to main's;
  // points, texture and the zoom/focus/context figures unchanged.
  BOOST_TEST(hv == 0xad239564d9d60d25ull);
  BOOST_TEST(hp == 0x6d95024f2796ffa7ull);
  // the same through a precomputation of the grid source, cold
  L4::Magnification_precomputation pre(L4::make_volume_mesh(ch2(), P::mesh_resolution(24)));
  const L4::Volume_magnification c = L4::magnify_volume(ch2(), pre, lens, P::warm_start(false));
  BOOST_TEST(fnv1a(c.output.data.data(), c.output.data.size() * sizeof(double)) == hv);
  // the mesh source's output is a valid mesh
  BOOST_TEST(L4::check_tetrahedral_mesh(pre.mesh()).is_valid());
}
