// Copyright (c) 2026 CGAL_Lens4D developers.
// SPDX-License-Identifier: LGPL-3.0-or-later
//
// Solid-model outputs: Medit .sol, TetGen .node/.ele, cut-plane pictures.

#include <CGAL_Lens4D/IO/solid_io.h>
#include <CGAL_Lens4D/internal/atomic_file.h>
#include <CGAL_Lens4D/volume_lens.h>

#include <cmath>
#include <fstream>
#include <limits>
#include <locale>
#include <sstream>

namespace CGAL {
namespace Lens4D {
namespace {

void start(std::ostream& s) {
  s.imbue(std::locale::classic());
  s.precision(std::numeric_limits<double>::max_digits10);
}

void require_finite(const std::vector<Point_3>& v, const char* what) {
  for (const Point_3& p : v)
    if (!p.allFinite()) throw Error(Error_code::NON_FINITE_INPUT, std::string(what) + ": NaN");
}

const Rgb_colour background{40, 40, 40};

} // namespace

void write_medit_solution(const std::vector<Point_3>& vectors, const std::string& path) {
  require_finite(vectors, "write_medit_solution");
  internal::Atomic_output_file file(path);
  std::ostream& s = file.stream();
  start(s);
  s << "MeshVersionFormatted 2\n\nDimension 3\n\nSolAtVertices\n" << vectors.size() << "\n1 2\n";
  for (const Point_3& p : vectors)
    s << p[0] << ' ' << p[1] << ' ' << p[2] << '\n';
  s << "\nEnd\n";
  file.commit();
}

std::vector<Point_3> read_medit_solution(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw Error(Error_code::IO_ERROR, "cannot open '" + path + "'");
  in.imbue(std::locale::classic());
  std::string word;
  int version = 0, dim = 0;
  std::size_t n = 0;
  int types = 0, type = 0;
  if (!(in >> word >> version) || word != "MeshVersionFormatted" || !(in >> word >> dim) ||
      word != "Dimension" || dim != 3 || !(in >> word >> n >> types >> type) ||
      word != "SolAtVertices" || types != 1 || type != 2)
    throw Error(Error_code::MALFORMED_FILE, "'" + path + "' is not a vector .sol file");
  std::vector<Point_3> v(n);
  for (Point_3& p : v)
    if (!(in >> p[0] >> p[1] >> p[2]))
      throw Error(Error_code::MALFORMED_FILE, "'" + path + "' is truncated");
  if (!(in >> word) || word != "End")
    throw Error(Error_code::MALFORMED_FILE, "'" + path + "': End is missing");
  return v;
}

void write_tetgen_mesh(const Tetrahedral_mesh_3& mesh, const std::string& base) {
  require_finite(mesh.points, "write_tetgen_mesh");
  const std::vector<char> boundary =
      mesh.has_boundary_flags() ? mesh.is_boundary : compute_boundary_vertices(mesh);
  internal::Atomic_output_file node(base + ".node"), ele(base + ".ele");
  std::ostream& s = node.stream();
  start(s);
  s << "# written by CGAL_Lens4D: index x y z boundary-marker\n"
    << mesh.points.size() << " 3 0 1\n";
  for (std::size_t i = 0; i < mesh.points.size(); ++i)
    s << i << ' ' << mesh.points[i][0] << ' ' << mesh.points[i][1] << ' ' << mesh.points[i][2]
      << ' ' << int(boundary[i] != 0) << '\n';
  std::ostream& e = ele.stream();
  start(e);
  e << "# written by CGAL_Lens4D: index v0 v1 v2 v3 [label]\n"
    << mesh.cells.size() << " 4 " << (mesh.has_labels() ? 1 : 0) << '\n';
  for (std::size_t c = 0; c < mesh.cells.size(); ++c) {
    const Cell& k = mesh.cells[c];
    e << c << ' ' << k[0] << ' ' << k[1] << ' ' << k[2] << ' ' << k[3];
    if (mesh.has_labels()) e << ' ' << mesh.labels[c];
    e << '\n';
  }
  node.commit();
  ele.commit();
}

Rgb_image render_textured_cut(const Solid_texture_3& texture, const Textured_cells& mesh, int axis,
                              const Point_3& centre, const Point_3& lo, const Point_3& hi,
                              int pixels, const Lens_set_3* lenses, bool heat, double vmin,
                              double vmax) {
  if (axis < 0 || axis > 2 || pixels < 8 || !mesh.cells || !mesh.points || !mesh.phi)
    throw Error(Error_code::INVALID_PARAMETER, "render_textured_cut: bad axis, size or mesh");
  if (heat && (!mesh.cell_values || mesh.cell_values->size() != mesh.cells->size()))
    throw Error(Error_code::INVALID_PARAMETER, "render_textured_cut: one value per cell needed");
  const int u = axis == 0 ? 1 : 0, v = axis == 2 ? 1 : 2;
  const double h = std::max(hi[u] - lo[u], hi[v] - lo[v]) / pixels;
  const int nu = std::max(1, int(std::ceil((hi[u] - lo[u]) / h))),
            nv = std::max(1, int(std::ceil((hi[v] - lo[v]) / h)));
  Deformation_3 d;
  d.dims = {{nu, nv, 1}};
  d.cells = *mesh.cells;
  d.points = *mesh.points;
  d.texture = *mesh.phi;
  d.voxel_to_world = Eigen::Matrix4d::Identity();
  d.voxel_to_world.block<3, 3>(0, 0).setZero();
  d.voxel_to_world(u, 0) = h;
  d.voxel_to_world(v, 1) = -h;
  d.voxel_to_world(axis, 2) = h;
  Point_3 origin = centre;
  origin[u] = lo[u] + 0.5 * h;
  origin[v] = hi[v] - 0.5 * h;
  d.voxel_to_world.block<3, 1>(0, 3) = origin;
  Rgb_image img(nu, nv, background);
  std::vector<double> dist(std::size_t(nu) * nv, std::numeric_limits<double>::quiet_NaN());
  for_each_deformed_voxel(d, [&](std::size_t idx, int cell, const Point_3& phi) {
    const int x = int(idx % nu), y = int(idx / nu);
    img.set_pixel(x, y,
                  heat ? heat_colour(((*mesh.cell_values)[cell] - vmin) / (vmax - vmin))
                       : texture.colour(phi));
    if (lenses && !mesh.lens_space) dist[idx] = lenses->normalized_distance(phi);
  });
  if (lenses && mesh.lens_space) {
    d.texture = *mesh.lens_space;
    for_each_deformed_voxel(d, [&](std::size_t idx, int, const Point_3& q) {
      dist[idx] = lenses->normalized_distance(q);
    });
  }
  if (lenses)
    for (int y = 0; y < nv; ++y)
      for (int x = 0; x < nu; ++x) {
        const double a = dist[std::size_t(y) * nu + x];
        for (const double level : {1.0, 0.5}) {
          bool edge = false;
          const int nb[2][2] = {{x + 1, y}, {x, y + 1}};
          for (const auto& q : nb)
            if (q[0] < nu && q[1] < nv) {
              const double b = dist[std::size_t(q[1]) * nu + q[0]];
              edge = edge || ((a < level) != (b < level) && std::isfinite(a) && std::isfinite(b));
            }
          if (edge) img.set_pixel(x, y, level == 1.0 ? lens_border_colour : lens_half_colour);
        }
      }
  return img;
}

Rgb_image solid_cuts_before_after(const Solid_texture_3& texture, const std::vector<Cell>& cells,
                                  const std::vector<Point_3>& rest, const std::vector<Point_3>& out,
                                  const std::vector<Point_3>& phi_out,
                                  const std::vector<double>& cell_distortion,
                                  const Lens_set_3& lenses, const Point_3& centre, int pixels) {
  return solid_cuts_before_after(texture, Textured_cells{&cells, &rest, &rest, nullptr},
                                 Textured_cells{&cells, &out, &phi_out, &cell_distortion}, lenses,
                                 centre, pixels);
}

Rgb_image solid_cuts_before_after(const Solid_texture_3& texture, const Textured_cells& before,
                                  const Textured_cells& after, const Lens_set_3& lenses,
                                  const Point_3& centre, int pixels) {
  if (!before.points || !after.cells)
    throw Error(Error_code::INVALID_PARAMETER, "solid_cuts_before_after: a mesh is missing");
  const auto box = bounding_box(*before.points);
  const Point_3 margin = 0.03 * (box.second - box.first);
  const Point_3 lo = box.first - margin, hi = box.second + margin;
  const bool heat_row = after.cell_values && !after.cell_values->empty();
  const char* names[3] = {"cut x", "cut y", "cut z"};
  std::vector<Rgb_image> rows[3];
  for (int axis = 0; axis < 3; ++axis) {
    rows[0].push_back(render_textured_cut(texture, before, axis, centre, lo, hi, pixels, &lenses));
    draw_label(rows[0].back(), 3, 3, std::string("before, ") + names[axis],
               Rgb_colour{255, 255, 255}, 1);
    rows[1].push_back(render_textured_cut(texture, after, axis, centre, lo, hi, pixels, &lenses));
    draw_label(rows[1].back(), 3, 3, std::string("after, ") + names[axis],
               Rgb_colour{255, 255, 255}, 1);
    if (heat_row) {
      rows[2].push_back(
          render_textured_cut(texture, after, axis, centre, lo, hi, pixels, &lenses, true));
      draw_label(rows[2].back(), 3, 3, "s1/s3", Rgb_colour{255, 255, 255}, 1);
    }
  }
  std::vector<Rgb_image> lines{hconcat(rows[0], 4), hconcat(rows[1], 4)};
  if (heat_row) lines.push_back(add_colour_bar(hconcat(rows[2], 4), 1.0, 2.0, "s1/s3"));
  return vconcat(lines, 4);
}

} // namespace Lens4D
} // namespace CGAL
