// Solid textures (issue 11): the procedural fruits, their seeds (paper Fig. 5: seeds stay
// seeds, keep their relative positions in the focus, stay put beyond the lens), volume
// textures, and the solid-model outputs.
#include "solid_test_support.h"

#include <CGAL_Lens4D/IO/solid_io.h>
#include <CGAL_Lens4D/magnify.h>
#include <CGAL_Lens4D/solid_mesh.h>
#include <CGAL_Lens4D/solid_texture.h>

#include "common/check_error.h"

#include <boost/test/unit_test.hpp>

#include <algorithm>
#include <cmath>

namespace L4 = CGAL::Lens4D;
namespace P = CGAL::Lens4D::parameters;
using lens4d_test::demo_mesh;

namespace {

double mean_edge_length(const L4::Tetrahedral_mesh_3& m) {
  double sum = 0;
  for (const L4::Cell& c : m.cells)
    for (int i = 0; i < 4; ++i)
      for (int j = i + 1; j < 4; ++j)
        sum += (m.points[c[i]] - m.points[c[j]]).norm();
  return sum / (6.0 * double(m.cells.size()));
}

} // namespace

BOOST_AUTO_TEST_CASE(fruits_know_their_seeds) {
  const L4::Point_3 lo(-2, -1, -1), hi(2, 1, 1);
  const L4::Watermelon_texture_3 a(lo, hi, 7), b(lo, hi, 7), c(lo, hi, 8);
  BOOST_TEST(a.seeds().size() == 150u);
  BOOST_TEST(a.seeds()[5].centre == b.seeds()[5].centre); // reproducible from the seed value
  BOOST_TEST((a.seeds()[5].centre - c.seeds()[5].centre).norm() > 1e-6);
  for (std::size_t i = 0; i < a.seeds().size(); ++i) {
    BOOST_TEST(a.seed_at(a.seeds()[i].centre) == int(i));
    BOOST_TEST((a.material(a.seeds()[i].centre) == L4::Fruit_material::SEED));
  }
  BOOST_TEST((a.material(L4::Point_3(0, 0, 0)) == L4::Fruit_material::FLESH));
  BOOST_TEST((a.material(L4::Point_3(0, 0, 0.97)) == L4::Fruit_material::SKIN));
  BOOST_TEST((a.material(L4::Point_3(0, 0, 0.89)) == L4::Fruit_material::LAYER));
  const L4::Kiwi_texture_3 k(lo, hi, 3);
  BOOST_TEST(k.seeds().size() > 100u);
  BOOST_TEST((k.material(L4::Point_3(0, 0, 0)) == L4::Fruit_material::CORE));
  BOOST_TEST((k.material(L4::Point_3(0, 0, 0.6)) == L4::Fruit_material::FLESH));
  for (std::size_t i = 0; i < k.seeds().size(); ++i)
    BOOST_TEST((k.material(k.seeds()[i].centre) == L4::Fruit_material::SEED));
  L4::Volume_3 v;
  v.dims = {{3, 2, 2}};
  v.data = {0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11};
  const L4::Volume_texture_3 t(v, lo, hi);
  BOOST_TEST(t.value(lo) == 0.0);
  BOOST_TEST(t.value(hi) == 11.0);
  BOOST_TEST(std::abs(t.value(0.5 * (lo + hi)) - 5.5) < 1e-12);
  BOOST_TEST(std::isnan(t.value(hi + L4::Point_3(0.1, 0, 0))));
}

BOOST_AUTO_TEST_CASE(seeds_stay_seeds) {
  const L4::Triangle_surface_3 s = L4::read_closed_surface(demo_mesh("ellipsoid"));
  const auto box = L4::bounding_box(s.points);
  const L4::Point_3 ext = box.second - box.first;
  L4::Solid_mesh_statistics st;
  const L4::Tetrahedral_mesh_3 m =
      L4::make_solid_tetrahedral_mesh(s, P::mesh_cell_size(ext.norm() / 50), &st);
  const L4::Watermelon_texture_3 melon(box.first, box.second, 1);
  const L4::Point_3 centre = box.first + L4::Point_3(0.5, 0.68, 0.5).cwiseProduct(ext);
  const double radius = 0.3 * ext.minCoeff();
  const L4::Sphere_lens_3 lens(centre, radius);
  // The spherical cap at H = r (the paper's 4D sphere): centre zoom 1.53, seed distances x 1.41,
  // spread 3.6 %. The common scale holds within 5 % up to a distance scale of about 1.4; at a
  // centre zoom of 2.1 the spread is 12 % (the 4D lens is a fisheye in its focus; bench_solid).
  const L4::Magnification_result r =
      L4::magnify(m, lens, P::lens_profile(L4::Lens_profile::SPHERICAL_CAP).lens_height(radius));
  const double zoom = r.centre_magnification();
  BOOST_TEST(r.distortion.inverted_in_output == 0u);
  const auto tracks = L4::track_seeds(melon, m.cells, r.texture, r.points, zoom);
  std::vector<const L4::Seed_track*> focus;
  const double cell = mean_edge_length(m);
  double context_move = 0;
  for (const auto& t : tracks) {
    BOOST_REQUIRE(t.located);
    const double d = lens.normalized_distance(t.before);
    if (d < 0.5) {
      focus.push_back(&t);
      BOOST_TEST(t.samples > 0u, "seed " << t.seed << " lost");
      BOOST_TEST(t.components == 1u, "seed " << t.seed << " in " << t.components << " pieces");
    } else if (d > 1) {
      context_move = std::max(context_move, (t.after - t.before).norm());
    }
  }
  BOOST_TEST(focus.size() >= 3u);
  std::vector<double> ratio;
  for (std::size_t i = 0; i < focus.size(); ++i)
    for (std::size_t j = i + 1; j < focus.size(); ++j)
      ratio.push_back((focus[i]->after - focus[j]->after).norm() /
                      (focus[i]->before - focus[j]->before).norm());
  std::sort(ratio.begin(), ratio.end());
  const double scale = ratio[ratio.size() / 2];
  const double spread = std::max(scale / ratio.front() - 1, ratio.back() / scale - 1);
  BOOST_TEST_MESSAGE("melon " << st.vertices << " v: centre zoom " << zoom << ", " << focus.size()
                              << " focus seeds, distance scale " << scale << " spread " << spread
                              << "; context seeds moved " << context_move << " (cell " << cell
                              << ")");
  BOOST_TEST(scale > 1.2);
  BOOST_TEST(spread < 0.05);
  BOOST_TEST(context_move < cell);
}

BOOST_AUTO_TEST_CASE(solid_outputs) {
  const L4::Triangle_surface_3 s = L4::read_closed_surface(demo_mesh("sphere"));
  const L4::Tetrahedral_mesh_3 m = L4::make_solid_tetrahedral_mesh(s);
  const std::string dir = lens4d_test::scratch_file("keep", "");
  const std::string sol = dir + ".sol";
  L4::write_medit_solution(m.texture, sol);
  BOOST_TEST(L4::read_medit_solution(sol) == m.texture); // exact round trip
  L4::write_tetgen_mesh(m, dir + "_tet");
  std::ifstream node(dir + "_tet.node"), ele(dir + "_tet.ele");
  std::string comment;
  std::size_t nv = 0, nc = 0;
  std::getline(node, comment);
  std::getline(ele, comment);
  node >> nv;
  ele >> nc;
  BOOST_TEST(nv == m.points.size());
  BOOST_TEST(nc == m.cells.size());
  const auto box = L4::bounding_box(m.points);
  const L4::Watermelon_texture_3 melon(box.first, box.second, 1);
  const L4::Point_3 c = 0.5 * (box.first + box.second);
  const L4::Sphere_lens_3 lens(c, 0.3);
  const L4::Textured_cells rest{&m.cells, &m.points, &m.points, nullptr};
  const L4::Rgb_image img =
      L4::render_textured_cut(melon, rest, 2, c, box.first, box.second, 100, nullptr);
  BOOST_TEST(img.width == 100);
  const L4::Rgb_colour centre = img.pixel(50, 50), corner = img.pixel(0, 0);
  BOOST_TEST((centre.r > 150 && centre.g < 100));     // red flesh at the centre (no seed there)
  BOOST_TEST((corner == L4::Rgb_colour{40, 40, 40})); // outside the model
  lens4d_test::check_error([&] { L4::read_medit_solution(dir + "_tet.node"); },
                           L4::Error_code::MALFORMED_FILE);
}
