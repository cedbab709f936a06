// lens4d magnify: reads the data, calls the library stage by stage with progress lines, writes
// the outputs and the library's report. It computes nothing itself.
#include "lens4d_compare.h"
#include "lens4d_magnify_checks.h"
#include "lens4d_objects.h"
#include "lens4d_options.h"
#include "lens4d_output.h"

#include <CGAL_Lens4D/IO/mesh_io.h>
#include <CGAL_Lens4D/IO/pictures.h>
#include <CGAL_Lens4D/IO/report.h>
#include <CGAL_Lens4D/Object_lens_3.h>
#include <CGAL_Lens4D/Skeleton_lens_3.h>
#include <CGAL_Lens4D/comparison_lenses.h>
#include <CGAL_Lens4D/internal/folded_views.h>
#include <CGAL_Lens4D/object_lenses_cost.h>
#include <CGAL_Lens4D/segmentation.h>
#include <CGAL_Lens4D/volume_lens.h>

#include <sys/stat.h>
#ifdef __GLIBC__
#include <malloc.h>
#endif

#include <algorithm>
#include <array>
#include <climits>
#include <cerrno>
#include <cmath>
#include <cstring>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <limits>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

namespace L4 = CGAL::Lens4D;
namespace P = CGAL::Lens4D::parameters;

namespace lens4d {

int run_magnify(const std::vector<std::string>& args);

namespace {

// Default region of ch2 (MNI space, 1 mm): the thalami and lateral ventricles around
// MNI (0, -10, 10), a structure everyone recognizes, with a 30 mm lens.
const double kDefaultCentreVoxel[3] = {91, 116, 82};

std::string extension_of(const std::string& path) {
  const std::string name =
      path.substr(path.find_last_of('/') == std::string::npos ? 0 : path.find_last_of('/') + 1);
  for (const char* e : {".nii.gz", ".inr.gz", ".nii", ".inr", ".nrrd", ".nhdr"}) {
    const std::size_t n = std::strlen(e);
    if (name.size() > n && name.compare(name.size() - n, n, e) == 0) return e + 1;
  }
  return "";
}

std::string vec3(const Eigen::Vector3d& v) {
  std::ostringstream s;
  s << std::setprecision(6) << v[0] << "," << v[1] << "," << v[2];
  return s.str();
}

// A raw input: x fastest, little endian, dims/type/spacing from the command line.
L4::Volume_3 read_raw_input(const Magnify_request& r) {
  L4::Voxel_type t = L4::Voxel_type::UINT8;
  bool found = false;
  for (L4::Voxel_type v : {L4::Voxel_type::UINT8, L4::Voxel_type::INT16, L4::Voxel_type::UINT16,
                           L4::Voxel_type::INT32, L4::Voxel_type::FLOAT32, L4::Voxel_type::FLOAT64})
    if (r.raw_type == L4::voxel_type_name(v)) {
      t = v;
      found = true;
    }
  if (!found)
    throw Usage_error("--raw-type: unknown '" + r.raw_type +
                      "' (uint8, int16, uint16, int32, float32, float64)");
  std::array<int, 3> d;
  for (std::size_t a = 0; a < 3; ++a) {
    if (!(r.raw_dims[a] >= 1) || r.raw_dims[a] != std::floor(r.raw_dims[a]))
      throw Usage_error("--raw-dims must be three integers >= 1");
    d[a] = int(r.raw_dims[a]);
  }
  const std::vector<double>& s = r.raw_spacing;
  return L4::read_raw_volume(r.input, d, t, {{s[0], s[1], s[2]}});
}

/// The volumes read, and the lengths of the request resolved on their grid.
struct Inputs {
  L4::Volume_3 volume, labels;
  std::pair<double, double> window; ///< the pictures' grey window (percentile_window(volume))
  double mean_spacing = 1, radius_mm = 30, mesh_size = -1;
};

/// The radius when none is given: 30 mm, or a sixth of the volume's shortest side when that is
/// smaller (ch2: min(30, 181 / 6) = 30 mm exactly; a 0.5 mm macaque template: 10.7 mm).
double default_radius_mm(const L4::Volume_3& v) {
  double side = v.dims[0] * v.spacing[0];
  for (int a = 1; a < 3; ++a)
    side = std::min(side, v.dims[a] * v.spacing[a]);
  return std::min(30.0, side / 6.0);
}

/// `v` on the grid of `input`: as it is when on it, else resampled (nearest) onto it through the
/// two voxel-to-world matrices, with a progress line saying so.
L4::Volume_3 on_input_grid(L4::Volume_3 v, const L4::Volume_3& input, const std::string& what,
                           Progress& progress) {
  if (v.is_on_grid(input.dims, input.voxel_to_world)) return v;
  std::size_t inside = 0;
  try {
    v = L4::resample_onto_grid(v, input, 0.0, &inside);
  } catch (const L4::Error& e) {
    throw L4::Error(e.code(), what + " is on another grid than INPUT and " + e.what());
  }
  progress.stage("regrid", what + " is on another grid than INPUT: resampled (nearest) onto its " +
                               "grid through the voxel-to-world matrices (" +
                               std::to_string(inside) + " of " +
                               std::to_string(input.number_of_voxels()) + " voxels inside it)");
  return v;
}

Inputs read_inputs(const Magnify_request& r, Progress& progress) {
  Inputs in;
  in.volume = r.raw_dims.empty() ? L4::read_volume(r.input, r.read_limits) : read_raw_input(r);
  const L4::Volume_3& v = in.volume;
  if (!r.labels_path.empty()) {
    in.labels = L4::read_volume(r.labels_path, r.read_limits);
    in.labels.is_label_image = true;
    // checked now, not when labels_magnified is written after the whole computation
    if (!L4::is_integer_voxel_type(in.labels.type))
      throw L4::Error(L4::Error_code::MALFORMED_FILE,
                      "--labels '" + r.labels_path +
                          "': a label volume needs an integer voxel type, not " +
                          L4::voxel_type_name(in.labels.type));
  }
  if (r.mesh3() &&
      std::all_of(in.labels.data.begin(), in.labels.data.end(), [](double x) { return x == 0; }))
    throw L4::Error(L4::Error_code::MALFORMED_FILE,
                    "--labels '" + r.labels_path + "' has no label other than 0: nothing to mesh");
  if (!r.no_pictures) { // the pictures' grey window, checked before the computation
    const auto w = in.window = L4::percentile_window(v);
    if (!(w.first < w.second) || !std::isfinite(w.second - w.first)) {
      std::ostringstream s;
      s << "'" << r.input << "' has no grey range to draw (window " << w.first << " .. " << w.second
        << "): give --no-pictures";
      throw L4::Error(L4::Error_code::MALFORMED_FILE, s.str());
    }
  }
  progress.stage("read", r.input + " " + std::to_string(v.dims[0]) + "x" +
                             std::to_string(v.dims[1]) + "x" + std::to_string(v.dims[2]));
  if (!r.labels_path.empty())
    in.labels = on_input_grid(in.labels, v, "--labels '" + r.labels_path + "'", progress);
  in.mean_spacing = L4::mean_spacing(v);
  in.mesh_size = r.mesh_size.value_or(r.mesh3() ? 12 * in.mean_spacing : -1.0);
  in.radius_mm = r.radius_voxels ? *r.radius_voxels * in.mean_spacing
                                 : r.radius_mm.value_or(default_radius_mm(v));
  // issue 14: the mesh against the volume and the memory budget, before any work
  check_mesh_request(r, v, in.labels, in.mesh_size, in.radius_mm);
  return in;
}

/// The lens set: a sphere, or one skeleton lens per object of --lens-labels.
struct Lenses {
  L4::Lens_set_3 set;
  std::vector<L4::Object_lens_report> objects;
  L4::Volume_3 objects_volume; ///< the --lens-labels volume
  std::string objects_file;
  std::vector<int> ids;
  double height = -1; ///< lens_height: -1 = each lens's own radius
  Eigen::Vector3d centre_voxel;
};

Eigen::Vector3d sphere_centre_voxel(const Magnify_request& r, const L4::Volume_3& v) {
  if (!r.centre_mm.empty())
    return v.voxel_of_world(Eigen::Vector3d(r.centre_mm[0], r.centre_mm[1], r.centre_mm[2]));
  if (!r.centre_voxel.empty())
    return Eigen::Vector3d(r.centre_voxel[0], r.centre_voxel[1], r.centre_voxel[2]);
  if (r.default_input)
    return Eigen::Vector3d(kDefaultCentreVoxel[0], kDefaultCentreVoxel[1], kDefaultCentreVoxel[2]);
  return Eigen::Vector3d((v.dims[0] - 1) / 2.0, (v.dims[1] - 1) / 2.0, (v.dims[2] - 1) / 2.0);
}

void add_object_lenses(const Magnify_request& r, const L4::Volume_3& volume, Lenses& l,
                       Progress& progress) {
  const std::string& spec = r.lens_labels;
  const std::size_t colon = spec.rfind(':');
  if (colon == std::string::npos || colon + 1 >= spec.size())
    throw Usage_error("--lens-labels needs FILE:ID[,ID...]");
  l.objects_file = spec.substr(0, colon);
  const std::size_t n = std::size_t(std::count(spec.begin() + long(colon), spec.end(), ',') + 1);
  for (double x : parse_list("--lens-labels", spec.substr(colon + 1), n)) {
    if (x != std::floor(x) || x < 0 || x > INT_MAX)
      throw Usage_error("--lens-labels: label id " + spec.substr(colon + 1) +
                        " is not an integer in [1, " + std::to_string(INT_MAX) + "]");
    if (x == 0) throw Usage_error("--lens-labels: label 0 is the background, not an object");
    l.ids.push_back(int(x));
  }
  l.objects_volume = on_input_grid(L4::read_volume(l.objects_file, r.read_limits), volume,
                                   "the --lens-labels volume '" + l.objects_file + "'", progress);
  l.objects_volume.is_label_image = true;
  const std::string c = L4::check_object_lenses_cost(l.objects_volume, l.ids, r.read_limits);
  if (!c.empty()) throw Usage_error(c); // issue 14: the objects' cost, before any lens is made
  for (int id : l.ids)
    if (L4::count_label_voxels(l.objects_volume, {id}) == 0)
      throw Usage_error("--lens-labels: label " + std::to_string(id) + " is not in '" +
                        l.objects_file + "' (no voxel has it)");
  const double strength = r.height_mm ? 1.0 : r.height() > 0 ? r.height() : 1.0;
  for (int id : l.ids) {
    L4::Object_lens_report o;
    o.label = id;
    o.lens = r.object_lens;
    add_object_lens(r, l.objects_volume, id, strength, l.set, o);
    l.objects.push_back(o);
  }
  if (r.height_mm)
    l.height = *r.height_mm;
  else if (r.height() == 0)
    l.height = 0;
  l.centre_voxel = volume.voxel_of_world(l.set[0].lens->centre());
  progress.stage("objects", std::to_string(l.ids.size()) + " " + r.object_lens + " lens(es) from " +
                                l.objects_file);
}

Lenses make_lenses(const Magnify_request& r, const Inputs& in, Progress& progress) {
  Lenses l;
  if (r.lens_labels.empty()) {
    l.centre_voxel = sphere_centre_voxel(r, in.volume);
    try {
      l.set.add(
          L4::sphere_lens_in_voxels(in.volume, l.centre_voxel, in.radius_mm / in.mean_spacing));
    } catch (const L4::Error& e) { // the centre given does not fit the volume
      if (e.code() != L4::Error_code::INVALID_LENS) throw;
      throw Usage_error(e.what());
    }
    l.height = r.height_mm ? *r.height_mm : r.height() * in.radius_mm;
  } else {
    add_object_lenses(r, in.volume, l, progress);
  }
  if (l.height != -1 && (!(l.height >= 0) || !std::isfinite(l.height)))
    throw Usage_error("the lens height must be finite and >= 0");
  check_lenses_on_grid(r, in.volume, l.set); // issue 14: a lens that cannot magnify
  return l;
}

L4::Labeled_tetrahedral_mesh make_mesh_3(const Inputs& in, Progress& progress) {
  L4::Labeled_tetrahedral_mesh lm =
      L4::make_labeled_tetrahedral_mesh(in.labels, P::mesh_cell_size(in.mesh_size)
                                                       .mesh_facet_size(in.mesh_size / 2)
                                                       .mesh_facet_distance(in.mesh_size / 8));
  const L4::Labeled_mesh_statistics& st = lm.statistics;
  std::ostringstream detail;
  detail << std::setprecision(4) << st.vertices << " vertices, " << st.cells << " cells (";
  for (std::size_t i = 0; i < st.labels.size(); ++i)
    detail << (i ? ", " : "") << "label " << st.labels[i] << ": " << st.cells_per_label[i];
  detail << "), " << st.facets << " boundary facets, make_mesh_3 " << st.seconds << " s, cell size "
         << st.criteria.cell_size << " mm, facet size " << st.criteria.facet_size
         << " mm, distance " << st.criteria.facet_distance << " mm, angle "
         << st.criteria.facet_angle << ", " << st.outside_voxels << " voxels in no cell";
  progress.stage("mesh_3", detail.str());
  return lm;
}

/// The label volumes after the lens (nearest) and the zoom of each --lens-labels object.
struct Label_outputs {
  L4::Volume_3 labels, objects;
  const L4::Volume_3* objects_after = &objects; ///< `labels` when it is the same file
};

Label_outputs resample_labels(const Magnify_request& r, const Inputs& in, Lenses& l,
                              const L4::Volume_magnification& m, Progress& progress) {
  // with Mesh_3, voxels in no cell keep theirs
  auto resample = [&](const L4::Volume_3& v) {
    const auto pack = P::interpolation(L4::Interpolation::NEAREST);
    return r.mesh3() ? L4::resample_volume(v, m.deformation, pack)
                     : L4::resample_volume(v, m.deformation, pack.background_value(0.0));
  };
  progress.reset();
  Label_outputs out;
  if (!r.labels_path.empty()) {
    out.labels = resample(in.labels);
    progress.stage("labels", r.labels_path);
  }
  if (l.objects.empty()) return out;
  if (!r.labels_path.empty() && r.labels_path == l.objects_file)
    out.objects_after = &out.labels;
  else
    out.objects = resample(l.objects_volume);
  std::ostringstream detail;
  detail << std::setprecision(4);
  for (L4::Object_lens_report& o : l.objects) {
    o.voxels_before = double(L4::count_label_voxels(l.objects_volume, {o.label}));
    o.voxels_after = double(L4::count_label_voxels(*out.objects_after, {o.label}));
    o.voxel_count_zoom = std::cbrt(o.voxels_after / o.voxels_before);
    // object lenses (issue 13): the shape of the object after, by its moment ellipsoid
    const L4::Object_shape_change sc =
        L4::object_shape_change(L4::measure_object_moments(l.objects_volume, {o.label}),
                                L4::measure_object_moments(*out.objects_after, {o.label}));
    o.axis_ratios = sc.axis_ratios;
    o.axis_spread = sc.spread;
    o.object_zoom =
        L4::measure_object_magnification(m.deformation, l.objects_volume, {o.label}, 2).linear();
    detail << (detail.tellp() > 0 ? ", " : "") << "label " << o.label << " zoom " << o.object_zoom
           << " (voxels x" << o.voxels_after / o.voxels_before << ", axes x" << o.axis_ratios[0]
           << " " << o.axis_ratios[1] << " " << o.axis_ratios[2] << ")";
  }
  progress.stage("zoom", detail.str());
  return out;
}

using Pictures = std::vector<std::pair<std::string, L4::Rgb_image>>;

/// The pictures of the run. The lens fields before and after and the distortion are computed
/// only where the pictures show them (slices through the lens centre, minima along the axes for
/// the MIP outlines): three whole volumes of them cost more than the rest of the pictures.
/// The voxel the pictures' slices go through: the lens centre's.
std::array<int, 3> picture_voxel(const Lenses& l) {
  const Eigen::Vector3d& c = l.centre_voxel;
  return {int(std::lround(c[0])), int(std::lround(c[1])), int(std::lround(c[2]))};
}

/// `folded`: the views of the deformed fields when the resampling made them (done).
Pictures make_pictures(const Inputs& in, const Lenses& l, const Label_outputs& labels,
                       const L4::Volume_magnification& m,
                       const L4::internal::Folded_views_request& folded, Progress& progress) {
  const L4::Volume_3& volume = in.volume;
  const L4::Lens_set_3& set = l.set;
  const auto& window = in.window;
  const std::array<int, 3> voxel = picture_voxel(l);
  const std::vector<double>& cd = m.deformation.cell_distortion; // checked by the library
  const L4::Field_views before_d = L4::lens_distance_views(volume, set, voxel);
  const L4::Deformed_field_views after =
      folded.done && folded.voxel == voxel
          ? folded.views
          : L4::deformed_field_views(volume, m.deformation, set, cd, voxel);
  const L4::Field_views& after_d = after.lens_distance;
  std::vector<L4::Object_outline> outlines;
  for (std::size_t i = 0; i < l.ids.size(); ++i)
    outlines.push_back(
        {{l.ids[i]}, L4::object_outline_colour(i), "label " + std::to_string(l.ids[i])});
  Pictures pictures;
  pictures.emplace_back("slices.png",
                        L4::orthogonal_slices_before_after_views(
                            volume, m.output, voxel, &before_d, &after_d, window,
                            outlines.empty() ? nullptr : &l.objects_volume,
                            outlines.empty() ? nullptr : labels.objects_after, outlines));
  pictures.emplace_back("mip.png",
                        L4::mip_before_after_views(volume, m.output, &before_d, &after_d, window));
  std::vector<L4::Rgb_image> row;
  for (int axis : {0, 1, 2}) {
    L4::Rgb_image img = L4::render_heat_slice(volume, after.cell_values, axis, 1.0, 2.0);
    L4::draw_contour(img, volume, after_d, axis, 1.0, L4::Rgb_colour{255, 255, 255});
    row.push_back(L4::scale_picture(img, L4::readable_scale(volume)));
  }
  pictures.emplace_back(
      "distortion.png",
      L4::add_colour_bar(L4::hconcat(row, 4, L4::Rgb_colour{0, 0, 0}), 1.0, 2.0, "s1/s3"));
  progress.stage("pictures");
  return pictures;
}

void write_deformed_mesh(const L4::Volume_magnification& m, const std::string& medit,
                         const std::string& vtu) {
  L4::Tetrahedral_mesh_3 deformed = m.mesh;
  deformed.points = m.result.points;
  deformed.texture = m.result.texture;
  L4::write_medit_mesh(deformed, medit);
  std::vector<double> phi(3 * deformed.texture.size());
  for (std::size_t i = 0; i < deformed.texture.size(); ++i)
    for (int k = 0; k < 3; ++k)
      phi[3 * i + k] = deformed.texture[i][k];
  L4::write_vtu(deformed, vtu, {{"height", 1, m.result.heights}, {"phi", 3, phi}},
                {{"distortion", 1, m.result.distortion.distortion},
                 {"magnification", 1, m.result.distortion.magnification}});
}

/// Writes the volumes, the deformation, the mesh and the pictures; returns the names written.
std::vector<std::string> write_outputs(const Magnify_request& r, const Output_folder& folder,
                                       const std::string& ext, const L4::Volume_magnification& m,
                                       const Label_outputs& labels, const Pictures& pictures,
                                       const Comparison* comparison) {
  std::vector<std::string> written;
  auto out = [&](const std::string& name) {
    check_test_failure_hook(written.size());
    written.push_back(name);
    return folder.file(name);
  };
  L4::write_volume(m.output, out("magnified." + ext), L4::Out_of_range_policy::CLAMP);
  if (comparison) // --compare: the best classical lens's volume, to view beside magnified.EXT
    L4::write_volume(comparison->best_output, out("magnified_" + comparison->best + "." + ext),
                     L4::Out_of_range_policy::CLAMP);
  if (!r.labels_path.empty())
    L4::write_volume(labels.labels, out("labels_magnified." + ext), L4::Out_of_range_policy::CLAMP);
  L4::write_deformation(m.deformation, out("deformation.l4d"),
                        L4::parse_deformation_format(r.deformation_format));
  if (!r.no_mesh) {
    const std::string medit = out("deformed.mesh");
    write_deformed_mesh(m, medit, out("deformed.vtu"));
  }
  for (const auto& p : pictures)
    L4::write_png(p.second, out(p.first));
  return written;
}

/// The mean s1/s3 of a region, or "no cell" when no cell is in it (a mean of nothing is not 0).
std::string mean_of(const L4::Region_statistics& s) {
  if (s.cells == 0) return "no cell";
  std::ostringstream o;
  o << std::fixed << std::setprecision(3) << s.distortion_mean;
  return o.str();
}

void print_summary(const Magnify_request& r, const std::string& ext, const Lenses& l,
                   const L4::Volume_magnification& m, const L4::Labeled_mesh_statistics* mesh_3) {
  const L4::Distortion_report& d = m.result.distortion;
  std::cout << std::fixed << std::setprecision(3) << "lens4d: " << r.input << " -> " << r.outdir
            << "/magnified." << ext << "\n  lens: centre voxel (" << vec3(l.centre_voxel)
            << "), radius " << l.set[0].lens->radius() << " mm, height "
            << m.result.lens_heights.at(0) << " mm, profile " << L4::profile_name(r.library.profile)
            << "\n  centre magnification " << d.lenses[0].centre_magnification
            << ", focus s1/s3 mean " << mean_of(d.lenses[0].focus) << ", context s1/s3 mean "
            << mean_of(d.context) << ", inverted cells " << d.inverted_in_texture << " (texture) / "
            << d.inverted_in_output << " (output), " << m.resampling.outside_voxels
            << " voxels outside\n";
  if (mesh_3)
    std::cout << "  mesh: Mesh_3 of " << r.labels_path << ", " << mesh_3->vertices << " vertices, "
              << mesh_3->cells << " cells, " << mesh_3->seconds << " s\n";
  for (const L4::Object_lens_report& o : l.objects)
    std::cout << "  object label " << o.label << ": zoom " << o.object_zoom << " (voxels x"
              << o.voxels_after / o.voxels_before << "), moment axes x" << o.axis_ratios[0] << " "
              << o.axis_ratios[1] << " " << o.axis_ratios[2] << " (spread " << o.axis_spread
              << ")\n";
}

/// True when a lens of `set` has its zoom set by its strength (the library's rule,
/// L4::is_zoom_searched(): the similarity lens takes its zoom as given, without a search).
bool has_searched_lens(const L4::Lens_set_3& set) {
  const auto& e = set.entries();
  return std::any_of(e.begin(), e.end(),
                     [](const L4::Lens_set_3::Entry& x) { return L4::is_zoom_searched(*x.lens); });
}

/// --object-magnification V (issue 13): the strengths of the object lenses searched until every
/// object's voxel count grows by V within 2%: a common factor first (geometric mean of the
/// objects' ratios), then each object's own by the secant method on log(ratio - 1) vs
/// log(strength). `run` is one pipeline run on the current strengths.
template <typename Run>
L4::Volume_magnification object_magnification(const Magnify_request& r, Lenses& l,
                                              Progress& progress, const Run& run) {
  const double target = r.segmentation.object_magnification;
  const std::size_t n = l.set.size();
  std::vector<double> base(n), before(n), ratio(n);
  for (std::size_t i = 0; i < n; ++i) {
    base[i] = l.set[i].strength;
    before[i] = double(L4::count_label_voxels(l.objects_volume, {l.objects[i].label}));
  }
  L4::Volume_magnification m;
  int runs = 0;
  auto evaluate = [&](const std::vector<double>& s) {
    for (std::size_t i = 0; i < n; ++i)
      l.set.set_strength(i, s[i]);
    m = run();
    ++runs;
    const L4::Volume_3 after = L4::resample_volume(l.objects_volume, m.deformation,
                                                   P::interpolation(L4::Interpolation::NEAREST));
    double log_mean = 0;
    for (std::size_t i = 0; i < n; ++i) {
      ratio[i] = double(L4::count_label_voxels(after, {l.objects[i].label})) / before[i];
      log_mean += std::log(std::max(ratio[i], 1e-12)) / double(n);
    }
    return std::exp(log_mean);
  };
  std::vector<double> s = base;
  const double f = L4::search_lens_height(
      [&](double x) {
        for (std::size_t i = 0; i < n; ++i)
          s[i] = base[i] * x;
        return evaluate(s);
      },
      target, 1.0, 0.005, 16);
  for (std::size_t i = 0; i < n; ++i)
    s[i] = base[i] * f;
  evaluate(s);
  std::vector<double> s_prev(n, 0.0), r_prev(n, 1.0);
  auto done = [&] {
    for (std::size_t i = 0; i < n; ++i)
      if (std::abs(ratio[i] / target - 1) > 0.02) return false;
    return true;
  };
  for (int round = 0; round < 6 && !done(); ++round) {
    std::vector<double> next = s;
    for (std::size_t i = 0; i < n; ++i) {
      if (std::abs(ratio[i] / target - 1) <= 0.01) continue;
      // slope of log(ratio - 1) in log(strength): 2 (small heights) until two points are known
      double p = 2.0;
      if (s_prev[i] > 0 && r_prev[i] > 1 && ratio[i] > 1 && s_prev[i] != s[i]) {
        p = std::log((ratio[i] - 1) / (r_prev[i] - 1)) / std::log(s[i] / s_prev[i]);
        if (!(p > 0.3 && p < 6)) p = 2.0;
      }
      next[i] = s[i] * std::pow((target - 1) / std::max(ratio[i] - 1, 1e-6), 1 / p);
    }
    s_prev = s;
    r_prev = ratio;
    s = next;
    evaluate(s);
  }
  std::ostringstream detail;
  detail << std::setprecision(4) << runs << " runs:";
  for (std::size_t i = 0; i < n; ++i)
    detail << " label " << l.objects[i].label << " voxels x" << ratio[i] << " (strength " << s[i]
           << ")";
  progress.stage("object magnification", detail.str());
  if (!done()) {
    std::ostringstream e;
    e << "--object-magnification " << target << ": not reached within 2% in " << runs << " runs ("
      << detail.str() << ")";
    throw L4::Error(L4::Error_code::MAGNIFICATION_OUT_OF_REACH, e.str());
  }
  return m;
}

/// The run after the lenses, on the named parameters `np` of the library (also the report's).
template <typename NP>
int magnify_and_write(const Magnify_request& r, Output_folder& folder, const Inputs& in, Lenses& l,
                      const L4::Labeled_tetrahedral_mesh* lm, Progress& progress, const NP& np) {
  L4::Volume_report report;
  set_stage("magnifying");
  // one volume pipeline: on the Mesh_3 mesh, or on the grid mesh source; or a classical lens
  const auto classical = [&]() {
    Classical_magnification c = classical_magnification(in.volume, *l.set[0].lens, r.method,
                                                        r.library.magnification, r.library);
    report.method = r.method;
    report.method_parameter_name = c.parameter_name;
    report.method_parameter = c.parameter;
    progress.stage("lens", r.method + " " + report.method_parameter_name + " = " +
                               std::to_string(report.method_parameter));
    return std::move(c.magnification);
  };
  auto pipeline = [&] {
    return lm ? L4::magnify_volume(in.volume, lm->mesh, l.set, np)
              : L4::magnify_volume(in.volume, l.set, np.mesh_resolution(r.library.mesh_resolution));
  };
  // the pictures' deformed views made by the resampling pass (one pipeline run only)
  L4::internal::Folded_views_request folded;
  folded.voxel = picture_voxel(l);
  const auto pipeline_with_views = [&] {
    const L4::internal::Folded_views_scope scope(folded);
    return pipeline();
  };
  const L4::Volume_magnification m =
      r.method != "4d" ? classical()
      : r.segmentation.object_magnification > 0 && has_searched_lens(l.set)
          ? object_magnification(r, l, progress, pipeline) // issue 13
      : r.no_pictures ? pipeline()
                      : pipeline_with_views();
  const L4::Distortion_report& d = m.result.distortion;
  if (d.inverted_in_output + d.inverted_in_texture > 0 && !r.allow_folds)
    throw Fold_error(
        "the result has inverted cells (folds): " + std::to_string(d.inverted_in_texture) +
        " in the texture, " + std::to_string(d.inverted_in_output) +
        " in the output; lower the height or the magnification, or give "
        "--allow-folds to write it anyway");
  set_stage("resampling the labels and drawing the pictures");
  const Label_outputs labels = resample_labels(r, in, l, m, progress);
  // pictures are computed before writing, so that a failure writes nothing
  Pictures pictures =
      r.no_pictures ? Pictures() : make_pictures(in, l, labels, m, folded, progress);
  Comparison comparison;
  if (r.compare) {
    set_stage("comparing with the classical lenses");
    comparison =
        compare_methods(in.volume, l.set, l.centre_voxel, m,
                        std::string("4D lens (") + L4::profile_name(r.library.profile) + ")",
                        !r.no_pictures, r.library, progress);
    if (!r.no_pictures) pictures.emplace_back("compare.png", std::move(comparison.figure));
  }
  std::string ext = r.format.empty() ? extension_of(r.input) : r.format;
  if (ext == "nhdr") ext = "nrrd";
  if (ext.empty()) ext = "nii.gz";
  report.input_path = r.input;
  report.input = &in.volume;
  report.labels_path = r.labels_path;
  report.lenses = &l.set;
  report.centre_voxel = l.centre_voxel;
  report.objects = l.objects;
  report.mesh_kind = r.mesh_kind;
  report.mesh_size = in.mesh_size;
  report.mesh_3 = lm ? &lm->statistics : nullptr;
  report.magnification = &m;
  set_stage("writing the outputs");
  report.outputs =
      write_outputs(r, folder, ext, m, labels, pictures, r.compare ? &comparison : nullptr);
  const L4::internal::Segmentation_options& s = r.segmentation;
  check_test_failure_hook(report.outputs.size());
  const auto report_np = np.lens_margin(s.lens_margin)
                             .centre_skeleton(s.centre_skeleton)
                             .extend_skeleton(s.extend_skeleton)
                             .object_band_width(s.object_band_width)
                             .object_core_margin(s.object_core_margin)
                             .object_band_axis_weights(s.object_band_axis_weights)
                             // objnp: the gauge and shape lenses' border, the offset's band
                             .object_lens_scale(s.object_lens_scale)
                             .object_band(s.object_band)
                             // simparams: the similarity lens's rows
                             .object_similarity_rings(s.object_similarity_rings)
                             .object_lift_height_factor(s.object_lift_height_factor)
                             .object_magnification(s.object_magnification)
                             .mesh_resolution(r.library.mesh_resolution)
                             // cliwork2: the classical lenses' own (--method)
                             .lamar_focus_radius_fraction(r.library.lamar_focus_radius_fraction)
                             .fisheye_distortion(r.library.fisheye_distortion);
  if (!r.compare) {
    L4::write_volume_report(folder.file("report.json"), report, report_np);
  } else { // the library's report with the "compare" section added
    std::ofstream f(folder.file("report.json"), std::ios::binary);
    f << report_with_comparison(L4::volume_report_json(report, report_np), comparison);
    if (!f.flush())
      throw L4::Error(L4::Error_code::IO_ERROR, "cannot write " + folder.file("report.json"));
  }
  check_test_failure_hook(report.outputs.size() + 1);
  folder.commit();
  progress.stage("write", r.outdir + "/ (" + std::to_string(report.outputs.size()) + " files)");
  print_summary(r, ext, l, m, report.mesh_3);
  if (r.compare) std::cout << comparison.summary;
  return 0;
}

} // namespace

int run_magnify(const std::vector<std::string>& args) {
#ifdef __GLIBC__
  // The run allocates and frees volumes of 7 M doubles (56 MB for ch2): served by mmap, each
  // costs fresh page faults (a sixth of the default run on a virtual machine). From the heap,
  // and not trimmed, they are reused.
  mallopt(M_MMAP_MAX, 0);
  mallopt(M_TRIM_THRESHOLD, 1 << 30);
#endif
  const Magnify_request r = parse_magnify_request(args);
  Progress progress(!r.quiet);
  // the output folder is checked and locked first; the outputs go to its temporary folder
  const std::string objects = r.lens_labels.substr(0, r.lens_labels.rfind(':'));
  Output_folder folder(r.outdir, r.overwrite, {r.input, r.labels_path, objects});
  // read and check everything before anything is written
  set_stage("reading the input");
  const Inputs in = read_inputs(r, progress);
  Lenses l = make_lenses(r, in, progress);
  L4::Labeled_tetrahedral_mesh lm;
  set_stage("meshing with Mesh_3");
  if (r.mesh3()) {
    lm = make_mesh_3(in, progress);
    check_lenses_on_mesh(lm.mesh, l.set); // issue 14: a lens that cannot magnify
  }
  const L4::internal::Options& o = r.library;
  // the core's named parameters as solid and surface pass them (lens4d_cli.h), then magnify's
  const auto np = core_named_parameters(o, P::lens_height(l.height))
                      .magnification(o.magnification)
                      .interpolation(o.interpolation)
                      .refinement_stretch_ratio(o.refinement_stretch_ratio) // issue 13
                      .refinement_curvature(o.refinement_curvature)         // issue 13 item 2
                      .preserved_axis(o.preserved_axis)                     // slice mode (issue 13)
                      .progress_stream(progress.stream());
  const L4::Labeled_tetrahedral_mesh* mesh = r.mesh3() ? &lm : nullptr;
  // with Mesh_3, voxels in no cell keep their input value unless --background is given
  if (r.mesh3() && !r.background_given)
    return magnify_and_write(r, folder, in, l, mesh, progress, np);
  return magnify_and_write(r, folder, in, l, mesh, progress,
                           np.background_value(o.background_value));
}

} // namespace lens4d
