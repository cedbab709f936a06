// The gauge, shape and offset object lenses from named parameters (objnp):
// make_object_gauge_lens(), make_object_shape_lens() and make_object_offset_lens() give the
// constructors' lenses bit for bit, and name a bad value.
#include "segmentation_test_support.h"

#include <CGAL_Lens4D/Object_lens_3.h>
#include <CGAL_Lens4D/volume_lens.h>

#include <limits>
#include <string>
#include <vector>

using namespace segmentation_test;
namespace P = CGAL::Lens4D::parameters;

BOOST_AUTO_TEST_SUITE(object_lens_entry_points)

namespace {

// Whether `a` and `b` give the same normalized distance, bit for bit, at every vertex of `mesh`
// and at the mid-points of its cells' first edges (points inside, on and beyond the object).
bool same_distances(const L4::Lens_3& a, const L4::Lens_3& b, const L4::Tetrahedral_mesh_3& mesh) {
  std::size_t differ = 0;
  for (const L4::Point_3& p : mesh.points)
    differ += a.normalized_distance(p) != b.normalized_distance(p);
  for (const L4::Cell& c : mesh.cells) {
    const L4::Point_3 m = 0.5 * (mesh.points[c[0]] + mesh.points[c[1]]);
    differ += a.normalized_distance(m) != b.normalized_distance(m);
  }
  return differ == 0;
}

} // namespace

// Each entry point reads its named parameters into exactly the constructor's lens (the same
// normalized distance everywhere, bit for bit, the same radius and description), and its
// defaults are the constructor's (scale 2, core fraction 0.5, band 12 mm, distance band).
BOOST_AUTO_TEST_CASE(object_lens_entry_points_are_the_constructors) {
  const L4::Volume_3 v = ellipsoid_label(Eigen::Vector3d(0.37, 0.21, 0.43));
  const L4::Tetrahedral_mesh_3 mesh = L4::make_volume_mesh(v, P::mesh_resolution(20));
  const std::vector<int> ids{1};
  // gauge and shape: object_lens_scale, plateau_fraction
  const auto np = P::object_lens_scale(2.5).plateau_fraction(0.4);
  const L4::Object_lens_3 gauge = L4::make_object_gauge_lens(v, ids, np);
  const L4::Object_lens_3 gauge_built(v, ids, 2.5, 0.4, 33, "label 1");
  BOOST_TEST(gauge.description() == gauge_built.description());
  BOOST_TEST(gauge.radius() == gauge_built.radius());
  BOOST_TEST(gauge.support_scale() == 2.5);
  BOOST_TEST(gauge.height_exponent() == 0.0);
  BOOST_TEST(same_distances(gauge, gauge_built, mesh));
  const L4::Object_lens_3 shape = L4::make_object_shape_lens(v, ids, np);
  const L4::Object_lens_3 shape_built(v, ids, 2.5, 0.4, 33, "label 1", 0.0, 0.0, 0.0, 1.0);
  BOOST_TEST(shape.height_exponent() == 1.0);
  BOOST_TEST(shape.description() == shape_built.description());
  BOOST_TEST(same_distances(shape, shape_built, mesh));
  BOOST_TEST(!same_distances(shape, gauge, mesh)); // the shape mode is not the gauge lens
  BOOST_TEST(same_distances(L4::make_object_gauge_lens(v, ids), L4::Object_lens_3(v, ids), mesh));
  // offset: band width, core margin, band coordinate, axis weights, plateau_fraction
  const L4::Object_offset_lens_3 harmonic = L4::make_object_offset_lens(
      v, ids,
      P::object_band_width(5.0).object_core_margin(1.0).object_band(L4::Object_band::HARMONIC));
  const L4::Object_offset_lens_3 harmonic_built(v, ids, 5.0, 0.5, 1.0, true, "label 1");
  BOOST_TEST(harmonic.description() == harmonic_built.description());
  BOOST_TEST(harmonic.radius() == harmonic_built.radius());
  BOOST_TEST(same_distances(harmonic, harmonic_built, mesh));
  const L4::Object_offset_lens_3 weighted =
      L4::make_object_offset_lens(v, ids,
                                  P::object_band_width(6.0)
                                      .object_band_axis_weights(L4::Axis_weights_3{{1.0, 0.5, 0.5}})
                                      .plateau_fraction(0.3));
  const L4::Object_offset_lens_3 weighted_built =
      L4::Object_offset_lens_3(v, ids, 6.0, 0.3, 0.0, false, "label 1")
          .with_axis_weights(Eigen::Vector3d(1.0, 0.5, 0.5));
  BOOST_TEST(weighted.axis_weights() == Eigen::Vector3d(1.0, 0.5, 0.5));
  BOOST_TEST(weighted.description() == weighted_built.description());
  BOOST_TEST(same_distances(weighted, weighted_built, mesh));
  const L4::Object_offset_lens_3 d = L4::make_object_offset_lens(v, ids);
  BOOST_TEST(same_distances(d, L4::Object_offset_lens_3(v, ids, 12.0), mesh));
  BOOST_TEST(!same_distances(d, harmonic, mesh));
}

// A bad value is an Error naming the named parameter and the value (or the lens's rule).
BOOST_AUTO_TEST_CASE(object_lens_entry_points_name_bad_values) {
  const L4::Volume_3 v = ellipsoid_label();
  const std::vector<int> ids{1};
  const double nan = std::numeric_limits<double>::quiet_NaN();
  for (double k : {1.0, 0.5, -2.0, nan, std::numeric_limits<double>::infinity()}) {
    const std::string m =
        error_message([&] { L4::make_object_gauge_lens(v, ids, P::object_lens_scale(k)); });
    BOOST_TEST(m.find("object_lens_scale") != std::string::npos, k << ": " << m);
    BOOST_TEST(m.find("> 1") != std::string::npos, m);
    BOOST_TEST(!error_message([&] {
                  L4::make_object_shape_lens(v, ids, P::object_lens_scale(k));
                }).empty());
  }
  BOOST_TEST(error_message([&] {
               L4::make_object_offset_lens(v, ids, P::object_band_width(0.0));
             }).find("object_band_width") != std::string::npos);
  BOOST_TEST(error_message([&] {
               L4::make_object_offset_lens(v, ids, P::object_core_margin(-1.0));
             }).find("object_core_margin") != std::string::npos);
  BOOST_TEST(error_message([&] {
               L4::make_object_offset_lens(
                   v, ids,
                   P::object_band(L4::Object_band::HARMONIC)
                       .object_band_axis_weights(L4::Axis_weights_3{{1.0, 2.0, 1.0}}));
             }).find("axis weights") != std::string::npos);
  BOOST_TEST(!error_message([&] { L4::make_object_gauge_lens(v, {7}); }).empty()); // absent
  BOOST_TEST(L4::object_band_from_name("harmonic") == L4::Object_band::HARMONIC);
  BOOST_TEST(std::string(L4::object_band_name(L4::Object_band::DISTANCE)) == "distance");
  BOOST_TEST(error_message([] { L4::object_band_from_name("cubic"); }).find("cubic") !=
             std::string::npos);
}

BOOST_AUTO_TEST_SUITE_END()
