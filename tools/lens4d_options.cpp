#include "lens4d_options.h"

#include <CGAL_Lens4D/Error.h>
#include <CGAL_Lens4D/IO/deformation_io.h>
#include <CGAL_Lens4D/internal/parameter_list.h>

#include <CLI/CLI.hpp>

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
               [--max-memory SIZE] [--allow-external-data]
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

using Setter = std::function<void(Magnify_request&, const std::string& name, const std::string& v)>;
using Info = L4::internal::Parameter_info;

/// One option: its names (the named parameter's first, then today's aliases), the name of its
/// value ("" for a switch), its --help text and what it sets; `parameter`: its row in the list.
struct Option {
  std::vector<std::string> names;
  std::string value;
  std::string help;
  Setter set;
  const Info* parameter = nullptr;
  bool takes_value() const { return !value.empty(); }
};

/// A setter of a named parameter, made with its row (for its range).
using Make_setter = std::function<Setter(const Info&)>;

/// The option that sets the named parameter `name` (a row of the one list): its flag, aliases,
/// value name and help come from the row; `extra` is added to the help (choices, a note).
Option param(const char* name, const Make_setter& make, const std::string& extra = "") {
  const Info* p = L4::internal::find_user_parameter(name);
  if (!p || p->flag[0] == '\0')
    throw std::logic_error(std::string("lens4d: no command-line row for parameter ") + name);
  Option o;
  o.names.push_back(p->flag);
  std::istringstream aliases(p->aliases);
  for (std::string a; aliases >> a;)
    o.names.push_back(a);
  o.value = p->value;
  std::string doc = p->doc;
  doc.erase(std::remove(doc.begin(), doc.end(), '`'), doc.end());
  o.help =
      doc + (extra.empty() ? "" : "; " + extra) + " (" + p->unit + "; " + p->help_default + ")";
  o.set = make(*p);
  o.parameter = p;
  return o;
}

/// An option of the program alone (no named parameter): names, value name, help, setter.
Option program(std::vector<std::string> names, const std::string& value, const std::string& help,
               Setter set) {
  return Option{std::move(names), value, help, std::move(set), nullptr};
}

Make_setter fixed(Setter s) {
  return [s](const Info&) { return s; };
}

/// A number (an int field: an integer) of the library's options or a segmentation option,
/// checked against its row's range.
template <typename Field>
Make_setter number(Field field) {
  return [field](const Info& p) -> Setter {
    const L4::internal::Parameter_range range = p.range;
    return [field, range](Magnify_request& r, const std::string& n, const std::string& v) {
      using T = std::decay_t<decltype(field(r))>;
      const T x = std::is_integral<T>::value ? T(parse_int(n, v)) : T(parse_number(n, v));
      if (!range.contains(x)) throw Usage_error(n + ": '" + v + "' must be " + range.text);
      field(r) = x;
    };
  };
}

template <typename Field>
Make_setter boolean(Field field) {
  return fixed([field](Magnify_request& r, const std::string& n, const std::string& v) {
    field(r) = parse_bool(n, v);
  });
}

/// `make`'s setter, that also records in `given` that the option was given.
Make_setter marking(const Make_setter& make, bool Magnify_request::*given) {
  return [make, given](const Info& p) -> Setter {
    const Setter set = make(p);
    return [set, given](Magnify_request& r, const std::string& n, const std::string& v) {
      set(r, n, v);
      r.*given = true;
    };
  };
}

Setter positive(std::optional<double> Magnify_request::*field) {
  return [field](Magnify_request& r, const std::string& n, const std::string& v) {
    r.*field = parse_positive(n, v);
  };
}

Setter text(std::string Magnify_request::*field) {
  return [field](Magnify_request& r, const std::string&, const std::string& v) { r.*field = v; };
}

Setter list3(std::vector<double> Magnify_request::*field) {
  return [field](Magnify_request& r, const std::string& n, const std::string& v) {
    r.*field = parse_list(n, v, 3);
  };
}

Setter flag(bool Magnify_request::*field) {
  return [field](Magnify_request& r, const std::string&, const std::string&) { r.*field = true; };
}

/// The setter of a choice, through the library's reader of its names.
template <typename Field, typename From_name>
Make_setter choice(Field field, From_name from_name) {
  return fixed([field, from_name](Magnify_request& r, const std::string&, const std::string& v) {
    field(r) = from_name(v);
  });
}

using R = Magnify_request;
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
      program({"--height"}, "H", "lens height H relative to the radius (1; 1.0, i.e. H = r)",
              [](R& r, const std::string& n, const std::string& v) {
                r.height_rel = parse_number(n, v);
                if (*r.height_rel < 0) throw Usage_error(n + ": '" + v + "' must be >= 0");
              }),
      param("lens_height", fixed([](R& r, const std::string& n, const std::string& v) {
              r.height_mm = parse_number(n, v);
              if (*r.height_mm < 0) throw Usage_error(n + ": '" + v + "' must be >= 0 (mm)");
            }),
            "not with --height"),
      param("magnification", fixed([](R& r, const std::string& n, const std::string& v) {
              r.magnification = parse_number(n, v);
              if (!(*r.magnification > 1))
                throw Usage_error(n + ": '" + v + "' must be > 1 (a zoom of the lens centre)");
              r.library.magnification = *r.magnification;
            }),
            "instead of a height: the run fails with \"out of reach\" when M needs inverted "
            "cells"),
      param("magnification_tolerance", number(LENS4D_FIELD(library.magnification_tolerance))),
      // issue 13: refinement of stretched cells (refinement.h)
      param("refinement_stretch_ratio", number(LENS4D_FIELD(library.refinement_stretch_ratio))),
      // issue 13: slice-preserving mode
      param("preserved_axis", fixed([](R& r, const std::string& n, const std::string& v) {
              bool ok = true;
              r.library.preserved_axis = L4::preserved_axis_from_name(v, &ok);
              if (!ok) throw Usage_error(n + ": unknown '" + v + "' (none, x, y, z)");
            }),
            "none | x | y | z"),
      param("centre_radius_fraction", number(LENS4D_FIELD(library.centre_radius_fraction))),
      program({"--method"}, "NAME",
              "4d | lamar | lamar_cubic | fisheye: the 4D lens, or a classical lens (LaMar et al. "
              "2001 with a linear or C1 cubic border, focus radius r/2; Sarkar-Brown fisheye) on "
              "the same sphere, its m or d found for --magnification M (required) (-; 4d)",
              [](R& r, const std::string&, const std::string& v) {
                if (v != "4d" && v != "lamar" && v != "lamar_cubic" && v != "fisheye")
                  throw Usage_error("--method: unknown '" + v +
                                    "' (4d, lamar, lamar_cubic, fisheye)");
                r.method = v;
              }),
      // --compare (issue 10): the 4D lens against the classical lenses at its measured zoom
      program({"--compare"}, "",
              "the 4D lens against each classical lens (lamar, lamar_cubic, fisheye) at its "
              "measured centre zoom, on the same sphere and grid: the best classical one (lowest "
              "mean s1/s3 inside the lens) in compare.png and magnified_METHOD.EXT, every method "
              "in report.json \"compare\" (-; off); a sphere lens on the grid, --method 4d only",
              flag(&R::compare)),
      param("lens_profile", choice(LENS4D_FIELD(library.profile), L4::profile_from_name),
            "smooth_bump | cut_gaussian | spherical_cap | plateau | paper"),
      param("plateau_fraction", number(LENS4D_FIELD(library.shape.plateau_fraction))),
      param("gaussian_width", number(LENS4D_FIELD(library.shape.gaussian_width))),
  };
}

std::vector<Option> mesh_and_solver_options() {
  return {
      program({"--mesh"}, "NAME",
              "grid | mesh3: the tetrahedral mesh of the volume's box (-; grid); grid: a uniform "
              "grid of --mesh-resolution vertices per longest axis; mesh3: CGAL Mesh_3 on the "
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
      program({"--mesh-size"}, "MM",
              "mesh3: Mesh_3 cell size MM, facet size MM/2, facet distance MM/8, facet angle 30, "
              "radius-edge ratio 3; at least 4 voxel spacings (mm; 12 voxel spacings, the "
              "geometric mean of the spacing)",
              [](R& r, const std::string& n, const std::string& v) {
                try {
                  r.mesh_size = parse_positive(n, v);
                } catch (const Usage_error& e) {
                  throw Usage_error(std::string(e.what()) +
                                    " (--mesh-size must be a finite length > 0, mm)");
                }
              }),
      param("laplacian_weights",
            choice(LENS4D_FIELD(library.laplacian_weights), L4::laplacian_weights_from_name),
            "fem | paper"),
      param("flattening_weights",
            choice(LENS4D_FIELD(library.flattening_weights), L4::flattening_weights_from_name),
            "cotangent | scaled_cotangent | paper | uniform"),
      param("linear_solver",
            choice(LENS4D_FIELD(library.linear_solver), L4::linear_solver_from_name),
            "auto | cg | cg_ssor | ldlt | lu"),
      param("solver_tolerance", number(LENS4D_FIELD(library.solver_tolerance))),
      param("convergence_threshold", number(LENS4D_FIELD(library.convergence_threshold))),
      param("number_of_iterations", number(LENS4D_FIELD(library.number_of_iterations))),
      program(
          {"--no-transfer"}, "",
          "skip the harmonic texture transfer (the paper's Fig. 4 ablation); the same as "
          "--texture-transfer false",
          [](R& r, const std::string&, const std::string&) { r.library.texture_transfer = false; }),
      param("texture_transfer", boolean(LENS4D_FIELD(library.texture_transfer))),
      param("interpolation", fixed([](R& r, const std::string&, const std::string& v) {
              r.library.interpolation = parse_interpolation(v);
            }),
            "auto | trilinear | nearest; auto: nearest for label images"),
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
              "skeleton | gauge | shape: the lens of each --lens-labels object; shape: gauge "
              "with a drop proportional to the object's extent along each direction, so that "
              "the object grows as a scaled copy (plateau profile); gauge: the flat top of "
              "the plateau profile is the object itself and the lens's level sets are scaled "
              "copies of it about its centre, out to the object scaled by --object-lens-scale "
              "(-; skeleton)",
              [](R& r, const std::string&, const std::string& v) {
                if (v != "gauge" && v != "skeleton" && v != "shape") // shape: issue 13
                  throw Usage_error("--object-lens: unknown '" + v + "' (gauge, shape, skeleton)");
                r.object_lens = v;
              }),
      program({"--object-lens-scale"}, "K",
              "gauge: the lens border is the object scaled by K > 1 (1; 2)",
              [](R& r, const std::string& n, const std::string& v) {
                r.object_lens_scale = parse_number(n, v);
                if (!(r.object_lens_scale > 1) || !std::isfinite(r.object_lens_scale))
                  throw Usage_error(n + ": '" + v + "' must be a finite number > 1");
              }),
      program({"--object-magnification"}, "V",
              "the requested volume ratio of every --lens-labels object (voxels of FILE "
              "resampled, nearest): each object's lens height is searched until it is within "
              "2% of V (1; -); not with --magnification or --height",
              [](R& r, const std::string& n, const std::string& v) {
                r.object_magnification = parse_number(n, v);
                if (!(*r.object_magnification > 1) || !std::isfinite(*r.object_magnification))
                  throw Usage_error(n + ": '" + v + "' must be > 1 (an object volume ratio)");
              }),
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
      program({"--allow-folds"}, "", "write a result that has inverted cells (else exit status 3)",
              flag(&R::allow_folds)),
      program({"-o", "--output"}, "OUTDIR",
              "output folder, created if needed (-; lens4d_output); an existing non-empty OUTDIR "
              "is refused unless --overwrite",
              text(&R::outdir)),
      program({"--overwrite"}, "",
              "replace a non-empty OUTDIR whole (never mixed with the old files)",
              flag(&R::overwrite)),
      program({"-q", "--quiet"}, "", "no progress lines on stderr", flag(&R::quiet)),
      program({"--max-memory"}, "SIZE",
              "refuse inputs whose voxels need more (bytes, or 512M, 4G; half the RAM)",
              [](R& r, const std::string& n, const std::string& v) {
                try {
                  r.read_limits.maximum_memory = L4::parse_memory_size(v);
                } catch (const L4::Error& e) {
                  throw Usage_error(n + ": " + e.what());
                }
              }),
      program({"--allow-external-data"}, "",
              "let an .nhdr read a data file outside its folder (-; no)",
              [](R& r, const std::string&, const std::string&) {
                r.read_limits.allow_external_data = true;
              }),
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

/// `text` as lines of at most `width` characters, the first after `first`, the others indented.
std::string wrapped(const std::string& first, const std::string& text, std::size_t width) {
  const std::size_t indent = 27;
  std::string out = first, line;
  if (out.size() + 1 > indent)
    out += "\n" + std::string(indent, ' ');
  else
    out += std::string(indent - out.size(), ' ');
  std::istringstream words(text);
  std::size_t column = indent;
  bool line_start = true;
  for (std::string w; words >> w;) {
    if (!line_start && column + 1 + w.size() > width) {
      out += "\n" + std::string(indent, ' ');
      column = indent;
      line_start = true;
    }
    if (!line_start) {
      out += ' ';
      ++column;
    }
    out += w;
    column += w.size();
    line_start = false;
  }
  return out + "\n";
}

std::string option_help(const Option& o) {
  std::string aliases;
  for (std::size_t i = 1; i < o.names.size(); ++i)
    if (o.names[i].rfind("--", 0) == 0) aliases += (aliases.empty() ? "" : ", ") + o.names[i];
  std::string names = o.names[0];
  // "-o, --output OUTDIR": a short name is shown with the long one
  if (names.rfind("--", 0) != 0 && o.names.size() > 1) {
    names += ", " + o.names[1];
    aliases.clear();
  }
  const std::string help =
      o.help + (aliases.empty() ? "" : (o.names.size() > 2 ? "; aliases " : "; alias ") + aliases);
  return wrapped("  " + names + (o.takes_value() ? " " + o.value : ""), help, 99);
}

/// The checks of the command line that need no data.
void check_request(const Magnify_request& r) {
  if (!r.centre_voxel.empty() && !r.centre_mm.empty())
    throw Usage_error("give --centre-voxel or --centre-mm, not both");
  if (r.radius_mm && r.radius_voxels)
    throw Usage_error("give --radius-mm or --radius-voxels, not both");
  if (r.height_mm && r.height_rel) throw Usage_error("give --height or --height-mm, not both");
  if (r.magnification && (r.height_mm || r.height_rel))
    throw Usage_error(std::string("give --magnification or ") +
                      (r.height_mm ? "--height-mm" : "--height") +
                      ", not both (the height is searched for the zoom)");
  if (r.mesh3() && r.labels_path.empty())
    throw Usage_error("--mesh mesh3 needs --labels FILE (the label volume Mesh_3 meshes)");
  if (r.mesh3() && r.mesh_resolution_given)
    throw Usage_error("--mesh-resolution is for --mesh grid; give --mesh-size with mesh3");
  if (!r.mesh3() && r.mesh_size)
    throw Usage_error("--mesh-size is for --mesh mesh3 (the grid takes --mesh-resolution)");
  if (r.method != "4d" && !r.magnification)
    throw Usage_error("--method " + r.method + " needs --magnification M");
  if (r.method != "4d" && (r.mesh3() || !r.lens_labels.empty()))
    throw Usage_error("--method " + r.method +
                      " is a sphere lens on the grid: not with --mesh "
                      "mesh3 or --lens-labels");
  // object lenses (issue 13)
  if (r.object_magnification && r.lens_labels.empty())
    throw Usage_error("--object-magnification needs --lens-labels FILE:ID[,ID...]");
  if (r.object_magnification && (r.magnification || r.height_mm || r.height_rel))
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

/// Calls the setter of `o` given as `name` with `v`; a library error on the value (an unknown
/// choice) is a usage error naming the option.
void set_option(const Option& o, Magnify_request& r, const std::string& name,
                const std::string& v) {
  try {
    o.set(r, name, v);
  } catch (const L4::Error& e) {
    if (e.code() == L4::Error_code::INVALID_PARAMETER) throw Usage_error(name + ": " + e.what());
    throw;
  }
}

} // namespace

// The arguments through CLI11: one CLI11 option per spelling (flag and aliases) of each row of
// magnify_options(), its callback run as it is read (so values are set and checked in the order
// given, and a message names the spelling given); --help is the dispatcher's. The messages are
// today's: CLI11's own errors (a missing value, an unknown option) are replaced by ours.
Magnify_request parse_magnify_request(const std::vector<std::string>& args) {
  Magnify_request r;
  CLI::App app("lens4d magnify");
  app.set_help_flag();
  app.allow_extras();
  for (const Option& o : magnify_options())
    for (const std::string& name : o.names) {
      const auto set = [&r, &o, name](const std::string& v) { set_option(o, r, name, v); };
      CLI::Option* c = o.takes_value() ? app.add_option_function<std::string>(name, set)
                                       : app.add_flag_callback(name, [set] { set(""); });
      c->trigger_on_parse()->multi_option_policy(CLI::MultiOptionPolicy::TakeLast);
    }
  std::vector<std::string> inputs;
  app.add_option("INPUT", inputs)->expected(0, -1);
  std::vector<std::string> reversed(args.rbegin(), args.rend()); // CLI11 reads from the back
  try {
    app.parse(reversed);
  } catch (const CLI::ArgumentMismatch&) { // only the last argument can lack its value
    throw Usage_error(args.back() + " needs a value");
  } catch (const CLI::ParseError& e) {
    throw Usage_error(e.what());
  }
  // what CLI11 left (unknown options) and positionals that look like options ("-5", after "--")
  std::vector<std::string> unknown = app.remaining();
  for (const std::string& a : inputs)
    if (!a.empty() && a[0] == '-') unknown.push_back(a);
  if (!unknown.empty()) throw Usage_error("unknown option " + unknown[0] + " (see lens4d --help)");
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
    for (const Option& o : magnify_options())
      h += option_help(o);
    return h + kHelpTail;
  }();
  return help.c_str();
}

} // namespace lens4d
