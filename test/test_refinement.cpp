// Refinement of over-stretched cells (refinement.h, paper §4): the refined mesh is valid and
// conforming, new vertices are interpolated as documented, and the pipeline runs on it.
#include "test_support.h"

#include <CGAL_Lens4D/lens_heights.h>
#include <CGAL_Lens4D/magnify.h>
#include <CGAL_Lens4D/refinement.h>
#include <CGAL_Lens4D/volume_lens.h>

#include <set>

using namespace lens4d_test;
namespace P = CGAL::Lens4D::parameters;

namespace {

const L4::Sphere_lens_3 kLens({0.5, 0.5, 0.5}, 0.3);

// A 13^3 grid (planes at multiples of 1/12, so x = 1/2 is a grid plane) with labels 1 / 2 on
// either side of x = 1/2 and a texture that is not the identity (so interpolation is seen).
L4::Tetrahedral_mesh_3 labelled_grid() {
  L4::Tetrahedral_mesh_3 m = L4::make_grid_tetrahedral_mesh({0, 0, 0}, {1, 1, 1}, 13, 13, 13);
  for (std::size_t i = 0; i < m.points.size(); ++i) {
    const L4::Point_3& p = m.points[i];
    m.texture[i] = L4::Point_3(p[0] + 0.05 * std::sin(3 * p[1]), p[1] + 0.1 * p[0] * p[2], p[2]);
  }
  for (const L4::Cell& c : m.cells) {
    const double x =
        0.25 * (m.points[c[0]][0] + m.points[c[1]][0] + m.points[c[2]][0] + m.points[c[3]][0]);
    m.labels.push_back(x < 0.5 ? 1 : 2);
  }
  return m;
}

bool on_box(const L4::Point_3& p) {
  for (int a = 0; a < 3; ++a)
    if (p[a] == 0.0 || p[a] == 1.0) return true;
  return false;
}

} // namespace

BOOST_AUTO_TEST_SUITE(refinement)

// The refined mesh passes check_tetrahedral_mesh (conforming: no face shared by three cells or
// by two with the same orientation, so no hanging node splits a face on one side only; every
// cell positively oriented), its boundary flags are the outer boundary's, and labels are
// inherited (each child lies in its parent, on one side of the label plane).
BOOST_AUTO_TEST_CASE(refined_mesh_is_conforming_and_positively_oriented) {
  const L4::Tetrahedral_mesh_3 m = labelled_grid();
  const L4::Refinement_result r =
      L4::refine_stretched_cells(m, kLens,
                                 P::lens_height(0.3)
                                     .lens_profile(L4::Lens_profile::SMOOTH_BUMP)
                                     .refinement_stretch_ratio(1.15));
  const L4::Refinement_statistics& s = r.statistics;
  BOOST_TEST_MESSAGE("refinement: " << s.cells_before << " -> " << s.cells_after << " cells, "
                                    << s.rounds << " rounds, stretch " << s.largest_stretch_before
                                    << " -> " << s.largest_stretch_after);
  BOOST_TEST(s.marked_cells > 0u);
  BOOST_TEST(s.cells_after > s.cells_before);
  BOOST_TEST(s.cells_after == r.mesh.cells.size());
  BOOST_TEST(s.vertices_after == s.vertices_before + r.bisected_edges.size());
  BOOST_TEST(!s.reached_cap);
  BOOST_TEST(s.stretched_cells_left == 0u);
  BOOST_TEST(s.largest_stretch_after <= 1.15);
  const L4::Mesh_validity_report v = L4::check_tetrahedral_mesh(r.mesh, true);
  BOOST_TEST(v.is_valid(), v.to_string());
  BOOST_TEST(v.inverted_cells == 0u);
  BOOST_TEST(v.non_manifold_faces == 0u);
  BOOST_TEST(v.inconsistent_faces == 0u);
  // the outer boundary is still the box's: 12 x 12 squares of two triangles per side, each
  // boundary face split as often as the cells under it (the count grows only on the box)
  const std::vector<char> computed = L4::compute_boundary_vertices(r.mesh);
  BOOST_TEST(r.mesh.is_boundary == computed);
  for (std::size_t i = 0; i < r.mesh.points.size(); ++i)
    BOOST_TEST((r.mesh.is_boundary[i] != 0) == on_box(r.mesh.points[i]));
  double volume = 0;
  for (std::size_t c = 0; c < r.mesh.cells.size(); ++c) {
    const L4::Cell& t = r.mesh.cells[c];
    volume += L4::signed_volume(r.mesh.points[t[0]], r.mesh.points[t[1]], r.mesh.points[t[2]],
                                r.mesh.points[t[3]]);
    const double x = 0.25 * (r.mesh.points[t[0]][0] + r.mesh.points[t[1]][0] +
                             r.mesh.points[t[2]][0] + r.mesh.points[t[3]][0]);
    BOOST_TEST(r.mesh.labels[c] == (x < 0.5 ? 1 : 2));
  }
  BOOST_TEST(volume == 1.0, boost::test_tools::tolerance(1e-12));
}

// Each new vertex is the midpoint of the edge it bisected, in position and texture, and its
// height is the lens's at it (not the mean of the endpoints' heights); magnify on the refined
// mesh lifts it to that same height.
BOOST_AUTO_TEST_CASE(new_vertices_interpolate_p_and_phi_and_take_the_lens_height) {
  const L4::Tetrahedral_mesh_3 m = labelled_grid();
  const auto np = P::lens_height(0.3).refinement_stretch_ratio(1.2);
  const L4::Refinement_result r = L4::refine_stretched_cells(m, kLens, np);
  const std::size_t n0 = m.points.size();
  BOOST_TEST(r.bisected_edges.size() > 0u);
  BOOST_TEST(r.mesh.points.size() == n0 + r.bisected_edges.size());
  std::size_t not_mean_height = 0;
  for (std::size_t i = 0; i < r.bisected_edges.size(); ++i) {
    const std::size_t v = n0 + i;
    const L4::Index a = r.bisected_edges[i][0], b = r.bisected_edges[i][1];
    BOOST_TEST(a < v);
    BOOST_TEST(b < v);
    BOOST_TEST((r.mesh.points[v] == 0.5 * (r.mesh.points[a] + r.mesh.points[b])));
    BOOST_TEST((r.mesh.texture[v] == 0.5 * (r.mesh.texture[a] + r.mesh.texture[b])));
    const double lens_h = L4::compute_lens_heights({r.mesh.points[v]}, kLens, np)[0];
    BOOST_TEST(r.heights[v] == lens_h);
    if (std::abs(r.heights[v] - 0.5 * (r.heights[a] + r.heights[b])) > 1e-6) ++not_mean_height;
  }
  BOOST_TEST(not_mean_height > 0u); // the lens is curved: its height is not the chord's
  // magnify refines the same way and lifts every vertex to the lens's height
  const L4::Magnification_result res = L4::magnify(m, kLens, np.number_of_iterations(3));
  BOOST_REQUIRE(res.refined_mesh);
  BOOST_TEST(res.refined_mesh->points == r.mesh.points);
  BOOST_TEST(res.refined_mesh->cells == r.mesh.cells);
  BOOST_TEST(res.heights == r.heights);
  BOOST_TEST(res.points.size() == r.mesh.points.size());
  BOOST_TEST(res.distortion.distortion.size() == r.mesh.cells.size());
  BOOST_TEST(res.refinement.cells_after == r.mesh.cells.size());
}

// With the ratio above every stretch nothing is split, and the pipeline's mesh and results are
// bit for bit those without refinement (one-call, precomputation and target-zoom paths).
BOOST_AUTO_TEST_CASE(ratio_above_every_stretch_changes_nothing) {
  const L4::Tetrahedral_mesh_3 m = L4::make_grid_tetrahedral_mesh({0, 0, 0}, {1, 1, 1}, 12, 12, 12);
  const L4::Refinement_result probe =
      L4::refine_stretched_cells(m, kLens, P::lens_height(0.3).refinement_stretch_ratio(1.01));
  const double above = probe.statistics.largest_stretch_before * 1.0001;
  BOOST_TEST(probe.statistics.largest_stretch_before > 1.05);
  const L4::Refinement_result same =
      L4::refine_stretched_cells(m, kLens, P::lens_height(0.3).refinement_stretch_ratio(above));
  BOOST_TEST(!same.statistics.refined());
  BOOST_TEST(same.mesh.points == m.points);
  BOOST_TEST(same.mesh.cells == m.cells);
  auto check_same = [](const L4::Magnification_result& a, const L4::Magnification_result& b) {
    BOOST_TEST(!b.refined_mesh);
    BOOST_TEST(a.points == b.points);
    BOOST_TEST(a.texture == b.texture);
    BOOST_TEST(a.heights == b.heights);
    BOOST_TEST(a.distortion.distortion == b.distortion.distortion);
    BOOST_TEST(a.flattening.iterations == b.flattening.iterations);
  };
  const auto np = P::lens_height(0.3);
  check_same(L4::magnify(m, kLens, np), L4::magnify(m, kLens, np.refinement_stretch_ratio(above)));
  L4::Magnification_precomputation pre(m);
  const L4::Magnification_result cold = L4::magnify(pre, kLens, np.warm_start(false));
  check_same(cold, L4::magnify(pre, kLens, np.warm_start(false).refinement_stretch_ratio(above)));
  const auto zoom = P::magnification(1.5);
  check_same(L4::magnify(m, kLens, zoom),
             L4::magnify(m, kLens, zoom.refinement_stretch_ratio(1e6)));
}

// On a precomputation, a lens that needs refinement runs cold on the refined mesh: the result
// is the one-call result bit for bit, and the precomputation's warm start is left alone.
BOOST_AUTO_TEST_CASE(precomputation_with_refinement_runs_cold_on_the_refined_mesh) {
  const L4::Tetrahedral_mesh_3 m = L4::make_grid_tetrahedral_mesh({0, 0, 0}, {1, 1, 1}, 12, 12, 12);
  const auto np = P::lens_height(0.3).refinement_stretch_ratio(1.2);
  const L4::Magnification_result one = L4::magnify(m, kLens, np);
  BOOST_REQUIRE(one.refined_mesh);
  L4::Magnification_precomputation pre(m);
  const L4::Magnification_result r = L4::magnify(pre, kLens, np);
  BOOST_REQUIRE(r.refined_mesh);
  BOOST_TEST(r.warm_start == 0);
  BOOST_TEST(r.points == one.points);
  BOOST_TEST(r.texture == one.texture);
  BOOST_TEST(!pre.has_previous_solution());
  BOOST_TEST(&r.mesh_computed_on(pre.mesh()) == r.refined_mesh.get());
  BOOST_TEST(r.refinement.cells_before == m.cells.size());
  check_error([&] { L4::magnify(m, kLens, np.refinement_stretch_ratio(0.5)); },
              L4::Error_code::INVALID_PARAMETER);
  check_error([&] { L4::refine_stretched_cells(m, kLens, P::refinement_stretch_ratio(1.0)); },
              L4::Error_code::INVALID_PARAMETER);
}

// The volume pipeline resamples through the refined mesh: its mesh, deformation and result
// agree in size, and the output is resampled through it.
BOOST_AUTO_TEST_CASE(magnify_volume_uses_the_refined_mesh) {
  L4::Volume_3 v = L4::make_volume({{16, 16, 16}}, {{1.0, 1.0, 1.0}}, Eigen::Vector3d(0, 0, 0),
                                   L4::Voxel_type::FLOAT32);
  for (int k = 0; k < 16; ++k)
    for (int j = 0; j < 16; ++j)
      for (int i = 0; i < 16; ++i)
        v(i, j, k) = i;
  const L4::Sphere_lens_3 lens({7.5, 7.5, 7.5}, 5.0);
  const L4::Volume_magnification r = L4::magnify_volume(
      v, lens, P::mesh_resolution(12).lens_height(5.0).refinement_stretch_ratio(1.3));
  BOOST_REQUIRE(r.result.refined_mesh);
  BOOST_TEST(r.mesh.cells == r.result.refined_mesh->cells);
  BOOST_TEST(r.deformation.cells.size() == r.mesh.cells.size());
  BOOST_TEST(r.deformation.points.size() == r.result.points.size());
  BOOST_TEST(r.result.refinement.cells_after > r.result.refinement.cells_before);
  // the resampling went through the refined mesh: values stay in the input's range and
  // differ from those through the unrefined mesh
  const L4::Volume_magnification plain =
      L4::magnify_volume(v, lens, P::mesh_resolution(12).lens_height(5.0));
  BOOST_TEST(!plain.result.refined_mesh);
  double largest_difference = 0;
  for (std::size_t i = 0; i < r.output.data.size(); ++i) {
    BOOST_TEST((r.output.data[i] >= -1e-9 && r.output.data[i] <= 15 + 1e-9));
    largest_difference =
        std::max(largest_difference, std::abs(r.output.data[i] - plain.output.data[i]));
  }
  BOOST_TEST(largest_difference > 1e-3);
}

// The 30^3 reference set-up of bench_compare (unit box, sphere r = 0.3 at the centre): the
// smooth bump at H = 0.42 reaches zoom 3.0 without refinement but folds (6 cells inverted in
// the texture when measured; zoom 3 is out of reach of the target search, bench_refinement),
// and does not fold with refinement_stretch_ratio 1.5 (zoom 3.1 there).
BOOST_AUTO_TEST_CASE(zoom_3_that_folds_without_refinement_does_not_fold_with_it) {
  const L4::Tetrahedral_mesh_3 m = L4::make_grid_tetrahedral_mesh({0, 0, 0}, {1, 1, 1}, 30, 30, 30);
  const auto np = P::lens_height(0.42).lens_profile(L4::Lens_profile::SMOOTH_BUMP);
  const L4::Magnification_result off = L4::magnify(m, kLens, np);
  const L4::Magnification_result on = L4::magnify(m, kLens, np.refinement_stretch_ratio(1.5));
  BOOST_TEST_MESSAGE(
      "smooth bump H = 0.42: without refinement zoom "
      << off.centre_magnification() << ", inverted " << off.distortion.inverted_in_texture << " / "
      << off.distortion.inverted_in_output << "; with: zoom " << on.centre_magnification()
      << ", inverted " << on.distortion.inverted_in_texture << " / "
      << on.distortion.inverted_in_output << ", cells " << on.refinement.cells_before << " -> "
      << on.refinement.cells_after);
  BOOST_TEST(off.distortion.inverted_in_texture + off.distortion.inverted_in_output > 0u);
  BOOST_REQUIRE(on.refined_mesh);
  BOOST_TEST(on.distortion.inverted_in_texture == 0u);
  BOOST_TEST(on.distortion.inverted_in_output == 0u);
  BOOST_TEST(on.centre_magnification() > 2.9);
}

// The kink rule: a profile whose slope jumps at the rim d = 1 (spherical cap, cut Gaussian) has
// no edge bisected across the rim (checked on the bisected edges, and on the mesh: every input
// edge across the rim is still an edge of the refined mesh, so the lift along it stays the
// input's linear one); the cells whose propagation path ends at such an edge stay stretched
// (not a cap stop). Profiles that are C1 at the rim are not concerned.
BOOST_AUTO_TEST_CASE(edges_across_a_profile_kink_are_not_bisected) {
  using L = L4::Lens_profile;
  BOOST_TEST(L4::internal::profile_has_rim_kink(L::SPHERICAL_CAP, L4::Profile_shape()));
  BOOST_TEST(L4::internal::profile_has_rim_kink(L::CUT_GAUSSIAN, L4::Profile_shape()));
  BOOST_TEST(!L4::internal::profile_has_rim_kink(L::SMOOTH_BUMP, L4::Profile_shape()));
  BOOST_TEST(!L4::internal::profile_has_rim_kink(L::PLATEAU, L4::Profile_shape()));
  BOOST_TEST(!L4::internal::profile_has_rim_kink(L::PAPER, L4::Profile_shape()));
  const L4::Tetrahedral_mesh_3 m = L4::make_grid_tetrahedral_mesh({0, 0, 0}, {1, 1, 1}, 20, 20, 20);
  std::set<std::pair<L4::Index, L4::Index>> input_edges;
  auto edges_of = [](const L4::Cell& t) {
    std::vector<std::pair<L4::Index, L4::Index>> e;
    for (int i = 0; i < 4; ++i)
      for (int j = i + 1; j < 4; ++j)
        e.emplace_back(std::min(t[i], t[j]), std::max(t[i], t[j]));
    return e;
  };
  for (const L4::Cell& t : m.cells)
    for (const auto& e : edges_of(t))
      input_edges.insert(e);
  auto inside = [](const L4::Point_3& p) { return kLens.normalized_distance(p) < 1; };
  for (L p : {L::SPHERICAL_CAP, L::CUT_GAUSSIAN}) {
    const auto np = P::lens_height(0.4).lens_profile(p).refinement_stretch_ratio(1.2);
    const L4::Refinement_result r = L4::refine_stretched_cells(m, kLens, np);
    const L4::Refinement_statistics& s = r.statistics;
    BOOST_TEST_MESSAGE(L4::profile_name(p)
                       << ": " << s.cells_before << " -> " << s.cells_after << " cells, "
                       << s.stretched_cells_left << " left stretched, " << s.rounds << " rounds");
    BOOST_TEST(s.refined());
    BOOST_TEST(!s.reached_cap);
    BOOST_TEST(s.stretched_cells_left > 0u); // the rim's cells: the kink is not resolved
    const L4::Mesh_validity_report v = L4::check_tetrahedral_mesh(r.mesh, true);
    BOOST_TEST(v.is_valid(), v.to_string());
    const std::vector<L4::Point_3>& x = r.mesh.points;
    for (const auto& e : r.bisected_edges) {
      const L4::Point_3 mid = 0.5 * (x[e[0]] + x[e[1]]);
      BOOST_TEST((inside(x[e[0]]) == inside(x[e[1]]) && inside(mid) == inside(x[e[0]])));
    }
    std::set<std::pair<L4::Index, L4::Index>> refined_edges;
    for (const L4::Cell& t : r.mesh.cells)
      for (const auto& e : edges_of(t))
        refined_edges.insert(e);
    std::size_t crossing = 0, split = 0; // input edges across the rim, and those split
    for (const auto& e : input_edges)
      if (inside(x[e.first]) != inside(x[e.second])) {
        ++crossing;
        if (!refined_edges.count(e)) ++split;
      }
    BOOST_TEST(crossing > 0u);
    BOOST_TEST(split == 0u);
  }
}

// The 30^3 reference set-up, spherical cap: with refinement (R = 1.5) it folded from zoom 1.15
// on (its rim's wall resolved: negative 4D weights just outside the rim); with the kink rule
// zoom 3 does not fold (bench_refinement: H = 0.471 reaches 2.97 without refinement 3.00).
BOOST_AUTO_TEST_CASE(spherical_cap_zoom_3_with_refinement_does_not_fold) {
  const L4::Tetrahedral_mesh_3 m = L4::make_grid_tetrahedral_mesh({0, 0, 0}, {1, 1, 1}, 30, 30, 30);
  for (double H : {0.35, 0.471}) {
    const L4::Magnification_result r =
        L4::magnify(m, kLens,
                    P::lens_height(H)
                        .lens_profile(L4::Lens_profile::SPHERICAL_CAP)
                        .refinement_stretch_ratio(1.5));
    BOOST_TEST_MESSAGE("spherical cap H = " << H << ": zoom " << r.centre_magnification()
                                            << ", cells " << r.refinement.cells_before << " -> "
                                            << r.refinement.cells_after << ", inverted "
                                            << r.distortion.inverted_in_texture << " / "
                                            << r.distortion.inverted_in_output);
    BOOST_REQUIRE(r.refined_mesh);
    BOOST_TEST(r.distortion.inverted_in_texture == 0u);
    BOOST_TEST(r.distortion.inverted_in_output == 0u);
    BOOST_TEST(r.centre_magnification() > (H > 0.4 ? 2.9 : 1.9));
  }
}

// ---- refinement where the lift is curved (refinement_curvature, refine2: issue 13 item 2) ----

namespace {
// The curvature of edge ab as the criterion defines it, computed here from its definition:
// |h(mid) - (h_a + h_b) / 2| / |a - b| with the lens's heights, 0 across the cut Gaussian's rim.
double edge_curvature(const L4::Point_3& a, const L4::Point_3& b, double H) {
  const L4::Point_3 mid = 0.5 * (a + b);
  const auto inside = [](const L4::Point_3& p) { return kLens.normalized_distance(p) < 1; };
  if (inside(a) != inside(b) || inside(mid) != inside(a)) return 0;
  const std::vector<double> h = L4::internal::compute_lens_heights(
      {a, b, mid}, kLens, L4::Lens_profile::CUT_GAUSSIAN, H, L4::Profile_shape());
  return std::abs(h[2] - 0.5 * (h[0] + h[1])) / (a - b).norm();
}

double largest_edge_curvature(const L4::Tetrahedral_mesh_3& m, const L4::Cell& t, double H) {
  double k = 0;
  for (int i = 0; i < 4; ++i)
    for (int j = i + 1; j < 4; ++j)
      k = std::max(k, edge_curvature(m.points[t[i]], m.points[t[j]], H));
  return k;
}
} // namespace

// The curvature criterion alone (R = 0) marks exactly the cells that have an edge curved beyond
// K (counted here from the definition: the default profile's centre, where the height bends
// most, is marked and the flat context is not), splits conformingly and positively, leaves
// fewer cells curved beyond K than it marked, and splits no edge far from the lens (d < 1.25: a
// longest-edge propagation path may step just outside its rim).
BOOST_AUTO_TEST_CASE(curvature_criterion_marks_only_where_the_lift_is_curved) {
  const L4::Tetrahedral_mesh_3 m = L4::make_grid_tetrahedral_mesh({0, 0, 0}, {1, 1, 1}, 16, 16, 16);
  const double H = 0.3, K = 0.08;
  std::size_t expected = 0, centre = 0;
  for (const L4::Cell& t : m.cells)
    if (largest_edge_curvature(m, t, H) > K) {
      ++expected;
      const L4::Point_3 c =
          0.25 * (m.points[t[0]] + m.points[t[1]] + m.points[t[2]] + m.points[t[3]]);
      if (kLens.normalized_distance(c) < 0.3) ++centre;
    }
  const L4::Refinement_result r =
      L4::refine_stretched_cells(m, kLens, P::lens_height(H).refinement_curvature(K));
  const L4::Refinement_statistics& s = r.statistics;
  BOOST_TEST_MESSAGE("curvature " << K << ": " << s.marked_cells << " marked (" << centre
                                  << " at the centre), " << s.cells_before << " -> "
                                  << s.cells_after << " cells, " << s.rounds << " rounds");
  BOOST_TEST(expected > 0u);
  BOOST_TEST(centre > 0u);
  BOOST_TEST(s.marked_cells == expected);
  BOOST_TEST(s.refined());
  const L4::Mesh_validity_report v = L4::check_tetrahedral_mesh(r.mesh, true);
  BOOST_TEST(v.is_valid(), v.to_string());
  std::size_t curved_after = 0; // cells still curved beyond K (edges at the length floor)
  for (const L4::Cell& t : r.mesh.cells)
    if (largest_edge_curvature(r.mesh, t, H) > K) ++curved_after;
  BOOST_TEST_MESSAGE(curved_after << " cells still curved beyond K");
  BOOST_TEST(curved_after < expected);
  for (const auto& e : r.bisected_edges) // near the lens (a propagation path may leave it)
    BOOST_TEST(std::min(kLens.normalized_distance(r.mesh.points[e[0]]),
                        kLens.normalized_distance(r.mesh.points[e[1]])) < 1.25);
}

// A threshold above every edge's curvature changes nothing, bit for bit; a negative or NaN one
// is refused.
BOOST_AUTO_TEST_CASE(curvature_above_every_edge_changes_nothing) {
  const L4::Tetrahedral_mesh_3 m = L4::make_grid_tetrahedral_mesh({0, 0, 0}, {1, 1, 1}, 12, 12, 12);
  double largest = 0;
  for (const L4::Cell& t : m.cells)
    largest = std::max(largest, largest_edge_curvature(m, t, 0.3));
  BOOST_TEST(largest > 0.01);
  const auto np = P::lens_height(0.3);
  const L4::Refinement_result same =
      L4::refine_stretched_cells(m, kLens, np.refinement_curvature(largest * 1.0001));
  BOOST_TEST(!same.statistics.refined());
  BOOST_TEST(same.mesh.points == m.points);
  BOOST_TEST(same.mesh.cells == m.cells);
  const L4::Magnification_result a = L4::magnify(m, kLens, np);
  const L4::Magnification_result b =
      L4::magnify(m, kLens, np.refinement_curvature(largest * 1.0001));
  BOOST_TEST(!b.refined_mesh);
  BOOST_TEST(a.points == b.points);
  BOOST_TEST(a.texture == b.texture);
  BOOST_TEST(a.distortion.distortion == b.distortion.distortion);
  BOOST_CHECK_THROW(L4::refine_stretched_cells(m, kLens, np.refinement_curvature(-0.1)), L4::Error);
  BOOST_CHECK_THROW(L4::magnify(m, kLens, np.refinement_curvature(std::nan(""))), L4::Error);
}

// What the criterion is for: the default profile at centre zoom 2 on a small grid has a lower
// focus s1/s3 mean with the curvature criterion than without (the unrefined mesh's focus error
// is partly discretisation of the height's curvature: finer uniform grids lower it too,
// bench_refinement --grid), with no inverted cell.
BOOST_AUTO_TEST_CASE(curvature_criterion_lowers_the_default_zoom_2_focus_mean) {
  const L4::Tetrahedral_mesh_3 m = L4::make_grid_tetrahedral_mesh({0, 0, 0}, {1, 1, 1}, 16, 16, 16);
  const auto np = P::magnification(2.0).magnification_tolerance(0.01);
  const L4::Magnification_result off = L4::magnify(m, kLens, np);
  const L4::Magnification_result on = L4::magnify(m, kLens, np.refinement_curvature(0.03));
  const double f_off = off.distortion.lenses.at(0).focus.distortion_mean;
  const double f_on = on.distortion.lenses.at(0).focus.distortion_mean;
  BOOST_TEST_MESSAGE("16^3, zoom 2: focus mean " << f_off << " -> " << f_on << ", cells "
                                                 << m.cells.size() << " -> "
                                                 << on.refinement.cells_after);
  BOOST_TEST(on.refinement.refined());
  BOOST_TEST(f_on < f_off);
  BOOST_TEST(on.distortion.inverted_in_texture == 0u);
  BOOST_TEST(on.distortion.inverted_in_output == 0u);
}

BOOST_AUTO_TEST_SUITE_END()
