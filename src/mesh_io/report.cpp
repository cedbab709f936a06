// Copyright (c) 2026 CGAL_Lens4D developers.
// SPDX-License-Identifier: LGPL-3.0-or-later
//
// report.json of a volume magnification through nlohmann-json (keys kept in insertion order).

#include <CGAL_Lens4D/IO/report.h>
#include <CGAL_Lens4D/internal/atomic_file.h>

#include <nlohmann/json.hpp>

namespace CGAL {
namespace Lens4D {
namespace internal {

namespace {

using Json = nlohmann::ordered_json;

Json region_json(const Region_statistics& r) {
  return Json{{"cells", r.cells},
              {"distortion_mean", r.distortion_mean},
              {"distortion_max", r.distortion_max},
              {"magnification_mean", r.magnification_mean},
              {"magnification_min", r.magnification_min},
              {"magnification_max", r.magnification_max}};
}

Json vector_json(const Eigen::Vector3d& v) {
  return Json::array({v[0], v[1], v[2]});
}

Json input_json(const Volume_report& r) {
  const Volume_3& v = *r.input;
  Json j{{"path", r.input_path},
         {"dims", Json::array({v.dims[0], v.dims[1], v.dims[2]})},
         {"spacing_mm", Json::array({v.spacing[0], v.spacing[1], v.spacing[2]})},
         {"type", voxel_type_name(v.type)}};
  if (!r.labels_path.empty()) j["labels"] = r.labels_path;
  return j;
}

Json objects_json(const Volume_report& r) {
  const Magnification_result& m = r.magnification->result;
  Json objects = Json::array();
  for (std::size_t i = 0; i < r.objects.size(); ++i) {
    const Object_lens_report& o = r.objects[i];
    objects.push_back(Json{{"label", o.label},
                           {"d_m_mm", (*r.lenses)[i].lens->radius()},
                           {"centre_magnification", m.distortion.lenses[i].centre_magnification},
                           {"object_zoom", o.object_zoom},
                           {"voxels_before", o.voxels_before},
                           {"voxels_after", o.voxels_after},
                           {"voxel_count_zoom", o.voxel_count_zoom},
                           {"surface_faces", o.statistics.boundary.faces},
                           {"skeleton_vertices", o.statistics.skeleton.vertices},
                           {"skeleton_polylines", o.statistics.skeleton.polylines},
                           {"boundary_seconds", o.statistics.boundary.seconds},
                           {"skeleton_seconds", o.statistics.skeleton.seconds}});
    // object lenses (issue 13): the lens kind and the shape of the object after it
    Json& j = objects.back();
    j["lens"] = o.lens;
    j["axis_ratios"] = vector_json(o.axis_ratios);
    j["axis_spread"] = o.axis_spread;
    if (o.requested_volume_ratio > 0) j["requested_volume_ratio"] = o.requested_volume_ratio;
  }
  return objects;
}

Json lens_json(const Volume_report& r) {
  const Lens_3& lens = *(*r.lenses)[0].lens;
  Json j{{"kind", r.objects.empty() ? "sphere" : r.objects[0].lens}, {"method", r.method}};
  if (r.method != "4d") j[r.method_parameter_name] = r.method_parameter;
  if (!r.objects.empty()) {
    j["objects"] = objects_json(r);
    j["object_zoom_note"] =
        "object_zoom: (volume of the object's image / its volume)^(1/3) integrated over the "
        "deformation; voxel_count_zoom: the same from the voxel counts of the label map "
        "resampled (nearest)";
  }
  j["centre_voxel"] = vector_json(r.centre_voxel);
  j["centre_mm"] = vector_json(lens.centre());
  j["radius_mm"] = lens.radius();
  j["height_mm"] = r.magnification->result.lens_heights.at(0);
  return j;
}

/// `v`, or null when it is the documented "omitted" (-1).
Json or_omitted(double v) {
  return v == -1.0 ? Json(nullptr) : Json(v);
}

/// Each named parameter once, under its name, with the value the run used (every row of the
/// list internal/parameter_list.h that `lens4d magnify` sets; test_hostile checks the keys).
Json parameters_json(const Volume_report& r, const Options& o, const Segmentation_options& s) {
  Json j;
  if (r.mesh_kind == "mesh3")
    j["mesh_size_mm"] = r.mesh_size; // the program's --mesh-size (Mesh_3 criteria: mesh.mesh_3)
  else
    j["mesh_resolution"] = o.mesh_resolution;
  j["lens_profile"] = profile_name(o.profile);
  j["lens_height"] = or_omitted(o.lens_height); // null: each lens's radius (lens.height_mm)
  j["plateau_fraction"] = o.shape.plateau_fraction;
  j["gaussian_width"] = o.shape.gaussian_width;
  j["magnification"] = or_omitted(o.magnification); // null: no search, the height is given
  j["magnification_tolerance"] = o.magnification_tolerance;
  j["refinement_stretch_ratio"] = o.refinement_stretch_ratio; // 0: off
  j["preserved_axis"] = preserved_axis_name(o.preserved_axis);
  j["centre_radius_fraction"] = o.centre_radius_fraction;
  j["texture_transfer"] = o.texture_transfer;
  j["laplacian_weights"] = laplacian_weights_name(o.laplacian_weights);
  j["flattening_weights"] = flattening_weights_name(o.flattening_weights);
  j["linear_solver"] = linear_solver_name(o.linear_solver);
  j["solver_tolerance"] = o.solver_tolerance;
  j["convergence_threshold"] = o.convergence_threshold;
  j["number_of_iterations"] = o.number_of_iterations;
  j["interpolation"] = interpolation_name(o.interpolation);
  // not given: voxels in no cell keep their input value
  j["background_value"] = o.has_background_value ? Json(o.background_value) : Json(nullptr);
  // skeleton lenses (--lens-labels); written for a sphere too, where they play no part
  j["lens_margin"] = s.lens_margin;
  j["centre_skeleton"] = s.centre_skeleton;
  j["extend_skeleton"] = s.extend_skeleton;
  return j;
}

Json mesh_3_json(const Volume_report& r) {
  const Labeled_mesh_statistics& st = *r.mesh_3;
  Json per_label = Json::array();
  for (std::size_t i = 0; i < st.labels.size(); ++i)
    per_label.push_back(Json{{"label", st.labels[i]}, {"cells", st.cells_per_label[i]}});
  return Json{{"labels", r.labels_path},
              {"vertices", st.vertices},
              {"cells", st.cells},
              {"boundary_facets", st.facets},
              {"cells_per_label", per_label},
              {"criteria",
               {{"facet_angle_deg", st.criteria.facet_angle},
                {"facet_size_mm", st.criteria.facet_size},
                {"facet_distance_mm", st.criteria.facet_distance},
                {"cell_size_mm", st.criteria.cell_size},
                {"cell_radius_edge_ratio", st.criteria.cell_radius_edge_ratio}}},
              {"flipped_cells", st.flipped_cells},
              {"outside_voxels", st.outside_voxels},
              {"outside_voxels_note", "voxel centres in no cell (Mesh_3 does not protect the box "
                                      "edges); they keep their input value"},
              {"make_mesh_3_seconds", st.seconds},
              {"conversion_seconds", st.conversion_seconds}};
}

Json mesh_json(const Volume_report& r) {
  const Tetrahedral_mesh_3& mesh = r.magnification->mesh;
  Json j{{"kind", r.mesh_kind},
         {"vertices", mesh.number_of_vertices()},
         {"cells", mesh.number_of_cells()}};
  if (r.mesh_3) j["mesh_3"] = mesh_3_json(r);
  // issue 13, refinement of stretched cells: "vertices"/"cells" above are the refined mesh's
  const Refinement_statistics& f = r.magnification->result.refinement;
  if (f.stretch_ratio > 0)
    j["refinement"] = Json{{"stretch_ratio", f.stretch_ratio},
                           {"cells_before", f.cells_before},
                           {"cells_after", f.cells_after},
                           {"vertices_before", f.vertices_before},
                           {"vertices_after", f.vertices_after},
                           {"marked_cells", f.marked_cells},
                           {"rounds", f.rounds},
                           {"reached_cell_cap", f.reached_cap},
                           {"maximum_cells", f.maximum_cells},
                           {"largest_stretch_before", f.largest_stretch_before},
                           {"largest_stretch_after", f.largest_stretch_after},
                           {"seconds", f.seconds}};
  return j;
}

Json results_json(const Volume_magnification& v) {
  const Magnification_result& m = v.result;
  const Distortion_report& d = m.distortion;
  const Lens_statistics& l = d.lenses.at(0);
  return Json{
      {"centre_magnification", l.centre_magnification},
      {"centre_magnification_note", "(output volume / input volume)^(1/3) of the ball of radius "
                                    "0.1 r around the lens centre"},
      {"centre_cell_average", l.centre_cell_average},
      {"centre_cells", l.centre_cells},
      {"focus", region_json(l.focus)},
      {"transition", region_json(l.transition)},
      {"context", region_json(d.context)},
      {"focus_by_texture", region_json(l.focus_by_texture)},
      {"transition_by_texture", region_json(l.transition_by_texture)},
      {"context_by_texture", region_json(d.context_by_texture)},
      {"regions_note", "focus: normalized lens distance < 0.5, transition: < 1, context: >= 1; "
                       "by output position of the cell, or by its texture position "
                       "(*_by_texture)"},
      {"inverted_cells_texture", d.inverted_in_texture},
      {"inverted_cells_output", d.inverted_in_output},
      {"max_context_displacement_mm", d.max_context_displacement},
      {"outside_voxels", v.resampling.outside_voxels},
      {"flattening_iterations", m.flattening.iterations},
      {"flattening_converged", m.flattening.converged},
      {"flattening_energies", m.flattening.energies},
      {"transfer_solver", linear_solver_name(m.transfer_solve.solver)}};
}

Json times_json(const Volume_report& r) {
  const Magnification_result& m = r.magnification->result;
  Json j;
  if (r.mesh_3) j["mesh_3"] = r.mesh_3->seconds + r.mesh_3->conversion_seconds;
  j["check"] = m.times.check;
  j["lift"] = m.times.lift;
  j["weights"] = m.times.weights;
  j["transfer"] = m.times.transfer;
  j["flatten"] = m.times.flatten;
  j["distortion"] = m.times.distortion;
  if (m.refinement.stretch_ratio > 0) j["refine"] = m.times.refine; // issue 13
  j["resample"] = r.magnification->resampling.seconds;
  return j;
}

} // namespace

std::string volume_report_json(const Volume_report& r, const Options& o,
                               const Segmentation_options& s) {
  if (!r.input || !r.lenses || r.lenses->empty() || !r.magnification)
    throw Error(Error_code::INVALID_PARAMETER,
                "a volume report needs the input volume, the lenses and the magnification");
  if (r.objects.size() > r.lenses->size())
    throw Error(Error_code::INVALID_PARAMETER,
                "a volume report has more object lenses than lenses in the lens set");
  Json j;
  j["program"] = r.program;
  j["input"] = input_json(r);
  j["lens"] = lens_json(r);
  j["parameters"] = parameters_json(r, o, s);
  j["mesh"] = mesh_json(r);
  j["results"] = results_json(*r.magnification);
  j["times_s"] = times_json(r);
  Json outputs = Json(r.outputs);
  outputs.push_back("report.json");
  j["outputs"] = outputs;
  return j.dump(2) + "\n";
}

void write_volume_report(const std::string& path, const Volume_report& r, const Options& o,
                         const Segmentation_options& s) {
  const std::string text = volume_report_json(r, o, s);
  Atomic_output_file file(path);
  file.stream().write(text.data(), static_cast<std::streamsize>(text.size()));
  file.commit();
}

} // namespace internal
} // namespace Lens4D
} // namespace CGAL
