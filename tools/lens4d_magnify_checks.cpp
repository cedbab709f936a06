// lens4d magnify: the request checked against the data before any computation (issue 14).
#include "lens4d_magnify_checks.h"

#include <CGAL_Lens4D/IO/volume_io.h>
#include <CGAL_Lens4D/internal/options.h>
#include <CGAL_Lens4D/volume_mesh.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <iostream>
#include <sstream>
#include <string>
#include <vector>

namespace L4 = CGAL::Lens4D;

namespace lens4d {

namespace {

const char kAxis[3] = {'x', 'y', 'z'};

double diagonal_mm(const L4::Volume_3& v) {
  double d = 0;
  for (int a = 0; a < 3; ++a)
    d += std::pow((v.dims[a] - 1) * v.spacing[a], 2);
  return std::sqrt(d);
}

/// The axis of the longest extent (mm), the one the grid gives --mesh-resolution vertices.
int longest_axis(const L4::Volume_3& v) {
  int longest = 0;
  for (int a = 1; a < 3; ++a)
    if ((v.dims[a] - 1) * v.spacing[a] > (v.dims[longest] - 1) * v.spacing[longest]) longest = a;
  return longest;
}

/// The cell size of the mesh the run will use (mm): the grid's step along the longest axis, or
/// the Mesh_3 cell size.
double mesh_cell_size(const Magnify_request& r, const L4::Volume_3& v, double mesh_size) {
  if (r.mesh3()) return mesh_size;
  const int a = longest_axis(v);
  return (v.dims[a] - 1) * v.spacing[a] / std::max(1, r.library.mesh_resolution - 1);
}

/// Grid: cells no smaller than a voxel along the longest axis (finer cells cost time and memory
/// and show nothing the voxels do not have), the default resolution always allowed.
void check_grid_resolution(const Magnify_request& r, const L4::Volume_3& v) {
  const int a = longest_axis(v), asked = r.library.mesh_resolution;
  const int fallback = L4::internal::Options().mesh_resolution;
  const int allowed = std::max(fallback, v.dims[a]);
  if (asked <= allowed) return;
  std::ostringstream s;
  s << "--mesh-resolution " << asked << " asks for grid cells smaller than a voxel: '" << r.input
    << "' has " << v.dims[a] << " voxels along its longest axis (" << kAxis[a] << ", "
    << (v.dims[a] - 1) * v.spacing[a] << " mm), so at most max(" << fallback << ", " << v.dims[a]
    << ") = " << allowed << " grid vertices along it";
  throw Usage_error(s.str());
}

/// The bytes per Mesh_3 cell of the whole run: the grid's 3 KB per vertex at the 5.4 cells per
/// vertex of Mesh_3's liver meshes (measured on liver.inr.gz: 2.03 M cells took 1.66 GB of peak
/// resident memory against 1.03 GB for 0.10 M cells, 323 bytes per cell more: a margin of 1.7
/// for the estimate's error, 9-13% low on AAL)
constexpr double kBytesPerMesh3Cell = 550;

void check_mesh_3_size(const Magnify_request& r, const L4::Volume_3& v, const L4::Volume_3& labels,
                       double mesh_size) {
  const double h = L4::mean_spacing(v);
  if (mesh_size < 4 * h) {
    std::ostringstream s;
    s << "--mesh-size " << mesh_size << " mm is below 4 voxel spacings (" << 4 * h << " mm) of '"
      << r.input << "': too fine for Mesh_3 on this grid";
    throw Usage_error(s.str());
  }
  const double cells = estimate_mesh_3_cells(labels, mesh_size);
  const double bytes = cells * kBytesPerMesh3Cell;
  const std::uint64_t budget = r.read_limits.maximum_memory;
  const std::uint64_t available = budget ? budget : L4::default_maximum_memory();
  if (bytes > double(available)) {
    std::ostringstream s;
    s << "--mesh-size " << mesh_size << " mm over the labels of '" << r.labels_path
      << "' makes a mesh of about " << std::uint64_t(cells) << " cells that needs about "
      << L4::memory_size_string(std::uint64_t(bytes)) << "; the memory budget is "
      << L4::memory_size_string(available) << " (give a larger --mesh-size or raise --max-memory)";
    throw L4::Error(L4::Error_code::INVALID_PARAMETER, s.str());
  }
}

} // namespace

// Mesh_3's cells per (mesh size)^3 of the box and per (mesh size)^2 of the boundary's staircase
// area, fitted on liver.inr.gz at mesh sizes 9.57 and 3.2 mm (100 254 and 2 030 924 cells); the
// fit gives 580 800 cells at 5 mm (measured: 584 978) and 231 274 at 7 mm (231 036)
constexpr double kCellsPerBox = 4.26, kCellsPerArea = 20.4;

double estimate_mesh_3_cells(const L4::Volume_3& labels, double mesh_size) {
  // faces between voxels of different labels (the background is meshed too): the boundary
  std::uint64_t faces[3] = {0, 0, 0};
  const int nx = labels.dims[0], ny = labels.dims[1], nz = labels.dims[2];
  const std::size_t step[3] = {1, std::size_t(nx), std::size_t(nx) * ny};
  for (int k = 0; k < nz; ++k)
    for (int j = 0; j < ny; ++j)
      for (int i = 0; i < nx; ++i) {
        const std::size_t o = i + step[1] * j + step[2] * k;
        const double x = labels.data[o];
        if (i + 1 < nx && labels.data[o + step[0]] != x) ++faces[0];
        if (j + 1 < ny && labels.data[o + step[1]] != x) ++faces[1];
        if (k + 1 < nz && labels.data[o + step[2]] != x) ++faces[2];
      }
  const double sx = labels.spacing[0], sy = labels.spacing[1], sz = labels.spacing[2];
  const double area = double(faces[0]) * sy * sz + double(faces[1]) * sx * sz +
                      double(faces[2]) * sx * sy; // mm^2, the staircase's
  const double box = (nx + 1) * sx * (ny + 1) * sy * (nz + 1) * sz;
  const double s = mesh_size;
  return kCellsPerBox * box / (s * s * s) + kCellsPerArea * area / (s * s);
}

void check_mesh_request(const Magnify_request& r, const L4::Volume_3& v, const L4::Volume_3& labels,
                        double mesh_size, double radius_mm) {
  if (r.mesh3())
    check_mesh_3_size(r, v, labels, mesh_size);
  else
    check_grid_resolution(r, v);
  const double cell = mesh_cell_size(r, v, mesh_size);
  if (r.lens_labels.empty() && radius_mm < cell) {
    std::ostringstream s;
    s << "the lens radius " << radius_mm << " mm is below one cell of the mesh (" << cell
      << " mm): it would not magnify; give a larger radius or "
      << (r.mesh3() ? "a smaller --mesh-size" : "a larger --mesh-resolution");
    throw Usage_error(s.str());
  }
  const double diagonal = diagonal_mm(v);
  if (r.lens_labels.empty() && radius_mm > diagonal)
    std::cerr << "[lens4d] warning: the lens radius " << radius_mm
              << " mm exceeds the volume's diagonal (" << diagonal
              << " mm): the whole volume is in the lens, no cell in the context\n";
  // the grid source's memory (its vertex count) against the budget, before any work
  if (!r.mesh3())
    L4::check_volume_mesh_memory(v, r.library.mesh_resolution, r.read_limits.maximum_memory);
}

namespace {

/// The box of voxel coordinates that holds the world box [lo, hi], clamped to the volume.
void voxel_box(const L4::Volume_3& v, const L4::Point_3& lo, const L4::Point_3& hi,
               Eigen::Vector3d& vlo, Eigen::Vector3d& vhi) {
  vlo = Eigen::Vector3d::Constant(HUGE_VAL);
  vhi = -vlo;
  for (int c = 0; c < 8; ++c) {
    const Eigen::Vector3d p(c & 1 ? hi[0] : lo[0], c & 2 ? hi[1] : lo[1], c & 4 ? hi[2] : lo[2]);
    const Eigen::Vector3d q = v.voxel_of_world(p);
    vlo = vlo.cwiseMin(q);
    vhi = vhi.cwiseMax(q);
  }
}

/// Whether `lens` holds a grid vertex off the boundary: grid vertex i on axis a is at voxel
/// coordinate i (dims - 1) / (n - 1); only the vertices in the lens's support box are tried.
bool holds_a_free_vertex(const L4::Volume_3& v, const std::array<int, 3>& n,
                         const L4::Lens_3& lens) {
  std::array<int, 3> first, last;
  L4::Point_3 lo, hi;
  Eigen::Vector3d vlo(0, 0, 0), vhi(v.dims[0] - 1, v.dims[1] - 1, v.dims[2] - 1);
  if (lens.support_box(lo, hi)) voxel_box(v, lo, hi, vlo, vhi);
  for (int a = 0; a < 3; ++a) {
    const double step = (v.dims[a] - 1.0) / (n[a] - 1);
    first[a] = std::max(1, int(std::floor(vlo[a] / step)));
    last[a] = std::min(n[a] - 2, int(std::ceil(vhi[a] / step)));
  }
  for (int k = first[2]; k <= last[2]; ++k)
    for (int j = first[1]; j <= last[1]; ++j)
      for (int i = first[0]; i <= last[0]; ++i) {
        const Eigen::Vector3d p =
            v.world_of_voxel(i * (v.dims[0] - 1.0) / (n[0] - 1), j * (v.dims[1] - 1.0) / (n[1] - 1),
                             k * (v.dims[2] - 1.0) / (n[2] - 1));
        if (lens.normalized_distance(p) < 1) return true;
      }
  return false;
}

std::string extent_text(const L4::Volume_3& v) {
  std::ostringstream s;
  s << (v.dims[0] - 1) * v.spacing[0] << " x " << (v.dims[1] - 1) * v.spacing[1] << " x "
    << (v.dims[2] - 1) * v.spacing[2] << " mm";
  return s.str();
}

} // namespace

void check_lenses_on_grid(const Magnify_request& r, const L4::Volume_3& v,
                          const L4::Lens_set_3& lenses) {
  if (r.mesh3()) return;
  const std::array<int, 3> n = L4::volume_mesh_grid_size(v, r.library.mesh_resolution);
  std::string flat; // axes with 2 grid vertices: no vertex is free to move
  for (int a = 0; a < 3; ++a)
    if (n[a] == 2) flat += std::string(flat.empty() ? "" : ", ") + kAxis[a];
  for (std::size_t i = 0; i < lenses.size(); ++i) {
    const L4::Lens_3& lens = *lenses[i].lens;
    if (flat.empty() && holds_a_free_vertex(v, n, lens)) continue;
    std::ostringstream s;
    s << "the lens (" << lens.description() << ") holds no vertex of the " << n[0] << " x " << n[1]
      << " x " << n[2] << " grid that is free to move (the volume is " << extent_text(v)
      << "; the boundary is fixed): it cannot magnify; ";
    if (!flat.empty())
      s << "the grid has only its two boundary vertices along " << flat
        << " (too thin for the grid's cubic cells)";
    else
      s << "give a larger radius or move the centre";
    throw Usage_error(s.str());
  }
  if (!r.lens_labels.empty()) return;
  // the sphere lens past the volume on both sides of an axis: legitimate (it still magnifies,
  // less: 32x32x8 voxels, radius 6 mm, zoom 1.59 against 1.90 in 32^3), said
  L4::Point_3 lo, hi; // (past the diagonal: check_mesh_request said it)
  if (lenses[0].lens->radius() > diagonal_mm(v) || !lenses[0].lens->support_box(lo, hi)) return;
  Eigen::Vector3d vlo, vhi;
  voxel_box(v, lo, hi, vlo, vhi);
  std::ostringstream covered;
  for (int a = 0; a < 3; ++a)
    if (vlo[a] <= 0 && vhi[a] >= v.dims[a] - 1)
      covered << (covered.tellp() > 0 ? ", " : "") << kAxis[a] << " ("
              << (v.dims[a] - 1) * v.spacing[a] << " mm)";
  if (covered.tellp() > 0)
    std::cerr << "[lens4d] warning: the lens (radius " << lenses[0].lens->radius()
              << " mm) covers the whole volume along " << covered.str()
              << ": the fixed boundary cuts it, it magnifies less than inside the volume\n";
}

void check_lenses_on_mesh(const L4::Tetrahedral_mesh_3& m, const L4::Lens_set_3& lenses) {
  const std::vector<char> boundary =
      m.has_boundary_flags() ? m.is_boundary : L4::compute_boundary_vertices(m);
  for (std::size_t i = 0; i < lenses.size(); ++i) {
    const L4::Lens_3& lens = *lenses[i].lens;
    bool found = false;
    for (std::size_t p = 0; p < m.points.size() && !found; ++p)
      found = !boundary[p] && lens.normalized_distance(m.points[p]) < 1;
    if (found) continue;
    std::ostringstream s;
    s << "the lens (" << lens.description() << ") holds no vertex of the Mesh_3 mesh ("
      << m.points.size() << " vertices) that is free to move (the boundary is fixed): it cannot "
      << "magnify; give a larger radius, move the centre or a smaller --mesh-size";
    throw Usage_error(s.str());
  }
}

} // namespace lens4d
