// Slice-preserving mode (issue 13): one coordinate of every vertex stays at its rest value, so
// every slice across that axis is an in-plane magnification of the same input slice.
#include "test_support.h"

#include <CGAL_Lens4D/distortion.h>
#include <CGAL_Lens4D/magnify.h>
#include <CGAL_Lens4D/volume_lens.h>

#include <cmath>

using namespace lens4d_test;
namespace P = CGAL::Lens4D::parameters;

namespace {
const L4::Tetrahedral_mesh_3& grid20() {
  static const L4::Tetrahedral_mesh_3 m =
      L4::make_grid_tetrahedral_mesh({0, 0, 0}, {1, 1, 1}, 20, 20, 20);
  return m;
}
const L4::Sphere_lens_3 centre_lens({0.5, 0.5, 0.5}, 0.35);

// The largest change of the coordinates other than `axis` (how much the lens did).
double in_plane_move(const std::vector<L4::Point_3>& a, const std::vector<L4::Point_3>& b,
                     int axis) {
  double m = 0;
  for (std::size_t i = 0; i < a.size(); ++i)
    for (int k = 0; k < 3; ++k)
      if (k != axis) m = std::max(m, std::abs(a[i][k] - b[i][k]));
  return m;
}
} // namespace

BOOST_AUTO_TEST_SUITE(slice_mode)

BOOST_AUTO_TEST_CASE(preserved_coordinate_is_the_rest_value_exactly) {
  // a strong lens (in-plane centre zoom 2 asked) along each of the three axes
  const L4::Tetrahedral_mesh_3& m = grid20();
  for (L4::Preserved_axis a :
       {L4::Preserved_axis::X, L4::Preserved_axis::Y, L4::Preserved_axis::Z}) {
    const int k = int(a);
    const L4::Magnification_result r =
        L4::magnify(m, centre_lens, P::preserved_axis(a).magnification(2.0));
    BOOST_TEST_CONTEXT("axis " << L4::preserved_axis_name(a)) {
      std::size_t off = 0;
      for (std::size_t i = 0; i < m.points.size(); ++i)
        if (!(r.points[i][k] == m.points[i][k]) || !(r.texture[i][k] == m.texture[i][k])) ++off;
      BOOST_TEST(off == 0u); // ==, not a tolerance
      BOOST_TEST(r.distortion.inverted_in_output == 0u);
      BOOST_TEST(r.distortion.inverted_in_texture == 0u);
      BOOST_TEST(r.distortion.preserved_axis == k);
      const double zoom = r.distortion.lenses[0].centre_in_plane_magnification;
      BOOST_TEST(zoom > 1.5);
      BOOST_TEST(std::abs(zoom / 2.0 - 1.0) <= 0.02 + 1e-12); // the search aims at it
      // the volume ratio is the area ratio: the 3D figure is the in-plane one to the 2/3
      BOOST_TEST(std::pow(r.distortion.lenses[0].centre_magnification, 1.5) == zoom,
                 boost::test_tools::tolerance(1e-9));
      BOOST_TEST(in_plane_move(r.points, m.points, k) > 0.02); // the lens did something
      BOOST_TEST(r.flattening.converged);
    }
  }
}

BOOST_AUTO_TEST_CASE(slice_flattening_energy_never_increases) {
  // local step (rotations about the axis) and global step (free columns) each minimise the
  // same energy: the sequence of energies does not increase
  const L4::Tetrahedral_mesh_3& m = grid20();
  const L4::Magnification_result r =
      L4::magnify(m, centre_lens,
                  P::preserved_axis(L4::Preserved_axis::Z)
                      .lens_height(0.3)
                      .linear_solver(L4::Linear_solver::SIMPLICIAL_LDLT));
  const std::vector<double>& e = r.flattening.energies;
  BOOST_TEST_REQUIRE(e.size() >= 3u);
  for (std::size_t i = 1; i < e.size(); ++i)
    BOOST_TEST(e[i] <= e[i - 1] * (1 + 1e-12));
  BOOST_TEST(e.back() < e.front());
}

BOOST_AUTO_TEST_CASE(preserved_axis_none_is_the_3d_lens_bit_for_bit) {
  const L4::Tetrahedral_mesh_3 m = jittered_grid(12, 0.2);
  const L4::Magnification_result a = L4::magnify(m, centre_lens, P::lens_height(0.3));
  const L4::Magnification_result b =
      L4::magnify(m, centre_lens, P::lens_height(0.3).preserved_axis(L4::Preserved_axis::NONE));
  std::size_t differ = 0;
  for (std::size_t i = 0; i < m.points.size(); ++i)
    if (!(a.points[i] == b.points[i]) || !(a.texture[i] == b.texture[i])) ++differ;
  BOOST_TEST(differ == 0u);
  BOOST_TEST(b.distortion.preserved_axis == -1);
  BOOST_TEST(b.distortion.in_plane_distortion.empty());
  // and the 3D lens moves z (so the exact z of the slice mode is not a given)
  double dz = 0;
  for (std::size_t i = 0; i < m.points.size(); ++i)
    dz = std::max(dz, std::abs(a.points[i][2] - m.points[i][2]));
  BOOST_TEST(dz > 0.01);
}

BOOST_AUTO_TEST_CASE(in_plane_measures_of_analytic_maps) {
  // out = (s R(x, y), z + 0.3 x): a similarity in every slice (z kept, sheared across slices):
  // s1/s2 = 1 and in-plane zoom s in every cell; with (2x, y, z): s1/s2 = 2, zoom sqrt(2)
  const L4::Tetrahedral_mesh_3 m = jittered_grid(6, 0.2);
  const double s = 1.7, c = std::cos(0.4), sn = std::sin(0.4);
  for (int map = 0; map < 2; ++map) {
    std::vector<L4::Point_3> out(m.points.size());
    for (std::size_t i = 0; i < out.size(); ++i) {
      const L4::Point_3& p = m.points[i];
      out[i] = map == 0 ? L4::Point_3(s * (c * p[0] - sn * p[1]), s * (sn * p[0] + c * p[1]),
                                      p[2] + 0.3 * p[0])
                        : L4::Point_3(2 * p[0], p[1], p[2]);
    }
    const L4::Distortion_report d = L4::measure_distortion(
        m.cells, m.texture, out, centre_lens, P::preserved_axis(L4::Preserved_axis::Z));
    const double ratio = map == 0 ? 1.0 : 2.0, zoom = map == 0 ? s : std::sqrt(2.0);
    BOOST_TEST(d.all_in_plane.cells == m.cells.size());
    BOOST_TEST(d.all_in_plane.distortion_max == ratio, boost::test_tools::tolerance(1e-9));
    BOOST_TEST(d.all_in_plane.magnification_min == zoom, boost::test_tools::tolerance(1e-9));
    BOOST_TEST(d.all_in_plane.magnification_max == zoom, boost::test_tools::tolerance(1e-9));
    BOOST_TEST(d.lenses[0].centre_in_plane_magnification == zoom,
               boost::test_tools::tolerance(1e-9));
  }
}

BOOST_AUTO_TEST_CASE(bad_preserved_axis_is_refused) {
  check_error(
      [] {
        L4::magnify(grid20(), centre_lens, P::preserved_axis(static_cast<L4::Preserved_axis>(3)));
      },
      L4::Error_code::INVALID_PARAMETER);
  bool ok = true;
  BOOST_TEST(int(L4::preserved_axis_from_name("z", &ok)) == int(L4::Preserved_axis::Z));
  BOOST_TEST(ok);
  L4::preserved_axis_from_name("w", &ok);
  BOOST_TEST(!ok);
}

BOOST_AUTO_TEST_CASE(volume_depending_on_z_only_is_reproduced) {
  // every output slice z = c samples the input slice z = c, so a volume that is constant in
  // each slice comes out unchanged: exactly with nearest sampling, to rounding with trilinear
  L4::Volume_3 v = L4::make_volume({{30, 28, 24}}, {{1.0, 1.2, 1.5}}, Eigen::Vector3d(-5, 3, 2),
                                   L4::Voxel_type::FLOAT64);
  for (int k = 0; k < v.dims[2]; ++k)
    for (int j = 0; j < v.dims[1]; ++j)
      for (int i = 0; i < v.dims[0]; ++i)
        v(i, j, k) = 50.0 + 7.0 * k + 20.0 * std::sin(0.7 * k);
  const L4::Sphere_lens_3 lens = L4::sphere_lens_in_voxels(v, {14.5, 13.5, 11.5}, 9.0);
  for (L4::Interpolation in : {L4::Interpolation::NEAREST, L4::Interpolation::TRILINEAR}) {
    const L4::Volume_magnification r = L4::magnify_volume(v, lens,
                                                          P::preserved_axis(L4::Preserved_axis::Z)
                                                              .magnification(2.0)
                                                              .mesh_resolution(20)
                                                              .interpolation(in));
    BOOST_TEST_REQUIRE(r.result.distortion.inverted_in_output == 0u);
    BOOST_TEST(r.result.distortion.lenses[0].centre_in_plane_magnification > 1.9);
    double worst = 0;
    for (std::size_t i = 0; i < v.data.size(); ++i)
      worst = std::max(worst, std::abs(r.output.data[i] - v.data[i]) / std::abs(v.data[i]));
    BOOST_TEST_MESSAGE("z-only volume, " << L4::interpolation_name(in)
                                         << ": largest relative error " << worst);
    if (in == L4::Interpolation::NEAREST)
      BOOST_TEST(worst == 0.0);
    else
      BOOST_TEST(worst <= 1e-12);
  }
  // the same lens on a volume that varies in x does change it (so the test above can fail)
  L4::Volume_3 w = v;
  for (int k = 0; k < w.dims[2]; ++k)
    for (int j = 0; j < w.dims[1]; ++j)
      for (int i = 0; i < w.dims[0]; ++i)
        w(i, j, k) = 10.0 + i;
  const L4::Volume_magnification rw = L4::magnify_volume(
      w, lens, P::preserved_axis(L4::Preserved_axis::Z).magnification(2.0).mesh_resolution(20));
  double change = 0;
  for (std::size_t i = 0; i < w.data.size(); ++i)
    change = std::max(change, std::abs(rw.output.data[i] - w.data[i]));
  BOOST_TEST(change > 1.0);
}

BOOST_AUTO_TEST_SUITE_END()
