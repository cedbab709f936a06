// Skeleton lenses: synthetic tubes (straight and bent), the hippocampus of ch2 (AAL label 37),
// several objects at once, and bad inputs.
#include "segmentation_test_support.h"
#include "skeleton_digest.h"

#include <CGAL/Random.h>

#include <chrono>
#include <cmath>

using namespace segmentation_test;
namespace P = CGAL::Lens4D::parameters;

namespace {

// Distance from p to the quarter circle of radius R around (cx, cy) in the plane z = cz,
// angles [0, pi/2].
double arc_distance(const Eigen::Vector3d& p, double cx, double cy, double cz, double R) {
  const double a = std::atan2(p[1] - cy, p[0] - cx);
  const double t = std::min(M_PI / 2, std::max(0.0, a));
  const Eigen::Vector3d q(cx + R * std::cos(t), cy + R * std::sin(t), cz);
  return (p - q).norm();
}

double seconds_since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

} // namespace

BOOST_AUTO_TEST_SUITE(skeleton_lens)

BOOST_AUTO_TEST_CASE(straight_tube_skeleton_is_its_axis_and_d_m_its_radius) {
  const double r = 6.0;
  const L4::Volume_3 v = make_label_volume({{40, 40, 64}}, [&](const Eigen::Vector3d& p) {
    return std::hypot(p[0] - 20, p[1] - 20) <= r && p[2] >= 8 && p[2] <= 55;
  });
  const L4::Skeleton_lens_result s = L4::make_skeleton_lens(v, {1});
  BOOST_TEST(s.statistics.boundary.components == 1u);
  // one polyline: the flow's twigs near its junctions are pruned (centre_skeleton)
  BOOST_TEST_MESSAGE("straight tube: " << s.statistics.skeleton.pruned_spurs << " spurs pruned");
  BOOST_TEST(s.statistics.skeleton.polylines == 1u);
  BOOST_TEST(s.lens.polylines().size() == 1u);
  double worst = 0, zmin = 1e9, zmax = -1e9;
  for (const auto& pl : s.lens.polylines())
    for (const auto& q : pl) {
      worst = std::max(worst, std::hypot(q[0] - 20, q[1] - 20));
      zmin = std::min(zmin, q[2]);
      zmax = std::max(zmax, q[2]);
    }
  BOOST_TEST_MESSAGE("straight tube: axis error " << worst << " mm, d_m " << s.lens.radius()
                                                  << ", z " << zmin << ".." << zmax);
  BOOST_TEST(worst < 1.0);  // within one voxel of the axis
  BOOST_TEST(zmin < 8 + r); // reaches the caps (ends extended)
  BOOST_TEST(zmax > 55 - r);
  BOOST_TEST(std::abs(s.lens.radius() - r) < 1.0); // d_m = radius within a voxel
  // the whole object is in the lens, the centre is on the axis near the middle
  for (int k = 0; k < v.dims[2]; ++k)
    for (int j = 0; j < v.dims[1]; ++j)
      for (int i = 0; i < v.dims[0]; ++i)
        if (v(i, j, k) == 1)
          BOOST_REQUIRE(s.lens.normalized_distance(v.world_of_voxel(i, j, k)) <= 1.0);
  BOOST_TEST(std::hypot(s.lens.centre()[0] - 20, s.lens.centre()[1] - 20) < 1.0);
  BOOST_TEST(std::abs(s.lens.centre()[2] - 31.5) < 2.0);
}

// CGAL's mean curvature flow alone cuts the corner of this bend by 2.3 mm = 0.46 r and the end
// extension then lands on the wall (arc error 4.7 mm, d_m 7.6 mm); the centring
// (centre_skeleton, on by default) puts it back on the arc.
BOOST_AUTO_TEST_CASE(bent_tube_skeleton_follows_the_arc_and_heights_vanish_outside) {
  const double R = 20, r = 5;
  // a quarter torus with flat caps (the planes y = 6 and x = 6)
  const L4::Volume_3 v = make_label_volume({{40, 40, 20}}, [&](const Eigen::Vector3d& p) {
    return p[0] >= 6 && p[1] >= 6 && arc_distance(p, 6, 6, 10, R) <= r;
  });
  const L4::Skeleton_lens_result s = L4::make_skeleton_lens(v, {1});
  double worst = 0;
  for (const auto& pl : s.lens.polylines())
    for (const auto& q : pl)
      worst = std::max(worst, arc_distance(q, 6, 6, 10, R));
  BOOST_TEST_MESSAGE("bent tube: arc error "
                     << worst << " mm, d_m " << s.lens.radius() << ", " << s.lens.polylines().size()
                     << " polylines, " << s.statistics.skeleton.extended_ends << " ends extended");
  for (const auto& pl : s.lens.polylines())
    for (std::size_t q = 0; q < pl.size(); ++q)
      if (arc_distance(pl[q], 6, 6, 10, R) > 1.0)
        BOOST_TEST_MESSAGE("  point " << q << "/" << pl.size() << " " << pl[q].transpose()
                                      << " off by " << arc_distance(pl[q], 6, 6, 10, R));
  BOOST_TEST(worst < 1.0);
  BOOST_TEST(std::abs(s.lens.radius() - r) < 1.0);
  // the centring did it (it moved points by more than a voxel); without it, the flow's skeleton
  const L4::Skeleton_lens_result raw = L4::make_skeleton_lens(v, {1}, P::centre_skeleton(false));
  double raw_worst = 0;
  for (const auto& pl : raw.lens.polylines())
    for (const auto& q : pl)
      raw_worst = std::max(raw_worst, arc_distance(q, 6, 6, 10, R));
  BOOST_TEST_MESSAGE("  centring moved points by up to "
                     << s.statistics.skeleton.centring_shift << " mm; without it: arc error "
                     << raw_worst << " mm, d_m " << raw.lens.radius());
  BOOST_TEST(s.statistics.skeleton.centring_shift > 1.0);
  BOOST_TEST(raw.statistics.skeleton.centring_shift == 0.0);
  BOOST_TEST(raw_worst > worst);
  // heights: zero wherever the distance to the skeleton is >= d_m, positive on the skeleton
  std::vector<L4::Point_3> pts;
  for (int k = 0; k < v.dims[2]; ++k)
    for (int j = 0; j < v.dims[1]; ++j)
      for (int i = 0; i < v.dims[0]; ++i)
        pts.push_back(v.world_of_voxel(i, j, k));
  const std::vector<double> h = L4::compute_lens_heights(
      pts, L4::Lens_set_3(s.lens), P::lens_profile(L4::Lens_profile::SMOOTH_BUMP));
  std::size_t outside_nonzero = 0, inside = 0;
  for (std::size_t i = 0; i < pts.size(); ++i) {
    const double d = s.lens.distance(pts[i]);
    if (d >= s.lens.radius()) outside_nonzero += h[i] != 0.0;
    if (d < 0.25 * s.lens.radius()) inside += h[i] > 0.5 * s.lens.radius();
  }
  BOOST_TEST(outside_nonzero == 0u);
  BOOST_TEST(inside > 0u);
  // the fast distance is the brute-force distance
  for (std::size_t i = 0; i < pts.size(); i += 97) {
    double best = 1e300;
    for (const auto& pl : s.lens.polylines())
      for (std::size_t q = 0; q + 1 < pl.size(); ++q) {
        const Eigen::Vector3d a = pl[q], d = pl[q + 1] - pl[q];
        const double t = std::min(1.0, std::max(0.0, (pts[i] - a).dot(d) / d.squaredNorm()));
        best = std::min(best, (pts[i] - a - t * d).norm());
      }
    BOOST_REQUIRE_SMALL(s.lens.distance(pts[i]) - best, 1e-9);
  }
  // far points (outside the lens's grid) too
  for (const Eigen::Vector3d& p : {Eigen::Vector3d(500, -300, 20), Eigen::Vector3d(-80, 10, 0)}) {
    double best = 1e300;
    for (const auto& pl : s.lens.polylines())
      for (std::size_t q = 0; q + 1 < pl.size(); ++q) {
        const Eigen::Vector3d a = pl[q], d = pl[q + 1] - pl[q];
        const double t = std::min(1.0, std::max(0.0, (p - a).dot(d) / d.squaredNorm()));
        best = std::min(best, (p - a - t * d).norm());
      }
    BOOST_TEST(std::abs(s.lens.distance(p) - best) < 1e-9);
  }
}

BOOST_AUTO_TEST_CASE(hippocampus_grows_and_the_rest_keeps_its_size) {
  const L4::Volume_3& labels = aal();
  const L4::Volume_3& volume = ch2();
  L4::require_same_grid(volume, labels, "test");
  const L4::Skeleton_lens_result s = L4::make_skeleton_lens(labels, {37});
  BOOST_TEST_MESSAGE("hippocampus: " << s.lens.description() << "; surface "
                                     << s.statistics.boundary.vertices << " vertices, skeleton "
                                     << s.statistics.skeleton.vertices << " vertices, "
                                     << s.statistics.total_seconds << " s");
  BOOST_TEST(s.statistics.boundary.vertices > 100u);
  BOOST_TEST(s.lens.radius() > 3.0);
  BOOST_TEST(s.lens.radius() < 25.0);
  // the example's default strength: plateau profile, H = 1.5 d_m, grid resolution 40
  const L4::Volume_magnification m = L4::magnify_volume(
      volume, s.lens,
      P::lens_profile(L4::Lens_profile::PLATEAU).lens_height(1.5 * s.lens.radius()));
  BOOST_TEST(m.resampling.outside_voxels == 0u);
  BOOST_TEST(m.result.distortion.inverted_in_output == 0u);
  const L4::Volume_3 out =
      L4::resample_volume(labels, m.deformation, P::interpolation(L4::Interpolation::NEAREST));
  const double grow =
      double(L4::count_label_voxels(out, {37})) / double(L4::count_label_voxels(labels, {37}));
  // the figure the pipeline reports for the object: the volume ratio of its region, integrated
  // over the deformed mesh, = (mean linear magnification)^3
  const L4::Region_magnification z = L4::measure_object_magnification(m.deformation, labels, {37});
  const double occ = double(L4::count_label_voxels(out, {52})) /
                     double(L4::count_label_voxels(labels, {52})); // Occipital_Mid_R
  BOOST_TEST_MESSAGE("hippocampus voxels x" << grow << ", pipeline zoom " << z.linear()
                                            << " (cubed " << std::pow(z.linear(), 3)
                                            << "), Occipital_Mid_R x" << occ);
  BOOST_TEST(grow >= 2.0);
  BOOST_TEST(std::abs(std::pow(z.linear(), 3) / grow - 1.0) < 0.15);
  BOOST_TEST(std::abs(occ - 1.0) < 0.05);
  // the outer boundary is unchanged: boundary vertices fixed, face voxels identical
  const std::vector<char> b = L4::compute_boundary_vertices(m.mesh);
  double moved = 0;
  for (std::size_t i = 0; i < b.size(); ++i)
    if (b[i]) moved = std::max(moved, (m.result.points[i] - m.mesh.points[i]).norm());
  BOOST_TEST(moved < 1e-9);
  std::size_t face_diff = 0;
  const auto& d = volume.dims;
  for (int k = 0; k < d[2]; ++k)
    for (int j = 0; j < d[1]; ++j)
      for (int i = 0; i < d[0]; ++i)
        if (i == 0 || j == 0 || k == 0 || i == d[0] - 1 || j == d[1] - 1 || k == d[2] - 1)
          face_diff += std::abs(m.output(i, j, k) - volume(i, j, k)) > 1e-6;
  BOOST_TEST(face_diff == 0u);
}

// Issue 4: the skeleton used to depend on the heap's layout (CGAL's skeletonization orders its
// work by handle address): d_m 14-16 mm and 1 or 3 polylines for the same hippocampus. Three
// runs on differently laid out heaps must agree to the bit (the ctest segmentation_determinism
// does the same across two processes).
BOOST_AUTO_TEST_CASE(skeleton_lens_does_not_depend_on_the_heap_layout) {
  const L4::Volume_3& labels = aal();
  std::vector<std::string> digests;
  for (int noise : {0, 3, 7}) {
    const auto keep = heap_noise(noise);
    digests.push_back(skeleton_digest(L4::make_skeleton_lens(labels, {37})));
    BOOST_TEST_MESSAGE("heap noise " << noise << ": " << digests.back());
  }
  BOOST_TEST(digests[1] == digests[0]);
  BOOST_TEST(digests[2] == digests[0]);
}

BOOST_AUTO_TEST_CASE(the_callers_default_random_generator_is_left_alone) {
  // Mesh_3 and the skeletonization are seeded for reproducibility; the caller's CGAL default
  // generator must come back as it was
  const L4::Volume_3 v = make_label_volume({{24, 24, 32}}, [&](const Eigen::Vector3d& p) {
    return std::hypot(p[0] - 12, p[1] - 12) <= 5 && p[2] >= 6 && p[2] <= 25;
  });
  CGAL::get_default_random() = CGAL::Random(12345);
  (void)CGAL::get_default_random().get_int(0, 1000); // not at its start
  CGAL::Random expected = CGAL::get_default_random();
  (void)L4::make_skeleton_lens(v, {1});
  for (int i = 0; i < 5; ++i)
    BOOST_TEST(CGAL::get_default_random().get_int(0, 1 << 30) == expected.get_int(0, 1 << 30));
}

BOOST_AUTO_TEST_CASE(two_hippocampi_each_with_its_strength) {
  const L4::Volume_3& labels = aal();
  const L4::Skeleton_lens_result left = L4::make_skeleton_lens(labels, {37});
  const L4::Skeleton_lens_result right = L4::make_skeleton_lens(labels, {38});
  const L4::Tetrahedral_mesh_3 mesh = L4::make_volume_mesh(ch2(), P::mesh_resolution(40));
  L4::Lens_set_3 both;
  both.add(left.lens, 1.0).add(right.lens, 0.5);
  const auto t0 = std::chrono::steady_clock::now();
  const std::vector<double> h2 = L4::compute_lens_heights(
      mesh.points, both, P::lens_profile(L4::Lens_profile::SMOOTH_BUMP).lens_height(10.0));
  const double t2 = seconds_since(t0);
  const auto t1 = std::chrono::steady_clock::now();
  const std::vector<double> hl =
      L4::compute_lens_heights(mesh.points, L4::Lens_set_3(left.lens),
                               P::lens_profile(L4::Lens_profile::SMOOTH_BUMP).lens_height(10.0));
  const double t_one = seconds_since(t1);
  L4::Lens_set_3 r_only;
  r_only.add(right.lens, 0.5);
  const std::vector<double> hr = L4::compute_lens_heights(
      mesh.points, r_only, P::lens_profile(L4::Lens_profile::SMOOTH_BUMP).lens_height(10.0));
  std::size_t left_on = 0, right_on = 0;
  double max_r = 0;
  for (std::size_t i = 0; i < h2.size(); ++i) {
    BOOST_REQUIRE_EQUAL(h2[i], std::max(hl[i], hr[i])); // heights are a max over lenses
    left_on += hl[i] > 0;
    right_on += hr[i] > 0;
    max_r = std::max(max_r, hr[i]);
  }
  BOOST_TEST_MESSAGE("heights of " << mesh.points.size() << " vertices: one lens " << t_one
                                   << " s, two lenses " << t2 << " s");
  BOOST_TEST(left_on > 0u);
  BOOST_TEST(right_on > 0u);
  BOOST_TEST(max_r <= 5.0 + 1e-12); // strength 0.5 of H = 10
  // and both in one magnification
  const L4::Magnification_result r = L4::magnify(mesh, both, P::lens_height(10.0));
  BOOST_TEST(r.distortion.lenses.size() == 2u);
  BOOST_TEST(r.centre_magnification(0) > r.centre_magnification(1));
  BOOST_TEST(r.centre_magnification(1) > 1.0);
}

BOOST_AUTO_TEST_CASE(bad_inputs_are_clear_errors) {
  const L4::Volume_3& labels = aal();
  // a label id absent from the file
  check_error([&] { L4::make_skeleton_lens(labels, {999}); }, L4::Error_code::INVALID_PARAMETER);
  check_error([&] { L4::make_skeleton_lens(labels, {}); }, L4::Error_code::INVALID_PARAMETER);
  // a label file on another grid
  const L4::Volume_3 other = L4::make_volume({{20, 20, 20}}, {{1.0, 1.0, 1.0}},
                                             Eigen::Vector3d::Zero(), L4::Voxel_type::UINT8, 0.0);
  check_error([&] { L4::require_same_grid(ch2(), other, "labels"); },
              L4::Error_code::INVALID_PARAMETER);
  // an object too thin to skeletonise: a sheet one voxel thick
  const L4::Volume_3 sheet = make_label_volume({{30, 30, 30}}, [](const Eigen::Vector3d& p) {
    return p[2] == 15 && p[0] > 5 && p[0] < 25 && p[1] > 5 && p[1] < 25;
  });
  check_error([&] { L4::make_skeleton_lens(sheet, {1}); }, L4::Error_code::INVALID_LENS);
  // bad named parameters
  check_error([&] { L4::make_skeleton_lens(labels, {37}, P::lens_margin(-1.0)); },
              L4::Error_code::INVALID_PARAMETER);
  // an open surface: an octahedron without one face
  L4::Triangle_surface_3 octa;
  octa.points = {{1, 0, 0}, {-1, 0, 0}, {0, 1, 0}, {0, -1, 0}, {0, 0, 1}, {0, 0, -1}};
  octa.triangles = {{{0, 2, 4}}, {{2, 1, 4}}, {{1, 3, 4}}, {{3, 0, 4}},
                    {{2, 0, 5}}, {{1, 2, 5}}, {{3, 1, 5}}, {{0, 3, 5}}};
  BOOST_CHECK_NO_THROW(L4::check_closed_manifold_surface(octa));
  L4::Triangle_surface_3 open = octa;
  open.triangles.pop_back();
  check_error([&] { L4::make_skeleton_lens(open); }, L4::Error_code::INVALID_PARAMETER);
  // a non-manifold surface: two octahedra sharing one vertex (pinched)
  L4::Triangle_surface_3 pinched = octa;
  const L4::Index n = L4::Index(octa.points.size());
  for (const auto& p : octa.points)
    pinched.points.push_back(p + Eigen::Vector3d(2, 0, 0));
  for (auto t : octa.triangles) {
    for (auto& i : t)
      i = (i == 1) ? 0 : i + n; // the copy's vertex -x is the first octahedron's vertex +x
    pinched.triangles.push_back(t);
  }
  check_error([&] { L4::make_skeleton_lens(pinched); }, L4::Error_code::INVALID_PARAMETER);
  // an edge in three triangles
  L4::Triangle_surface_3 fin = octa;
  fin.points.push_back({0, 0, 3});
  fin.triangles.push_back({{0, 2, 6}});
  check_error([&] { L4::check_closed_manifold_surface(fin); }, L4::Error_code::INVALID_PARAMETER);
}

BOOST_AUTO_TEST_SUITE_END()
