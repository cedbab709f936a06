#include "lens4d_options.h"

#include <CGAL_Lens4D/Error.h>
#include <CGAL_Lens4D/IO/deformation_io.h>
#include <CGAL_Lens4D/internal/parameter_list.h>

#include <algorithm>
#include <cmath>
#include <functional>
#include <sstream>
#include <type_traits>

namespace L4 = CGAL::Lens4D;

namespace lens4d {

const char* const kDefaultInput = "/usr/share/mricron/templates/ch2.nii.gz";

namespace {

// `lens4d --help` is this text, the option lines made from magnify_options() (the named
// parameters' lines from the one list, internal/parameter_list.h), then kHelpTail.
const char* kHelpHead = R"(lens4d - the 4D geometry lens (Li, Zhao & Qin) on volumes

usage:
  lens4d magnify [INPUT] [options] [-o OUTDIR]
  lens4d apply DEFORMATION INPUT -o OUTPUT [--interpolation auto|trilinear|nearest]
               [--max-memory SIZE] [--allow-external-data]   (lens4d apply --help)
  lens4d info INPUT
  lens4d surface [INPUT] ... -o OUTDIR   the lens on a triangle surface (lens4d surface --help)
  lens4d solid [SURFACE] [options] [-o OUTDIR]   (a solid textured model; lens4d solid --help)
  lens4d --help

INPUT: a volume (.nii, .nii.gz, .inr, .inr.gz, .nrrd, .nhdr). Default for `magnify`:
  /usr/share/mricron/templates/ch2.nii.gz (Debian package mricron-data), with the lens on
  the thalami and lateral ventricles (voxel 91,116,82, radius 30 mm).

)";

const char* kHelpTail = R"(
outputs in OUTDIR: magnified.EXT, deformation.l4d (reuse with `lens4d apply`), deformed.mesh
  (Medit), deformed.vtu (ParaView: per-cell distortion s1/s3 and magnification, per-vertex
  height h and texture phi), report.json (every parameter and measured figure),
  slices.png (orthogonal slices through the lens centre, before | after, lens outline, object
  outlines with --lens-labels),
  distortion.png (s1/s3 heat map with colour bar), mip.png (maximum intensity projection);
  with --compare also compare.png (4D | best classical lens: slices and heat maps) and
  magnified_METHOD.EXT (the best classical lens's volume).

every subcommand writes all its outputs or none: into a temporary folder .OUTDIR.tmp-PID beside
OUTDIR, moved into place at the end; a second run into the same OUTDIR fails at once (lock
.OUTDIR.lock); SIGINT/SIGTERM remove the temporary folder; no output may be an input.

exit status (one line "lens4d: ..." on stderr gives the reason):
  0  success
  1  the data or the environment is wrong: unreadable or invalid input file, I/O error,
     out of memory, another run holds the output's lock
  2  the command line is wrong: unknown or malformed option, bad value (radius, height,
     magnification, label id, ...), conflicting options, a value that does not fit the data
     (centre outside the volume, radius below one mesh cell, label absent), an output path
     refused (empty, root, not empty without --overwrite, an input)
  3  the result would contain inverted cells (folds) and --allow-folds was not given
  130, 143  interrupted by SIGINT, SIGTERM (nothing written)
)";

using R = Magnify_request;
using Option = lens4d::Option<R>;
#define LENS4D_FIELD(expr)                                                                         \
  [](R & r) -> auto& {                                                                             \
    return r.expr;                                                                                 \
  }

std::vector<Option> lens_options() {
  return {
      program({"--centre-voxel", "--center-voxel"}, "I,J,K",
              "lens centre in voxel indices (voxels; volume centre, or the ch2 ROI)",
              list3(&R::centre_voxel)),
      program({"--centre-mm", "--center-mm"}, "X,Y,Z", "lens centre in world coordinates (mm; -)",
              list3(&R::centre_mm)),
      program({"--radius-mm"}, "R",
              "lens radius (mm; 30, or a sixth of the volume's shortest side (dims x spacing) "
              "when that is smaller: 30 for ch2's 181 mm)",
              positive(&R::radius_mm)),
      program({"--radius-voxels"}, "R", "lens radius in voxels, times the mean spacing (voxels; -)",
              positive(&R::radius_voxels)),
      shared_option<R>("--height"),
      core_parameter<R>("lens_height"),
      core_parameter<R>("magnification"),
      core_parameter<R>("magnification_tolerance"),
      // issue 13: refinement of stretched cells (refinement.h)
      core_parameter<R>("refinement_stretch_ratio"),
      // cliwork2: the curvature criterion of the refinement (refine2's named parameter)
      param("refinement_curvature", number(LENS4D_FIELD(library.refinement_curvature))),
      // issue 13: slice-preserving mode
      core_parameter<R>("preserved_axis"),
      core_parameter<R>("centre_radius_fraction"),
      program({"--method"}, "NAME",
              "4d | lamar | lamar_cubic | fisheye: the 4D lens, or a classical lens (LaMar et al. "
              "2001 with a linear or C1 cubic border, focus radius --lamar-focus-radius-fraction "
              "times r; Sarkar-Brown fisheye) on the same sphere, its m or d found for "
              "--magnification M (required, but for the fisheye with --fisheye-distortion D) "
              "(-; 4d)",
              [](R& r, const std::string&, const std::string& v) {
                if (v != "4d" && v != "lamar" && v != "lamar_cubic" && v != "fisheye")
                  throw Usage_error("--method: unknown '" + v +
                                    "' (4d, lamar, lamar_cubic, fisheye)");
                r.method = v;
              }),
      // cliwork2 (issue 10 item 3): the classical lenses' own parameters (no part elsewhere)
      param("lamar_focus_radius_fraction",
            number(LENS4D_FIELD(library.lamar_focus_radius_fraction))),
      param("fisheye_distortion", number(LENS4D_FIELD(library.fisheye_distortion))),
      // --compare (issue 10): the 4D lens against the classical lenses at its measured zoom
      program({"--compare"}, "",
              "the 4D lens against each classical lens (lamar, lamar_cubic, fisheye) at its "
              "measured centre zoom, on the same sphere and grid: the best classical one (lowest "
              "mean s1/s3 inside the lens) in compare.png and magnified_METHOD.EXT, every method "
              "in report.json \"compare\" (-; off); a sphere lens on the grid, --method 4d only",
              flag(&R::compare)),
      core_parameter<R>("lens_profile"),
      core_parameter<R>("plateau_fraction"),
      core_parameter<R>("gaussian_width"),
  };
}

std::vector<Option> mesh_and_solver_options() {
  return {
      program(
          {"--mesh"}, "NAME",
          "grid | mesh3: the tetrahedral mesh of the volume's box (-; grid); grid: a uniform "
          "grid of --mesh-resolution vertices per longest axis (at most max(40, voxels along it): "
          "no cell smaller than a voxel); mesh3: CGAL Mesh_3 on the "
          "--labels volume (required), every cell carrying its label (subdomain), so label "
          "boundaries are mesh faces; its statistics go to the progress lines and report.json",
          [](R& r, const std::string&, const std::string& v) {
            if (v != "grid" && v != "mesh3")
              throw Usage_error("--mesh: unknown '" + v + "' (grid, mesh3)");
            r.mesh_kind = v;
          }),
      param("mesh_resolution",
            marking(number(LENS4D_FIELD(library.mesh_resolution)), &R::mesh_resolution_given),
            "--mesh grid"),
      program(
          {"--mesh-size"}, "MM",
          "mesh3: Mesh_3 cell size MM, facet size MM/2, facet distance MM/8, facet angle 30, "
          "radius-edge ratio 3; at least 4 voxel spacings, its estimated cells (550 bytes each) "
          "within --max-memory (mm; 12 voxel spacings, the geometric mean of the spacing)",
          [](R& r, const std::string& n, const std::string& v) {
            try {
              r.mesh_size = parse_positive(n, v);
            } catch (const Usage_error& e) {
              throw Usage_error(std::string(e.what()) +
                                " (--mesh-size must be a finite length > 0, mm)");
            }
          }),
      core_parameter<R>("laplacian_weights"),
      core_parameter<R>("flattening_weights"),
      core_parameter<R>("linear_solver"),
      core_parameter<R>("solver_tolerance"),
      core_parameter<R>("convergence_threshold"),
      core_parameter<R>("number_of_iterations"),
      program(
          {"--no-transfer"}, "",
          "skip the harmonic texture transfer (the paper's Fig. 4 ablation); the same as "
          "--texture-transfer false",
          [](R& r, const std::string&, const std::string&) { r.library.texture_transfer = false; }),
      core_parameter<R>("texture_transfer"),
      core_parameter<R>("interpolation"),
      param("background_value",
            marking(number(LENS4D_FIELD(library.background_value)), &R::background_given),
            "grid; with mesh3 such voxels (a thin layer along the box edges) keep their input "
            "value unless it is given"),
  };
}

std::vector<Option> data_options() {
  return {
      program({"--labels"}, "FILE",
              "a label volume on the grid of INPUT: resampled with the same deformation "
              "(nearest), written as labels_magnified.EXT, and the volume that --mesh mesh3 "
              "meshes. On another grid of the same world space (e.g. FSL's MNI 182x218x182 for "
              "ch2), FILE is first resampled (nearest) onto INPUT's grid through both "
              "voxel-to-world matrices; the same for --lens-labels",
              text(&R::labels_path)),
      program({"--raw-dims"}, "NX,NY,NZ",
              "read INPUT as raw voxels (x fastest, little endian) of these dims (-; -)",
              list3(&R::raw_dims)),
      program({"--raw-type"}, "T",
              "uint8 | int16 | uint16 | int32 | float32 | float64 (-; required with raw)",
              text(&R::raw_type)),
      program({"--raw-spacing"}, "SX,SY,SZ", "voxel size of a raw input (mm; 1,1,1)",
              list3(&R::raw_spacing)),
      program({"--lens-labels"}, "FILE:ID[,ID...]",
              "magnify segmented objects instead of a sphere: one skeleton (medial-axis) lens per "
              "label ID of FILE (INPUT's world space); the height is relative to each object's "
              "d_m (largest distance of the object to its skeleton) (-; -); slices.png outlines "
              "each object before (FILE) and after (FILE resampled, nearest), one colour each",
              text(&R::lens_labels)),
      param("lens_margin", number(LENS4D_FIELD(segmentation.lens_margin)), "--lens-labels"),
      param("centre_skeleton", boolean(LENS4D_FIELD(segmentation.centre_skeleton)),
            "--lens-labels; true | false"),
      param("extend_skeleton", boolean(LENS4D_FIELD(segmentation.extend_skeleton)),
            "--lens-labels; true | false"),
      // object lenses (issue 13): which lens, its support scale, the object volume ratio mode
      program({"--object-lens"}, "NAME",
              "similarity | skeleton | gauge | shape | offset: the lens of each --lens-labels "
              "object; similarity: the transfer is fixed on the object to an exact similarity "
              "(the object shown is the object scaled by the linear zoom cbrt(V) of "
              "--object-magnification V, or M of --magnification M, else cbrt(2)), lifted by an "
              "offset lens of band --object-band-width at --object-lift-height-factor times the "
              "height; "
              "offset: the flat top of the plateau profile is the object and the fall-off a band "
              "of constant width --object-band-width around it; shape: gauge "
              "with a drop proportional to the object's extent along each direction, so that "
              "the object grows as a scaled copy (plateau profile); gauge: the flat top of "
              "the plateau profile is the object itself and the lens's level sets are scaled "
              "copies of it about its centre, out to the object scaled by --object-lens-scale "
              "(-; similarity)",
              [](R& r, const std::string&, const std::string& v) {
                if (v != "gauge" && v != "skeleton" && v != "shape" && v != "offset" &&
                    v != "similarity")
                  throw Usage_error("--object-lens: unknown '" + v +
                                    "' (gauge, offset, shape, similarity, skeleton)");
                r.object_lens = v;
              }),
      param("object_lens_scale", number(LENS4D_FIELD(segmentation.object_lens_scale))),
      // the similarity lens's own rows (simparams: named parameters of the one list)
      param("object_similarity_rings",
            marking(number(LENS4D_FIELD(segmentation.object_similarity_rings)),
                    &R::object_similarity_given)),
      param("object_lift_height_factor",
            marking(number(LENS4D_FIELD(segmentation.object_lift_height_factor)),
                    &R::object_similarity_given)),
      param("object_band_width",
            marking(number(LENS4D_FIELD(segmentation.object_band_width)), &R::object_band_given)),
      param("object_band", fixed([](R& r, const std::string& n, const std::string& v) {
              if (v != "distance" && v != "harmonic")
                throw Usage_error(n + ": unknown '" + v + "' (distance, harmonic)");
              r.segmentation.object_band = L4::object_band_from_name(v);
              r.object_band_given = true;
            }),
            "distance | harmonic"),
      // the offset lens's core margin and per-axis band weights (issue 13, cliwork)
      param("object_core_margin", marking(number(LENS4D_FIELD(segmentation.object_core_margin)),
                                          &R::object_offset_given)),
      param("object_band_axis_weights",
            marking<R>(
                [](const lens4d::Parameter_info& p) -> lens4d::Setter<R> {
                  const L4::internal::Parameter_range range = p.range;
                  return [range](R& r, const std::string& n, const std::string& v) {
                    const std::vector<double> w = parse_list(n, v, 3);
                    for (double x : w)
                      if (!range.contains(x))
                        throw Usage_error(n + ": '" + v + "' must be " + range.text);
                    r.segmentation.object_band_axis_weights = {{w[0], w[1], w[2]}};
                    r.object_band_axis_weights_given = true;
                  };
                },
                &R::object_offset_given)),
      param("object_magnification", number(LENS4D_FIELD(segmentation.object_magnification)),
            "--lens-labels; not with --magnification or --height"),
  };
}

std::vector<Option> output_options() {
  return {
      program({"--format"}, "EXT", "nii.gz | nii | inr | inr.gz | nrrd (-; the input's format)",
              text(&R::format)),
      program({"--no-pictures"}, "", "do not write the PNG figures", flag(&R::no_pictures)),
      program({"--deformation-format"}, "F",
              "binary | text: the form of deformation.l4d (-; binary: compact, with a checksum; "
              "text: readable); `lens4d apply` reads both",
              [](R& r, const std::string&, const std::string& v) {
                L4::parse_deformation_format(v); // throws INVALID_PARAMETER: a usage error
                r.deformation_format = v;
              }),
      program({"--no-mesh"}, "", "do not write deformed.mesh / deformed.vtu", flag(&R::no_mesh)),
      shared_option<R>("--allow-folds"),
      shared_option<R>("-o", "output folder, created if needed (-; lens4d_output); an existing "
                             "non-empty OUTDIR is refused unless --overwrite"),
      shared_option<R>("--overwrite"),
      shared_option<R>("-q"),
      shared_option<R>("--max-memory"),
      shared_option<R>("--allow-external-data"),
  };
}
#undef LENS4D_FIELD

/// The options of `lens4d magnify` and their aliases, in the order of `lens4d --help`.
/// A new option is one row in one of the four groups above: `param("NAME", setter)` for a
/// named parameter of the list (internal/parameter_list.h), `program(...)` for the others.
const std::vector<Option>& magnify_options() {
  static const std::vector<Option> options = [] {
    std::vector<Option> all;
    for (auto group : {lens_options, mesh_and_solver_options, data_options, output_options})
      for (Option& o : group())
        all.push_back(std::move(o));
    return all;
  }();
  return options;
}

/// The checks of the command line that need no data.
void check_request(const Magnify_request& r) {
  if (!r.centre_voxel.empty() && !r.centre_mm.empty())
    throw Usage_error("give --centre-voxel or --centre-mm, not both");
  if (r.radius_mm && r.radius_voxels)
    throw Usage_error("give --radius-mm or --radius-voxels, not both");
  check_lens_request(r);
  if (r.mesh3() && r.labels_path.empty())
    throw Usage_error("--mesh mesh3 needs --labels FILE (the label volume Mesh_3 meshes)");
  if (r.mesh3() && r.mesh_resolution_given)
    throw Usage_error("--mesh-resolution is for --mesh grid; give --mesh-size with mesh3");
  if (!r.mesh3() && r.mesh_size)
    throw Usage_error("--mesh-size is for --mesh mesh3 (the grid takes --mesh-resolution)");
  // cliwork2: a fisheye d given is applied as is; the search for M would override it
  const bool fisheye_fixed = r.method == "fisheye" && r.library.fisheye_distortion > 0;
  if (fisheye_fixed && r.magnification)
    throw Usage_error("give --fisheye-distortion D or --magnification M, not both (D fixes "
                      "the fisheye's zoom; M searches d)");
  if (r.method == "fisheye" && !r.magnification && !fisheye_fixed)
    throw Usage_error("--method fisheye needs --magnification M or --fisheye-distortion D");
  if (r.method != "4d" && !r.magnification && !fisheye_fixed)
    throw Usage_error("--method " + r.method + " needs --magnification M");
  if (r.method != "4d" && (r.mesh3() || !r.lens_labels.empty()))
    throw Usage_error("--method " + r.method +
                      " is a sphere lens on the grid: not with --mesh "
                      "mesh3 or --lens-labels");
  // object lenses (issue 13)
  const bool object_magnification = r.segmentation.object_magnification > 0;
  if (object_magnification && r.lens_labels.empty())
    throw Usage_error("--object-magnification needs --lens-labels FILE:ID[,ID...]");
  const bool similarity = r.object_lens == "similarity" && !r.lens_labels.empty();
  if (r.object_band_given && r.object_lens != "offset" && !similarity)
    throw Usage_error("--object-band-width and --object-band are for --object-lens offset "
                      "(or similarity with --lens-labels: its lift)");
  if (r.object_similarity_given && !similarity)
    throw Usage_error("--object-similarity-rings and --object-lift-height-factor are for "
                      "--object-lens similarity with --lens-labels");
  if (r.object_offset_given && r.object_lens != "offset")
    throw Usage_error(
        "--object-core-margin and --object-band-axis-weights are for --object-lens offset");
  if (r.object_band_axis_weights_given && r.segmentation.object_band == L4::Object_band::HARMONIC)
    throw Usage_error("--object-band-axis-weights is for --object-band distance (the harmonic "
                      "band has no per-axis width)");
  if (object_magnification && (r.magnification || r.height_mm || r.height_rel))
    throw Usage_error("give --object-magnification or --magnification / --height / "
                      "--height-mm, not both (the height is searched for the object's growth)");
  // --compare (issue 10): one sphere lens, the 4D method, the grid mesh
  if (r.compare && r.method != "4d")
    throw Usage_error("--compare runs every classical lens against the 4D lens: give it "
                      "without --method " +
                      r.method);
  if (r.compare && !r.lens_labels.empty())
    throw Usage_error("--compare is for one sphere lens: not with --lens-labels");
  if (r.compare && r.mesh3())
    throw Usage_error("--compare runs every lens on the grid mesh: not with --mesh mesh3");
  const std::string& f = r.format;
  if (!f.empty() && f != "nii.gz" && f != "nii" && f != "inr" && f != "inr.gz" && f != "nrrd")
    throw Usage_error("--format: unknown '" + f + "' (nii.gz, nii, inr, inr.gz, nrrd)");
}

} // namespace

// The arguments through CLI11 (read_command_line, lens4d_cli.cpp); --help is the dispatcher's.
Magnify_request parse_magnify_request(const std::vector<std::string>& args) {
  Magnify_request r;
  const Command_line line = read_command_line(magnify_options(), r, args);
  const std::vector<std::string>& inputs = line.positionals;
  if (!line.unknown.empty())
    throw Usage_error("unknown option " + line.unknown + " (see lens4d --help)");
  if (!inputs.empty() && inputs[0].empty()) throw Usage_error("INPUT is empty ('')");
  if (inputs.size() > 1)
    throw Usage_error("more than one INPUT given: '" + inputs[0] + "' and '" + inputs[1] + "'");
  r.default_input = inputs.empty();
  r.input = r.default_input ? kDefaultInput : inputs[0];
  check_request(r);
  return r;
}

const char* lens4d_help() {
  static const std::string help = [] {
    std::string h = std::string(kHelpHead) + "magnify options (unit; default):\n";
    return h + options_help(magnify_options()) + kHelpTail;
  }();
  return help.c_str();
}

} // namespace lens4d
