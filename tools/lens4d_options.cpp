#include "lens4d_options.h"

#include <CGAL_Lens4D/Error.h>
#include <CGAL_Lens4D/IO/deformation_io.h>

#include <algorithm>
#include <cmath>
#include <functional>

namespace L4 = CGAL::Lens4D;

namespace lens4d {

const char* const kDefaultInput = "/usr/share/mricron/templates/ch2.nii.gz";

namespace {

const char* kHelp = R"(lens4d - the 4D geometry lens (Li, Zhao & Qin) on volumes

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

magnify options (unit; default):
  --centre-voxel I,J,K     lens centre in voxel indices (voxels; volume centre, or the ch2 ROI)
  --centre-mm X,Y,Z        lens centre in world coordinates (mm; -)
  --radius-mm R            lens radius (mm; 30, or a sixth of the volume's shortest side
                           (dims x spacing) when that is smaller: 30 for ch2's 181 mm)
  --radius-voxels R        lens radius in voxels, times the mean spacing (voxels; -)
  --height H               lens height H relative to the radius (1; 1.0, i.e. H = r)
  --height-mm H            lens height in mm (mm; -)
  --magnification M        target centre zoom instead of a height: the height is searched until
                           the measured zoom is within 2% of M (1; -), or the run fails with
                           "out of reach" when M needs inverted cells
  --magnification-tolerance T
                           relative tolerance of that search (1; 0.02)
  --centre-radius-fraction F
                           the centre zoom is measured on the ball of radius F r (1; 0.1)
    --method NAME            4d | lamar | lamar_cubic | fisheye: the 4D lens, or a classical
                           lens (LaMar et al. 2001 with a linear or C1 cubic border, focus
                           radius r/2; Sarkar-Brown fisheye) on the same sphere, its m or d
                           found for --magnification M (required) (-; 4d)
  --lens-profile NAME       smooth_bump | cut_gaussian | spherical_cap | plateau | paper
                           (-; cut_gaussian); alias --profile
  --plateau-fraction T     flat top of the plateau profile, d < T (1; 0.5)
  --gaussian-width W       width of cut_gaussian, in radii (1; 1)
  --mesh NAME              grid | mesh3: the tetrahedral mesh of the volume's box (-; grid)
                           grid: a uniform grid of --mesh-resolution vertices per longest axis;
                           mesh3: CGAL Mesh_3 on the --labels volume (required), every cell
                           carrying its label (subdomain), so label boundaries are mesh faces;
                           its statistics go to the progress lines and report.json
  --mesh-resolution N      grid: vertices along the longest axis (-; 40)
  --mesh-size MM           mesh3: Mesh_3 cell size MM, facet size MM/2, facet distance MM/8,
                           facet angle 30, radius-edge ratio 3; at least 4 voxel spacings
                           (mm; 12 voxel spacings, the geometric mean of the spacing)
  --laplacian-weights NAME fem | paper: weights of the texture transfer (-; fem);
                           alias --laplacian
  --flattening-weights NAME
                           cotangent | scaled_cotangent | paper | uniform (-; cotangent);
                           alias --flattening
  --linear-solver NAME     auto | cg | cg_ssor | ldlt | lu (-; auto); alias --solver
  --solver-tolerance EPS   relative residual of the iterative linear solvers (1; 1e-8)
  --convergence-threshold EPS
                           flattening stop: largest move / bbox diagonal (1; 1e-4);
                           alias --tolerance
  --number-of-iterations N flattening iteration limit (-; 100); alias --iterations
  --no-transfer            skip the harmonic texture transfer (the paper's Fig. 4 ablation);
                           the same as --texture-transfer false
  --interpolation NAME     auto | trilinear | nearest (-; auto: nearest for label images)
  --background-value V     grid: value of output voxels outside every cell (input units; 0);
                           alias --background;
                           with mesh3 such voxels (a thin layer along the box edges) keep
                           their input value
  --labels FILE            a label volume on the grid of INPUT: resampled with the same
                           deformation (nearest), written as labels_magnified.EXT, and the
                           volume that --mesh mesh3 meshes. On another grid of the same
                           world space (e.g. FSL's MNI 182x218x182 for ch2), FILE is first
                           resampled (nearest) onto INPUT's grid through both voxel-to-world
                           matrices; the same for --lens-labels
  --raw-dims NX,NY,NZ      read INPUT as raw voxels (x fastest, little endian) of these dims (-; -)
  --raw-type T             uint8 | int16 | uint16 | int32 | float32 | float64 (-; required with raw)
  --raw-spacing SX,SY,SZ   voxel size of a raw input (mm; 1,1,1)
  --lens-labels FILE:ID[,ID...]
                           magnify segmented objects instead of a sphere: one skeleton
                           (medial-axis) lens per label ID of FILE (INPUT's world space); the
                           height is relative to each object's d_m (largest distance of the
                           object to its skeleton) (-; -); slices.png outlines each object
                           before (FILE) and after (FILE resampled, nearest), one colour each
  --lens-margin MM         added to each object's d_m (mm; 0)
  --centre-skeleton B      move the skeleton onto the medial ridge (true|false; true)
  --extend-skeleton B      extend skeleton ends to the boundary (true|false; true)
  --format EXT             nii.gz | nii | inr | inr.gz | nrrd (-; the input's format)
  --no-pictures            do not write the PNG figures
  --deformation-format F   binary | text: the form of deformation.l4d (-; binary: compact, with
                           a checksum; text: readable); `lens4d apply` reads both
  --no-mesh                do not write deformed.mesh / deformed.vtu
  --allow-folds            write a result that has inverted cells (else exit status 3)
  -o, --output OUTDIR      output folder, created if needed (-; lens4d_output); an existing
                           non-empty OUTDIR is refused unless --overwrite
  --overwrite              replace a non-empty OUTDIR whole (never mixed with the old files)
  -q, --quiet              no progress lines on stderr
  --max-memory SIZE        refuse inputs whose voxels need more (bytes, or 512M, 4G; half the RAM)
  --allow-external-data    let an .nhdr read a data file outside its folder (-; no)

outputs in OUTDIR: magnified.EXT, deformation.l4d (reuse with `lens4d apply`), deformed.mesh
  (Medit), deformed.vtu (ParaView: per-cell distortion s1/s3 and magnification, per-vertex
  height h and texture phi), report.json (every parameter and measured figure),
  slices.png (orthogonal slices through the lens centre, before | after, lens outline, object
  outlines with --lens-labels),
  distortion.png (s1/s3 heat map with colour bar), mip.png (maximum intensity projection).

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

} // namespace

namespace {

using Setter = std::function<void(Magnify_request&, const std::string& name, const std::string& v)>;

/// One option: its names (the named parameter's first, then today's aliases), whether it takes a
/// value, and what it sets.
struct Option {
  std::vector<std::string> names;
  bool takes_value;
  Setter set;
};

Setter number(double L4::internal::Options::*field) {
  return [field](Magnify_request& r, const std::string& n, const std::string& v) {
    r.library.*field = parse_number(n, v);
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

Setter segmentation_flag(bool L4::internal::Segmentation_options::*field) {
  return [field](Magnify_request& r, const std::string& n, const std::string& v) {
    r.segmentation.*field = parse_bool(n, v);
  };
}

/// The options of `lens4d magnify` and their aliases, in the order of `lens4d --help`.
const std::vector<Option>& magnify_options() {
  using R = Magnify_request;
  using O = L4::internal::Options;
  static const std::vector<Option> options = {
      {{"-o", "--output"}, true, text(&R::outdir)},
      {{"--centre-voxel", "--center-voxel"}, true, list3(&R::centre_voxel)},
      {{"--centre-mm", "--center-mm"}, true, list3(&R::centre_mm)},
      {{"--radius-mm"}, true, positive(&R::radius_mm)},
      {{"--radius-voxels"}, true, positive(&R::radius_voxels)},
      {{"--height"},
       true,
       [](R& r, const std::string& n, const std::string& v) {
         r.height_rel = parse_number(n, v);
         if (*r.height_rel < 0) throw Usage_error(n + ": '" + v + "' must be >= 0");
       }},
      {{"--height-mm"},
       true,
       [](R& r, const std::string& n, const std::string& v) {
         r.height_mm = parse_number(n, v);
         if (*r.height_mm < 0) throw Usage_error(n + ": '" + v + "' must be >= 0 (mm)");
       }},
      {{"--magnification"},
       true,
       [](R& r, const std::string& n, const std::string& v) {
         r.magnification = parse_number(n, v);
         if (!(*r.magnification > 1))
           throw Usage_error(n + ": '" + v + "' must be > 1 (a zoom of the lens centre)");
         r.library.magnification = *r.magnification;
       }},
      {{"--magnification-tolerance"}, true, number(&O::magnification_tolerance)},
      {{"--centre-radius-fraction", "--center-radius-fraction"},
       true,
       number(&O::centre_radius_fraction)},
      {{"--lens-profile", "--profile"},
       true,
       [](R& r, const std::string&, const std::string& v) {
         r.library.profile = L4::profile_from_name(v);
       }},
      {{"--plateau-fraction"},
       true,
       [](R& r, const std::string& n, const std::string& v) {
         r.library.shape.plateau_fraction = parse_number(n, v);
       }},
      {{"--gaussian-width"},
       true,
       [](R& r, const std::string& n, const std::string& v) {
         r.library.shape.gaussian_width = parse_number(n, v);
       }},
      {{"--mesh-resolution"},
       true,
       [](R& r, const std::string& n, const std::string& v) {
         r.library.mesh_resolution = parse_int(n, v);
         if (r.library.mesh_resolution < 2) throw Usage_error(n + ": '" + v + "' must be >= 2");
         r.mesh_resolution_given = true;
       }},
      {{"--method"},
       true,
       [](R& r, const std::string&, const std::string& v) {
         if (v != "4d" && v != "lamar" && v != "lamar_cubic" && v != "fisheye")
           throw Usage_error("--method: unknown '" + v + "' (4d, lamar, lamar_cubic, fisheye)");
         r.method = v;
       }},
      {{"--mesh"},
       true,
       [](R& r, const std::string&, const std::string& v) {
         if (v != "grid" && v != "mesh3")
           throw Usage_error("--mesh: unknown '" + v + "' (grid, mesh3)");
         r.mesh_kind = v;
       }},
      {{"--mesh-size"},
       true,
       [](R& r, const std::string& n, const std::string& v) {
         try {
           r.mesh_size = parse_positive(n, v);
         } catch (const Usage_error& e) {
           throw Usage_error(std::string(e.what()) +
                             " (--mesh-size must be a finite length > 0, mm)");
         }
       }},
      {{"--laplacian-weights", "--laplacian"},
       true,
       [](R& r, const std::string&, const std::string& v) {
         r.library.laplacian_weights = L4::laplacian_weights_from_name(v);
       }},
      {{"--flattening-weights", "--flattening"},
       true,
       [](R& r, const std::string&, const std::string& v) {
         r.library.flattening_weights = L4::flattening_weights_from_name(v);
       }},
      {{"--linear-solver", "--solver"},
       true,
       [](R& r, const std::string&, const std::string& v) {
         r.library.linear_solver = L4::linear_solver_from_name(v);
       }},
      {{"--solver-tolerance"}, true, number(&O::solver_tolerance)},
      {{"--convergence-threshold", "--tolerance"}, true, number(&O::convergence_threshold)},
      {{"--number-of-iterations", "--iterations"},
       true,
       [](R& r, const std::string& n, const std::string& v) {
         r.library.number_of_iterations = parse_int(n, v);
         if (r.library.number_of_iterations < 1)
           throw Usage_error(n + ": '" + v + "' must be >= 1");
       }},
      {{"--no-transfer"},
       false,
       [](R& r, const std::string&, const std::string&) { r.library.texture_transfer = false; }},
      {{"--texture-transfer"},
       true,
       [](R& r, const std::string& n, const std::string& v) {
         r.library.texture_transfer = parse_bool(n, v);
       }},
      {{"--interpolation"},
       true,
       [](R& r, const std::string&, const std::string& v) {
         r.library.interpolation = parse_interpolation(v);
       }},
      {{"--background-value", "--background"},
       true,
       [](R& r, const std::string& n, const std::string& v) {
         r.library.background_value = parse_number(n, v);
         r.background_given = true;
       }},
      {{"--labels"}, true, text(&R::labels_path)},
      {{"--raw-dims"}, true, list3(&R::raw_dims)},
      {{"--raw-type"}, true, text(&R::raw_type)},
      {{"--raw-spacing"}, true, list3(&R::raw_spacing)},
      {{"--lens-labels"}, true, text(&R::lens_labels)},
      {{"--lens-margin"},
       true,
       [](R& r, const std::string& n, const std::string& v) {
         r.segmentation.lens_margin = parse_number(n, v);
       }},
      {{"--centre-skeleton", "--center-skeleton"},
       true,
       segmentation_flag(&L4::internal::Segmentation_options::centre_skeleton)},
      {{"--extend-skeleton"},
       true,
       segmentation_flag(&L4::internal::Segmentation_options::extend_skeleton)},
      {{"--format"}, true, text(&R::format)},
      {{"--no-pictures"}, false, flag(&R::no_pictures)},
      {{"--overwrite"}, false, flag(&R::overwrite)},
      {{"--allow-folds"}, false, flag(&R::allow_folds)},
      {{"--deformation-format"},
       true,
       [](R& r, const std::string&, const std::string& v) {
         L4::parse_deformation_format(v); // throws INVALID_PARAMETER: a usage error
         r.deformation_format = v;
       }},
      {{"--no-mesh"}, false, flag(&R::no_mesh)},
      {{"-q", "--quiet"}, false, flag(&R::quiet)},
      {{"--max-memory"},
       true,
       [](R& r, const std::string& n, const std::string& v) {
         try {
           r.read_limits.maximum_memory = L4::parse_memory_size(v);
         } catch (const L4::Error& e) {
           throw Usage_error(n + ": " + e.what());
         }
       }},
      {{"--allow-external-data"},
       false,
       [](R& r, const std::string&, const std::string&) {
         r.read_limits.allow_external_data = true;
       }},
  };
  return options;
}

const Option* find_option(const std::string& a) {
  for (const Option& o : magnify_options())
    if (std::find(o.names.begin(), o.names.end(), a) != o.names.end()) return &o;
  return nullptr;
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
  const std::string& f = r.format;
  if (!f.empty() && f != "nii.gz" && f != "nii" && f != "inr" && f != "inr.gz" && f != "nrrd")
    throw Usage_error("--format: unknown '" + f + "' (nii.gz, nii, inr, inr.gz, nrrd)");
}

} // namespace

Magnify_request parse_magnify_request(const std::vector<std::string>& args) {
  Magnify_request r;
  bool input_given = false;
  for (std::size_t i = 0; i < args.size(); ++i) {
    const std::string& a = args[i];
    const Option* o = find_option(a);
    try {
      if (o) {
        if (o->takes_value && i + 1 >= args.size()) throw Usage_error(a + " needs a value");
        o->set(r, a, o->takes_value ? args[++i] : std::string());
      } else if (!a.empty() && a[0] == '-')
        throw Usage_error("unknown option " + a + " (see lens4d --help)");
      else if (!input_given) {
        if (a.empty()) throw Usage_error("INPUT is empty ('')");
        r.input = a;
        input_given = true;
      } else
        throw Usage_error("more than one INPUT given: '" + r.input + "' and '" + a + "'");
    } catch (const L4::Error& e) {
      if (e.code() == L4::Error_code::INVALID_PARAMETER) throw Usage_error(a + ": " + e.what());
      throw;
    }
  }
  r.default_input = !input_given;
  if (r.default_input) r.input = kDefaultInput;
  check_request(r);
  return r;
}

const char* lens4d_help() {
  return kHelp;
}

} // namespace lens4d
