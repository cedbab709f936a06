// Copyright (c) 2026 CGAL_Lens4D developers.
// SPDX-License-Identifier: LGPL-3.0-or-later
//
// Tests of the surface area: OpenMesh IO, the polycube cover, the lens on surfaces (issue 12).

#define BOOST_TEST_MODULE CGAL_Lens4D_surface
#include <boost/test/unit_test.hpp>

#include "check_error.h"
#include "scratch_dir.h"

#include <CGAL_Lens4D/IO/surface_io.h>
#include <CGAL_Lens4D/surface_comparison.h>
#include <CGAL_Lens4D/interop/face_graph.h>
#include <CGAL_Lens4D/surface_lens.h>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/boost/graph/IO/polygon_mesh_io.h>

#include <cstdio>

#include <cmath>
#include <filesystem>
#include <cstdlib>
#include <fstream>
#include <sys/wait.h>
#include <iostream>

namespace L4 = CGAL::Lens4D;
using lens4d_test::check_error;

namespace {

std::string mesh_path(const std::string& name) {
  return std::string(LENS4D_MESH_DIR) + "/" + name;
}

void write_text(const std::string& path, const std::string& text) {
  std::ofstream(path) << text;
}

// The vertex with the largest coordinate along `axis`.
std::size_t extreme_vertex(const L4::Triangle_surface_3& s, int axis) {
  std::size_t best = 0;
  for (std::size_t v = 1; v < s.points.size(); ++v)
    if (s.points[v][axis] > s.points[best][axis]) best = v;
  return best;
}

} // namespace

BOOST_AUTO_TEST_CASE(surface_io_round_trip_keeps_connectivity) {
  const std::string dir = lens4d_test::make_scratch_dir(".", "surface_io");
  const L4::Surface_file_3 f = L4::Surface_file_3::read(mesh_path("sphere.off"));
  const L4::Triangle_surface_3& s = f.surface();
  BOOST_CHECK_EQUAL(s.points.size(), 162u);
  BOOST_CHECK_EQUAL(s.triangles.size(), 320u);
  std::vector<L4::Point_3> moved = s.points;
  for (auto& p : moved)
    p *= 1.25;
  for (const char* ext : {"off", "obj", "ply", "stl"}) {
    const std::string out = dir + "/moved." + ext;
    f.write(moved, out);
    const L4::Triangle_surface_3 back = L4::read_triangle_surface(out);
    BOOST_REQUIRE_EQUAL(back.triangles.size(), s.triangles.size());
    BOOST_REQUIRE_EQUAL(back.points.size(), s.points.size());
    double err = 0;
    for (std::size_t t = 0; t < s.triangles.size(); ++t)
      for (int k = 0; k < 3; ++k)
        err = std::max(err, (back.points[back.triangles[t][k]] - moved[s.triangles[t][k]]).norm());
    BOOST_TEST_MESSAGE(ext << ": largest position error " << err);
    // STL stores single-precision floats; the text formats are written with 17 digits
    // OpenMesh's readers parse single-precision floats: 2^-24 of the coordinates' size
    BOOST_CHECK_LE(err, 0.625 * std::pow(2.0, -23));
    if (std::string(ext) != "stl") {
      BOOST_CHECK(back.triangles == s.triangles);
    }
  }
}

BOOST_AUTO_TEST_CASE(surface_io_bad_inputs) {
  const std::string dir = lens4d_test::make_scratch_dir(".", "surface_bad");
  write_text(dir + "/empty.off", "");
  check_error([&] { L4::read_triangle_surface(dir + "/empty.off"); }, L4::Error_code::EMPTY_MESH);
  write_text(dir + "/garbage.off", "this is not an OFF file\n@@@\n");
  check_error([&] { L4::read_triangle_surface(dir + "/garbage.off"); },
              L4::Error_code::MALFORMED_FILE);
  write_text(dir + "/nan.off", "OFF\n3 1 0\n0 0 0\n1 nan 0\n0 1 0\n3 0 1 2\n");
  check_error([&] { L4::read_triangle_surface(dir + "/nan.off"); },
              L4::Error_code::NON_FINITE_INPUT);
  write_text(dir + "/flat.off", "OFF\n3 1 0\n0 0 0\n1 0 0\n2 0 0\n3 0 1 2\n");
  check_error([&] { L4::read_triangle_surface(dir + "/flat.off"); },
              L4::Error_code::DEGENERATE_CELL);
  write_text(dir + "/novertex.off", "OFF\n0 0 0\n");
  check_error([&] { L4::read_triangle_surface(dir + "/novertex.off"); },
              L4::Error_code::EMPTY_MESH);
  check_error([&] { L4::read_triangle_surface(dir + "/missing.off"); }, L4::Error_code::IO_ERROR);
  check_error([&] { L4::read_triangle_surface(dir + "/x.xyz"); },
              L4::Error_code::UNSUPPORTED_FORMAT);
}

BOOST_AUTO_TEST_CASE(polycube_cover_locates_every_vertex) {
  for (const char* name : {"sphere.off", "man.off"}) {
    const L4::Triangle_surface_3 s = L4::read_triangle_surface(mesh_path(name));
    const L4::Polycube_cover_3 c =
        L4::make_polycube_cover(s, L4::parameters::polycube_resolution(24).polycube_layers(1));
    const L4::Mesh_validity_report r = L4::check_tetrahedral_mesh(c.mesh);
    BOOST_CHECK_MESSAGE(r.is_valid(), r.to_string());
    BOOST_TEST_MESSAGE(name << ": " << c.cubes.size() << " cubes (" << c.surface_cubes
                            << " on the surface, " << c.inside_cubes << " inside), "
                            << c.mesh.points.size() << " vertices, " << c.mesh.cells.size()
                            << " cells, closed " << c.closed_surface);
    BOOST_CHECK(c.closed_surface);
    BOOST_CHECK_LE(c.max_vertex_cell_distance, 1e-12);
    double worst = 0;
    for (std::size_t v = 0; v < s.points.size(); ++v) {
      double sum = 0;
      for (double w : c.vertex_barycentric[v]) {
        BOOST_CHECK(w >= -1e-12 && w <= 1 + 1e-12);
        sum += w;
      }
      BOOST_CHECK_CLOSE_FRACTION(sum, 1.0, 1e-12);
      worst = std::max(worst, (L4::carried_position(c, c.mesh.points, v) - s.points[v]).norm());
    }
    BOOST_CHECK_LE(worst, 1e-12);
    const L4::Polycube_cover_3 box =
        L4::make_bounding_box_cover(s, L4::parameters::polycube_resolution(24));
    BOOST_CHECK_GE(box.cubes.size(), c.cubes.size());
  }
}

// sphere.off (radius 0.5, 162 vertices) with a lens of radius 0.6 at its top vertex, focus area
// zoom 2. The cover has 8 layers (0.4) around the ball: the fixed outer faces must be far enough
// from the lens centre for the zoom to be reached without folds (4 layers reach 1.8).
BOOST_AUTO_TEST_CASE(sphere_lens_at_a_vertex) {
  const std::string dir = lens4d_test::make_scratch_dir(".", "surface_sphere");
  const L4::Surface_file_3 file = L4::Surface_file_3::read(mesh_path("sphere.off"));
  const L4::Triangle_surface_3& s = file.surface();
  const L4::Polycube_cover_3 c =
      L4::make_polycube_cover(s, L4::parameters::polycube_resolution(20).polycube_layers(8));
  const std::size_t top = extreme_vertex(s, 1);
  const L4::Sphere_lens_3 lens = L4::surface_vertex_lens(s, top, 0.6);
  const double f = 0.3; // focus patch and the core's centre ball: normalized distance < 0.3
  const L4::Surface_magnification_result r = L4::magnify_surface(
      s, c, lens, L4::parameters::focus_zoom(2.0).focus_fraction(f).centre_radius_fraction(f));
  const L4::Surface_measures& m = r.measures;
  BOOST_TEST_MESSAGE("sphere: focus area zoom "
                     << m.focus_area_zoom << " (" << m.focus_triangles
                     << " triangles), core centre zoom " << r.cover.centre_magnification()
                     << ", core target " << r.core_magnification << ", runs " << r.zoom_evaluations
                     << ", flipped " << m.flipped_triangles << ", self-intersections "
                     << m.self_intersections_after << ", focus sigma " << m.focus_distortion_mean
                     << ", context max " << m.context_distortion_max << ", beyond lens "
                     << m.max_displacement_beyond_lens);
  BOOST_CHECK_CLOSE_FRACTION(m.focus_area_zoom, 2.0, 0.01);
  BOOST_CHECK_GE(m.focus_triangles, 3u);
  // the volume pipeline's zoom of the same ball on the same cover
  BOOST_CHECK_CLOSE_FRACTION(m.focus_area_zoom, r.cover.centre_magnification(), 0.05);
  BOOST_CHECK_EQUAL(m.flipped_triangles, 0u);
  BOOST_CHECK_EQUAL(m.self_intersections_before, 0);
  BOOST_CHECK_EQUAL(m.self_intersections_after, 0);
  BOOST_CHECK_EQUAL(r.outside_texture_cells, 0u);
  // vertices whose cover cell has every vertex beyond the lens support (1.5 radii, the default) stay put
  std::size_t still = 0, moved = 0;
  for (std::size_t v = 0; v < s.points.size(); ++v) {
    const L4::Cell& cell = c.mesh.cells[c.vertex_cell[v]];
    bool beyond = true;
    for (L4::Index k : cell)
      beyond = beyond && lens.normalized_distance(c.mesh.points[k]) >= 1.5;
    if (beyond) {
      ++still;
      BOOST_CHECK(r.points[v] == s.points[v]); // bit-exact
    } else if (r.points[v] != s.points[v])
      ++moved;
  }
  BOOST_TEST_MESSAGE("sphere: " << still << " vertices beyond the support, " << moved << " moved");
  BOOST_CHECK_GE(still, 20u);
  BOOST_CHECK_GE(moved, 20u);
  // connectivity unchanged: written in the input's format and read back
  file.write(r.points, dir + "/magnified.off");
  const L4::Triangle_surface_3 back = L4::read_triangle_surface(dir + "/magnified.off");
  BOOST_CHECK(back.triangles == s.triangles);
  BOOST_REQUIRE_EQUAL(back.points.size(), s.points.size());
  for (std::size_t v = 0; v < s.points.size(); ++v)
    BOOST_CHECK_LE((back.points[v] - r.points[v]).norm(), 1e-7);
}

BOOST_AUTO_TEST_CASE(surface_lens_bad_inputs) {
  const L4::Triangle_surface_3 s = L4::read_triangle_surface(mesh_path("sphere.off"));
  check_error([&] { L4::surface_vertex_lens(s, s.points.size(), 0.3); },
              L4::Error_code::INVALID_PARAMETER);
  check_error([&] { L4::surface_vertex_lens(s, 0, 0.0); }, L4::Error_code::INVALID_LENS);
  check_error([&] { L4::surface_vertex_lens(s, 0, -1.0); }, L4::Error_code::INVALID_LENS);
  check_error([&] { L4::make_polycube_cover(s, L4::parameters::polycube_resolution(0)); },
              L4::Error_code::INVALID_PARAMETER);
  check_error([&] { L4::make_polycube_cover(s, L4::parameters::polycube_resolution(100000)); },
              L4::Error_code::INVALID_PARAMETER);
  check_error([&] { L4::make_polycube_cover(s, L4::parameters::polycube_layers(-1)); },
              L4::Error_code::INVALID_PARAMETER);
  L4::Triangle_surface_3 empty;
  check_error([&] { L4::make_polycube_cover(empty); }, L4::Error_code::EMPTY_MESH);
  L4::Triangle_surface_3 nan = s;
  nan.points[3][1] = std::nan("");
  check_error([&] { L4::make_polycube_cover(nan); }, L4::Error_code::NON_FINITE_INPUT);
  const L4::Polycube_cover_3 c = L4::make_polycube_cover(s, L4::parameters::polycube_resolution(8));
  const L4::Triangle_surface_3 other = L4::read_triangle_surface(mesh_path("man.off"));
  check_error([&] { L4::magnify_surface(other, c, L4::Sphere_lens_3(other.points[0], 0.1)); },
              L4::Error_code::INVALID_PARAMETER);
  check_error([&] { L4::magnify_surface(s, c, L4::Sphere_lens_3(L4::Point_3(9, 9, 9), 0.1)); },
              L4::Error_code::INVALID_LENS);
}

// man.off (standing along z, head at the top): the head lens of `top_of_surface_lens()` with a
// plateau profile, focus patch d < 0.5 (the head), magnified to area zoom 1.5. The landmark
// proportion (standing height up to the neck over shoulder width, `Surface_landmarks`) is
// kept within 2% by the polycube cover; the bounding-box cover and the fisheye are recorded.
BOOST_AUTO_TEST_CASE(man_head_keeps_proportions) {
  const L4::Triangle_surface_3 s = L4::read_triangle_surface(mesh_path("man.off"));
  const L4::Sphere_lens_3 lens = L4::top_of_surface_lens(s);
  const double zoom = 1.5, f = 0.5;
  auto cover_np = L4::parameters::polycube_resolution(48).polycube_layers(4);
  auto lens_np =
      L4::parameters::focus_zoom(zoom).focus_fraction(f).lens_profile(L4::Lens_profile::PLATEAU);
  const L4::Polycube_cover_3 poly = L4::make_polycube_cover(s, cover_np);
  const L4::Surface_magnification_result r = L4::magnify_surface(s, poly, lens, lens_np);
  const L4::Surface_landmarks& l = r.measures.landmarks;
  BOOST_TEST_MESSAGE("man polycube: area zoom "
                     << r.measures.focus_area_zoom << ", ratio " << l.ratio_before << " -> "
                     << l.ratio_after << " (" << 100 * l.ratio_change() << "%), height "
                     << l.height_before << " -> " << l.height_after << ", width " << l.width_before
                     << " -> " << l.width_after << ", flipped " << r.measures.flipped_triangles
                     << ", self-intersections " << r.measures.self_intersections_before << " -> "
                     << r.measures.self_intersections_after);
  BOOST_CHECK_CLOSE_FRACTION(r.measures.focus_area_zoom, zoom, 0.01);
  BOOST_CHECK_GT(l.width_before, 0.1 * l.height_before); // the band found the shoulders
  BOOST_CHECK_LE(std::abs(l.ratio_change()), 0.02);
  // the landmarks are outside the lens but not all beyond its support: they can move
  BOOST_CHECK_GT(l.height_before, 0.8);
  const L4::Polycube_cover_3 box = L4::make_bounding_box_cover(s, cover_np);
  const L4::Surface_magnification_result rb = L4::magnify_surface(s, box, lens, lens_np);
  const L4::Surface_comparison_result fish = L4::fisheye_at_focus_zoom(s, lens, zoom, f);
  BOOST_TEST_MESSAGE("man bounding-box cover: area zoom "
                     << rb.measures.focus_area_zoom << ", ratio change "
                     << 100 * rb.measures.landmarks.ratio_change() << "%; fisheye: k "
                     << fish.parameter << ", area zoom " << fish.measures.focus_area_zoom
                     << ", ratio change " << 100 * fish.measures.landmarks.ratio_change()
                     << "%, context sigma max " << fish.measures.context_distortion_max);
  BOOST_CHECK_CLOSE_FRACTION(rb.measures.focus_area_zoom, zoom, 0.01);
  BOOST_CHECK_CLOSE_FRACTION(fish.measures.focus_area_zoom, zoom, 0.01);
  // the fisheye is the identity beyond the lens: the landmarks (all outside it) do not move
  BOOST_CHECK_EQUAL(fish.measures.landmarks.ratio_change(), 0.0);
}

// The comparisons on the sphere at the same focus zoom: the fisheye and ARAP editing reach it;
// the fisheye leaves everything beyond the lens in place. (ARAP's focus sigma1/sigma2 is
// recorded only: the patch's triangles straddle the handle's border on this coarse sphere.)
BOOST_AUTO_TEST_CASE(sphere_comparisons_at_the_same_zoom) {
  const L4::Triangle_surface_3 s = L4::read_triangle_surface(mesh_path("sphere.off"));
  const L4::Sphere_lens_3 lens = L4::surface_vertex_lens(s, extreme_vertex(s, 1), 0.6);
  const L4::Surface_comparison_result fish = L4::fisheye_at_focus_zoom(s, lens, 1.5, 0.5);
  const L4::Surface_comparison_result arap = L4::arap_at_focus_zoom(s, lens, 1.5, 0.5);
  BOOST_TEST_MESSAGE("sphere fisheye: k "
                     << fish.parameter << ", focus sigma " << fish.measures.focus_distortion_mean
                     << "; ARAP: scale " << arap.parameter << ", focus sigma "
                     << arap.measures.focus_distortion_mean << ", context max "
                     << arap.measures.context_distortion_max << ", self-intersections "
                     << arap.measures.self_intersections_after);
  BOOST_CHECK_CLOSE_FRACTION(fish.measures.focus_area_zoom, 1.5, 0.01);
  BOOST_CHECK_CLOSE_FRACTION(arap.measures.focus_area_zoom, 1.5, 0.01);
  BOOST_CHECK_EQUAL(arap.measures.flipped_triangles, 0u);
  BOOST_CHECK_EQUAL(fish.measures.max_displacement_beyond_lens, 0.0);
}

// lens4d surface: bad inputs give their exit code and write nothing.
BOOST_AUTO_TEST_CASE(lens4d_surface_bad_inputs_write_nothing) {
  const std::string dir = lens4d_test::make_scratch_dir(".", "surface_program");
  write_text(dir + "/nan.off", "OFF\n3 1 0\n0 0 0\n1 nan 0\n0 1 0\n3 0 1 2\n");
  write_text(dir + "/garbage.off", "not a mesh\n");
  const std::string sphere = mesh_path("sphere.off");
  const struct {
    std::string arguments;
    int status;
  } cases[] = {{dir + "/nan.off --centre-vertex 0 --radius-mm 0.3", 1},
               {dir + "/garbage.off --centre-vertex 0 --radius-mm 0.3", 1},
               {sphere + " --centre-vertex 162 --radius-mm 0.3", 2},
               {sphere + " --centre-vertex 0 --radius-mm 0", 2}, // the command line is wrong
               {sphere + " --centre-vertex 0 --radius-mm -2", 2},
               {sphere + " --centre-vertex 0 --radius-mm 0.3 --polycube-resolution 0", 2},
               {sphere + " --centre-vertex 0 --radius-mm 0.3 --polycube-resolution 99999", 2},
               {sphere + " --radius-mm 0.3", 2}};
  for (const auto& c : cases) {
    const std::string out = dir + "/out";
    const std::string command =
        std::string(LENS4D_PROGRAM) + " surface " + c.arguments + " -o " + out + " 2>/dev/null";
    const int rc = std::system(command.c_str());
    BOOST_CHECK_MESSAGE(WIFEXITED(rc) && WEXITSTATUS(rc) == c.status,
                        c.arguments << ": exit " << WEXITSTATUS(rc) << ", expected " << c.status);
    BOOST_CHECK_MESSAGE(!std::filesystem::exists(out), c.arguments << ": wrote " << out);
  }
}

// Two lenses (top and bottom of the sphere) in one call: both patches grow alike, nothing flips.
BOOST_AUTO_TEST_CASE(sphere_two_lenses) {
  const L4::Triangle_surface_3 s = L4::read_triangle_surface(mesh_path("sphere.off"));
  const L4::Polycube_cover_3 c =
      L4::make_polycube_cover(s, L4::parameters::polycube_resolution(16).polycube_layers(6));
  std::size_t bottom = 0;
  for (std::size_t v = 1; v < s.points.size(); ++v)
    if (s.points[v][1] < s.points[bottom][1]) bottom = v;
  const L4::Sphere_lens_3 one[2] = {L4::surface_vertex_lens(s, extreme_vertex(s, 1), 0.5),
                                    L4::surface_vertex_lens(s, bottom, 0.5)};
  L4::Lens_set_3 lenses;
  lenses.add(one[0]);
  lenses.add(one[1]);
  const L4::Surface_magnification_result r =
      L4::magnify_surface(s, c, lenses, L4::parameters::magnification(1.5).focus_fraction(0.4));
  const L4::Surface_measures& m = r.measures;
  double zoom[2] = {0, 0};
  for (int l = 0; l < 2; ++l) {
    const L4::Surface_measures ml = L4::measure_surface_deformation(s, r.points, one[l], 0.4);
    zoom[l] = ml.focus_area_zoom;
  }
  BOOST_TEST_MESSAGE("two lenses: area zoom " << m.focus_area_zoom << " (" << zoom[0] << ", "
                                              << zoom[1] << "), centre zooms "
                                              << r.cover.centre_magnification(0) << ", "
                                              << r.cover.centre_magnification(1));
  BOOST_CHECK_GT(zoom[0], 1.2);
  BOOST_CHECK_CLOSE_FRACTION(zoom[0], zoom[1], 0.03);
  BOOST_CHECK_EQUAL(m.flipped_triangles, 0u);
  BOOST_CHECK_EQUAL(m.self_intersections_after, 0);
}

// The same file through OpenMesh (the package's reader) and through a CGAL Surface_mesh (CGAL's
// reader, then the FaceGraph adapter) gives the same surface and the same magnified output.
// OpenMesh reads coordinates as floats and CGAL as doubles, so the file is first rewritten with
// float coordinates printed exactly (%.17g): both readers then see the same numbers.
BOOST_AUTO_TEST_CASE(openmesh_and_surface_mesh_inputs_give_identical_outputs) {
  const std::string dir = lens4d_test::make_scratch_dir(".", "surface_two_readers");
  const L4::Triangle_surface_3 read = L4::read_triangle_surface(mesh_path("sphere.off"));
  const std::string path = dir + "/sphere_float.off";
  {
    std::ofstream out(path);
    out << "OFF\n" << read.points.size() << " " << read.triangles.size() << " 0\n";
    char line[128];
    for (const L4::Point_3& p : read.points) {
      std::snprintf(line, sizeof line, "%.17g %.17g %.17g\n", double(float(p[0])),
                    double(float(p[1])), double(float(p[2])));
      out << line;
    }
    for (const auto& t : read.triangles)
      out << "3 " << t[0] << " " << t[1] << " " << t[2] << "\n";
  }
  const L4::Triangle_surface_3 a = L4::read_triangle_surface(path);
  CGAL::Surface_mesh<CGAL::Exact_predicates_inexact_constructions_kernel::Point_3> sm;
  BOOST_TEST_REQUIRE(CGAL::IO::read_polygon_mesh(path, sm));
  const L4::Triangle_surface_3 b = L4::make_triangle_surface_from_face_graph(sm);
  BOOST_TEST_REQUIRE(a.points.size() == b.points.size());
  for (std::size_t i = 0; i < a.points.size(); ++i)
    BOOST_TEST_REQUIRE((a.points[i] - b.points[i]).norm() == 0.0);
  BOOST_TEST_REQUIRE((a.triangles == b.triangles));
  const auto np = L4::parameters::polycube_resolution(12).polycube_layers(2);
  const L4::Sphere_lens_3 lens = L4::surface_vertex_lens(a, extreme_vertex(a, 1), 0.6);
  const L4::Surface_magnification_result ra =
      L4::magnify_surface(a, L4::make_polycube_cover(a, np), lens);
  const L4::Surface_magnification_result rb =
      L4::magnify_surface(b, L4::make_polycube_cover(b, np), lens);
  BOOST_TEST_REQUIRE(ra.points.size() == rb.points.size());
  std::size_t moved = 0;
  for (std::size_t i = 0; i < ra.points.size(); ++i) {
    BOOST_TEST_REQUIRE((ra.points[i] - rb.points[i]).norm() == 0.0);
    moved += (ra.points[i] - a.points[i]).norm() > 0;
  }
  BOOST_TEST(moved > 0u); // the lens did something
}

// The cover does not need a closed surface: an open sphere (its bottom cap removed), a second
// component that touches it at one shared, non-manifold vertex, and a lens on the first.
BOOST_AUTO_TEST_CASE(open_surfaces_components_and_non_manifold_vertices_are_allowed) {
  const L4::Triangle_surface_3 sphere = L4::read_triangle_surface(mesh_path("sphere.off"));
  L4::Triangle_surface_3 s;
  s.points = sphere.points;
  double bottom = sphere.points[0][2];
  for (const L4::Point_3& p : sphere.points)
    bottom = std::min(bottom, p[2]);
  for (const auto& t : sphere.triangles) // the cap below z = bottom + 0.3 goes
    if (sphere.points[t[0]][2] > bottom + 0.3 || sphere.points[t[1]][2] > bottom + 0.3 ||
        sphere.points[t[2]][2] > bottom + 0.3)
      s.triangles.push_back(t);
  const std::size_t removed = sphere.triangles.size() - s.triangles.size();
  BOOST_TEST_REQUIRE(removed > 0u);
  // a translated copy whose leftmost vertex is the sphere's rightmost vertex (shared index)
  std::size_t right = 0, left = 0;
  for (std::size_t v = 1; v < sphere.points.size(); ++v) {
    if (sphere.points[v][0] > sphere.points[right][0]) right = v;
    if (sphere.points[v][0] < sphere.points[left][0]) left = v;
  }
  const L4::Point_3 t = sphere.points[right] - sphere.points[left];
  const L4::Index base = L4::Index(s.points.size());
  for (const L4::Point_3& p : sphere.points)
    s.points.push_back(p + t);
  for (const auto& tri : sphere.triangles) {
    std::array<L4::Index, 3> u;
    for (int k = 0; k < 3; ++k)
      u[k] = tri[k] == left ? L4::Index(right) : base + tri[k];
    s.triangles.push_back(u);
  }
  s.points[base + left] = s.points[right]; // the copy's own vertex is left unused
  const L4::Polycube_cover_3 c =
      L4::make_polycube_cover(s, L4::parameters::polycube_resolution(36).polycube_layers(4));
  BOOST_TEST(L4::check_tetrahedral_mesh(c.mesh).is_valid());
  const L4::Sphere_lens_3 lens = L4::surface_vertex_lens(s, extreme_vertex(sphere, 2), 0.6);
  const L4::Surface_magnification_result r =
      L4::magnify_surface(s, c, lens, L4::parameters::focus_zoom(1.3));
  BOOST_CHECK_CLOSE_FRACTION(r.measures.focus_area_zoom, 1.3, 0.01);
  BOOST_TEST(r.measures.flipped_triangles == 0u);
  std::size_t moved_far = 0;
  for (std::size_t v = 0; v < s.points.size(); ++v) {
    BOOST_TEST_REQUIRE(r.points[v].allFinite());
    if ((s.points[v] - lens.centre()).norm() > 3 * lens.radius())
      moved_far += (r.points[v] - s.points[v]).norm() > 0;
  }
  BOOST_TEST(moved_far == 0u); // the second component, far from the lens, does not move
}
