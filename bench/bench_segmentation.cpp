// Benchmark of the arbitrary-shape lenses (single thread): boundary extraction, skeletonization,
// lens heights and the whole pipeline for the left hippocampus of ch2 (aal label 37); then, for
// both hippocampi (aal 37, 38), the object table: the skeleton lens, the enclosing sphere and the
// object (gauge) lens at the same object growth (voxels x2), with the shape of the object after
// (moment ellipsoid axis ratios), its cells' distortion and the spill on the 10 mm shell. Also
// the Mesh_3 mesh of CGAL's liver.inr.gz.
//
// usage: bench_segmentation [--ids 37,38] [--lenses skeleton,sphere,gauge2,simoffset12]
//        [--resolution 40] [--png PREFIX]
//        [LIVER.inr.gz]
#include <CGAL_Lens4D/IO/pictures.h>
#include <CGAL_Lens4D/Object_lens_3.h>
#include <CGAL_Lens4D/Skeleton_lens_3.h>
#include <CGAL_Lens4D/region_magnification.h>
#include <CGAL_Lens4D/segmentation.h>
#include <CGAL_Lens4D/volume_lens.h>

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <memory>
#include <string>
#include <vector>

namespace L4 = CGAL::Lens4D;
namespace P = CGAL::Lens4D::parameters;

namespace {

double seconds_since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

// One object of aal: its moments and the mask of its 10 mm shell (voxels within 10 mm of it,
// not in it).
struct Object_setup {
  int id = 0;
  L4::Object_moments before;
  std::vector<char> object, shell;
};

Object_setup object_setup(const L4::Volume_3& aal, int id) {
  Object_setup o;
  o.id = id;
  o.before = L4::measure_object_moments(aal, {id});
  o.object.assign(aal.data.size(), 0);
  o.shell.assign(aal.data.size(), 0);
  std::vector<std::array<int, 3>> pts;
  std::array<int, 3> lo{{1 << 30, 1 << 30, 1 << 30}}, hi{{-1, -1, -1}};
  for (int k = 0; k < aal.dims[2]; ++k)
    for (int j = 0; j < aal.dims[1]; ++j)
      for (int i = 0; i < aal.dims[0]; ++i)
        if (aal(i, j, k) == id) {
          o.object[aal.index(i, j, k)] = 1;
          pts.push_back({{i, j, k}});
          const int c[3] = {i, j, k};
          for (int a = 0; a < 3; ++a) {
            lo[a] = std::min(lo[a], c[a]);
            hi[a] = std::max(hi[a], c[a]);
          }
        }
  const int m = int(std::ceil(10.0 / std::min({aal.spacing[0], aal.spacing[1], aal.spacing[2]})));
  for (int k = std::max(0, lo[2] - m); k <= std::min(aal.dims[2] - 1, hi[2] + m); ++k)
    for (int j = std::max(0, lo[1] - m); j <= std::min(aal.dims[1] - 1, hi[1] + m); ++j)
      for (int i = std::max(0, lo[0] - m); i <= std::min(aal.dims[0] - 1, hi[0] + m); ++i) {
        const std::size_t x = aal.index(i, j, k);
        if (o.object[x]) continue;
        const L4::Point_3 p = aal.world_of_voxel(i, j, k);
        for (const auto& q : pts)
          if ((aal.world_of_voxel(q[0], q[1], q[2]) - p).squaredNorm() < 100.0) {
            o.shell[x] = 1;
            break;
          }
      }
  return o;
}

struct Row {
  double height = 0, voxel_ratio = 0, shell_ratio = 0, context_mean = 0;
  L4::Object_shape_change shape;
  L4::Object_cell_distortion cells;
  std::size_t inverted = 0;
  int evaluations = 0;
};

// The pipeline with the plateau profile at lens height H (mm), and the object's figures.
Row run(const L4::Volume_3& ch2, const L4::Volume_3& aal, const L4::Tetrahedral_mesh_3& mesh,
        const L4::Lens_set_3& lens, double height, const Object_setup& o) {
  const L4::Volume_magnification m = L4::magnify_volume(
      ch2, mesh, lens, P::lens_profile(L4::Lens_profile::PLATEAU).lens_height(height));
  const L4::Volume_3 lab =
      L4::resample_volume(aal, m.deformation, P::interpolation(L4::Interpolation::NEAREST));
  Row r;
  r.height = height;
  r.shape = L4::object_shape_change(o.before, L4::measure_object_moments(lab, {o.id}));
  r.voxel_ratio = r.shape.volume_ratio;
  r.cells = L4::measure_object_cell_distortion(m.deformation, aal, {o.id});
  auto mask_at = [&](const std::vector<char>& mask, const L4::Point_3& p) {
    const Eigen::Vector3d u = aal.voxel_of_world(p);
    const int i = int(std::lround(u[0])), j = int(std::lround(u[1])), k = int(std::lround(u[2]));
    return i >= 0 && j >= 0 && k >= 0 && i < aal.dims[0] && j < aal.dims[1] && k < aal.dims[2] &&
           mask[aal.index(i, j, k)];
  };
  r.shell_ratio = L4::measure_region_magnification(m.deformation, [&](const L4::Point_3& p) {
                    return mask_at(o.shell, p);
                  }).volume_ratio();
  r.context_mean = m.result.distortion.context.distortion_mean;
  r.inverted = m.result.distortion.inverted_in_output + m.result.distortion.inverted_in_texture;
  return r;
}

// The height at which the object's voxel count grows by `target` (within 1%).
Row at_object_growth(const L4::Volume_3& ch2, const L4::Volume_3& aal,
                     const L4::Tetrahedral_mesh_3& mesh, const L4::Lens_set_3& lens,
                     const Object_setup& o, double target) {
  Row best;
  int evaluations = 0;
  try {
    L4::search_lens_height(
        [&](double h) {
          best = run(ch2, aal, mesh, lens, h, o);
          return best.voxel_ratio;
        },
        target, lens[0].lens->radius(), 0.01, 14, &evaluations);
  } catch (const L4::Error& e) {
    std::printf("  (search: %s)\n", e.what());
  }
  best.evaluations = evaluations;
  return best;
}

void print_row(const char* name, const L4::Lens_3& lens, const Row& r) {
  std::printf("%-22s %6.2f %7.3f %6.3f %6.3f %6.3f %7.3f %7.3f %7.3f %9.3f %7.3f %5zu %3d\n", name,
              lens.radius(), r.height / lens.radius(), r.voxel_ratio, r.shape.axis_ratios[0],
              r.shape.axis_ratios[1], r.shape.axis_ratios[2], r.shape.spread, r.cells.mean,
              r.shell_ratio, r.context_mean, r.inverted, r.evaluations);
}

const char* png_prefix = nullptr; // --png PREFIX: pictures of the similarity rows

// PREFIX_aalID_NAME.png: the axial slice of the magnified ch2 through the object's centroid, the
// magnified object's outline in red, the input object's in green.
void write_object_picture(const L4::Volume_3& ch2, const L4::Volume_3& aal,
                          const L4::Tetrahedral_mesh_3& mesh, const L4::Lens_set_3& lens,
                          double height, const Object_setup& o, const std::string& name) {
  const auto np = P::lens_profile(L4::Lens_profile::PLATEAU).lens_height(height);
  const L4::Volume_magnification m = L4::magnify_volume(ch2, mesh, lens, np);
  const L4::Volume_3 lab =
      L4::resample_volume(aal, m.deformation, P::interpolation(L4::Interpolation::NEAREST));
  const int k = int(std::lround(ch2.voxel_of_world(o.before.centroid)[2]));
  const std::pair<double, double> w = L4::percentile_window(m.output);
  L4::Rgb_image img = L4::render_slice(m.output, 2, k, w.first, w.second);
  L4::draw_label_outline(img, aal, 2, k, {o.id}, L4::Rgb_colour{0, 200, 0});
  L4::draw_label_outline(img, lab, 2, k, {o.id}, L4::Rgb_colour{230, 0, 0});
  std::string file = std::string(png_prefix) + "_aal" + std::to_string(o.id) + "_" + name + ".png";
  std::replace(file.begin() + long(std::string(png_prefix).size()), file.end(), '/', '-');
  L4::write_png(L4::scale_picture(img, L4::readable_scale(m.output)), file);
  std::printf("  (picture %s, axial slice %d)\n", file.c_str(), k);
}

// The radius of the sphere about the object's centroid that holds its voxels (+ 1 mm).
double enclosing_radius(const L4::Volume_3& aal, const Object_setup& o) {
  double r = 0;
  for (int k = 0; k < aal.dims[2]; ++k)
    for (int j = 0; j < aal.dims[1]; ++j)
      for (int i = 0; i < aal.dims[0]; ++i)
        if (o.object[aal.index(i, j, k)])
          r = std::max(r, (aal.world_of_voxel(i, j, k) - o.before.centroid).norm());
  return r + 1.0;
}

// The similarity lens (issue 13): "simBASE[/RINGS[/HF[/C]]]", BASE the lift lens ("offsetW",
// "gaugeK", "skeleton", "sphere"), RINGS the rings of constrained cells (1), HF a factor on the
// lift's height (1), C 'f' (the flattened centre, default) or 'r' (the rest centroid). The lift's
// height is searched without the constraint to the object growth (its row is printed first), then
// the constrained run at HF times that height with the linear zoom cbrt(target) (the request: the
// constrained object's volume hardly depends on the height).
void similarity_rows(const L4::Volume_3& ch2, const L4::Volume_3& aal,
                     const L4::Tetrahedral_mesh_3& mesh, const Object_setup& o, double target,
                     const std::string& name) {
  const std::string spec = name.substr(3);
  const std::string base = spec.substr(0, spec.find('/'));
  int rings = 1;
  double hf = 1.0;
  char where = 'f';
  if (spec.find('/') != std::string::npos)
    std::sscanf(spec.c_str() + spec.find('/'), "/%d/%lf/%c", &rings, &hf, &where);
  std::shared_ptr<const L4::Lens_3> lift;
  if (base.rfind("offset", 0) == 0) {
    double w = 12.0;
    std::sscanf(base.c_str() + 6, "%lf", &w);
    lift = std::make_shared<L4::Object_offset_lens_3>(aal, std::vector<int>{o.id}, w);
  } else if (base.rfind("gauge", 0) == 0) { // gaugeK: the gauge lens of support scale K
    double k = 2.0;
    std::sscanf(base.c_str() + 5, "%lf", &k);
    lift = std::make_shared<L4::Object_lens_3>(aal, std::vector<int>{o.id}, k);
  } else if (base == "skeleton")
    lift = std::make_shared<L4::Skeleton_lens_3>(L4::make_skeleton_lens(aal, {o.id}).lens);
  else
    lift = std::make_shared<L4::Sphere_lens_3>(o.before.centroid, enclosing_radius(aal, o));
  L4::Lens_set_3 lift_set;
  lift_set.add_shared(lift);
  const Row free = at_object_growth(ch2, aal, mesh, lift_set, o, target);
  print_row(("(lift " + base + ")").c_str(), *lift, free);
  const L4::Object_similarity_lens_3 sim(aal, {o.id}, lift, std::cbrt(target), rings,
                                         where == 'r' ? L4::Similarity_centre::REST
                                                      : L4::Similarity_centre::FLATTENED);
  Row r = run(ch2, aal, mesh, sim, hf * free.height, o);
  r.evaluations = 1;
  print_row(name.c_str(), sim, r);
  if (png_prefix) write_object_picture(ch2, aal, mesh, sim, hf * free.height, o, name);
}

// The skeleton lens, the enclosing sphere and object (gauge) lenses of one object at the same
// object growth. `lenses`: "skeleton", "sphere" ("sphereS": S times the enclosing radius, e.g.
// sphere2: the plateau's flat top holds the object, a uniform zoom), "gaugeK", "gaugeK/B",
// "gaugeK/B/M" or "gaugeK/B/M/A" (support scale K, fall-off exponent B, core margin M mm, axial
// slope A), "shape", "shapeK/BETA/M/B" (the gauge lens's shape-keeping mode, height exponent BETA =
// 1), "cal", "calK/BETA/ITERATIONS/SLOPE/W0/W1/W2" (the shape-keeping mode with its per-axis
// calibration: every run's row, then the weights kept).
void object_table(const L4::Volume_3& ch2, const L4::Volume_3& aal,
                  const L4::Tetrahedral_mesh_3& mesh, int id, double target,
                  const std::vector<std::string>& lenses) {
  const Object_setup o = object_setup(aal, id);
  std::printf("\n== aal %d: object voxels x%.2f (plateau profile, fraction 0.5; searched height; "
              "%zu mesh vertices) ==\n",
              id, target, mesh.number_of_vertices());
  std::printf("moment semi-axes before: %.2f %.2f %.2f mm, %zu voxels\n", o.before.semi_axes[0],
              o.before.semi_axes[1], o.before.semi_axes[2], o.before.voxels);
  std::printf("%-22s %6s %7s %6s %6s %6s %7s %7s %7s %9s %7s %5s %3s\n", "lens", "r", "H/r",
              "obj.v", "ax1", "ax2", "ax3", "spread", "obj.mn", "shell.vol", "ctx.mn", "inv", "ev");
  for (const std::string& name : lenses) {
    if (name == "skeleton") {
      const L4::Skeleton_lens_result sk = L4::make_skeleton_lens(aal, {id});
      print_row("skeleton", sk.lens, at_object_growth(ch2, aal, mesh, sk.lens, o, target));
    } else if (name.rfind("sim", 0) == 0) {
      similarity_rows(ch2, aal, mesh, o, target, name);
    } else if (name.rfind("sphere", 0) == 0) { // sphereS: S times the enclosing radius
      double scale = 1.0;
      std::sscanf(name.c_str() + 6, "%lf", &scale);
      const L4::Sphere_lens_3 sphere(o.before.centroid, scale * enclosing_radius(aal, o));
      print_row(scale == 1.0 ? "enclosing sphere" : name.c_str(), sphere,
                at_object_growth(ch2, aal, mesh, sphere, o, target));
    } else if (name.rfind("shape", 0) == 0) { // the shape-keeping mode: shapeK/BETA/M/B
      double k = 2.0, beta = 1.0, m = 0.0, b = 0.0;
      std::sscanf(name.c_str() + 5, "%lf/%lf/%lf/%lf", &k, &beta, &m, &b);
      const L4::Object_lens_3 shape(aal, {id}, k, 0.5, 33, "", b, m, 0.0, beta);
      char label[64];
      std::snprintf(label, sizeof label, "shape k%.2g beta%.2g m%.2g b%.2g", k, beta, m, b);
      print_row(label, shape, at_object_growth(ch2, aal, mesh, shape, o, target));
    } else if (name.rfind("cal", 0) ==
               0) { // calK/BETA/ITERATIONS/SLOPE/W0/W1/W2: calibrated shape mode
      double k = 2.0, beta = 1.0, slope = 0.3;
      int iterations = 3;
      Eigen::Vector3d start = Eigen::Vector3d::Ones();
      std::sscanf(name.c_str() + 3, "%lf/%lf/%d/%lf/%lf/%lf/%lf", &k, &beta, &iterations, &slope,
                  &start[0], &start[1], &start[2]);
      const L4::Object_lens_3 shape(aal, {id}, k, 0.5, 33, "", 0.0, 0.0, 0.0, beta);
      std::vector<L4::Object_calibration_run> runs;
      std::vector<Row> rows;
      const Eigen::Vector3d w = L4::calibrate_object_axis_weights(
          [&](const Eigen::Vector3d& weights) {
            const auto t0 = std::chrono::steady_clock::now();
            const L4::Object_lens_3 lens = shape.with_axis_weights(weights);
            rows.push_back(at_object_growth(ch2, aal, mesh, lens, o, target));
            char label[64];
            std::snprintf(label, sizeof label, "cal w%.3f/%.3f/%.3f", weights[0], weights[1],
                          weights[2]);
            print_row(label, lens, rows.back());
            std::printf("  (%.1f s)\n", seconds_since(t0));
            std::fflush(stdout);
            return rows.back().shape;
          },
          iterations, 1.01, slope, start, &runs);
      std::printf("  calibrated k%.2g beta%.2g: weights %.3f %.3f %.3f (the run of least "
                  "spread)\n",
                  k, beta, w[0], w[1], w[2]);
    } else if (name.rfind("offset", 0) == 0 || name.rfind("ocal", 0) == 0) {
      // offsetW/M/H: the offset lens, width W mm; ocalW/M/ITERATIONS/SLOPE/W0/W1/W2: calibrated
      const bool cal = name[0] == 'o' && name[1] == 'c';
      double w = 10.0, m = 0.0, slope = 0.08;
      int harmonic = 0, iterations = 3;
      Eigen::Vector3d start = Eigen::Vector3d::Ones();
      if (cal)
        std::sscanf(name.c_str() + 4, "%lf/%lf/%d/%lf/%lf/%lf/%lf", &w, &m, &iterations, &slope,
                    &start[0], &start[1], &start[2]);
      else
        std::sscanf(name.c_str() + 6, "%lf/%lf/%d", &w, &m, &harmonic);
      const L4::Object_offset_lens_3 lens(aal, {id}, w, 0.5, m, harmonic != 0);
      char label[64];
      std::snprintf(label, sizeof label, "offset w%.3g m%.2g%s", w, m, harmonic ? " harm" : "");
      if (!cal)
        print_row(label, lens, at_object_growth(ch2, aal, mesh, lens, o, target));
      else
        L4::calibrate_object_axis_weights(
            [&](const Eigen::Vector3d& weights) {
              const auto t0 = std::chrono::steady_clock::now();
              const L4::Object_offset_lens_3 wl = lens.with_axis_weights(weights);
              const Row r = at_object_growth(ch2, aal, mesh, wl, o, target);
              std::snprintf(label, sizeof label, "ocal%.3g w%.2f/%.2f/%.2f", w, weights[0],
                            weights[1], weights[2]);
              print_row(label, wl, r);
              std::printf("  (%.1f s)\n", seconds_since(t0));
              std::fflush(stdout);
              return r.shape;
            },
            iterations, 1.01, slope, start);
    } else if (name.rfind("gauge", 0) == 0) {
      double k = 2.0, b = 0.0, m = 0.0, a = 0.0;
      std::sscanf(name.c_str() + 5, "%lf/%lf/%lf/%lf", &k, &b, &m, &a);
      const L4::Object_lens_3 gauge(aal, {id}, k, 0.5, 33, "", b, m, a);
      char label[64];
      std::snprintf(label, sizeof label, "gauge k%.2g b%.2g m%.2g a%.2g", k, b, m, a);
      print_row(label, gauge, at_object_growth(ch2, aal, mesh, gauge, o, target));
    }
    std::fflush(stdout);
  }
}

} // namespace

int main(int argc, char** argv) {
  try {
    const char* ch2_path = "/usr/share/mricron/templates/ch2.nii.gz";
    const char* aal_path = "/usr/share/mricron/templates/aal.nii.gz";
    if (!std::ifstream(ch2_path) || !std::ifstream(aal_path)) {
      std::fprintf(
          stderr,
          "bench_segmentation: ch2.nii.gz / aal.nii.gz missing (Debian package mricron-data)\n");
      return 1;
    }
    const L4::Volume_3 ch2 = L4::read_volume(ch2_path), aal = L4::read_volume(aal_path);
    // --ids A,B (37,38) and --lenses L,... (skeleton,sphere,gauge2): the object table's rows
    std::vector<int> ids = {37, 38};
    std::vector<std::string> lenses = {"skeleton", "sphere", "gauge2"};
    const char* liver = nullptr;
    int resolution = 40;
    for (int a = 1; a < argc; ++a) {
      const std::string arg = argv[a];
      if (arg == "--resolution" && a + 1 < argc)
        resolution = std::stoi(argv[++a]);
      else if (arg == "--png" && a + 1 < argc)
        png_prefix = argv[++a];
      else if ((arg == "--ids" || arg == "--lenses") && a + 1 < argc) {
        std::vector<std::string> items;
        std::string item;
        for (const char* c = argv[++a];; ++c) {
          if (*c == ',' || !*c) {
            items.push_back(item);
            item.clear();
            if (!*c) break;
          } else
            item += *c;
        }
        if (arg == "--lenses")
          lenses = items;
        else {
          ids.clear();
          for (const auto& i : items)
            ids.push_back(std::stoi(i));
        }
      } else
        liver = argv[a];
    }

    std::printf("== Left hippocampus (aal 37) on ch2: skeleton lens ==\n");
    const auto t0 = std::chrono::steady_clock::now();
    const L4::Skeleton_lens_result sk = L4::make_skeleton_lens(aal, {37});
    const double t_lens = seconds_since(t0);
    const auto& st = sk.statistics;
    const L4::Tetrahedral_mesh_3 mesh = L4::make_volume_mesh(ch2, P::mesh_resolution(resolution));
    const auto t1 = std::chrono::steady_clock::now();
    const std::vector<double> h =
        L4::compute_lens_heights(mesh.points, sk.lens, P::lens_profile(L4::Lens_profile::PLATEAU));
    const double t_heights = seconds_since(t1);
    std::printf("boundary %.3f s (%zu vertices, %zu faces, %zu components), skeleton %.3f s (%zu "
                "vertices, %zu "
                "polylines), lens total %.3f s, d_m %.2f mm, heights on %zu vertices %.4f s\n",
                st.boundary.seconds, st.boundary.vertices, st.boundary.faces,
                st.boundary.components, st.skeleton.seconds, st.skeleton.vertices,
                st.skeleton.polylines, t_lens, st.d_m, mesh.number_of_vertices(), t_heights);

    for (int id : ids)
      object_table(ch2, aal, mesh, id, 2.0, lenses);
    std::printf("(H/r: lens height over the lens radius; obj.v: object voxels after / before "
                "(label map resampled, nearest); ax1..3: the moment ellipsoid's semi-axes after / "
                "before, largest first; spread: max / min of them; obj.mn: s1/s3 mean over the "
                "cells whose input centroid is in the object; shell.vol: volume ratio of the "
                "10 mm shell around the object; ctx.mn: s1/s3 mean beyond the lens; inv: inverted "
                "cells; ev: pipeline runs of the height search)\n");

    if (liver) {
      std::printf("\n== Mesh_3 mesh of %s ==\n", liver);
      const L4::Volume_3 liver_volume = L4::read_volume(liver);
      const L4::Labeled_tetrahedral_mesh lm = L4::make_labeled_tetrahedral_mesh(liver_volume);
      std::printf("%zu vertices, %zu cells, %zu surface facets, labels", lm.statistics.vertices,
                  lm.statistics.cells, lm.statistics.facets);
      for (int l : lm.statistics.labels)
        std::printf(" %d", l);
      std::printf(", make_mesh_3 %.2f s, conversion %.2f s, %zu grid voxels in no cell\n",
                  lm.statistics.seconds, lm.statistics.conversion_seconds,
                  lm.statistics.outside_voxels);
    }
  } catch (const std::exception& e) {
    std::fprintf(stderr, "bench_segmentation: %s\n", e.what());
    return 1;
  }
  return 0;
}
