// Copyright (c) 2026 CGAL_Lens4D developers.
// SPDX-License-Identifier: LGPL-3.0-or-later
//
// report.json of a volume magnification through nlohmann-json (keys kept in insertion order).

#include <CGAL_Lens4D/IO/report.h>
#include <CGAL_Lens4D/internal/atomic_file.h>

#include <nlohmann/json.hpp>

#include <functional>
#include <map>

namespace CGAL {
namespace Lens4D {
namespace internal {

namespace {

using Json = nlohmann::ordered_json;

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
    // the lenses' named parameters (band width, core margin, axis weights, band coordinate,
    // support scale, rings, lift factor, volume ratio) are under "parameters", once; here what
    // is the object's own
    if (o.lens == "similarity") j["similarity_zoom"] = o.similarity_zoom; // s (objshape)
    j["axis_ratios"] = vector_json(o.axis_ratios);
    j["axis_spread"] = o.axis_spread;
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

/// The value of the named parameter `name` that the run used, as the report writes it (a
/// choice by its name; -1, the documented "omitted", as null).
Json parameter_json(const Options& o, const Segmentation_options& s, const std::string& name) {
  const std::map<std::string, std::function<Json()>> values = {
      {"mesh_resolution", [&] { return Json(o.mesh_resolution); }},
      {"lens_profile", [&] { return Json(profile_name(o.profile)); }},
      {"lens_height", [&] { return or_omitted(o.lens_height); }}, // null: each lens's radius
      {"plateau_fraction", [&] { return Json(o.shape.plateau_fraction); }},
      {"gaussian_width", [&] { return Json(o.shape.gaussian_width); }},
      {"magnification", [&] { return or_omitted(o.magnification); }}, // null: no search
      {"magnification_tolerance", [&] { return Json(o.magnification_tolerance); }},
      {"refinement_stretch_ratio", [&] { return Json(o.refinement_stretch_ratio); }}, // 0: off
      {"refinement_curvature", [&] { return Json(o.refinement_curvature); }},         // 0: off
      // the classical lenses' own (cliwork2): fisheye d 0 = searched
      {"lamar_focus_radius_fraction", [&] { return Json(o.lamar_focus_radius_fraction); }},
      {"fisheye_distortion", [&] { return Json(o.fisheye_distortion); }},
      {"preserved_axis", [&] { return Json(preserved_axis_name(o.preserved_axis)); }},
      {"centre_radius_fraction", [&] { return Json(o.centre_radius_fraction); }},
      {"texture_transfer", [&] { return Json(o.texture_transfer); }},
      {"laplacian_weights", [&] { return Json(laplacian_weights_name(o.laplacian_weights)); }},
      {"flattening_weights", [&] { return Json(flattening_weights_name(o.flattening_weights)); }},
      {"linear_solver", [&] { return Json(linear_solver_name(o.linear_solver)); }},
      {"solver_tolerance", [&] { return Json(o.solver_tolerance); }},
      {"convergence_threshold", [&] { return Json(o.convergence_threshold); }},
      {"number_of_iterations", [&] { return Json(o.number_of_iterations); }},
      {"interpolation", [&] { return Json(interpolation_name(o.interpolation)); }},
      // not given: voxels in no cell keep their input value
      {"background_value",
       [&] { return o.has_background_value ? Json(o.background_value) : Json(nullptr); }},
      {"lens_margin", [&] { return Json(s.lens_margin); }},
      {"centre_skeleton", [&] { return Json(s.centre_skeleton); }},
      {"extend_skeleton", [&] { return Json(s.extend_skeleton); }},
      {"object_band_width", [&] { return Json(s.object_band_width); }}, // --object-lens offset
      // offset object lens (cliwork): core margin, per-axis band weights
      {"object_core_margin", [&] { return Json(s.object_core_margin); }},
      {"object_band_axis_weights", [&] { return Json(s.object_band_axis_weights); }},
      // the gauge and shape lenses' border, the offset lens's band coordinate (objnp)
      {"object_lens_scale", [&] { return Json(s.object_lens_scale); }},
      {"object_band", [&] { return Json(object_band_name(s.object_band)); }},
      // similarity object lens (simparams): rings, lift, volume ratio (0: none)
      {"object_similarity_rings", [&] { return Json(s.object_similarity_rings); }},
      {"object_lift_height_factor", [&] { return Json(s.object_lift_height_factor); }},
      {"object_magnification", [&] { return Json(s.object_magnification); }},
  };
  const auto v = values.find(name);
  if (v == values.end())
    throw Error(Error_code::INVALID_PARAMETER, "no report value for the parameter '" + name + "'");
  return v->second();
}

/// Each named parameter once, under its name, with the value the run used (every row of the
/// list internal/parameter_list.h that `lens4d magnify` sets; test_hostile checks the keys).
Json parameters_json(const Volume_report& r, const Options& o, const Segmentation_options& s) {
  Json j;
  if (r.mesh_kind == "mesh3")
    j["mesh_size_mm"] = r.mesh_size; // the program's --mesh-size (Mesh_3 criteria: mesh.mesh_3)
  else
    j["mesh_resolution"] = o.mesh_resolution;
  // skeleton lenses (--lens-labels, the last four): written for a sphere too, where they play
  // no part
  for (const char* name : {"lens_profile",
                           "lens_height",
                           "plateau_fraction",
                           "gaussian_width",
                           "magnification",
                           "magnification_tolerance",
                           "refinement_stretch_ratio",
                           "refinement_curvature",
                           "preserved_axis",
                           "centre_radius_fraction",
                           "texture_transfer",
                           "laplacian_weights",
                           "flattening_weights",
                           "linear_solver",
                           "solver_tolerance",
                           "convergence_threshold",
                           "number_of_iterations",
                           "interpolation",
                           "background_value",
                           "lens_margin",
                           "centre_skeleton",
                           "extend_skeleton",
                           "object_band_width",
                           "object_core_margin",
                           "object_band_axis_weights",
                           "object_lens_scale",
                           "object_band",
                           "object_similarity_rings",
                           "object_lift_height_factor",
                           "object_magnification",
                           "lamar_focus_radius_fraction",
                           "fisheye_distortion"})
    j[name] = parameter_json(o, s, name);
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
  if (f.stretch_ratio > 0 || f.curvature > 0) // cliwork2: the curvature criterion alone too
    j["refinement"] = Json{{"stretch_ratio", f.stretch_ratio},
                           {"curvature", f.curvature},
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
      {"focus", region_json<Json>(l.focus)},
      {"transition", region_json<Json>(l.transition)},
      {"context", region_json<Json>(d.context)},
      {"focus_by_texture", region_json<Json>(l.focus_by_texture)},
      {"transition_by_texture", region_json<Json>(l.transition_by_texture)},
      {"context_by_texture", region_json<Json>(d.context_by_texture)},
      // the regions through the exported helper (IO/report.h), as the --compare section writes them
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
  if (m.refinement.stretch_ratio > 0 || m.refinement.curvature > 0)
    j["refine"] = m.times.refine; // issue 13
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

std::string parameters_json(const Options& o, const Segmentation_options& s,
                            const std::vector<std::string>& names) {
  Json j = Json::object();
  for (const std::string& name : names)
    j[name] = parameter_json(o, s, name);
  return j.dump();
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
