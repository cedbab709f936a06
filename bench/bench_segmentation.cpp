// Benchmark of the arbitrary-shape lens (single thread): boundary extraction, skeletonization,
// lens heights and the whole pipeline for the left hippocampus of ch2 (aal label 37), and the
// zoom it gives next to a sphere lens enclosing the same object at the same relative strength,
// which spends its zoom on the surroundings. Also the Mesh_3 mesh of CGAL's liver.inr.gz.
//
// usage: bench_segmentation [LIVER.inr.gz]
#include <CGAL_Lens4D/Skeleton_lens_3.h>
#include <CGAL_Lens4D/segmentation.h>
#include <CGAL_Lens4D/volume_lens.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <fstream>

namespace L4 = CGAL::Lens4D;
namespace P = CGAL::Lens4D::parameters;

namespace {

double seconds_since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

// Zoom of the object, of the 10 mm shell around it, and of everything else, for one lens.
double compare_row(const char* name, const L4::Volume_3& ch2, const L4::Volume_3& aal,
                   const L4::Lens_set_3& lens, double relative_height, double build_seconds,
                   bool print = true) {
  const auto t0 = std::chrono::steady_clock::now();
  const L4::Volume_magnification m =
      L4::magnify_volume(ch2, lens,
                         P::lens_profile(L4::Lens_profile::PLATEAU)
                             .lens_height(relative_height * lens[0].lens->radius()));
  const double t = seconds_since(t0);
  const L4::Volume_3 lab =
      L4::resample_volume(aal, m.deformation, P::interpolation(L4::Interpolation::NEAREST));
  const std::size_t before = L4::count_label_voxels(aal, {37}),
                    after = L4::count_label_voxels(lab, {37});
  // the shell: voxels within 10 mm of the object, not in it (distance by a box search on the mask)
  std::vector<char> object(aal.data.size());
  for (std::size_t i = 0; i < aal.data.size(); ++i)
    object[i] = aal.data[i] == 37;
  const L4::Region_magnification obj = L4::measure_object_magnification(m.deformation, aal, {37});
  std::vector<L4::Point_3> object_points;
  for (int k = 0; k < aal.dims[2]; ++k)
    for (int j = 0; j < aal.dims[1]; ++j)
      for (int i = 0; i < aal.dims[0]; ++i)
        if (object[aal.index(i, j, k)]) object_points.push_back(aal.world_of_voxel(i, j, k));
  L4::Point_3 lo = object_points[0], hi = object_points[0];
  for (const auto& p : object_points) {
    lo = lo.cwiseMin(p);
    hi = hi.cwiseMax(p);
  }
  const L4::Region_magnification shell =
      L4::measure_region_magnification(m.deformation, [&](const L4::Point_3& p) {
        if ((p - lo).minCoeff() < -10 || (hi - p).minCoeff() < -10) return false;
        const Eigen::Vector3d u = aal.voxel_of_world(p);
        const int i = int(std::lround(u[0])), j = int(std::lround(u[1])),
                  k = int(std::lround(u[2]));
        if (i >= 0 && j >= 0 && k >= 0 && i < aal.dims[0] && j < aal.dims[1] && k < aal.dims[2] &&
            object[aal.index(i, j, k)])
          return false;
        for (const auto& q : object_points)
          if ((q - p).squaredNorm() < 100.0) return true;
        return false;
      });
  const L4::Distortion_report& d = m.result.distortion;
  if (!print) return double(after) / double(before);
  std::printf("%-26s %7.2f %8.3f %8.3f %9.3f %9.3f %8.3f %8.3f %6zu %7.2f %7.2f\n", name,
              lens[0].lens->radius(), double(after) / double(before), obj.linear(),
              shell.volume_ratio(), shell.linear(), d.context.distortion_mean,
              d.lenses[0].focus.distortion_mean, d.inverted_in_output + d.inverted_in_texture,
              build_seconds, t);
  return double(after) / double(before);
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

    std::printf("== Left hippocampus (aal 37) on ch2: skeleton lens ==\n");
    const auto t0 = std::chrono::steady_clock::now();
    const L4::Skeleton_lens_result sk = L4::make_skeleton_lens(aal, {37});
    const double t_lens = seconds_since(t0);
    const auto& st = sk.statistics;
    const L4::Tetrahedral_mesh_3 mesh = L4::make_volume_mesh(ch2, P::mesh_resolution(40));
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

    std::printf("\n== Same object, same profile (plateau) and relative height 1.5: skeleton lens "
                "vs enclosing sphere ==\n");
    std::printf("%-26s %7s %8s %8s %9s %9s %8s %8s %6s %7s %7s\n", "lens", "r/d_m", "obj.vol",
                "obj.lin", "shell.vol", "shell.lin", "ctx.mn", "foc.mn", "inv", "lens s", "pipe s");
    const double target =
        compare_row("skeleton lens", ch2, aal, L4::Lens_set_3(sk.lens), 1.5, t_lens);
    // the sphere enclosing the object: centroid and the largest distance of an object voxel
    L4::Point_3 c = L4::Point_3::Zero();
    std::size_t n = 0;
    for (int k = 0; k < aal.dims[2]; ++k)
      for (int j = 0; j < aal.dims[1]; ++j)
        for (int i = 0; i < aal.dims[0]; ++i)
          if (aal(i, j, k) == 37) {
            c += aal.world_of_voxel(i, j, k);
            ++n;
          }
    c /= double(n);
    double r = 0;
    for (int k = 0; k < aal.dims[2]; ++k)
      for (int j = 0; j < aal.dims[1]; ++j)
        for (int i = 0; i < aal.dims[0]; ++i)
          if (aal(i, j, k) == 37) r = std::max(r, (aal.world_of_voxel(i, j, k) - c).norm());
    const L4::Lens_set_3 sphere(L4::Sphere_lens_3(c, r + 1.0));
    compare_row("enclosing sphere, same H/r", ch2, aal, sphere, 1.5, 0.0);
    // the sphere's height for the same object growth (bisection on H / r)
    double lo = 0.0, hi = 1.5;
    for (int it = 0; it < 12; ++it) {
      const double mid = 0.5 * (lo + hi);
      const double g = compare_row("", ch2, aal, sphere, mid, 0.0, false);
      if (std::abs(g / target - 1.0) < 0.02) {
        lo = hi = mid;
        break;
      }
      (g < target ? lo : hi) = mid;
    }
    compare_row("enclosing sphere, same obj", ch2, aal, sphere, 0.5 * (lo + hi), 0.0);
    std::printf("(obj: object voxels after / before, and the mesh-integrated linear zoom of the "
                "object; shell: the 10 mm\n"
                " around the object, volume ratio and linear zoom; ctx/foc: s1/s3 means; inv: "
                "inverted cells)\n");

    if (argc > 1) {
      std::printf("\n== Mesh_3 mesh of %s ==\n", argv[1]);
      const L4::Volume_3 liver = L4::read_volume(argv[1]);
      const L4::Labeled_tetrahedral_mesh lm = L4::make_labeled_tetrahedral_mesh(liver);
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
