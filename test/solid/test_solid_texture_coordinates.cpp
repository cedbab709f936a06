// Texture coordinates phi read from a file (issue 11 item 3): carried through a magnification by
// compose_texture_coordinates, and volume textures read from a file and looked up by phi.
#include "solid_test_support.h"

#include <CGAL_Lens4D/IO/solid_io.h>
#include <CGAL_Lens4D/IO/volume_io.h>
#include <CGAL_Lens4D/magnify.h>
#include <CGAL_Lens4D/solid_mesh.h>
#include <CGAL_Lens4D/solid_texture.h>

#include "common/check_error.h"

#include <boost/test/unit_test.hpp>

#include <cmath>
#include <limits>

namespace L4 = CGAL::Lens4D;
namespace P = CGAL::Lens4D::parameters;
using lens4d_test::demo_mesh;

namespace {

struct Magnified_sphere {
  L4::Tetrahedral_mesh_3 mesh;
  L4::Magnification_result result;
  Magnified_sphere() {
    const L4::Triangle_surface_3 s = L4::read_closed_surface(demo_mesh("sphere"));
    const auto box = L4::bounding_box(s.points);
    mesh =
        L4::make_solid_tetrahedral_mesh(s, P::mesh_cell_size((box.second - box.first).norm() / 20));
    const L4::Point_3 centre = 0.5 * (box.first + box.second);
    const double radius = 0.3 * (box.second - box.first).minCoeff();
    result = L4::magnify(mesh, L4::Sphere_lens_3(centre, radius), P::lens_height(radius));
  }
};

template <typename F>
void expect_error(F&& f, L4::Error_code code, const std::string& fragment) {
  lens4d_test::check_error(f, code);
  try {
    f();
  } catch (const L4::Error& e) {
    BOOST_TEST(std::string(e.what()).find(fragment) != std::string::npos,
               "'" << e.what() << "' does not say '" << fragment << "'");
  }
}

double max_difference(const std::vector<L4::Point_3>& a, const std::vector<L4::Point_3>& b) {
  double d = 0;
  for (std::size_t i = 0; i < a.size(); ++i)
    d = std::max(d, (a[i] - b[i]).cwiseAbs().maxCoeff());
  return d;
}

} // namespace

BOOST_AUTO_TEST_CASE(texture_coordinates_from_a_file_follow_the_magnification) {
  const Magnified_sphere s;
  const L4::Tetrahedral_mesh_3& m = s.mesh;
  const std::vector<L4::Point_3>& psi = s.result.texture;
  BOOST_TEST_REQUIRE(s.result.centre_magnification() > 1.3);
  // phi = the rest positions: the composition is the transfer itself.
  L4::Texture_composition_statistics st;
  const auto same = L4::compose_texture_coordinates(m, m.points, psi, &st);
  BOOST_TEST(max_difference(same, psi) < 1e-12);
  BOOST_TEST(st.at_rest + st.located + st.nearest == m.points.size());
  BOOST_TEST(st.located > 0u);
  BOOST_TEST(st.nearest * 100 <= m.points.size(),
             st.nearest << " vertices outside every rest cell");
  // An affine phi (through a .sol file, as lens4d solid reads it): interpolation is exact for it,
  // so every vertex located in a rest cell shows A psi + b, and the fixed surface keeps its phi.
  Eigen::Matrix3d A;
  A << 2, 0.5, 0, -0.3, 1, 0.2, 0.1, 0, 3;
  const L4::Point_3 b(10, -4, 7);
  std::vector<L4::Point_3> phi;
  for (const L4::Point_3& p : m.points)
    phi.push_back(A * p + b);
  const std::string sol = lens4d_test::scratch_file("affine.sol", "");
  L4::write_medit_solution(phi, sol);
  BOOST_TEST(max_difference(L4::read_medit_solution(sol), phi) == 0.0);
  const auto out = L4::compose_texture_coordinates(m, L4::read_medit_solution(sol), psi, &st);
  std::size_t checked = 0, boundary = 0;
  double worst = 0;
  for (std::size_t i = 0; i < m.points.size(); ++i) {
    if (m.is_boundary[i]) {
      BOOST_TEST_REQUIRE(psi[i] == m.points[i]);
      BOOST_TEST_REQUIRE(out[i] == phi[i]); // bit-exact on the fixed outer surface
      ++boundary;
    }
    if (psi[i] != m.points[i] && st.nearest == 0) {
      worst = std::max(worst, (out[i] - (A * psi[i] + b)).norm());
      ++checked;
    }
  }
  BOOST_TEST_MESSAGE("composition: " << st.located << " located, " << st.at_rest << " at rest, "
                                     << st.nearest << " nearest; affine error " << worst);
  BOOST_TEST(boundary > 0u);
  if (st.nearest == 0) {
    BOOST_TEST(checked > 0u);
    BOOST_TEST(worst < 1e-9);
  }
  // The composed coordinates differ from the transfer's wherever the vertex moved in texture space.
  BOOST_TEST(max_difference(out, psi) > 1.0);
}

BOOST_AUTO_TEST_CASE(texture_coordinates_that_do_not_fit_are_refused) {
  const Magnified_sphere s;
  const auto& m = s.mesh;
  std::vector<L4::Point_3> short_phi(m.points.begin(), m.points.end() - 1);
  expect_error([&] { L4::compose_texture_coordinates(m, short_phi, s.result.texture); },
               L4::Error_code::INVALID_MESH, "vertices but phi has");
  std::vector<L4::Point_3> nan_phi = m.points;
  nan_phi[3][1] = std::numeric_limits<double>::quiet_NaN();
  expect_error([&] { L4::compose_texture_coordinates(m, nan_phi, s.result.texture); },
               L4::Error_code::INVALID_PARAMETER, "phi of vertex 3 is not finite");
}

BOOST_AUTO_TEST_CASE(a_volume_file_is_a_texture_placed_in_the_box) {
  // A ramp 2i + 3j + 5k on a 5 x 4 x 3 grid, read back from NIfTI: trilinear lookup by phi in the
  // box [lo, hi] reproduces the ramp at any point inside, and gives NaN outside.
  L4::Volume_3 v = L4::make_volume({{5, 4, 3}}, {{1.0, 2.0, 0.5}}, Eigen::Vector3d::Zero(),
                                   L4::Voxel_type::FLOAT32);
  for (int k = 0; k < 3; ++k)
    for (int j = 0; j < 4; ++j)
      for (int i = 0; i < 5; ++i)
        v.at(i, j, k) = 2 * i + 3 * j + 5 * k;
  const std::string path = lens4d_test::scratch_file("ramp.nii", "");
  L4::write_volume(v, path);
  const L4::Point_3 lo(-1, 0, 2), hi(3, 6, 3);
  const auto t = L4::make_solid_texture(path, lo, hi);
  BOOST_TEST(t->description().find("volume") == 0u);
  BOOST_TEST(t->seeds().empty());
  for (const L4::Point_3& f : {L4::Point_3(0, 0, 0), L4::Point_3(1, 1, 1),
                               L4::Point_3(0.3, 0.71, 0.45), L4::Point_3(0.9, 0.05, 0.5)}) {
    const L4::Point_3 phi = lo + f.cwiseProduct(hi - lo);
    const double expected = 2 * 4 * f[0] + 3 * 3 * f[1] + 5 * 2 * f[2];
    BOOST_TEST(std::abs(t->value(phi) - expected) < 1e-9, "at " << f.transpose());
  }
  BOOST_TEST(std::isnan(t->value(L4::Point_3(-1.5, 1, 2.5))));
  expect_error([&] { L4::make_solid_texture("/nonexistent/texture.nii", lo, hi); },
               L4::Error_code::IO_ERROR, "texture.nii");
}
