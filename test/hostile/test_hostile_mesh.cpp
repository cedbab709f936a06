// Hostile-input rows of the mesh and the lens against the data (issue 14): a grid finer than the
// voxels, a Mesh_3 size past the memory budget, lenses that cannot magnify on the grid. Same
// harness and row form as test_hostile.cpp (hostile_support.h), its own inputs in mesh_in/.
#include "hostile_support.h"

#include <CGAL_Lens4D/IO/volume_io.h>
#include <CGAL_Lens4D/Volume_3.h>
#include <CGAL_Lens4D/volume_mesh.h>

#include <cmath>
#include <filesystem>
#include <string>
#include <vector>

namespace L4 = CGAL::Lens4D;

namespace {

using namespace hostile;

const std::string kV32 = "mesh_in/v32.nii";     // 32^3 float volume, 1 mm
const std::string kV16 = "mesh_in/v16.nii";     // 16^3
const std::string kLab16 = "mesh_in/lab16.nii"; // labels 3 (a ball) and 0 on the v16 grid
const std::string kV100 = "mesh_in/v100.nii";   // 100^3 uint8 (a big grid within the voxels)
const std::string kFlat = "mesh_in/flat.nii";   // 16^3 voxels of 1e-4 x 100 x 1 mm
const std::string kSlab = "mesh_in/slab.nii";   // 32 x 32 x 8 voxels, 1 mm
const std::string kLiver = LENS4D_LIVER_PATH;   // libcgal-demo: 438 x 353 x 165, 0.62 x 0.62 x 1.33

L4::Volume_3 ramp(int nx, int ny, int nz, std::array<double, 3> spacing, L4::Voxel_type t) {
  L4::Volume_3 v = L4::make_volume({{nx, ny, nz}}, spacing, Eigen::Vector3d(0, 0, 0), t, 0.0);
  if (t != L4::Voxel_type::FLOAT32) return v;
  for (int k = 0; k < nz; ++k)
    for (int j = 0; j < ny; ++j)
      for (int i = 0; i < nx; ++i)
        v(i, j, k) = 10 + i + 2 * j + 3 * k + 20 * ((i / 4 + j / 4 + k / 4) % 2);
  return v;
}

void make_mesh_inputs() {
  static bool done = false;
  if (done) return;
  done = true;
  fs::remove_all("mesh_in");
  fs::remove_all("mesh_rows");
  fs::create_directories("mesh_in");
  fs::create_directories("mesh_rows");
  const L4::Voxel_type f = L4::Voxel_type::FLOAT32;
  L4::write_volume(ramp(32, 32, 32, {{1, 1, 1}}, f), kV32);
  L4::write_volume(ramp(16, 16, 16, {{1, 1, 1}}, f), kV16);
  L4::write_volume(ramp(100, 100, 100, {{1, 1, 1}}, L4::Voxel_type::UINT8), kV100);
  L4::write_volume(ramp(16, 16, 16, {{1e-4, 100, 1}}, f), kFlat);
  L4::write_volume(ramp(32, 32, 8, {{1, 1, 1}}, f), kSlab);
  L4::Volume_3 lab = ramp(16, 16, 16, {{1, 1, 1}}, L4::Voxel_type::UINT8);
  for (int k = 0; k < 16; ++k)
    for (int j = 0; j < 16; ++j)
      for (int i = 0; i < 16; ++i)
        lab(i, j, k) =
            std::pow(i - 7.5, 2) + std::pow(j - 7.5, 2) + std::pow(k - 7.5, 2) < 16 ? 3 : 0;
  lab.is_label_image = true;
  L4::write_volume(lab, kLab16);
}

Args magnify(const std::string& input, const Args& options, const std::string& out) {
  Args a = {"magnify", input, "--no-pictures", "-q"};
  a.insert(a.end(), options.begin(), options.end());
  a.insert(a.end(), {"-o", out});
  return a;
}

// The cell count in "makes a mesh of about N cells".
double estimated_cells(const Result& r) {
  const std::string key = "makes a mesh of about ";
  const std::size_t at = r.err.find(key);
  return at == std::string::npos ? -1 : std::stod(r.err.substr(at + key.size()));
}

} // namespace

BOOST_AUTO_TEST_SUITE(hostile_inputs)

// The mesh the options ask for against the volume (cells no finer than a voxel) and the budget,
// the lenses against the grid: refused before any work, or accepted with a warning.
BOOST_AUTO_TEST_CASE(mesh_and_lens_against_the_data) {
  make_mesh_inputs();
  BOOST_TEST_REQUIRE(fs::exists(kLiver), kLiver << " is missing (Debian package libcgal-demo)");
  const std::string G = "mesh", o = "mesh_rows/out";
  Child_options small_memory;
  small_memory.memory_limit = 600L << 20;
  const std::vector<Row> rows = {
      // issue 14: ran > 300 s and took 11 GB (within the default budget of half the RAM)
      {G, "--mesh-resolution 150 on a 32^3 volume",
       magnify(kV32, {"--mesh-resolution", "150", "--radius-mm", "6"}, o), 2,
       "has 32 voxels along its longest axis (x, 31 mm), so at most max(40, 32) = 40 grid", o},
      {G, "--mesh-resolution 41 on a 32^3 volume",
       magnify(kV32, {"--mesh-resolution", "41", "--radius-mm", "6"}, o), 2,
       "--mesh-resolution 41 asks for grid cells smaller than a voxel", o},
      {G, "the default resolution on a 16^3 volume is accepted",
       magnify(kV16, {"--radius-mm", "5"}, "mesh_rows/default16"), 0, "", "mesh_rows/default16",
       Expect::WRITTEN},
      {G, "one grid vertex per voxel on a 32^3 volume is accepted",
       magnify(kV32, {"--mesh-resolution", "32", "--radius-mm", "6"}, "mesh_rows/one_per_voxel"), 0,
       "", "mesh_rows/one_per_voxel", Expect::WRITTEN},
      // within the voxels and the budget given, not within the process's 600 MB
      {G,
       "out of memory names the stage",
       magnify(kV100, {"--mesh-resolution", "100", "--radius-mm", "20", "--max-memory", "16G"}, o),
       1,
       "out of memory while",
       o,
       Expect::NOTHING_WRITTEN,
       {},
       small_memory},
      {G, "--mesh-size below 4 voxel spacings",
       magnify(kV16, {"--mesh", "mesh3", "--labels", kLab16, "--mesh-size", "3"}, o), 2,
       "mm is below 4 voxel spacings", o},
      // issue 14: timed out; it finishes (2.03 M cells, 1.66 GB, 192 s of processor time) but
      // not within 512 MB. The estimate before meshing is within 2% of Mesh_3's count.
      {G,
       "liver at the smallest --mesh-size over --max-memory 512M",
       magnify(
           kLiver,
           {"--mesh", "mesh3", "--labels", kLiver, "--mesh-size", "3.2", "--max-memory", "512M"},
           o),
       1,
       "cells that needs about",
       o,
       Expect::NOTHING_WRITTEN,
       {},
       {},
       [](const Result& r) {
         BOOST_TEST(std::abs(estimated_cells(r) / 2030924 - 1) < 0.02, r.err);
       }},
      // issue 14: exited 0 with zoom 1.000: the grid is 2 x 40 x 2, every vertex on the boundary
      {G, "lens on a volume of 1e-4 x 100 x 1 mm voxels", magnify(kFlat, {"--radius-mm", "200"}, o),
       2, "holds no vertex of the 2 x 40 x 2 grid that is free to move", o},
      {G, "lens at a corner holding no free grid vertex",
       magnify(kV32,
               {"--radius-mm", "1", "--centre-voxel", "0.2,0.2,0.2", "--mesh-resolution", "32"}, o),
       2, "give a larger radius or move the centre", o},
      // exited 0 with zoom 1.000: every Mesh_3 vertex within 4 mm of the corner is on the box
      {G, "lens at a corner holding no free Mesh_3 vertex",
       magnify(kV16,
               {"--mesh", "mesh3", "--labels", kLab16, "--mesh-size", "4", "--radius-mm", "4",
                "--centre-voxel", "0.5,0.5,0.5"},
               o),
       2, "holds no vertex of the Mesh_3 mesh (352 vertices) that is free to move", o},
      // it still magnifies (centre zoom 1.59 against 1.90 for the same lens in 32^3): a warning
      {G, "lens covering a slab along z is written with a warning",
       magnify(kSlab, {"--radius-mm", "6"}, "mesh_rows/slab"), 0,
       "covers the whole volume along z (7 mm)", "mesh_rows/slab", Expect::WRITTEN},
  };
  for (const Row& r : rows)
    run_row(r);
  BOOST_TEST_MESSAGE("mesh and lens rows: " << rows.size());
}

// The grid the checks reason about without making it (volume_mesh_grid_size, vertex i of axis a
// at voxel coordinate i (dims - 1) / (n - 1), free iff 0 < i < n - 1) is the grid
// make_volume_mesh makes, with its boundary flags.
BOOST_AUTO_TEST_CASE(checked_grid_is_the_mesh) {
  const L4::Voxel_type f = L4::Voxel_type::FLOAT32;
  struct Case {
    L4::Volume_3 v;
    int resolution;
  };
  const std::vector<Case> cases = {{ramp(16, 16, 16, {{1e-4, 100, 1}}, f), 40},
                                   {ramp(32, 32, 8, {{1, 1, 1}}, f), 40},
                                   {ramp(32, 32, 32, {{1, 1, 1}}, f), 32},
                                   {ramp(20, 12, 9, {{0.5, 1, 2.5}}, f), 17}};
  for (const Case& c : cases) {
    const std::array<int, 3> n = L4::volume_mesh_grid_size(c.v, c.resolution);
    const L4::Tetrahedral_mesh_3 m =
        L4::make_volume_mesh(c.v, CGAL::Lens4D::parameters::mesh_resolution(c.resolution));
    BOOST_TEST_REQUIRE(m.points.size() == std::size_t(n[0]) * n[1] * n[2]);
    BOOST_TEST_REQUIRE(m.has_boundary_flags());
    std::size_t free = 0, agree = 0;
    for (std::size_t p = 0; p < m.points.size(); ++p) {
      const Eigen::Vector3d x = c.v.voxel_of_world(m.points[p]);
      bool inside = true, on_grid = true;
      for (int a = 0; a < 3; ++a) {
        const double i = x[a] * (n[a] - 1) / (c.v.dims[a] - 1);
        on_grid = on_grid && std::abs(i - std::round(i)) < 1e-6;
        inside = inside && std::round(i) > 0 && std::round(i) < n[a] - 1;
      }
      free += inside;
      agree += on_grid && inside == !m.is_boundary[p];
    }
    BOOST_TEST(free == std::size_t(n[0] - 2) * (n[1] - 2) * (n[2] - 2));
    BOOST_TEST(agree == m.points.size());
  }
  BOOST_TEST((L4::volume_mesh_grid_size(cases[0].v, 40) == std::array<int, 3>{{2, 40, 2}}));
}

BOOST_AUTO_TEST_SUITE_END()
