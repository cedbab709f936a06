// lens4d: the 4D geometry lens on volumes, from the command line.
//
//   lens4d magnify [INPUT] [options] -o OUTDIR   magnify a region of a volume (default: ch2.nii.gz)
//   lens4d apply DEFORMATION INPUT -o OUTPUT     resample another volume on the same grid
//   lens4d info INPUT                            print a volume's grid and value range
//
// Run `lens4d --help` for every option with its default and unit.
#include <CGAL_Lens4D/IO/json_writer.h>
#include <CGAL_Lens4D/IO/mesh_io.h>
#include <CGAL_Lens4D/IO/pictures.h>
#include <CGAL_Lens4D/Skeleton_lens_3.h>
#include <CGAL_Lens4D/segmentation.h>
#include <CGAL_Lens4D/volume_lens.h>

#include "lens4d_solid.h"

#include <sys/stat.h>

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <iomanip>
#include <iostream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

namespace L4 = CGAL::Lens4D;
namespace P = CGAL::Lens4D::parameters;

namespace {

const char* kDefaultInput = "/usr/share/mricron/templates/ch2.nii.gz";
// Default region of ch2 (MNI space, 1 mm): the thalami and lateral ventricles around
// MNI (0, -10, 10), a structure everyone recognizes, with a 30 mm lens.
const double kDefaultCentreVoxel[3] = {91, 116, 82};

struct Usage_error : std::runtime_error {
  using std::runtime_error::runtime_error;
};

/// The library's names (auto, trilinear, nearest); anything else is a usage error.
L4::Interpolation parse_interpolation(const std::string& s) {
  try {
    return L4::interpolation_from_name(s);
  } catch (const L4::Error& e) {
    throw Usage_error(std::string("--interpolation: ") + e.what());
  }
}

const char* kHelp = R"(lens4d - the 4D geometry lens (Li, Zhao & Qin) on volumes

usage:
  lens4d magnify [INPUT] [options] [-o OUTDIR]
  lens4d apply DEFORMATION INPUT -o OUTPUT [--interpolation auto|trilinear|nearest]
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
  --radius-mm R            lens radius (mm; 30)
  --radius-voxels R        lens radius in voxels, times the mean spacing (voxels; -)
  --height H               lens height H relative to the radius (1; 1.0, i.e. H = r)
  --height-mm H            lens height in mm (mm; -)
  --magnification M        target centre zoom instead of a height: the height is searched until
                           the measured zoom is within 2% of M (1; -), or the run fails with
                           "out of reach" when M needs inverted cells
  --profile NAME           smooth_bump | cut_gaussian | spherical_cap | plateau | paper
                           (-; cut_gaussian)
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
  --laplacian NAME         fem | paper: weights of the texture transfer (-; fem)
  --flattening NAME        cotangent | scaled_cotangent | paper | uniform (-; cotangent)
  --solver NAME            auto | cg | cg_ssor | ldlt | lu (-; auto)
  --tolerance EPS          flattening stop: largest move / bbox diagonal (1; 1e-4)
  --iterations N           flattening iteration limit (-; 100)
  --no-transfer            skip the harmonic texture transfer (the paper's Fig. 4 ablation)
  --interpolation NAME     auto | trilinear | nearest (-; auto: nearest for label images)
  --background V           grid: value of output voxels outside every cell (input units; 0);
                           with mesh3 such voxels (a thin layer along the box edges) keep
                           their input value
  --labels FILE            a label volume on the grid of INPUT: resampled with the same
                           deformation (nearest), written as labels_magnified.EXT, and the
                           volume that --mesh mesh3 meshes
  --raw-dims NX,NY,NZ      read INPUT as raw voxels (x fastest, little endian) of these dims (-; -)
  --raw-type T             uint8 | int16 | uint16 | int32 | float32 | float64 (-; required with raw)
  --raw-spacing SX,SY,SZ   voxel size of a raw input (mm; 1,1,1)
  --lens-labels FILE:ID[,ID...]
                           magnify segmented objects instead of a sphere: one skeleton
                           (medial-axis) lens per label ID of FILE (same grid as INPUT); the
                           height is relative to each object's d_m (largest distance of the
                           object to its skeleton) (-; -); slices.png outlines each object
                           before (FILE) and after (FILE resampled, nearest), one colour each
  --format EXT             nii.gz | nii | inr | inr.gz | nrrd (-; the input's format)
  --no-pictures            do not write the PNG figures
  --no-mesh                do not write deformed.mesh / deformed.vtu
  -o, --output OUTDIR      output folder, created if needed (-; lens4d_output)
  -q, --quiet              no progress lines on stderr

outputs in OUTDIR: magnified.EXT, deformation.l4d (reuse with `lens4d apply`), deformed.mesh
  (Medit), deformed.vtu (ParaView: per-cell distortion s1/s3 and magnification, per-vertex
  height h and texture phi), report.json (every parameter and measured figure),
  slices.png (orthogonal slices through the lens centre, before | after, lens outline, object
  outlines with --lens-labels),
  distortion.png (s1/s3 heat map with colour bar), mip.png (maximum intensity projection).

exit status: 0 on success; 1 with a one-line reason on an error; 2 on a usage error.
)";

std::vector<double> parse_list(const std::string& opt, const std::string& s, std::size_t n) {
  std::vector<double> v;
  std::stringstream ss(s);
  std::string item;
  while (std::getline(ss, item, ',')) {
    char* end = nullptr;
    const double x = std::strtod(item.c_str(), &end);
    if (item.empty() || *end != '\0')
      throw Usage_error(opt + ": '" + s + "' is not a list of numbers");
    v.push_back(x);
  }
  if (v.size() != n)
    throw Usage_error(opt + " needs " + std::to_string(n) + " comma-separated numbers");
  return v;
}

double parse_number(const std::string& opt, const std::string& s) {
  char* end = nullptr;
  const double x = std::strtod(s.c_str(), &end);
  if (s.empty() || *end != '\0') throw Usage_error(opt + ": '" + s + "' is not a number");
  return x;
}

int parse_int(const std::string& opt, const std::string& s) {
  const double x = parse_number(opt, s);
  if (x != std::floor(x) || std::abs(x) > 1e9)
    throw Usage_error(opt + ": '" + s + "' is not an integer");
  return int(x);
}

std::string extension_of(const std::string& path) {
  const std::string name =
      path.substr(path.find_last_of('/') == std::string::npos ? 0 : path.find_last_of('/') + 1);
  for (const char* e : {".nii.gz", ".inr.gz", ".nii", ".inr", ".nrrd", ".nhdr"}) {
    const std::size_t n = std::strlen(e);
    if (name.size() > n && name.compare(name.size() - n, n, e) == 0) return e + 1;
  }
  return "";
}

void make_directory(const std::string& dir) {
  std::string partial;
  std::stringstream ss(dir);
  std::string part;
  if (!dir.empty() && dir[0] == '/') partial = "/";
  while (std::getline(ss, part, '/')) {
    if (part.empty()) continue;
    partial += part + "/";
    if (mkdir(partial.c_str(), 0755) != 0 && errno != EEXIST)
      throw L4::Error(L4::Error_code::IO_ERROR,
                      "cannot create the output folder '" + dir + "': " + std::strerror(errno));
  }
}

class Progress {
public:
  explicit Progress(bool on) : on_(on), t_(std::chrono::steady_clock::now()) {}
  void stage(const std::string& name, const std::string& detail = "") {
    const auto now = std::chrono::steady_clock::now();
    if (on_)
      std::cerr << "[lens4d] " << std::left << std::setw(12) << name << std::right << std::fixed
                << std::setprecision(3) << std::chrono::duration<double>(now - t_).count() << " s"
                << (detail.empty() ? "" : "  " + detail) << std::endl;
    t_ = now;
  }
  void reset() { t_ = std::chrono::steady_clock::now(); }
  std::ostream* stream() { return on_ ? &std::cerr : nullptr; }

private:
  bool on_;
  std::chrono::steady_clock::time_point t_;
};

void json_region(L4::Json_writer& j, const char* name, const L4::Region_statistics& r) {
  j.key(name).begin_object();
  j.key("cells").value(r.cells);
  j.key("distortion_mean").value(r.distortion_mean);
  j.key("distortion_max").value(r.distortion_max);
  j.key("magnification_mean").value(r.magnification_mean);
  j.key("magnification_min").value(r.magnification_min);
  j.key("magnification_max").value(r.magnification_max);
  j.end_object();
}

std::string vec3(const Eigen::Vector3d& v) {
  std::ostringstream s;
  s << std::setprecision(6) << v[0] << "," << v[1] << "," << v[2];
  return s.str();
}

// A raw input: x fastest, little endian, dims/type/spacing from the command line.
L4::Volume_3 read_raw_input(const std::string& path, const std::vector<double>& dims,
                            const std::string& type, const std::vector<double>& spacing) {
  L4::Voxel_type t = L4::Voxel_type::UINT8;
  bool found = false;
  for (L4::Voxel_type v : {L4::Voxel_type::UINT8, L4::Voxel_type::INT16, L4::Voxel_type::UINT16,
                           L4::Voxel_type::INT32, L4::Voxel_type::FLOAT32, L4::Voxel_type::FLOAT64})
    if (type == L4::voxel_type_name(v)) {
      t = v;
      found = true;
    }
  if (!found)
    throw Usage_error("--raw-type: unknown '" + type +
                      "' (uint8, int16, uint16, int32, float32, float64)");
  std::array<int, 3> d;
  for (int a = 0; a < 3; ++a) {
    if (!(dims[std::size_t(a)] >= 1) || dims[std::size_t(a)] != std::floor(dims[std::size_t(a)]))
      throw Usage_error("--raw-dims must be three integers >= 1");
    d[std::size_t(a)] = int(dims[std::size_t(a)]);
  }
  return L4::read_raw_volume(path, d, t, {{spacing[0], spacing[1], spacing[2]}});
}

int run_info(const std::vector<std::string>& args) {
  if (args.size() != 1) throw Usage_error("info needs exactly one INPUT");
  const L4::Volume_3 v = L4::read_volume(args[0]);
  const auto range = v.value_range();
  std::cout << args[0] << "\n  dims " << v.dims[0] << " x " << v.dims[1] << " x " << v.dims[2]
            << "\n  spacing " << v.spacing[0] << " x " << v.spacing[1] << " x " << v.spacing[2]
            << " mm\n  type " << L4::voxel_type_name(v.type)
            << (v.is_label_image ? " (labels)" : "") << "\n  values [" << range.first << ", "
            << range.second << "]\n  voxel_to_world\n"
            << v.voxel_to_world << "\n";
  return 0;
}

int run_apply(const std::vector<std::string>& args) {
  std::vector<std::string> pos;
  std::string out;
  L4::Interpolation interp = L4::Interpolation::AUTOMATIC;
  for (std::size_t i = 0; i < args.size(); ++i) {
    if (args[i] == "-o" || args[i] == "--output") {
      if (i + 1 >= args.size()) throw Usage_error(args[i] + " needs a value");
      out = args[++i];
    } else if (args[i] == "--interpolation") {
      if (i + 1 >= args.size()) throw Usage_error("--interpolation needs a value");
      interp = parse_interpolation(args[++i]);
    } else if (!args[i].empty() && args[i][0] == '-') {
      throw Usage_error("unknown option " + args[i]);
    } else {
      pos.push_back(args[i]);
    }
  }
  if (pos.size() != 2 || out.empty()) throw Usage_error("apply needs DEFORMATION INPUT -o OUTPUT");
  Progress progress(true);
  const L4::Deformation_3 d = L4::read_deformation(pos[0]);
  const L4::Volume_3 v = L4::read_volume(pos[1]);
  progress.stage("read");
  L4::Resampling_statistics st;
  const L4::Volume_3 r = L4::resample_volume(
      v, d, P::interpolation(interp).background_value(0.0).resampling_statistics(&st));
  progress.stage("resample", std::to_string(st.outside_voxels) + " voxels outside every cell");
  L4::write_volume(r, out, L4::Out_of_range_policy::CLAMP);
  progress.stage("write", out);
  return 0;
}

int run_magnify(const std::vector<std::string>& args) {
  std::string input, outdir = "lens4d_output", labels_path, format, raw_type, lens_labels;
  std::vector<double> raw_dims, raw_spacing = {1, 1, 1};
  std::vector<double> centre_voxel, centre_mm;
  double radius_mm = -1, radius_voxels = -1, height_rel = 1.0, height_mm = -1, magnification = -1;
  bool no_pictures = false, no_mesh = false, quiet = false;
  std::map<std::string, std::string> named; // for the report
  L4::Lens_profile profile = L4::Lens_profile::CUT_GAUSSIAN;
  double plateau = 0.5, gwidth = 1.0, tolerance = 1e-4, background = 0;
  bool background_given = false; // mesh3: voxels in no cell keep their value unless given
  int resolution = 40, iterations = 100;
  std::string mesh_kind = "grid";
  double mesh_size = -1; // mm; -1: 12 voxel spacings
  bool resolution_given = false;
  L4::Laplacian_weights lap = L4::Laplacian_weights::FEM;
  L4::Flattening_weights flat = L4::Flattening_weights::COTANGENT;
  L4::Linear_solver solver = L4::Linear_solver::AUTOMATIC;
  L4::Interpolation interp = L4::Interpolation::AUTOMATIC;
  bool transfer = true;
  for (std::size_t i = 0; i < args.size(); ++i) {
    const std::string& a = args[i];
    auto value = [&]() -> std::string {
      if (i + 1 >= args.size()) throw Usage_error(a + " needs a value");
      return args[++i];
    };
    try {
      if (a == "-o" || a == "--output")
        outdir = value();
      else if (a == "--centre-voxel" || a == "--center-voxel")
        centre_voxel = parse_list(a, value(), 3);
      else if (a == "--centre-mm" || a == "--center-mm")
        centre_mm = parse_list(a, value(), 3);
      else if (a == "--radius-mm")
        radius_mm = parse_number(a, value());
      else if (a == "--radius-voxels")
        radius_voxels = parse_number(a, value());
      else if (a == "--height")
        height_rel = parse_number(a, value());
      else if (a == "--height-mm")
        height_mm = parse_number(a, value());
      else if (a == "--magnification")
        magnification = parse_number(a, value());
      else if (a == "--profile")
        profile = L4::profile_from_name(value());
      else if (a == "--plateau-fraction")
        plateau = parse_number(a, value());
      else if (a == "--gaussian-width")
        gwidth = parse_number(a, value());
      else if (a == "--mesh-resolution") {
        resolution = parse_int(a, value());
        resolution_given = true;
      } else if (a == "--mesh") {
        mesh_kind = value();
        if (mesh_kind != "grid" && mesh_kind != "mesh3")
          throw Usage_error("--mesh: unknown '" + mesh_kind + "' (grid, mesh3)");
      } else if (a == "--mesh-size") {
        mesh_size = parse_number(a, value());
        if (!(mesh_size > 0) || !std::isfinite(mesh_size))
          throw Usage_error("--mesh-size must be a finite length > 0 (mm)");
      } else if (a == "--laplacian")
        lap = L4::laplacian_weights_from_name(value());
      else if (a == "--flattening")
        flat = L4::flattening_weights_from_name(value());
      else if (a == "--solver")
        solver = L4::linear_solver_from_name(value());
      else if (a == "--tolerance")
        tolerance = parse_number(a, value());
      else if (a == "--iterations")
        iterations = parse_int(a, value());
      else if (a == "--no-transfer")
        transfer = false;
      else if (a == "--background") {
        background = parse_number(a, value());
        background_given = true;
      } else if (a == "--interpolation")
        interp = parse_interpolation(value());
      else if (a == "--labels")
        labels_path = value();
      else if (a == "--raw-dims")
        raw_dims = parse_list(a, value(), 3);
      else if (a == "--raw-type")
        raw_type = value();
      else if (a == "--raw-spacing")
        raw_spacing = parse_list(a, value(), 3);
      else if (a == "--lens-labels")
        lens_labels = value();
      else if (a == "--format")
        format = value();
      else if (a == "--no-pictures")
        no_pictures = true;
      else if (a == "--no-mesh")
        no_mesh = true;
      else if (a == "-q" || a == "--quiet")
        quiet = true;
      else if (!a.empty() && a[0] == '-')
        throw Usage_error("unknown option " + a + " (see lens4d --help)");
      else if (input.empty())
        input = a;
      else
        throw Usage_error("more than one INPUT given: '" + input + "' and '" + a + "'");
    } catch (const L4::Error& e) {
      if (e.code() == L4::Error_code::INVALID_PARAMETER) throw Usage_error(a + ": " + e.what());
      throw;
    }
  }
  const bool default_input = input.empty();
  if (default_input) input = kDefaultInput;
  if (!centre_voxel.empty() && !centre_mm.empty())
    throw Usage_error("give --centre-voxel or --centre-mm, not both");
  if (radius_mm > -1 && radius_voxels > -1)
    throw Usage_error("give --radius-mm or --radius-voxels, not both");
  if (height_mm != -1 && height_rel != 1.0)
    throw Usage_error("give --height or --height-mm, not both");
  if (!(height_rel >= 0) || !std::isfinite(height_rel))
    throw Usage_error("--height must be finite and >= 0");
  const bool mesh3 = mesh_kind == "mesh3";
  if (mesh3 && labels_path.empty())
    throw Usage_error("--mesh mesh3 needs --labels FILE (the label volume Mesh_3 meshes)");
  if (mesh3 && resolution_given)
    throw Usage_error("--mesh-resolution is for --mesh grid; give --mesh-size with mesh3");
  if (!mesh3 && mesh_size != -1)
    throw Usage_error("--mesh-size is for --mesh mesh3 (the grid takes --mesh-resolution)");
  if (!format.empty() && format != "nii.gz" && format != "nii" && format != "inr" &&
      format != "inr.gz" && format != "nrrd")
    throw Usage_error("--format: unknown '" + format + "' (nii.gz, nii, inr, inr.gz, nrrd)");

  Progress progress(!quiet);
  // ---- read and check everything before anything is written --------------------------------
  const L4::Volume_3 volume = raw_dims.empty()
                                  ? L4::read_volume(input)
                                  : read_raw_input(input, raw_dims, raw_type, raw_spacing);
  L4::Volume_3 labels;
  if (!labels_path.empty()) {
    labels = L4::read_volume(labels_path);
    L4::require_same_grid(labels, volume, "--labels '" + labels_path + "' and '" + input + "'");
    labels.is_label_image = true;
  }
  progress.stage("read", input + " " + std::to_string(volume.dims[0]) + "x" +
                             std::to_string(volume.dims[1]) + "x" + std::to_string(volume.dims[2]));
  const double mean_spacing = std::cbrt(volume.spacing[0] * volume.spacing[1] * volume.spacing[2]);
  if (mesh3 && mesh_size == -1) mesh_size = 12 * mean_spacing;
  if (mesh3 && mesh_size < 4 * mean_spacing) {
    std::ostringstream s;
    s << "--mesh-size " << mesh_size << " mm is below 4 voxel spacings (" << 4 * mean_spacing
      << " mm) of '" << input << "': too fine for Mesh_3 on this grid";
    throw Usage_error(s.str());
  }
  if (radius_voxels > -1) radius_mm = radius_voxels * mean_spacing;
  if (radius_mm == -1) radius_mm = 30.0;
  Eigen::Vector3d c_vox;
  if (!centre_mm.empty())
    c_vox = volume.voxel_of_world(Eigen::Vector3d(centre_mm[0], centre_mm[1], centre_mm[2]));
  else if (!centre_voxel.empty())
    c_vox = Eigen::Vector3d(centre_voxel[0], centre_voxel[1], centre_voxel[2]);
  else if (default_input)
    c_vox = Eigen::Vector3d(kDefaultCentreVoxel[0], kDefaultCentreVoxel[1], kDefaultCentreVoxel[2]);
  else
    c_vox = Eigen::Vector3d((volume.dims[0] - 1) / 2.0, (volume.dims[1] - 1) / 2.0,
                            (volume.dims[2] - 1) / 2.0);
  L4::Lens_set_3 lens_set;
  std::vector<std::pair<int, L4::Skeleton_lens_statistics>> objects;
  L4::Volume_3 objects_volume; // the --lens-labels volume
  std::vector<int> ids;
  double H = -1; // lens_height: -1 = each lens's own radius
  if (lens_labels.empty()) {
    lens_set.add(L4::sphere_lens_in_voxels(volume, c_vox, radius_mm / mean_spacing));
    H = height_mm != -1 ? height_mm : height_rel * radius_mm;
  } else {
    const std::size_t colon = lens_labels.rfind(':');
    if (colon == std::string::npos || colon + 1 >= lens_labels.size())
      throw Usage_error("--lens-labels needs FILE:ID[,ID...]");
    const std::string file = lens_labels.substr(0, colon);
    for (double x :
         parse_list("--lens-labels", lens_labels.substr(colon + 1),
                    std::size_t(
                        std::count(lens_labels.begin() + long(colon), lens_labels.end(), ',') + 1)))
      ids.push_back(int(x));
    objects_volume = L4::read_volume(file);
    L4::require_same_grid(objects_volume, volume, "the --lens-labels volume");
    objects_volume.is_label_image = true;
    for (int id : ids) {
      L4::Skeleton_lens_result sk = L4::make_skeleton_lens(objects_volume, {id});
      if (height_mm != -1)
        lens_set.add(sk.lens);
      else
        lens_set.add(sk.lens, height_rel > 0 ? height_rel : 1.0);
      objects.emplace_back(id, sk.statistics);
    }
    if (height_mm != -1)
      H = height_mm;
    else if (height_rel == 0)
      H = 0;
    c_vox = volume.voxel_of_world(lens_set[0].lens->centre());
    progress.stage("objects", std::to_string(ids.size()) + " skeleton lens(es) from " + file);
  }
  if (H != -1 && (!(H >= 0) || !std::isfinite(H)))
    throw Usage_error("the lens height must be finite and >= 0");
  const L4::Lens_3& lens = *lens_set[0].lens;

  // ---- the mesh: the grid (inside magnify_volume) or Mesh_3 on the label volume -----------
  L4::Labeled_tetrahedral_mesh lm;
  if (mesh3) {
    lm = L4::make_labeled_tetrahedral_mesh(labels, P::mesh_cell_size(mesh_size)
                                                       .mesh_facet_size(mesh_size / 2)
                                                       .mesh_facet_distance(mesh_size / 8));
    const L4::Labeled_mesh_statistics& st = lm.statistics;
    std::ostringstream detail;
    detail << std::setprecision(4) << st.vertices << " vertices, " << st.cells << " cells (";
    for (std::size_t i = 0; i < st.labels.size(); ++i)
      detail << (i ? ", " : "") << "label " << st.labels[i] << ": " << st.cells_per_label[i];
    detail << "), " << st.facets << " boundary facets, make_mesh_3 " << st.seconds
           << " s, cell size " << st.criteria.cell_size << " mm, facet size "
           << st.criteria.facet_size << " mm, distance " << st.criteria.facet_distance
           << " mm, angle " << st.criteria.facet_angle << ", " << st.outside_voxels
           << " voxels in no cell";
    progress.stage("mesh_3", detail.str());
  }
  const auto np = P::lens_profile(profile)
                      .lens_height(H)
                      .plateau_fraction(plateau)
                      .gaussian_width(gwidth)
                      .laplacian_weights(lap)
                      .flattening_weights(flat)
                      .linear_solver(solver)
                      .convergence_threshold(tolerance)
                      .number_of_iterations(iterations)
                      .texture_transfer(transfer)
                      .magnification(magnification)
                      .interpolation(interp)
                      .progress_stream(progress.stream());
  // one volume pipeline: on the Mesh_3 mesh, or on the grid mesh source (whose voxels are all
  // in a cell; the background value is given there, as it always was)
  auto run = [&](const auto& pack) {
    return mesh3 ? L4::magnify_volume(volume, lm.mesh, lens_set, pack)
                 : L4::magnify_volume(volume, lens_set, pack.mesh_resolution(resolution));
  };
  const L4::Volume_magnification m =
      mesh3 && !background_given ? run(np) : run(np.background_value(background));
  // labels through the same deformation (nearest); with Mesh_3, voxels in no cell keep theirs
  auto resample_labels = [&](const L4::Volume_3& v, L4::Resampling_statistics* st) {
    const auto pack = P::interpolation(L4::Interpolation::NEAREST).resampling_statistics(st);
    return mesh3 ? L4::resample_volume(v, m.deformation, pack)
                 : L4::resample_volume(v, m.deformation, pack.background_value(0.0));
  };
  progress.reset();
  L4::Volume_3 labels_out;
  L4::Resampling_statistics label_stats;
  if (!labels_path.empty()) {
    labels_out = resample_labels(labels, &label_stats);
    progress.stage("labels", labels_path);
  }
  // the --lens-labels objects after the lens (nearest), for their outlines and their zoom
  L4::Volume_3 objects_out;
  const L4::Volume_3* objects_after = &objects_out; // labels_out when it is the same file
  std::vector<std::array<double, 4>> object_zoom;   // voxels before, after, voxel zoom, pipeline
  if (!objects.empty()) {
    if (!labels_path.empty() && labels_path == lens_labels.substr(0, lens_labels.rfind(':')))
      objects_after = &labels_out;
    else
      objects_out = resample_labels(objects_volume, nullptr);
    std::ostringstream detail;
    detail << std::setprecision(4);
    for (int id : ids) {
      const double before = double(L4::count_label_voxels(objects_volume, {id}));
      const double after = double(L4::count_label_voxels(*objects_after, {id}));
      const double zoom =
          L4::measure_object_magnification(m.deformation, objects_volume, {id}, 2).linear();
      object_zoom.push_back({before, after, std::cbrt(after / before), zoom});
      detail << (detail.tellp() > 0 ? ", " : "") << "label " << id << " zoom " << zoom
             << " (voxels x" << after / before << ")";
    }
    progress.stage("zoom", detail.str());
  }

  // ---- pictures (computed before writing, so that a failure writes nothing) -----------------
  std::vector<std::pair<std::string, L4::Rgb_image>> pictures;
  if (!no_pictures) {
    const L4::Lens_set_3& set = lens_set;
    const L4::Volume_3 before_d = L4::make_field_volume(
        volume, [&](const L4::Point_3& p) { return set.normalized_distance(p); });
    const L4::Volume_3 after_d = L4::deformed_lens_distance(volume, m.deformation, set);
    const auto window = L4::percentile_window(volume);
    const std::array<int, 3> voxel = {int(std::lround(c_vox[0])), int(std::lround(c_vox[1])),
                                      int(std::lround(c_vox[2]))};
    std::vector<L4::Object_outline> outlines;
    for (std::size_t i = 0; i < ids.size(); ++i)
      outlines.push_back(
          {{ids[i]}, L4::object_outline_colour(i), "label " + std::to_string(ids[i])});
    pictures.emplace_back(
        "slices.png",
        outlines.empty()
            ? L4::orthogonal_slices_before_after(volume, m.output, voxel, &before_d, &after_d,
                                                 window)
            : L4::orthogonal_slices_before_after(volume, m.output, voxel, &before_d, &after_d,
                                                 window, &objects_volume, objects_after, outlines));
    pictures.emplace_back("mip.png",
                          L4::mip_before_after(volume, m.output, &before_d, &after_d, window));
    const L4::Volume_3 dist =
        L4::cell_values_volume(volume, m.deformation, m.deformation.cell_distortion);
    std::vector<L4::Rgb_image> row;
    for (int axis : {0, 1, 2}) {
      L4::Rgb_image img = L4::render_heat_slice(dist, axis, voxel[axis], 1.0, 2.0);
      L4::draw_contour(img, after_d, axis, voxel[axis], 1.0, L4::Rgb_colour{255, 255, 255});
      row.push_back(img);
    }
    pictures.emplace_back(
        "distortion.png",
        L4::add_colour_bar(L4::hconcat(row, 4, L4::Rgb_colour{0, 0, 0}), 1.0, 2.0, "s1/s3"));
    progress.stage("pictures");
  }

  // ---- write --------------------------------------------------------------------------------
  make_directory(outdir);
  std::string ext = format.empty() ? extension_of(input) : format;
  if (ext == "nhdr") ext = "nrrd";
  if (ext.empty()) ext = "nii.gz";
  std::vector<std::string> written;
  auto out = [&](const std::string& name) {
    written.push_back(name);
    return outdir + "/" + name;
  };
  L4::write_volume(m.output, out("magnified." + ext), L4::Out_of_range_policy::CLAMP);
  if (!labels_path.empty())
    L4::write_volume(labels_out, out("labels_magnified." + ext), L4::Out_of_range_policy::CLAMP);
  L4::write_deformation(m.deformation, out("deformation.l4d"));
  if (!no_mesh) {
    L4::Tetrahedral_mesh_3 deformed = m.mesh;
    deformed.points = m.result.points;
    deformed.texture = m.result.texture;
    L4::write_medit_mesh(deformed, out("deformed.mesh"));
    std::vector<double> phi(3 * deformed.texture.size());
    for (std::size_t i = 0; i < deformed.texture.size(); ++i)
      for (int k = 0; k < 3; ++k)
        phi[3 * i + k] = deformed.texture[i][k];
    L4::write_vtu(deformed, out("deformed.vtu"), {{"height", 1, m.result.heights}, {"phi", 3, phi}},
                  {{"distortion", 1, m.result.distortion.distortion},
                   {"magnification", 1, m.result.distortion.magnification}});
  }
  for (const auto& p : pictures)
    L4::write_png(p.second, out(p.first));

  // ---- report -------------------------------------------------------------------------------
  const L4::Magnification_result& r = m.result;
  const L4::Distortion_report& d = r.distortion;
  L4::Json_writer j;
  j.begin_object();
  j.key("program").value("lens4d magnify");
  j.key("input").begin_object();
  j.key("path").value(input);
  j.key("dims")
      .begin_array()
      .value(volume.dims[0])
      .value(volume.dims[1])
      .value(volume.dims[2])
      .end_array();
  j.key("spacing_mm")
      .begin_array()
      .value(volume.spacing[0])
      .value(volume.spacing[1])
      .value(volume.spacing[2])
      .end_array();
  j.key("type").value(L4::voxel_type_name(volume.type));
  if (!labels_path.empty()) j.key("labels").value(labels_path);
  j.end_object();
  j.key("lens").begin_object();
  j.key("kind").value(objects.empty() ? "sphere" : "skeleton");
  if (!objects.empty()) {
    j.key("objects").begin_array();
    for (std::size_t i = 0; i < objects.size(); ++i) {
      const L4::Skeleton_lens_statistics& st = objects[i].second;
      j.begin_object();
      j.key("label").value(objects[i].first);
      j.key("d_m_mm").value(lens_set[i].lens->radius());
      j.key("centre_magnification").value(m.result.distortion.lenses[i].centre_magnification);
      j.key("object_zoom").value(object_zoom[i][3]);
      j.key("voxels_before").value(object_zoom[i][0]);
      j.key("voxels_after").value(object_zoom[i][1]);
      j.key("voxel_count_zoom").value(object_zoom[i][2]);
      j.key("surface_faces").value(st.boundary.faces);
      j.key("skeleton_vertices").value(st.skeleton.vertices);
      j.key("skeleton_polylines").value(st.skeleton.polylines);
      j.key("boundary_seconds").value(st.boundary.seconds);
      j.key("skeleton_seconds").value(st.skeleton.seconds);
      j.end_object();
    }
    j.end_array();
    j.key("object_zoom_note")
        .value("object_zoom: (volume of the object's image / its volume)^(1/3) integrated over "
               "the deformation; voxel_count_zoom: the same from the voxel counts of the label "
               "map resampled (nearest)");
  }
  j.key("centre_voxel").begin_array().value(c_vox[0]).value(c_vox[1]).value(c_vox[2]).end_array();
  const Eigen::Vector3d cmm = lens.centre();
  j.key("centre_mm").begin_array().value(cmm[0]).value(cmm[1]).value(cmm[2]).end_array();
  j.key("radius_mm").value(lens.radius());
  j.key("height_mm").value(m.result.lens_heights.at(0));
  if (magnification > 0) j.key("requested_magnification").value(magnification);
  j.key("profile").value(L4::profile_name(profile));
  j.end_object();
  j.key("parameters").begin_object();
  j.key("mesh").value(mesh_kind);
  if (mesh3)
    j.key("mesh_size_mm").value(mesh_size);
  else
    j.key("mesh_resolution").value(resolution);
  j.key("plateau_fraction").value(plateau);
  j.key("gaussian_width").value(gwidth);
  j.key("texture_transfer").value(transfer);
  j.key("laplacian_weights").value(L4::laplacian_weights_name(lap));
  j.key("flattening_weights").value(L4::flattening_weights_name(flat));
  j.key("linear_solver").value(L4::linear_solver_name(solver));
  j.key("convergence_threshold").value(tolerance);
  j.key("number_of_iterations").value(iterations);
  j.key("interpolation")
      .value(interp == L4::Interpolation::AUTOMATIC ? "auto"
             : interp == L4::Interpolation::NEAREST ? "nearest"
                                                    : "trilinear");
  j.key("background_value").value(background);
  j.end_object();
  j.key("mesh").begin_object();
  j.key("kind").value(mesh_kind);
  j.key("vertices").value(m.mesh.number_of_vertices());
  j.key("cells").value(m.mesh.number_of_cells());
  if (mesh3) {
    const L4::Labeled_mesh_statistics& st = lm.statistics;
    j.key("mesh_3").begin_object();
    j.key("labels").value(labels_path);
    j.key("vertices").value(st.vertices);
    j.key("cells").value(st.cells);
    j.key("boundary_facets").value(st.facets);
    j.key("cells_per_label").begin_array();
    for (std::size_t i = 0; i < st.labels.size(); ++i) {
      j.begin_object();
      j.key("label").value(st.labels[i]);
      j.key("cells").value(st.cells_per_label[i]);
      j.end_object();
    }
    j.end_array();
    j.key("criteria").begin_object();
    j.key("facet_angle_deg").value(st.criteria.facet_angle);
    j.key("facet_size_mm").value(st.criteria.facet_size);
    j.key("facet_distance_mm").value(st.criteria.facet_distance);
    j.key("cell_size_mm").value(st.criteria.cell_size);
    j.key("cell_radius_edge_ratio").value(st.criteria.cell_radius_edge_ratio);
    j.end_object();
    j.key("flipped_cells").value(st.flipped_cells);
    j.key("outside_voxels").value(st.outside_voxels);
    j.key("outside_voxels_note")
        .value("voxel centres in no cell (Mesh_3 does not protect the box edges); they keep "
               "their input value");
    j.key("make_mesh_3_seconds").value(st.seconds);
    j.key("conversion_seconds").value(st.conversion_seconds);
    j.end_object();
  }
  j.end_object();
  j.key("results").begin_object();
  j.key("centre_magnification").value(d.lenses[0].centre_magnification);
  j.key("centre_magnification_note")
      .value("(output volume / input volume)^(1/3) of the ball of radius 0.1 r around the lens "
             "centre");
  j.key("centre_cell_average").value(d.lenses[0].centre_cell_average);
  j.key("centre_cells").value(d.lenses[0].centre_cells);
  json_region(j, "focus", d.lenses[0].focus);
  json_region(j, "transition", d.lenses[0].transition);
  json_region(j, "context", d.context);
  json_region(j, "focus_by_texture", d.lenses[0].focus_by_texture);
  json_region(j, "transition_by_texture", d.lenses[0].transition_by_texture);
  json_region(j, "context_by_texture", d.context_by_texture);
  j.key("regions_note")
      .value("focus: normalized lens distance < 0.5, transition: < 1, context: >= 1; by output "
             "position of the cell, or by its texture position (*_by_texture)");
  j.key("inverted_cells_texture").value(d.inverted_in_texture);
  j.key("inverted_cells_output").value(d.inverted_in_output);
  j.key("max_context_displacement_mm").value(d.max_context_displacement);
  j.key("outside_voxels").value(m.resampling.outside_voxels);
  j.key("flattening_iterations").value(r.flattening.iterations);
  j.key("flattening_converged").value(r.flattening.converged);
  j.key("flattening_energies").begin_array();
  for (double e : r.flattening.energies)
    j.value(e);
  j.end_array();
  j.key("transfer_solver").value(L4::linear_solver_name(r.transfer_solve.solver));
  j.end_object();
  j.key("times_s").begin_object();
  if (mesh3) j.key("mesh_3").value(lm.statistics.seconds + lm.statistics.conversion_seconds);
  j.key("check").value(r.times.check);
  j.key("lift").value(r.times.lift);
  j.key("weights").value(r.times.weights);
  j.key("transfer").value(r.times.transfer);
  j.key("flatten").value(r.times.flatten);
  j.key("distortion").value(r.times.distortion);
  j.key("resample").value(m.resampling.seconds);
  j.end_object();
  j.key("outputs").begin_array();
  for (const std::string& w : written)
    j.value(w);
  j.value("report.json");
  j.end_array();
  j.end_object();
  L4::write_text_file_atomically(out("report.json"), j.str() + "\n");
  progress.stage("write", outdir + "/ (" + std::to_string(written.size()) + " files)");

  std::cout << std::fixed << std::setprecision(3) << "lens4d: " << input << " -> " << outdir
            << "/magnified." << ext << "\n  lens: centre voxel (" << vec3(c_vox) << "), radius "
            << lens.radius() << " mm, height " << m.result.lens_heights.at(0) << " mm, profile "
            << L4::profile_name(profile) << "\n  centre magnification "
            << d.lenses[0].centre_magnification << ", focus s1/s3 mean "
            << d.lenses[0].focus.distortion_mean << ", context s1/s3 mean "
            << d.context.distortion_mean << ", inverted cells " << d.inverted_in_texture
            << " (texture) / " << d.inverted_in_output << " (output), "
            << m.resampling.outside_voxels << " voxels outside\n";
  if (mesh3)
    std::cout << "  mesh: Mesh_3 of " << labels_path << ", " << lm.statistics.vertices
              << " vertices, " << lm.statistics.cells << " cells, " << lm.statistics.seconds
              << " s\n";
  for (std::size_t i = 0; i < ids.size(); ++i)
    std::cout << "  object label " << ids[i] << ": zoom " << object_zoom[i][3] << " (voxels x"
              << object_zoom[i][1] / object_zoom[i][0] << ")\n";
  return 0;
}

} // namespace

int lens4d_surface_main(const std::vector<std::string>& args); // lens4d_surface.cpp

int main(int argc, char** argv) {
  std::vector<std::string> args(argv + 1, argv + argc);
  try {
    if (args.empty()) return run_magnify({});
    const std::string cmd = args[0];
    const std::vector<std::string> rest(args.begin() + 1, args.end());
    if (cmd == "surface") return lens4d_surface_main(rest);
    if (cmd == "solid") return run_solid(rest); // solid textured models (lens4d_solid.cpp)
    if (cmd == "--help" || cmd == "-h" || cmd == "help") {
      std::cout << kHelp;
      return 0;
    }
    for (const std::string& a : rest)
      if (a == "--help" || a == "-h") {
        std::cout << kHelp;
        return 0;
      }
    if (cmd == "magnify") return run_magnify(rest);
    if (!cmd.empty() && cmd[0] == '-')
      return run_magnify(args); // `lens4d -o DIR`: magnify the default
    if (cmd == "apply") return run_apply(rest);
    if (cmd == "info") return run_info(rest);
    throw Usage_error("unknown command '" + cmd + "' (magnify, apply, info, solid, surface; see lens4d --help)");
  } catch (const Usage_error& e) {
    std::cerr << "lens4d: usage error: " << e.what() << "\n";
    return 2;
  } catch (const L4::Error& e) {
    std::cerr << "lens4d: error: " << e.what() << "\n";
    return 1;
  } catch (const std::exception& e) {
    std::cerr << "lens4d: error: " << e.what() << "\n";
    return 1;
  }
}
