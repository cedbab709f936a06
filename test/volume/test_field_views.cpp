// The pictures' fields without their volumes (issue 10): the views made voxel by voxel (lens
// distance before, lens distance and cell values after a deformation) equal those taken from the
// whole field volumes, the figures made from them have the same pixels, and the rasterizer's
// results (resampling, views) do not depend on its number of threads.
#include "volume_test_support.h"

#include <CGAL_Lens4D/IO/pictures.h>
#include <CGAL_Lens4D/internal/folded_views.h>

#include <Eigen/Geometry>

#include <cmath>
#include <cstring>

using namespace volume_test;
namespace P = CGAL::Lens4D::parameters;

namespace {

// Equal values, NaN equal to NaN, bit for bit otherwise (+0 and -0 apart).
bool same(const std::vector<double>& a, const std::vector<double>& b) {
  if (a.size() != b.size()) return false;
  for (std::size_t i = 0; i < a.size(); ++i)
    if (!(std::isnan(a[i]) && std::isnan(b[i])) && std::memcmp(&a[i], &b[i], sizeof(double)) != 0)
      return false;
  return true;
}

void check_same_views(const L4::Field_views& a, const L4::Field_views& b, bool minima) {
  BOOST_TEST((a.dims == b.dims));
  BOOST_TEST((a.voxel == b.voxel));
  for (int axis = 0; axis < 3; ++axis) {
    BOOST_TEST(same(a.slices[axis], b.slices[axis]), "slice " << axis);
    BOOST_TEST(a.minima[axis].empty() == !minima);
    BOOST_TEST(same(a.minima[axis], b.minima[axis]), "minimum " << axis);
  }
}

struct Ch2_run {
  L4::Sphere_lens_3 lens = L4::sphere_lens_in_mm(ch2(), {20.0, -20.0, 10.0}, 25.0);
  L4::Lens_set_3 set;
  L4::Volume_magnification m;
  std::array<int, 3> voxel{{0, 0, 0}};
  Ch2_run() {
    set.add(lens);
    m = L4::magnify_volume(ch2(), set, P::mesh_resolution(24));
    const Eigen::Vector3d c = ch2().voxel_of_world(lens.centre());
    for (int a = 0; a < 3; ++a)
      voxel[a] = int(std::lround(c[a]));
  }
};

const Ch2_run& ch2_run() {
  static const Ch2_run r;
  return r;
}

} // namespace

BOOST_AUTO_TEST_SUITE(field_views)

BOOST_AUTO_TEST_CASE(views_made_voxel_by_voxel_equal_the_whole_volumes_views) {
  const Ch2_run& r = ch2_run();
  const L4::Volume_3& v = ch2();
  const L4::Volume_3 before =
      L4::make_field_volume(v, [&](const L4::Point_3& p) { return r.set.normalized_distance(p); });
  check_same_views(L4::lens_distance_views(v, r.set, r.voxel), L4::field_views(before, r.voxel),
                   true);
  const std::vector<double>& cd = r.m.deformation.cell_distortion;
  const L4::Deformed_field_views after =
      L4::deformed_field_views(v, r.m.deformation, r.set, cd, r.voxel);
  check_same_views(after.lens_distance,
                   L4::field_views(L4::deformed_lens_distance(v, r.m.deformation, r.set), r.voxel),
                   true);
  check_same_views(after.cell_values,
                   L4::field_views(L4::cell_values_volume(v, r.m.deformation, cd), r.voxel, false),
                   false);
  // the views are not trivial: the lens border crosses the slices and the minima
  const auto& s = after.lens_distance.slices[2];
  BOOST_TEST(*std::min_element(s.begin(), s.end()) < 0.5);
  BOOST_TEST(*std::max_element(s.begin(), s.end()) > 1.0);
}

// lens_distance_views() computes only the voxels that may be in a support box and gives the
// others 2: the same views as the whole volume's, on an oblique grid, for lenses inside it,
// covering it along every axis, across its corner, outside it, and two lenses.
BOOST_AUTO_TEST_CASE(lens_distance_views_outside_the_support_boxes) {
  L4::Volume_3 v = L4::make_volume({{31, 24, 19}}, {{1.0, 1.5, 2.0}}, Eigen::Vector3d(-5, 3, 1),
                                   L4::Voxel_type::FLOAT32);
  Eigen::Matrix4d R = Eigen::Matrix4d::Identity();
  R.topLeftCorner<3, 3>() = Eigen::AngleAxisd(0.4, Eigen::Vector3d(1, 2, 3).normalized()).matrix();
  v.voxel_to_world = R * v.voxel_to_world;
  const L4::Point_3 mid = v.world_of_voxel(15, 12, 9), corner = v.world_of_voxel(0, 23, 18);
  std::vector<L4::Lens_set_3> sets;
  sets.emplace_back(L4::Sphere_lens_3(mid, 6.0));
  sets.emplace_back(L4::Sphere_lens_3(mid, 80.0));
  sets.emplace_back(L4::Sphere_lens_3(corner, 9.0));
  sets.emplace_back(L4::Sphere_lens_3(corner + L4::Point_3(200, 0, 0), 5.0));
  sets.emplace_back(L4::Sphere_lens_3(mid, 4.0));
  sets.back().add(L4::Sphere_lens_3(corner, 7.0), 0.5);
  const std::array<int, 3> voxel{{15, 0, 18}};
  for (const L4::Lens_set_3& set : sets) {
    const L4::Volume_3 whole =
        L4::make_field_volume(v, [&](const L4::Point_3& p) { return set.normalized_distance(p); });
    check_same_views(L4::lens_distance_views(v, set, voxel), L4::field_views(whole, voxel), true);
  }
}

BOOST_AUTO_TEST_CASE(figures_from_views_have_the_pixels_of_figures_from_volumes) {
  const Ch2_run& r = ch2_run();
  const L4::Volume_3& v = ch2();
  const L4::Volume_3 before =
      L4::make_field_volume(v, [&](const L4::Point_3& p) { return r.set.normalized_distance(p); });
  const L4::Volume_3 after = L4::deformed_lens_distance(v, r.m.deformation, r.set);
  const L4::Field_views vb = L4::lens_distance_views(v, r.set, r.voxel);
  const L4::Deformed_field_views va =
      L4::deformed_field_views(v, r.m.deformation, r.set, r.m.deformation.cell_distortion, r.voxel);
  const auto window = L4::percentile_window(v);
  const L4::Rgb_image s1 =
      L4::orthogonal_slices_before_after(v, r.m.output, r.voxel, &before, &after, window);
  const L4::Rgb_image s2 = L4::orthogonal_slices_before_after_views(
      v, r.m.output, r.voxel, &vb, &va.lens_distance, window, nullptr, nullptr, {});
  BOOST_TEST((s1.width == s2.width && s1.height == s2.height && s1.rgb == s2.rgb));
  const L4::Rgb_image m1 = L4::mip_before_after(v, r.m.output, &before, &after, window);
  const L4::Rgb_image m2 =
      L4::mip_before_after_views(v, r.m.output, &vb, &va.lens_distance, window);
  BOOST_TEST((m1.width == m2.width && m1.height == m2.height && m1.rgb == m2.rgb));
  const L4::Volume_3 dist =
      L4::cell_values_volume(v, r.m.deformation, r.m.deformation.cell_distortion);
  for (int axis = 0; axis < 3; ++axis) {
    L4::Rgb_image h1 = L4::render_heat_slice(dist, axis, r.voxel[axis], 1.0, 2.0);
    L4::draw_contour(h1, after, axis, r.voxel[axis], 1.0, L4::Rgb_colour{255, 255, 255});
    L4::Rgb_image h2 = L4::render_heat_slice(v, va.cell_values, axis, 1.0, 2.0);
    L4::draw_contour(h2, v, va.lens_distance, axis, 1.0, L4::Rgb_colour{255, 255, 255});
    BOOST_TEST((h1.rgb == h2.rgb), "axis " << axis);
  }
  // views without minima cannot draw the MIP; views through another voxel not the slices
  const L4::Field_views no_minima = L4::field_views(before, r.voxel, false);
  check_error([&] { L4::mip_before_after_views(v, r.m.output, &no_minima, nullptr, window); },
              L4::Error_code::INVALID_PARAMETER);
  const L4::Field_views elsewhere = L4::field_views(before, {{1, 2, 3}}, false);
  check_error(
      [&] {
        L4::orthogonal_slices_before_after_views(v, r.m.output, r.voxel, &elsewhere, nullptr,
                                                 window, nullptr, nullptr, {});
      },
      L4::Error_code::INVALID_PARAMETER);
}

BOOST_AUTO_TEST_CASE(rasterizer_results_do_not_depend_on_the_number_of_threads) {
  const Ch2_run& r = ch2_run();
  const L4::Volume_3& v = ch2();
  auto run = [&](int threads) {
    L4::internal::set_maximum_volume_threads(threads);
    std::vector<int> cells;
    L4::Resampling_statistics st;
    L4::Volume_3 out = L4::resample_volume(v, r.m.deformation,
                                           P::interpolation(L4::Interpolation::TRILINEAR)
                                               .voxel_cells(&cells)
                                               .resampling_statistics(&st));
    L4::Deformed_field_views views = L4::deformed_field_views(
        v, r.m.deformation, r.set, r.m.deformation.cell_distortion, r.voxel);
    L4::internal::set_maximum_volume_threads(0);
    return std::make_tuple(std::move(out), std::move(cells), st.outside_voxels, std::move(views));
  };
  const auto one = run(1), three = run(3);
  BOOST_TEST(same(std::get<0>(one).data, std::get<0>(three).data));
  BOOST_TEST((std::get<1>(one) == std::get<1>(three)));
  BOOST_TEST(std::get<2>(one) == std::get<2>(three));
  check_same_views(std::get<3>(one).lens_distance, std::get<3>(three).lens_distance, true);
  check_same_views(std::get<3>(one).cell_values, std::get<3>(three).cell_values, false);
  // and equal to the magnification's own output
  BOOST_TEST(same(std::get<0>(one).data, r.m.output.data));
}

// The lens4d program's hook (internal::Folded_views_request): the views the trilinear resampling
// pass of magnify_volume() makes are those of a separate deformed_field_views() pixel for pixel,
// whatever the number of threads, and the magnification is the same; the request is left undone
// (the caller rasterizes itself) with nearest interpolation and with a voxel outside the grid.
BOOST_AUTO_TEST_CASE(views_folded_into_the_resampling_equal_the_separate_views) {
  const Ch2_run& r = ch2_run();
  const L4::Volume_3& v = ch2();
  const L4::Deformed_field_views separate =
      L4::deformed_field_views(v, r.m.deformation, r.set, r.m.deformation.cell_distortion, r.voxel);
  auto folded_run = [&](const std::array<int, 3>& voxel, L4::Interpolation interpolation) {
    L4::internal::Folded_views_request request;
    request.voxel = voxel;
    const L4::internal::Folded_views_scope scope(request);
    L4::Volume_magnification m =
        L4::magnify_volume(v, r.set, P::mesh_resolution(24).interpolation(interpolation));
    return std::make_pair(std::move(m), std::move(request));
  };
  for (int threads : {1, 3}) {
    L4::internal::set_maximum_volume_threads(threads);
    const auto folded = folded_run(r.voxel, L4::Interpolation::TRILINEAR);
    L4::internal::set_maximum_volume_threads(0);
    BOOST_TEST_REQUIRE(folded.second.done);
    check_same_views(folded.second.views.lens_distance, separate.lens_distance, true);
    check_same_views(folded.second.views.cell_values, separate.cell_values, false);
    BOOST_TEST(same(folded.first.output.data, r.m.output.data));
  }
  BOOST_TEST(L4::internal::folded_views_request() == nullptr); // the scope ended
  const auto nearest = folded_run(r.voxel, L4::Interpolation::NEAREST);
  BOOST_TEST(!nearest.second.done);
  const auto outside = folded_run({{v.dims[0], 0, 0}}, L4::Interpolation::TRILINEAR);
  BOOST_TEST(!outside.second.done);
  BOOST_TEST(same(outside.first.output.data, r.m.output.data));
}

BOOST_AUTO_TEST_SUITE_END()
