// Object (gauge) lenses: the gauge of an ellipsoid, the magnified ellipsoid's axis ratios (moment
// fit) at volume x2 under the shape-keeping mode, the bent tube's cells are less distorted than
// under its skeleton lens at the same growth (and under the offset lens than the shape-keeping
// mode), the per-axis weights and their calibration (on a model), the offset lens's band (distance
// and harmonic coordinate on a ball), the height search for an object volume ratio, and bad
// inputs.
#include "segmentation_test_support.h"

#include <CGAL_Lens4D/Object_lens_3.h>
#include <CGAL_Lens4D/region_magnification.h>
#include <CGAL_Lens4D/segmentation.h>
#include <CGAL_Lens4D/volume_lens.h>

#include <cmath>
#include <functional>
#include <limits>
#include <memory>
#include <string>
#include <utility>
#include <vector>

using namespace segmentation_test;
namespace P = CGAL::Lens4D::parameters;

namespace {

struct Grown {
  double height = 0, ratio = 0;
  int evaluations = 0;
  L4::Object_shape_change shape;
  L4::Object_cell_distortion cells;
  std::size_t inverted = 0;
};

// The lens's height searched until the object's voxels grow by `target` (within 1%); the
// labels are their own input volume (nearest interpolation).
Grown grow_object(const L4::Volume_3& labels, const L4::Tetrahedral_mesh_3& mesh,
                  const L4::Lens_set_3& lens, double target) {
  const L4::Object_moments before = L4::measure_object_moments(labels, {1});
  Grown g;
  L4::Volume_magnification last;
  g.height = L4::search_lens_height(
      [&](double h) {
        last = L4::magnify_volume(labels, mesh, lens,
                                  P::lens_profile(L4::Lens_profile::PLATEAU)
                                      .lens_height(h)
                                      .interpolation(L4::Interpolation::NEAREST));
        g.shape = L4::object_shape_change(before, L4::measure_object_moments(last.output, {1}));
        return g.shape.volume_ratio;
      },
      target, lens[0].lens->radius(), 0.01, 16, &g.evaluations, &g.ratio);
  g.cells = L4::measure_object_cell_distortion(last.deformation, labels, {1});
  g.inverted =
      last.result.distortion.inverted_in_output + last.result.distortion.inverted_in_texture;
  return g;
}

} // namespace

// ---- the similarity lens (issue 13): the transfer constrained to a similarity on the object

namespace {

// The similarity lens of linear zoom cbrt(target) over `lift` at a low height (0.05 times the
// lift's radius: on the hippocampi the lower the height, the less the 10 mm shell and the
// context are distorted, bench_segmentation).
Grown grow_similar(const L4::Volume_3& labels, const L4::Tetrahedral_mesh_3& mesh,
                   std::shared_ptr<const L4::Lens_3> lift, double target,
                   L4::Volume_magnification* out = nullptr) {
  const L4::Object_similarity_lens_3 sim(labels, {1}, lift, std::cbrt(target));
  // the 0/1 label resampled trilinearly and cut at 1/2: the object's boundary to a fraction of
  // a voxel (the nearest voxel of a 6-voxel radius aliases by up to 5 % per axis)
  L4::Volume_magnification m = L4::magnify_volume(labels, mesh, sim,
                                                  P::lens_profile(L4::Lens_profile::PLATEAU)
                                                      .lens_height(0.05 * lift->radius())
                                                      .interpolation(L4::Interpolation::TRILINEAR));
  for (double& x : m.output.data)
    x = x >= 0.5 ? 1.0 : 0.0;
  Grown g;
  g.height = 0.05 * lift->radius();
  g.shape = L4::object_shape_change(L4::measure_object_moments(labels, {1}),
                                    L4::measure_object_moments(m.output, {1}));
  g.ratio = g.shape.volume_ratio;
  g.cells = L4::measure_object_cell_distortion(m.deformation, labels, {1});
  g.inverted = m.result.distortion.inverted_in_output + m.result.distortion.inverted_in_texture;
  if (out) *out = m;
  return g;
}

} // namespace

BOOST_AUTO_TEST_SUITE(object_lens)

BOOST_AUTO_TEST_CASE(gauge_of_an_ellipsoid_is_its_scaled_copies) {
  const L4::Volume_3 v = ellipsoid_label();
  const L4::Object_lens_3 lens(v, {1}, 2.0, 0.5);
  BOOST_TEST((lens.centre() - Eigen::Vector3d(32, 24, 24)).norm() < 0.1);
  // R(u) is the ellipsoid's radius along u, within a voxel
  for (const Eigen::Vector3d& u : {Eigen::Vector3d(1, 0, 0), Eigen::Vector3d(0, 1, 0),
                                   Eigen::Vector3d(0, 0, -1), Eigen::Vector3d(1, 1, 1)}) {
    const Eigen::Vector3d n = u.normalized();
    const double exact =
        1 / std::sqrt(std::pow(n[0] / 12, 2) + std::pow(n[1] / 6, 2) + std::pow(n[2] / 6, 2));
    BOOST_TEST(std::abs(lens.boundary_distance(u) - exact) < 1.0, "R" << u.transpose());
    // the object scaled by s about its centre is the gauge's level set s
    for (double s : {0.5, 1.0, 1.7})
      BOOST_TEST(std::abs(lens.gauge(lens.centre() + s * exact * n) - s) < s / exact + 1e-9);
  }
  // the object is the flat top (d <= f), the border is the object scaled by k
  BOOST_TEST(lens.normalized_distance(lens.centre() + Eigen::Vector3d(11.5, 0, 0)) <= 0.5);
  BOOST_TEST(std::abs(lens.normalized_distance(lens.centre() + Eigen::Vector3d(0, 0, 12)) - 1) <
             0.1);
  L4::Point_3 lo, hi;
  BOOST_TEST(lens.support_box(lo, hi));
  BOOST_TEST(lo[0] <= 32 - 24 + 1e-9);
  BOOST_TEST(hi[0] >= 32 + 24 - 1e-9);
}

BOOST_AUTO_TEST_CASE(magnified_ellipsoid_keeps_its_axis_ratios_at_volume_x2) {
  const L4::Volume_3 v = ellipsoid_label();
  const L4::Tetrahedral_mesh_3 mesh = L4::make_volume_mesh(v, P::mesh_resolution(40));
  // the shape-keeping mode (height exponent 1): the drop along u is proportional to R(u)
  const L4::Object_lens_3 lens(v, {1}, 2.0, 0.5, 33, "", 0.0, 0.0, 0.0, 1.0);
  BOOST_TEST(lens.height_exponent() == 1.0);
  const Grown g = grow_object(v, mesh, lens, 2.0);
  BOOST_TEST_MESSAGE("ellipsoid 12x6x6, shape-keeping object lens k=2: voxels x"
                     << g.ratio << " at H=" << g.height << " mm (" << g.evaluations
                     << " runs), axes x" << g.shape.axis_ratios.transpose() << ", spread "
                     << g.shape.spread << ", object s1/s3 mean " << g.cells.mean << ", inverted "
                     << g.inverted);
  // the object mode reaches its target within 2 %
  BOOST_TEST(std::abs(g.ratio / 2.0 - 1) < 0.02);
  // a scaled copy: the three axes of the moment ellipsoid grow by the same factor within 5 %
  // (measured on this grid, 40 vertices per axis: x1.251 1.291 1.265, spread 1.032, object
  // s1/s3 mean 1.39; the gauge lens of constant height, height exponent 0, gives x1.171 1.333
  // 1.308, spread 1.139), each within 5 % of the linear zoom cbrt(2)
  BOOST_TEST(g.shape.spread <= 1.05);
  for (int a = 0; a < 3; ++a)
    BOOST_TEST(std::abs(g.shape.axis_ratios[a] / std::cbrt(2.0) - 1) < 0.05);
  BOOST_TEST(g.inverted == 0u);
}

BOOST_AUTO_TEST_CASE(bent_tube_cells_are_less_distorted_than_under_the_skeleton_lens) {
  // (and less under the offset lens than under the shape-keeping mode)
  const double R = 20, r = 5;
  auto arc = [&](const Eigen::Vector3d& p) {
    const double a = std::min(M_PI / 2, std::max(0.0, std::atan2(p[1] - 12, p[0] - 12)));
    return (p - Eigen::Vector3d(12 + R * std::cos(a), 12 + R * std::sin(a), 16)).norm();
  };
  const L4::Volume_3 v = make_label_volume({{56, 56, 32}}, [&](const Eigen::Vector3d& p) {
    return p[0] >= 12 && p[1] >= 12 && arc(p) <= r;
  });
  const L4::Tetrahedral_mesh_3 mesh = L4::make_volume_mesh(v, P::mesh_resolution(40));
  const L4::Skeleton_lens_result sk = L4::make_skeleton_lens(v, {1});
  const Grown s = grow_object(v, mesh, sk.lens, 2.0);
  const Grown o =
      grow_object(v, mesh, L4::Object_lens_3(v, {1}, 2.0, 0.5, 33, "", 0.0, 0.0, 0.0, 1.0), 2.0);
  BOOST_TEST_MESSAGE("bent tube at voxels x2: skeleton lens object s1/s3 mean "
                     << s.cells.mean << " (axes x" << s.shape.axis_ratios.transpose() << ", spread "
                     << s.shape.spread << "), shape-keeping object lens " << o.cells.mean
                     << " (axes x" << o.shape.axis_ratios.transpose() << ", spread "
                     << o.shape.spread << ")");
  BOOST_TEST(s.cells.cells > 0u);
  BOOST_TEST(o.cells.cells > 0u);
  // measured: the shape-keeping mode 1.97 against the skeleton lens's 2.45 (spreads 1.24 and
  // 1.20; the gauge lens of constant height: 1.40, spread 1.29)
  BOOST_TEST(o.cells.mean < s.cells.mean);
  // the offset lens (a band of 4 voxels around the tube): the same fall-off along the whole
  // curved tube; measured 1.37, spread 1.20, no inverted cell
  const Grown b = grow_object(v, mesh, L4::Object_offset_lens_3(v, {1}, 4.0), 2.0);
  BOOST_TEST_MESSAGE("bent tube at voxels x2: offset lens object s1/s3 mean "
                     << b.cells.mean << " (axes x" << b.shape.axis_ratios.transpose() << ", spread "
                     << b.shape.spread << ")");
  BOOST_TEST(std::abs(b.ratio / 2.0 - 1) < 0.02);
  BOOST_TEST(b.cells.mean < o.cells.mean);
  BOOST_TEST(b.cells.mean < 1.6);
  BOOST_TEST(b.inverted == 0u);
  // the similarity lens over that offset lens (issue 13): the object's cells are similarities
  const Grown q = grow_similar(
      v, mesh, std::make_shared<L4::Object_offset_lens_3>(v, std::vector<int>{1}, 4.0), 2.0);
  BOOST_TEST_MESSAGE("bent tube at voxels x2: similarity lens object s1/s3 mean "
                     << q.cells.mean << " (axes x" << q.shape.axis_ratios.transpose() << ", spread "
                     << q.shape.spread << ", inverted " << q.inverted << ")");
  BOOST_TEST(q.cells.mean < s.cells.mean);
  BOOST_TEST(q.cells.mean < b.cells.mean);
  BOOST_TEST(q.inverted == 0u);
}

BOOST_AUTO_TEST_CASE(height_search_reaches_its_target_or_says_why) {
  // an analytic ratio: 1 + h^2 reaches 3 at h = sqrt(2)
  int n = 0;
  double reached = 0;
  const double h =
      L4::search_lens_height([](double x) { return 1 + x * x; }, 3.0, 0.1, 0.005, 30, &n, &reached);
  BOOST_TEST(std::abs(reached / 3.0 - 1) <= 0.005);
  BOOST_TEST(std::abs(h - std::sqrt(2.0)) < 0.01);
  // a ratio that never reaches the target
  check_error([] { L4::search_lens_height([](double) { return 1.5; }, 2.0, 1.0, 0.01, 8); },
              L4::Error_code::MAGNIFICATION_OUT_OF_REACH);
  check_error([] { L4::search_lens_height([](double x) { return 1 + x; }, 0.5, 1.0); },
              L4::Error_code::INVALID_PARAMETER);
}

BOOST_AUTO_TEST_CASE(axis_weights_scale_the_drop_along_the_moment_axes) {
  const L4::Volume_3 v = ellipsoid_label();
  const L4::Object_lens_3 lens(v, {1}, 2.0, 0.5, 33, "", 0.0, 0.0, 0.0, 1.0);
  BOOST_TEST(lens.axis_weights() == Eigen::Vector3d::Ones());
  // the long moment axis is x
  BOOST_TEST(std::abs(std::abs(lens.moment_axes().col(0)[0]) - 1) < 1e-6);
  // weights 1: the same lens
  const L4::Object_lens_3 same = lens.with_axis_weights(Eigen::Vector3d::Ones());
  const L4::Object_lens_3 half = lens.with_axis_weights(Eigen::Vector3d(1, 0.5, 0.5));
  const L4::Point_3 c = lens.centre();
  for (const L4::Point_3& d : {L4::Point_3(9, 0, 0), L4::Point_3(0, 4, 1), L4::Point_3(3, 5, 6)})
    BOOST_TEST(same.normalized_distance(c + d) == lens.normalized_distance(c + d));
  // the plateau profile's relative height S at normalized distance d (the inverse of the lens's
  // mapping): the drop on the boundary along y is halved by the weight 0.5, along x unchanged
  auto height = [](double d) {
    if (d <= 0.5) return 1.0;
    const double x = (d - 0.5) / 0.5;
    return 1 - x * x * x * (x * (6 * x - 15) + 10);
  };
  const L4::Point_3 on_x = c + L4::Point_3(lens.boundary_distance(L4::Point_3::UnitX()), 0, 0);
  const L4::Point_3 on_y = c + L4::Point_3(0, lens.boundary_distance(L4::Point_3::UnitY()), 0);
  BOOST_TEST(std::abs(height(half.normalized_distance(on_x)) -
                      height(lens.normalized_distance(on_x))) < 1e-6);
  BOOST_TEST(std::abs(height(half.normalized_distance(on_y)) -
                      0.5 * height(lens.normalized_distance(on_y))) < 1e-6);
  // continuous at the centre: the factor there is mean(w) / max(w) in every direction
  const double e = 1e-4;
  BOOST_TEST(std::abs(half.normalized_distance(c + L4::Point_3(e, 0, 0)) -
                      half.normalized_distance(c + L4::Point_3(0, 0, e))) < 1e-3);
  BOOST_TEST(half.description().find("axis weights=1/0.5/0.5") != std::string::npos);
  check_error([&] { lens.with_axis_weights(Eigen::Vector3d(1, 0, 1)); },
              L4::Error_code::INVALID_PARAMETER);
  check_error([&] { lens.with_axis_weights(Eigen::Vector3d(1, NAN, 1)); },
              L4::Error_code::INVALID_PARAMETER);
  check_error([&] { L4::Object_lens_3(v, {1}).with_axis_weights(Eigen::Vector3d::Ones()); },
              L4::Error_code::INVALID_PARAMETER);
}

BOOST_AUTO_TEST_CASE(axis_calibration_finds_the_fixed_point_of_a_model) {
  // a model of the pipeline: axis i grows by c w_i^0.4 / (w_0 w_1 w_2)^(0.4/3) * b_i at a fixed
  // volume (b: the uncalibrated bias); the fixed point equalizes the axes: w_i ~ b_i^(-1/0.4)
  const Eigen::Vector3d b(1.0, 1.15, 1.2);
  int calls = 0;
  auto model = [&](const Eigen::Vector3d& w) {
    ++calls;
    Eigen::Vector3d a;
    for (int i = 0; i < 3; ++i)
      a[i] = b[i] * std::pow(w[i], 0.4) / std::pow(w.prod(), 0.4 / 3);
    a *= std::cbrt(2.0 / a.prod());
    L4::Object_shape_change s;
    s.volume_ratio = 2.0;
    s.axis_ratios = a;
    s.spread = a.maxCoeff() / a.minCoeff();
    return s;
  };
  std::vector<L4::Object_calibration_run> runs;
  // a wrong initial slope (0.2 against 0.4): the secant corrects it
  const Eigen::Vector3d w =
      L4::calibrate_object_axis_weights(model, 6, 1.001, 0.2, Eigen::Vector3d::Ones(), &runs);
  for (const auto& r : runs)
    BOOST_TEST_MESSAGE("calibration run: weights " << r.weights.transpose() << ", spread "
                                                   << r.shape.spread);
  BOOST_TEST(calls == int(runs.size()));
  BOOST_TEST(runs.front().shape.spread > 1.19);
  BOOST_TEST(model(w).spread <= 1.001);
  BOOST_TEST(w.maxCoeff() == 1.0);
  BOOST_TEST(std::abs(w[1] / w[2] - std::pow(1.2 / 1.15, 2.5)) < 0.01);
  // a model whose slope has the other sign than the initial one: the runs that get worse are
  // followed by steps back, and the weights returned are those of the best run (the start's)
  std::vector<L4::Object_calibration_run> wrong;
  const Eigen::Vector3d kept = L4::calibrate_object_axis_weights(
      [&](const Eigen::Vector3d& x) { return model(x.cwiseInverse()); }, 3, 1.001, 0.4,
      Eigen::Vector3d::Ones(), &wrong);
  BOOST_TEST(wrong.size() == 4u);
  BOOST_TEST(wrong[1].shape.spread > wrong[0].shape.spread);
  BOOST_TEST(wrong[2].shape.spread < wrong[1].shape.spread);
  BOOST_TEST(kept == Eigen::Vector3d::Ones());
  // no iteration: the start's run only
  calls = 0;
  L4::calibrate_object_axis_weights(model, 0);
  BOOST_TEST(calls == 1);
  check_error([&] { L4::calibrate_object_axis_weights(model, -1); },
              L4::Error_code::INVALID_PARAMETER);
  check_error([&] { L4::calibrate_object_axis_weights(model, 2, 1.01, 0.0); },
              L4::Error_code::INVALID_PARAMETER);
}

BOOST_AUTO_TEST_CASE(offset_lens_band_is_the_distance_or_the_harmonic_coordinate) {
  // a ball of radius 8 voxels about (24, 24, 24)
  const L4::Volume_3 v = make_label_volume({{48, 48, 48}}, [](const Eigen::Vector3d& p) {
    return (p - Eigen::Vector3d(24, 24, 24)).norm() <= 8;
  });
  const L4::Object_offset_lens_3 distance(v, {1}, 8.0), harmonic(v, {1}, 8.0, 0.5, 0.0, true);
  const L4::Point_3 c(24, 24, 24);
  BOOST_TEST((distance.centre() - c).norm() < 1e-9);
  // the signed distance to the ball's nearest-voxel boundary (radius 8.5 within a voxel; inside,
  // the nearest voxel out of the ball is (8, 1, 0) at 8.06 from the centre)
  for (const L4::Point_3& u : {L4::Point_3(1, 0, 0), L4::Point_3(0, 0.6, 0.8)}) {
    for (double t : {0.0, 4.0, 12.0, 15.0})
      BOOST_TEST(std::abs(distance.signed_distance(c + t * u) - (t - 8.5)) < (t < 8 ? 1.0 : 0.6),
                 "t " << t << ": " << distance.signed_distance(c + t * u));
    // f on the boundary, 1 at the width beyond it, in between the distance over the width
    BOOST_TEST(std::abs(distance.normalized_distance(c + 8.5 * u) - 0.5) < 0.05);
    BOOST_TEST(std::abs(distance.normalized_distance(c + 12.5 * u) - 0.75) < 0.05);
    BOOST_TEST(distance.normalized_distance(c + 17 * u) >= 1.0);
    BOOST_TEST(distance.normalized_distance(c + 30 * u) >= 1.0);
    BOOST_TEST(distance.normalized_distance(c + 2 * u) < 0.5);
    // the harmonic coordinate between spheres of radii a and b: (1/a - 1/t) / (1/a - 1/b),
    // 0.70 at mid-band against the distance's 0.5 (a = 8: the object's outermost voxel centres
    // hold the 0; b = 16.5: the first voxel centres 8 beyond the boundary hold the 1)
    const double a = 8, b = 16.5, t = 12.5;
    const double exact = (1 / a - 1 / t) / (1 / a - 1 / b);
    const double x = (harmonic.normalized_distance(c + t * u) - 0.5) / 0.5;
    BOOST_TEST(std::abs(x - exact) < 0.04, "harmonic " << x << " against " << exact);
  }
  L4::Point_3 lo, hi;
  BOOST_TEST(distance.support_box(lo, hi));
  BOOST_TEST((lo.array() <= 24 - 16.5).all());
  BOOST_TEST((hi.array() >= 24 + 16.5).all());
  BOOST_TEST(std::abs(distance.radius() - (std::cbrt(3 * 2109.0 / (4 * M_PI)) + 8)) < 0.5);
  // per-axis widths: the band along the weight-0.5 axis is half as wide
  const L4::Object_offset_lens_3 w = distance.with_axis_weights(Eigen::Vector3d(1, 1, 0.5));
  BOOST_TEST(w.description().find("axis weights=1/1/0.5") != std::string::npos);
  check_error([&] { harmonic.with_axis_weights(Eigen::Vector3d::Ones()); },
              L4::Error_code::INVALID_PARAMETER);
  check_error([&] { distance.with_axis_weights(Eigen::Vector3d(1, -1, 1)); },
              L4::Error_code::INVALID_PARAMETER);
  check_error([&] { L4::Object_offset_lens_3(v, {1}, 0.0); }, L4::Error_code::INVALID_PARAMETER);
  check_error([&] { L4::Object_offset_lens_3(v, {2}, 4.0); }, L4::Error_code::INVALID_PARAMETER);
  check_error([&] { L4::Object_offset_lens_3(v, {1}, 4.0, 1.0); },
              L4::Error_code::INVALID_PARAMETER);
}

BOOST_AUTO_TEST_CASE(similarity_lens_magnifies_the_ellipsoid_as_a_scaled_copy) {
  // about a voxel centre, the nearest-voxel label of the exact similarity x1.26 has axes x1.288
  // 1.215 1.215 and 1.886 times the voxels (the grid's aliasing, measured; see grow_similar):
  // the ellipsoid is off the grid here
  const L4::Volume_3 v = ellipsoid_label(Eigen::Vector3d(0.37, 0.21, 0.43));
  const L4::Tetrahedral_mesh_3 mesh = L4::make_volume_mesh(v, P::mesh_resolution(40));
  auto lift = std::make_shared<L4::Object_offset_lens_3>(v, std::vector<int>{1}, 6.0);
  L4::Volume_magnification m;
  const Grown g = grow_similar(v, mesh, lift, 2.0, &m);
  BOOST_TEST_MESSAGE("ellipsoid 12x6x6, similarity lens (offset lift 6 mm): voxels x"
                     << g.ratio << " at H=" << g.height << " mm, axes x"
                     << g.shape.axis_ratios.transpose() << ", spread " << g.shape.spread
                     << ", object s1/s3 mean " << g.cells.mean << ", inverted " << g.inverted);
  // the zoom is the request's: the volume grows by s^3 = 2 (voxel quantization aside)
  BOOST_TEST(std::abs(g.ratio / 2.0 - 1) < 0.03);
  // the moment ellipsoid's axis ratios are the input's within 5 %: each axis grows by cbrt(2)
  BOOST_TEST(g.shape.spread <= 1.05);
  for (int a = 0; a < 3; ++a)
    BOOST_TEST(std::abs(g.shape.axis_ratios[a] / std::cbrt(2.0) - 1) < 0.05);
  // the object's cells are similarities (s1/s3 = 1) but for the ones straddling its border
  BOOST_TEST(g.cells.mean < 1.1);
  BOOST_TEST(g.inverted == 0u);
}

// On a labelled Mesh_3 mesh of the ellipsoid (objshape: the lens of `lens4d magnify --mesh
// mesh3`): the magnified mesh and its texture pass check_tetrahedral_mesh, no cell inverts, and
// the ellipsoid is a scaled copy (spread <= 1.05) of volume x2 (within 3 %).
BOOST_AUTO_TEST_CASE(similarity_lens_on_a_mesh_3_mesh_keeps_it_valid) {
  const L4::Volume_3 v = ellipsoid_label(Eigen::Vector3d(0.37, 0.21, 0.43));
  const L4::Labeled_tetrahedral_mesh lm =
      L4::make_labeled_tetrahedral_mesh(v, P::mesh_cell_size(3.0).mesh_facet_size(2.0));
  auto lift = std::make_shared<L4::Object_offset_lens_3>(v, std::vector<int>{1}, 6.0);
  L4::Volume_magnification m;
  const Grown g = grow_similar(v, lm.mesh, lift, 2.0, &m);
  BOOST_TEST_MESSAGE("Mesh_3 ellipsoid ("
                     << lm.mesh.number_of_cells() << " cells), similarity lens: voxels x" << g.ratio
                     << ", spread " << g.shape.spread << ", inverted " << g.inverted);
  L4::Tetrahedral_mesh_3 out = lm.mesh, texture = lm.mesh;
  out.points = m.result.points;
  out.texture = m.result.texture;
  texture.points = m.result.texture;
  for (const L4::Tetrahedral_mesh_3* t : {&out, &texture}) {
    const L4::Mesh_validity_report rep = L4::check_tetrahedral_mesh(*t);
    BOOST_TEST(rep.is_valid(), rep.to_string());
    BOOST_TEST(rep.inverted_cells == 0u);
  }
  BOOST_TEST(g.inverted == 0u);
  BOOST_TEST(std::abs(g.ratio / 2.0 - 1) < 0.03);
  BOOST_TEST(g.shape.spread <= 1.05);
}

BOOST_AUTO_TEST_CASE(similarity_lens_prescribes_phi_exactly_and_only_there) {
  // two balls (several objects at once), radius 5 voxels, on the grid mesh
  const L4::Volume_3 v = make_label_volume({{48, 32, 32}}, [](const Eigen::Vector3d& p) {
    return (p - Eigen::Vector3d(14, 16, 16)).norm() <= 5 ||
           (p - Eigen::Vector3d(34, 16, 16)).norm() <= 5;
  });
  L4::Volume_3 two = v; // the second ball is label 2
  for (int k = 0; k < v.dims[2]; ++k)
    for (int j = 0; j < v.dims[1]; ++j)
      for (int i = 24; i < v.dims[0]; ++i)
        if (v(i, j, k) == 1) two(i, j, k) = 2;
  const L4::Tetrahedral_mesh_3 mesh = L4::make_volume_mesh(two, P::mesh_resolution(32));
  L4::Lens_set_3 lenses;
  std::vector<L4::Object_similarity_lens_3> sims;
  for (int id : {1, 2}) {
    auto lift = std::make_shared<L4::Object_offset_lens_3>(two, std::vector<int>{id}, 4.0);
    sims.emplace_back(two, std::vector<int>{id}, lift, 1.2);
    lenses.add(sims.back());
  }
  const auto np = P::lens_profile(L4::Lens_profile::PLATEAU).lens_height(6.0);
  L4::Magnification_precomputation pre(mesh);
  const L4::Magnification_result r = L4::magnify(pre, lenses, np);
  std::vector<char> on(mesh.points.size(), 0);
  for (const auto& s : sims) {
    std::vector<L4::Index> vs;
    std::vector<L4::Point_3> phi;
    s.texture_constraints(pre.mesh(), r.points, vs, phi);
    BOOST_TEST(vs.size() > 20u);
    std::size_t exact = 0;
    const L4::Point_3 c2 = s.output_centre(pre.mesh(), r.points);
    for (std::size_t i = 0; i < vs.size(); ++i) {
      exact += r.texture[vs[i]] == phi[i];
      on[vs[i]] = 1;
      // the value is the similarity c + (p' - c') / s
      BOOST_TEST((phi[i] - (s.centre() + (r.points[vs[i]] - c2) / 1.2)).norm() < 1e-12);
    }
    BOOST_TEST(exact == vs.size()); // bit for bit
  }
  // the other vertices are free: the same lenses without the constraint give another phi there
  // but for the outer boundary, and the same flattening (the flattening does not read phi)
  L4::Lens_set_3 lifts;
  for (const auto& s : sims)
    lifts.add_shared(std::shared_ptr<const L4::Lens_3>(&s.lift(), [](const L4::Lens_3*) {}));
  const L4::Magnification_result f = L4::magnify(mesh, lifts, np);
  BOOST_TEST(f.points == r.points);
  std::size_t moved = 0, free = 0;
  for (std::size_t i = 0; i < mesh.points.size(); ++i)
    if (!on[i] && !pre.mesh().is_boundary[i]) {
      ++free;
      moved += (f.texture[i] - r.texture[i]).norm() > 1e-6;
    }
  BOOST_TEST(moved > free / 4);
  BOOST_TEST(r.distortion.inverted_in_output + r.distortion.inverted_in_texture == 0u);
  // an empty constraint set is the transfer without constraints, bit for bit
  const std::vector<L4::Point_4> p4 = L4::lift_to_4d(mesh.points, f.heights);
  const L4::internal::Options o = L4::internal::read_options(np);
  const std::vector<L4::Point_3> plain =
      L4::internal::harmonic_texture_transfer(mesh, p4, o, nullptr);
  const std::vector<L4::Point_3> empty =
      L4::internal::harmonic_texture_transfer(mesh, p4, o, nullptr, nullptr, nullptr, nullptr,
                                              nullptr, L4::internal::Texture_constraints());
  BOOST_TEST(plain == empty);
}

BOOST_AUTO_TEST_CASE(bad_object_lens_parameters_are_errors) {
  const L4::Volume_3 v = ellipsoid_label();
  check_error([&] { L4::Object_lens_3(v, {2}); }, L4::Error_code::INVALID_PARAMETER);
  check_error([&] { L4::Object_lens_3(v, {}); }, L4::Error_code::INVALID_PARAMETER);
  check_error([&] { L4::Object_lens_3(v, {1}, 1.0); }, L4::Error_code::INVALID_PARAMETER);
  check_error([&] { L4::Object_lens_3(v, {1}, 2.0, 1.0); }, L4::Error_code::INVALID_PARAMETER);
  check_error([&] { L4::Object_lens_3(v, {1}, 2.0, 0.5, 33, "", 0.0, 0.0, 0.0, -1.0); },
              L4::Error_code::INVALID_PARAMETER);
  check_error([&] { L4::Object_lens_3(v, {1}, 2.0, 0.5, 33, "", 0.0, 0.0, 0.5, 1.0); },
              L4::Error_code::INVALID_PARAMETER);
  auto lift = std::make_shared<L4::Sphere_lens_3>(Eigen::Vector3d(32, 24, 24), 20.0);
  check_error([&] { L4::Object_similarity_lens_3(v, {2}, lift, 1.2); },
              L4::Error_code::INVALID_PARAMETER);
  check_error([&] { L4::Object_similarity_lens_3(v, {1}, nullptr, 1.2); },
              L4::Error_code::INVALID_PARAMETER);
  check_error([&] { L4::Object_similarity_lens_3(v, {1}, lift, 0.9); },
              L4::Error_code::INVALID_PARAMETER);
  check_error([&] { L4::Object_similarity_lens_3(v, {1}, lift, 1.2, -1); },
              L4::Error_code::INVALID_PARAMETER);
}

// ---- make_object_similarity_lens() (simparams): the lens from named parameters

namespace {

// The constraints of `lens` on `mesh` for the flattened positions `flat`.
std::pair<std::vector<L4::Index>, std::vector<L4::Point_3>>
constraints_of(const L4::Object_similarity_lens_3& lens, const L4::Tetrahedral_mesh_3& mesh,
               const std::vector<L4::Point_3>& flat) {
  std::pair<std::vector<L4::Index>, std::vector<L4::Point_3>> c;
  lens.texture_constraints(mesh, flat, c.first, c.second);
  return c;
}

// Flattened positions that move the ellipsoid's vertices outward (x 1.2 about its centre, so
// that its image reaches past the object) and the others not at all.
std::vector<L4::Point_3> grown_positions(const L4::Tetrahedral_mesh_3& mesh) {
  std::vector<L4::Point_3> flat = mesh.points;
  const L4::Point_3 c(32, 24, 24);
  for (L4::Point_3& p : flat)
    if ((p - c).norm() < 14) p = c + 1.2 * (p - c);
  return flat;
}

} // namespace

// The entry point reads the named parameters into exactly the constructor's lens: the same
// zoom (cbrt(object_magnification), else magnification, else cbrt(2)), rings, lift (the offset
// lens of band object_band_width, core fraction plateau_fraction), lift factor and name, and
// the same phi constraints bit for bit.
BOOST_AUTO_TEST_CASE(similarity_lens_from_named_parameters_is_the_constructors) {
  const L4::Volume_3 v = ellipsoid_label();
  const L4::Tetrahedral_mesh_3 mesh = L4::make_volume_mesh(v, P::mesh_resolution(24));
  const std::vector<L4::Point_3> flat = grown_positions(mesh);
  const L4::Object_similarity_lens_3 made =
      L4::make_object_similarity_lens(v, {1},
                                      P::object_similarity_rings(2)
                                          .object_lift_height_factor(0.25)
                                          .object_band_width(5.0)
                                          .plateau_fraction(0.4)
                                          .magnification(1.3));
  const L4::Object_similarity_lens_3 built(
      v, {1}, std::make_shared<L4::Object_offset_lens_3>(v, std::vector<int>{1}, 5.0, 0.4), 1.3, 2,
      L4::Similarity_centre::FLATTENED, "label 1", 0.25);
  BOOST_TEST(made.zoom() == 1.3);
  BOOST_TEST(made.rings() == 2);
  BOOST_TEST(made.lift_height_factor() == 0.25);
  BOOST_TEST(made.description() == built.description());
  BOOST_TEST(made.radius() == built.radius());
  for (const L4::Point_3& p : mesh.points)
    if (made.normalized_distance(p) != built.normalized_distance(p)) {
      BOOST_ERROR("the lifts differ at " << p.transpose());
      break;
    }
  const auto a = constraints_of(made, mesh, flat), b = constraints_of(built, mesh, flat);
  BOOST_TEST(a.first.size() > 50u);
  BOOST_TEST(a.first == b.first);
  BOOST_TEST(a.second == b.second); // bit for bit
  // the zoom's sources, and the defaults (rings 1, no lift, band 12, s = cbrt(2))
  BOOST_TEST(L4::make_object_similarity_lens(v, {1}, P::object_magnification(1.8)).zoom() ==
             std::cbrt(1.8));
  const L4::Object_similarity_lens_3 d = L4::make_object_similarity_lens(v, {1});
  BOOST_TEST(d.zoom() == std::cbrt(2.0));
  BOOST_TEST(d.rings() == 1);
  BOOST_TEST(d.lift_height_factor() == 0.0);
  BOOST_TEST(d.lift().radius() == L4::Object_offset_lens_3(v, {1}, 12.0, 0.5).radius());
}

// object_similarity_rings k fixes phi on the vertices whose similarity image is in the object
// (k = 0) and on k rings of cells around them: each ring adds exactly the vertices of the cells
// that touch the previous set.
BOOST_AUTO_TEST_CASE(similarity_rings_add_one_ring_of_cells_each) {
  const L4::Volume_3 v = ellipsoid_label();
  const L4::Tetrahedral_mesh_3 mesh = L4::make_volume_mesh(v, P::mesh_resolution(24));
  const std::vector<L4::Point_3> flat = grown_positions(mesh);
  std::vector<std::size_t> counts;
  std::vector<char> expected;
  for (int k = 0; k <= 3; ++k) {
    const auto c = constraints_of(
        L4::make_object_similarity_lens(v, {1}, P::object_similarity_rings(k)), mesh, flat);
    std::vector<char> on(mesh.points.size(), 0);
    for (L4::Index i : c.first)
      on[i] = 1;
    if (k > 0) BOOST_TEST((on == expected), "ring " << k << " is not the previous set's ring");
    expected = on; // the next ring: every vertex of a cell that touches the set
    for (const L4::Cell& cell : mesh.cells)
      if (on[cell[0]] || on[cell[1]] || on[cell[2]] || on[cell[3]])
        for (L4::Index i : cell)
          expected[i] = 1;
    counts.push_back(c.first.size());
  }
  BOOST_TEST(counts[0] > 10u);
  for (std::size_t k = 1; k < counts.size(); ++k)
    BOOST_TEST(counts[k] > counts[k - 1], "rings " << k << ": " << counts[k]);
}

// magnification(m) does not search the strength of a lens that fixes phi: alone, the run is the
// one without a target, bit for bit (one evaluation, the similarity's zoom); beside a sphere lens,
// the sphere's strength is searched to m and the similarity lens keeps its own.
BOOST_AUTO_TEST_CASE(magnification_search_leaves_the_similarity_lens_its_zoom) {
  const L4::Volume_3 v = ellipsoid_label();
  const L4::Tetrahedral_mesh_3 mesh = L4::make_volume_mesh(v, P::mesh_resolution(32));
  const L4::Object_similarity_lens_3 sim = L4::make_object_similarity_lens(
      v, {1}, P::magnification(1.3).object_lift_height_factor(0.05).object_band_width(4.0));
  BOOST_TEST(!L4::is_zoom_searched(sim)); // the rule magnify() and lens4d both ask
  BOOST_TEST(L4::is_zoom_searched(sim.lift()));
  L4::Lens_set_3 alone;
  alone.add(sim);
  alone.set_strength(0, sim.lift_height_factor());
  const auto np = P::lens_profile(L4::Lens_profile::PLATEAU);
  const L4::Magnification_result a = L4::magnify(mesh, alone, np.magnification(1.3));
  const L4::Magnification_result b = L4::magnify(mesh, alone, np);
  BOOST_TEST(a.magnification_evaluations == 1);
  BOOST_TEST(a.points == b.points);
  BOOST_TEST(a.texture == b.texture);
  BOOST_TEST(a.lens_heights == b.lens_heights);
  BOOST_TEST(std::abs(a.centre_magnification(0) / 1.3 - 1) < 0.01, a.centre_magnification(0));
  // a sphere lens away from the object (its ball ends 15 mm from it), searched to m = 1.25
  L4::Lens_set_3 both = alone;
  both.add(L4::Sphere_lens_3(L4::Point_3(10, 10, 10), 8.0));
  const L4::Magnification_result c = L4::magnify(mesh, both, np.magnification(1.25));
  BOOST_TEST(c.magnification_evaluations > 1);
  BOOST_TEST(std::abs(c.centre_magnification(1) / 1.25 - 1) <= 0.02, c.centre_magnification(1));
  BOOST_TEST(c.lens_heights[0] == b.lens_heights[0]); // the similarity lens's strength is kept
  BOOST_TEST(std::abs(c.centre_magnification(0) / 1.3 - 1) < 0.01, c.centre_magnification(0));
}

// A bad value is an Error naming the named parameter and the value.
BOOST_AUTO_TEST_CASE(similarity_lens_bad_named_parameters_name_themselves) {
  const L4::Volume_3 v = ellipsoid_label();
  const double nan = std::nan("");
  const auto make = [&](const auto& np) { L4::make_object_similarity_lens(v, {1}, np); };
  const std::vector<std::pair<std::string, std::function<void()>>> rows = {
      {"object_similarity_rings = -1", [&] { make(P::object_similarity_rings(-1)); }},
      {"object_similarity_rings = 17", [&] { make(P::object_similarity_rings(17)); }},
      {"object_lift_height_factor = -0.5", [&] { make(P::object_lift_height_factor(-0.5)); }},
      {"object_lift_height_factor = nan", [&] { make(P::object_lift_height_factor(nan)); }},
      {"object_lift_height_factor = inf",
       [&] { make(P::object_lift_height_factor(std::numeric_limits<double>::infinity())); }},
      {"object_magnification = 0.5", [&] { make(P::object_magnification(0.5)); }},
      {"object_magnification = nan", [&] { make(P::object_magnification(nan)); }},
      {"object_magnification = -2", [&] { make(P::object_magnification(-2.0)); }},
      {"magnification = 0.5", [&] { make(P::magnification(0.5)); }},
      {"magnification = nan", [&] { make(P::magnification(nan)); }},
      {"object_magnification and magnification = 1.2",
       [&] { make(P::object_magnification(1.5).magnification(1.2)); }},
      {"object_band_width = 0", [&] { make(P::object_band_width(0.0)); }},
      {"plateau_fraction = 0", [&] { make(P::plateau_fraction(0.0)); }},
  };
  for (const auto& row : rows) {
    const std::string m = error_message(row.second);
    BOOST_TEST(m.find(row.first) != std::string::npos, "'" << m << "' does not name " << row.first);
    BOOST_TEST(m.find('\n') == std::string::npos);
  }
  BOOST_TEST(error_message([&] { L4::make_object_similarity_lens(v, {2}); }) != "");
}

BOOST_AUTO_TEST_SUITE_END()
