// Benchmark of the volume path: resampling through the deformed mesh next to a
// plain trilinear copy of the same volume in the same run (the sampling work without the point
// location), for ch2 (7.1 M voxels) and a 256^3 synthetic volume; and the stages of a
// magnify_volume run on ch2 with its peak memory.
//
// usage: bench_volume [--quick | --resampling]   (--quick: a 64^3 synthetic volume only;
//        --resampling: the resampling rows only, without the magnify_volume stages)
#include <CGAL_Lens4D/volume_lens.h>

#include <sys/resource.h>
#include <time.h>
#ifdef __GLIBC__
#include <malloc.h>
#endif

#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <thread>

namespace L4 = CGAL::Lens4D;
namespace P = CGAL::Lens4D::parameters;

namespace {

double seconds_since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

// CPU time of this thread (s): on a machine shared with other jobs it moves much less than the
// wall clock, and the ratio of two such times in one run is what is compared.
double thread_cpu_seconds() {
  timespec t;
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
  return double(t.tv_sec) + 1e-9 * double(t.tv_nsec);
}

double peak_rss_mb() {
  rusage u;
  getrusage(RUSAGE_SELF, &u);
  return double(u.ru_maxrss) / 1024.0;
}

// The baseline: every voxel sampled trilinearly at its own centre shifted by a fixed sub-voxel
// offset, with the same clamping as the resampler.
double plain_trilinear_copy(const L4::Volume_3& v, L4::Volume_3& out) {
  const double t0 = thread_cpu_seconds();
  const int nx = v.dims[0], ny = v.dims[1], nz = v.dims[2];
  const std::size_t sy = std::size_t(nx), sz = std::size_t(nx) * ny;
  const double* src = v.data.data();
  out.data.resize(v.data.size());
  for (int k = 0; k < nz; ++k)
    for (int j = 0; j < ny; ++j)
      for (int i = 0; i < nx; ++i) {
        const double x = std::min(nx - 1.0, i + 0.3), y = std::min(ny - 1.0, j + 0.2),
                     z = std::min(nz - 1.0, k + 0.1);
        const int a = std::min(nx - 2, int(x)), b = std::min(ny - 2, int(y)),
                  c = std::min(nz - 2, int(z));
        const double fx = x - a, fy = y - b, fz = z - c;
        const std::size_t o = std::size_t(a) + sy * b + sz * c;
        auto lerp = [](double p, double q, double f) { return (1 - f) * p + f * q; };
        const double c0 =
            lerp(lerp(src[o], src[o + 1], fx), lerp(src[o + sy], src[o + sy + 1], fx), fy);
        const double c1 = lerp(lerp(src[o + sz], src[o + sz + 1], fx),
                               lerp(src[o + sz + sy], src[o + sz + sy + 1], fx), fy);
        out.data[std::size_t(i) + sy * j + sz * k] = lerp(c0, c1, fz);
      }
  return thread_cpu_seconds() - t0;
}

// Best of 5 of the resampling and of the copy: wall clock with the rasterizer's default threads
// (the copy is single-threaded), and thread CPU time with the rasterizer on one thread.
void resampling_row(const char* name, const L4::Volume_3& v, const L4::Lens_set_3& lens) {
  const L4::Volume_magnification m = L4::magnify_volume(v, lens);
  double wall_resample = 1e9, wall_copy = 1e9, cpu_resample = 1e9, cpu_copy = 1e9;
  L4::Volume_3 copy = v;
  const auto resample = [&] {
    L4::resample_volume(v, m.deformation,
                        P::interpolation(L4::Interpolation::TRILINEAR).background_value(0.0));
  };
  for (int rep = 0; rep < 5; ++rep) {
    auto t0 = std::chrono::steady_clock::now();
    resample();
    wall_resample = std::min(wall_resample, seconds_since(t0));
    t0 = std::chrono::steady_clock::now();
    plain_trilinear_copy(v, copy);
    wall_copy = std::min(wall_copy, seconds_since(t0));
    L4::internal::set_maximum_volume_threads(1);
    const double c0 = thread_cpu_seconds();
    resample();
    cpu_resample = std::min(cpu_resample, thread_cpu_seconds() - c0);
    L4::internal::set_maximum_volume_threads(0);
    cpu_copy = std::min(cpu_copy, plain_trilinear_copy(v, copy));
  }
  std::printf("%-18s %9zu %7zu %8.3f %8.3f %6.2fx %8.3f %8.3f %6.2fx %7zu %6.0fMB\n", name,
              v.number_of_voxels(), m.deformation.cells.size(), wall_resample, wall_copy,
              wall_resample / wall_copy, cpu_resample, cpu_copy, cpu_resample / cpu_copy,
              m.resampling.outside_voxels, peak_rss_mb());
}

L4::Volume_3 synthetic(int n) {
  L4::Volume_3 v = L4::make_volume({{n, n, n}}, {{1.0, 1.0, 1.0}}, Eigen::Vector3d::Zero(),
                                   L4::Voxel_type::FLOAT32);
  for (int k = 0; k < n; ++k)
    for (int j = 0; j < n; ++j)
      for (int i = 0; i < n; ++i)
        v(i, j, k) = std::sin(0.3 * i) * std::cos(0.2 * j) + 0.01 * k;
  return v;
}

} // namespace

int main(int argc, char** argv) {
#ifdef __GLIBC__
  // as lens4d magnify: freed volumes are reused from the heap, not page-faulted again (the copy
  // below writes into a buffer it already has; the resampler makes a new output each time)
  mallopt(M_MMAP_MAX, 0);
  mallopt(M_TRIM_THRESHOLD, 1 << 30);
#endif
  const bool quick = argc > 1 && std::strcmp(argv[1], "--quick") == 0;
  const bool resampling_only = argc > 1 && std::strcmp(argv[1], "--resampling") == 0;
  try {
    std::printf("== Resampling through the deformed mesh vs a plain trilinear copy (best of 5; "
                "wall s with the rasterizer's %u hardware threads, thread CPU s on one) ==\n",
                std::thread::hardware_concurrency());
    std::printf("%-18s %9s %7s %8s %8s %7s %8s %8s %7s %7s %8s\n", "volume", "voxels", "cells",
                "resample", "copy", "ratio", "1-thread", "copy", "ratio", "outside", "peakRSS");
    if (quick) {
      const L4::Volume_3 s = synthetic(64);
      resampling_row("synthetic 64^3", s, L4::Sphere_lens_3({32, 32, 32}, 15));
      return 0;
    }
    const char* ch2_path = "/usr/share/mricron/templates/ch2.nii.gz";
    if (!std::ifstream(ch2_path)) {
      std::fprintf(stderr, "bench_volume: %s is missing (Debian package mricron-data)\n", ch2_path);
      return 1;
    }
    const L4::Volume_3 ch2 = L4::read_volume(ch2_path);
    const L4::Sphere_lens_3 ch2_lens = L4::sphere_lens_in_voxels(ch2, {91, 116, 82}, 30);
    resampling_row("ch2 181x217x181", ch2, ch2_lens);
    {
      const L4::Volume_3 s = synthetic(256);
      resampling_row("synthetic 256^3", s, L4::Sphere_lens_3({128, 128, 128}, 50));
    }
    if (resampling_only) return 0;

    std::printf(
        "\n== magnify_volume on ch2, default settings (mesh resolution 40, cut Gaussian w = 1, H "
        "= r = 30 mm) ==\n");
    const auto t0 = std::chrono::steady_clock::now();
    const L4::Volume_3 v = L4::read_volume(ch2_path);
    const double t_read = seconds_since(t0);
    const L4::Volume_magnification m = L4::magnify_volume(v, ch2_lens);
    const L4::Stage_times& t = m.result.times;
    std::printf("read %.3f  mesh+check %.3f  lift %.3f  weights %.3f  transfer %.3f  flatten %.3f  "
                "distortion %.3f  "
                "resample %.3f  (s)\n",
                t_read, t.check, t.lift, t.weights, t.transfer, t.flatten, t.distortion,
                m.resampling.seconds);
    std::printf("mesh %zu vertices, %zu cells; %d flattening iterations; centre zoom %.3f; peak "
                "RSS %.0f MB\n",
                m.mesh.number_of_vertices(), m.mesh.number_of_cells(),
                m.result.flattening.iterations, m.result.centre_magnification(), peak_rss_mb());
  } catch (const std::exception& e) {
    std::fprintf(stderr, "bench_volume: %s\n", e.what());
    return 1;
  }
  return 0;
}
