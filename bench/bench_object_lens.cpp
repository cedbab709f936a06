// Object lenses on synthetic objects (issue 13 item 1): the synthetic ellipsoid (semi-axes 12, 6,
// 6 voxels) and the bent tube, each lens's height searched until the object's voxels grow x2; the
// object's moment-ellipsoid axis ratios and spread, its cells' s1/s3, the 6-voxel shell's growth.
//
// usage: bench_object_lens [--object ellipsoid|tube] [--resolution N] [--lenses L,...]
//   L: skeleton | sphere | gaugeK/B/M/A (Object_lens_3) | shapeK/BETA/M/B (Object_lens_3 in its
//   shape-keeping mode, height exponent BETA, default 1) | calK/BETA/ITERATIONS/SLOPE/W0/W1/W2 (the
//   shape-keeping mode with its per-axis calibration, a row per run) | offsetW/M/H
//   (Object_offset_lens_3: band width W, core margin M, H = 1: harmonic band coordinate)
#include <CGAL_Lens4D/Object_lens_3.h>
#include <CGAL_Lens4D/Skeleton_lens_3.h>
#include <CGAL_Lens4D/region_magnification.h>
#include <CGAL_Lens4D/volume_lens.h>

#include <cmath>
#include <cstdio>
#include <memory>
#include <string>
#include <vector>

namespace L4 = CGAL::Lens4D;
namespace P = CGAL::Lens4D::parameters;

namespace {

template <typename F>
L4::Volume_3 label_volume(const std::array<int, 3>& dims, F inside) {
  L4::Volume_3 v = L4::make_volume(dims, {{1.0, 1.0, 1.0}}, Eigen::Vector3d(0, 0, 0),
                                   L4::Voxel_type::UINT8, 0.0);
  v.is_label_image = true;
  for (int k = 0; k < dims[2]; ++k)
    for (int j = 0; j < dims[1]; ++j)
      for (int i = 0; i < dims[0]; ++i)
        v(i, j, k) = inside(Eigen::Vector3d(i, j, k)) ? 1.0 : 0.0;
  return v;
}

L4::Volume_3 make_object(const std::string& name) {
  if (name == "tube") {
    const double R = 20, r = 5;
    return label_volume({{56, 56, 32}}, [&](const Eigen::Vector3d& p) {
      const double a = std::min(M_PI / 2, std::max(0.0, std::atan2(p[1] - 12, p[0] - 12)));
      return p[0] >= 12 && p[1] >= 12 &&
             (p - Eigen::Vector3d(12 + R * std::cos(a), 12 + R * std::sin(a), 16)).norm() <= r;
    });
  }
  return label_volume({{64, 48, 48}}, [](const Eigen::Vector3d& p) {
    const Eigen::Vector3d q = p - Eigen::Vector3d(32, 24, 24);
    return std::pow(q[0] / 12, 2) + std::pow(q[1] / 6, 2) + std::pow(q[2] / 6, 2) <= 1;
  });
}

struct Row {
  double height = 0, ratio = 0, shell = 0, context = 0;
  int evaluations = 0;
  L4::Object_shape_change shape;
  L4::Object_cell_distortion cells;
  std::size_t inverted = 0;
};

Row grow(const L4::Volume_3& labels, const L4::Tetrahedral_mesh_3& mesh, const L4::Lens_set_3& lens,
         double target) {
  const L4::Object_moments before = L4::measure_object_moments(labels, {1});
  Row g;
  L4::Volume_magnification last;
  try {
    g.height = L4::search_lens_height(
        [&](double h) {
          last = L4::magnify_volume(labels, mesh, lens,
                                    P::lens_profile(L4::Lens_profile::PLATEAU)
                                        .lens_height(h)
                                        .interpolation(L4::Interpolation::NEAREST));
          g.shape = L4::object_shape_change(before, L4::measure_object_moments(last.output, {1}));
          return g.shape.volume_ratio;
        },
        target, lens[0].lens->radius(), 0.01, 16, &g.evaluations, &g.ratio);
  } catch (const L4::Error& e) {
    std::printf("  (search: %s)\n", e.what());
  }
  g.cells = L4::measure_object_cell_distortion(last.deformation, labels, {1});
  g.inverted =
      last.result.distortion.inverted_in_output + last.result.distortion.inverted_in_texture;
  g.context = last.result.distortion.context.distortion_mean;
  // the shell: voxels within 6 voxels of the object, not in it (distance to the object's voxels)
  std::vector<Eigen::Vector3d> in;
  for (int k = 0; k < labels.dims[2]; ++k)
    for (int j = 0; j < labels.dims[1]; ++j)
      for (int i = 0; i < labels.dims[0]; ++i)
        if (labels(i, j, k) == 1) in.push_back(labels.world_of_voxel(i, j, k));
  g.shell = L4::measure_region_magnification(last.deformation, [&](const L4::Point_3& p) {
              const Eigen::Vector3d u = labels.voxel_of_world(p);
              const int i = int(std::lround(u[0])), j = int(std::lround(u[1])),
                        k = int(std::lround(u[2]));
              if (i < 0 || j < 0 || k < 0 || i >= labels.dims[0] || j >= labels.dims[1] ||
                  k >= labels.dims[2] || labels(i, j, k) == 1)
                return false;
              for (const auto& q : in)
                if ((q - p).squaredNorm() < 36.0) return true;
              return false;
            }).volume_ratio();
  return g;
}

std::shared_ptr<const L4::Lens_3> make_lens(const L4::Volume_3& v, const std::string& name) {
  if (name == "skeleton")
    return std::make_shared<L4::Skeleton_lens_3>(make_skeleton_lens(v, {1}).lens);
  if (name == "sphere") {
    const L4::Object_moments m = L4::measure_object_moments(v, {1});
    double r = 0;
    for (int k = 0; k < v.dims[2]; ++k)
      for (int j = 0; j < v.dims[1]; ++j)
        for (int i = 0; i < v.dims[0]; ++i)
          if (v(i, j, k) == 1) r = std::max(r, (v.world_of_voxel(i, j, k) - m.centroid).norm());
    return std::make_shared<L4::Sphere_lens_3>(m.centroid, r + 1.0);
  }
  double k = 2.0, b = 0.0, m = 0.0, a = 0.0;
  if (name.rfind("offset", 0) == 0) { // offsetW/M/H: Object_offset_lens_3
    double w = 6.0;
    int harmonic = 0;
    std::sscanf(name.c_str() + 6, "%lf/%lf/%d", &w, &m, &harmonic);
    return std::make_shared<L4::Object_offset_lens_3>(v, std::vector<int>{1}, w, 0.5, m,
                                                      harmonic != 0);
  }
  if (name.rfind("shape", 0) == 0) { // shapeK/BETA/M/B: Object_lens_3's shape-keeping mode
    double beta = 1.0;
    std::sscanf(name.c_str() + 5, "%lf/%lf/%lf/%lf", &k, &beta, &m, &b);
    return std::make_shared<L4::Object_lens_3>(v, std::vector<int>{1}, k, 0.5, 33, "", b, m, 0.0,
                                               beta);
  }
  std::sscanf(name.c_str() + 5, "%lf/%lf/%lf/%lf", &k, &b, &m, &a);
  return std::make_shared<L4::Object_lens_3>(v, std::vector<int>{1}, k, 0.5, 33, "", b, m, a);
}

std::vector<std::string> split(const char* s) {
  std::vector<std::string> items(1);
  for (; *s; ++s)
    if (*s == ',')
      items.emplace_back();
    else
      items.back() += *s;
  return items;
}

} // namespace

int main(int argc, char** argv) {
  std::string object = "ellipsoid";
  int resolution = 40;
  std::vector<std::string> lenses = {"skeleton", "sphere", "gauge2"};
  for (int a = 1; a + 1 < argc; a += 2) {
    const std::string arg = argv[a];
    if (arg == "--object") object = argv[a + 1];
    if (arg == "--resolution") resolution = std::atoi(argv[a + 1]);
    if (arg == "--lenses") lenses = split(argv[a + 1]);
  }
  try {
    const L4::Volume_3 v = make_object(object);
    const L4::Tetrahedral_mesh_3 mesh = L4::make_volume_mesh(v, P::mesh_resolution(resolution));
    std::printf("%s, mesh resolution %d, object voxels x2 (plateau 0.5, searched height)\n",
                object.c_str(), resolution);
    std::printf("%-22s %7s %6s %6s %6s %6s %7s %7s %7s %7s %4s %3s\n", "lens", "H", "obj.v", "ax1",
                "ax2", "ax3", "spread", "obj.mn", "shell", "ctx.mn", "inv", "ev");
    auto print = [](const std::string& name, const Row& r) {
      std::printf("%-22s %7.3f %6.3f %6.3f %6.3f %6.3f %7.3f %7.3f %7.3f %7.3f %4zu %3d\n",
                  name.c_str(), r.height, r.ratio, r.shape.axis_ratios[0], r.shape.axis_ratios[1],
                  r.shape.axis_ratios[2], r.shape.spread, r.cells.mean, r.shell, r.context,
                  r.inverted, r.evaluations);
      std::fflush(stdout);
    };
    for (const std::string& name : lenses) {
      if (name.rfind("cal", 0) != 0) {
        print(name, grow(v, mesh, L4::Lens_set_3().add_shared(make_lens(v, name)), 2.0));
        continue;
      }
      // calK/BETA/ITERATIONS/SLOPE/W0/W1/W2: the shape-keeping mode with its per-axis calibration
      double k = 2.0, beta = 1.0, slope = 0.3;
      int iterations = 3;
      Eigen::Vector3d start = Eigen::Vector3d::Ones();
      std::sscanf(name.c_str() + 3, "%lf/%lf/%d/%lf/%lf/%lf/%lf", &k, &beta, &iterations, &slope,
                  &start[0], &start[1], &start[2]);
      const L4::Object_lens_3 shape(v, {1}, k, 0.5, 33, "", 0.0, 0.0, 0.0, beta);
      L4::calibrate_object_axis_weights(
          [&](const Eigen::Vector3d& w) {
            const Row r = grow(v, mesh, L4::Lens_set_3().add(shape.with_axis_weights(w)), 2.0);
            char label[64];
            std::snprintf(label, sizeof label, "cal %.3f/%.3f/%.3f", w[0], w[1], w[2]);
            print(label, r);
            return r.shape;
          },
          iterations, 1.01, slope, start);
    }
  } catch (const std::exception& e) {
    std::fprintf(stderr, "bench_object_lens: %s\n", e.what());
    return 1;
  }
  return 0;
}
