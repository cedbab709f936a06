// Mesh_3 meshes of labelled volumes: liver.inr.gz (CGAL's data, Debian package libcgal-demo).
#include "segmentation_test_support.h"

#include <algorithm>
#include <cmath>
#include <set>

using namespace segmentation_test;
namespace P = CGAL::Lens4D::parameters;

BOOST_AUTO_TEST_SUITE(labeled_mesh)

BOOST_AUTO_TEST_CASE(liver_mesh_is_valid_and_cells_carry_their_label) {
  const L4::Volume_3& v = liver();
  const L4::Labeled_tetrahedral_mesh& lm = liver_mesh();
  const L4::Tetrahedral_mesh_3& m = lm.mesh;
  BOOST_TEST_MESSAGE("liver Mesh_3: " << lm.statistics.vertices << " vertices, "
                                      << lm.statistics.cells << " cells, " << lm.statistics.seconds
                                      << " s, " << lm.statistics.outside_voxels
                                      << " voxels in no cell");
  BOOST_TEST(m.number_of_cells() == lm.statistics.cells);
  BOOST_TEST(m.number_of_cells() > 1000u);
  const L4::Mesh_validity_report rep = L4::check_tetrahedral_mesh(m);
  BOOST_TEST(rep.is_valid(), rep.to_string());
  BOOST_TEST(m.labels.size() == m.cells.size());
  BOOST_TEST(m.has_boundary_flags());
  BOOST_TEST(lm.statistics.labels.size() >= 2u); // background 0 and the liver
  // per-label cell counts: one per label, each the number of cells carrying it
  BOOST_TEST_REQUIRE(lm.statistics.cells_per_label.size() == lm.statistics.labels.size());
  std::size_t total = 0;
  for (std::size_t i = 0; i < lm.statistics.labels.size(); ++i) {
    const std::size_t n =
        std::size_t(std::count(m.labels.begin(), m.labels.end(), lm.statistics.labels[i]));
    BOOST_TEST(lm.statistics.cells_per_label[i] == n, "label " << lm.statistics.labels[i]);
    BOOST_TEST(n > 0u);
    total += n;
  }
  BOOST_TEST(total == m.number_of_cells());
  // the criteria used: the documented defaults in mm, s the geometric mean spacing
  const double s = std::cbrt(v.spacing[0] * v.spacing[1] * v.spacing[2]);
  BOOST_TEST(lm.statistics.criteria.facet_angle == 30.0);
  BOOST_TEST(std::abs(lm.statistics.criteria.facet_size - 6 * s) < 1e-9);
  BOOST_TEST(std::abs(lm.statistics.criteria.facet_distance - 1.5 * s) < 1e-9);
  BOOST_TEST(std::abs(lm.statistics.criteria.cell_size - 12 * s) < 1e-9);
  BOOST_TEST(lm.statistics.criteria.cell_radius_edge_ratio == 3.0);
  // every cell's label is the image label at its centroid (nearest voxel), for >= 95% of cells
  std::size_t agree = 0;
  for (std::size_t c = 0; c < m.cells.size(); ++c) {
    Eigen::Vector3d g = Eigen::Vector3d::Zero();
    for (L4::Index i : m.cells[c])
      g += m.points[i] / 4.0;
    const Eigen::Vector3d u = v.voxel_of_world(g);
    int q[3];
    for (int a = 0; a < 3; ++a)
      q[a] = std::min(v.dims[a] - 1, std::max(0, int(std::lround(u[a]))));
    agree += int(std::lround(v(q[0], q[1], q[2]))) == m.labels[c];
  }
  const double frac = double(agree) / double(m.cells.size());
  BOOST_TEST_MESSAGE("labels agree at " << 100 * frac << "% of the cell centroids");
  BOOST_TEST(frac >= 0.95);
  // the mesh covers nearly all of the box of the voxel centres
  BOOST_TEST(double(lm.statistics.outside_voxels) < 0.05 * double(v.number_of_voxels()));
}

BOOST_AUTO_TEST_CASE(liver_magnified_by_its_skeleton_lens_on_the_mesh_3_mesh) {
  const L4::Volume_3& v = liver();
  std::set<int> present;
  for (double x : v.data)
    present.insert(int(std::lround(x)));
  present.erase(0);
  BOOST_REQUIRE(!present.empty());
  const int organ = *present.rbegin();
  const L4::Labeled_tetrahedral_mesh& lm = liver_mesh();
  const L4::Skeleton_lens_result s = L4::make_skeleton_lens(v, {organ});
  BOOST_TEST_MESSAGE("liver: " << s.lens.description());
  const L4::Volume_magnification m = L4::magnify_volume(
      v, lm.mesh, s.lens,
      P::lens_profile(L4::Lens_profile::PLATEAU).lens_height(0.5 * s.lens.radius()));
  BOOST_TEST(m.result.distortion.inverted_in_output == 0u);
  const double grow = double(L4::count_label_voxels(m.output, {organ})) /
                      double(L4::count_label_voxels(v, {organ}));
  const L4::Region_magnification z = L4::measure_object_magnification(m.deformation, v, {organ});
  BOOST_TEST_MESSAGE("liver voxels x" << grow << ", pipeline volume ratio " << z.volume_ratio());
  // skeleton and Mesh_3 mesh are deterministic (issue 4): growth 1.1158, volume ratio / growth
  // 1.033 on every run (before: 1.08-1.16 from run to run); the margins leave room for another
  // compiler or CGAL version
  BOOST_TEST(grow > 1.08);
  BOOST_TEST(std::abs(z.volume_ratio() / grow - 1.0) < 0.07);
  // voxels in no cell keep their input value
  BOOST_TEST(m.resampling.outside_voxels == lm.statistics.outside_voxels);
}

BOOST_AUTO_TEST_CASE(labelled_mesh_errors) {
  L4::Volume_3 v = liver();
  check_error(
      [&] { L4::make_labeled_tetrahedral_mesh(v, P::mesh_label_ids(std::vector<int>{77})); },
      L4::Error_code::INVALID_PARAMETER);
  check_error([&] { L4::make_labeled_tetrahedral_mesh(v, P::mesh_facet_size(-2.0)); },
              L4::Error_code::INVALID_PARAMETER);
  v.data[0] = 0.5;
  check_error([&] { L4::make_labeled_tetrahedral_mesh(v); }, L4::Error_code::INVALID_PARAMETER);
}

BOOST_AUTO_TEST_SUITE_END()
