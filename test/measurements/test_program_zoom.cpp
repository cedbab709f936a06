// The lens4d program's report against figures measured from its output files alone, never
// against the numbers it was asked for:
// - the centre zoom from the volumes: coordinate ramps resampled with `lens4d apply` through the
//   written deformation tell which input point each output voxel shows; the ball of radius
//   0.1 r around the lens centre occupies N output voxels, zoom = (N voxel volumes / ball)^(1/3);
// - the same zoom exactly from deformation.l4d: a fine lattice of the ball in the texture, each
//   point weighted by the volume ratio of the cell that holds it;
// - s1/s3 and det(A)^(1/3) of every cell (an SVD here), their focus and context means, and the
//   inverted cells, from the deformation's positions and texture.
// With --magnification M, M is chosen 1.5% above the zoom of the default height: within the 2%
// tolerance, so that a report that echoes M differs from what the files show.
#include <CGAL_Lens4D/volume_lens.h>

#include <Eigen/Dense>

#include <boost/test/unit_test.hpp>

#include <sys/wait.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

namespace L4 = CGAL::Lens4D;

namespace {

const Eigen::Vector3d kCentre(17.3, 18.1, 16.6); // mm
const double kRadius = 14.0;                     // mm
const double kRho = 0.1 * kRadius;               // the centre ball

std::string read_all(const std::string& path) {
  std::ifstream f(path);
  std::stringstream s;
  s << f.rdbuf();
  return s.str();
}

int lens4d(const std::string& args) {
  const std::string cmd = std::string(LENS4D_PROGRAM) + " " + args +
                          " --overwrite > /dev/null 2> zoom_err.txt"; // reruns replace outputs
  const int rc = std::system(cmd.c_str());
  return WIFEXITED(rc) ? WEXITSTATUS(rc) : -1;
}

// The number after "key": at or after `from` in a report.
double report_number(const std::string& report, const std::string& key, std::size_t from) {
  const std::size_t at = report.find("\"" + key + "\": ", from);
  BOOST_REQUIRE_MESSAGE(at != std::string::npos, "the report has no " << key);
  return std::stod(report.substr(at + key.size() + 4));
}

// A 90^3 volume of 0.4 mm voxels with some structure, and the world coordinate ramps on its grid.
const L4::Volume_3& input_volume() {
  static const L4::Volume_3 v = [] {
    L4::Volume_3 g = L4::make_volume({{90, 90, 90}}, {{0.4, 0.4, 0.4}}, Eigen::Vector3d(0, 0, 0),
                                     L4::Voxel_type::FLOAT32, 0.0);
    g = L4::make_field_volume(g, [](const L4::Point_3& p) {
      return 50 + 20 * std::sin(p[0]) * std::cos(0.7 * p[1]) + p[2];
    });
    g.type = L4::Voxel_type::FLOAT32;
    L4::write_volume(g, "zoom_input.nii");
    for (int a = 0; a < 3; ++a) {
      L4::Volume_3 f = L4::make_field_volume(g, [a](const L4::Point_3& p) { return p[a]; });
      f.type = L4::Voxel_type::FLOAT64;
      L4::write_volume(f, "zoom_ramp" + std::to_string(a) + ".nii");
    }
    return g;
  }();
  return v;
}

// Centre zoom from the volumes: the ramps resampled by `lens4d apply` through the deformation.
double zoom_from_ramps(const std::string& dir) {
  L4::Volume_3 ramp[3];
  for (int a = 0; a < 3; ++a) {
    const std::string out = dir + "/ramp" + std::to_string(a) + ".nii";
    BOOST_REQUIRE(lens4d("apply " + dir + "/deformation.l4d zoom_ramp" + std::to_string(a) +
                         ".nii --interpolation trilinear -o " + out) == 0);
    ramp[a] = L4::read_volume(out);
  }
  std::size_t inside = 0;
  for (std::size_t i = 0; i < ramp[0].data.size(); ++i)
    inside +=
        (Eigen::Vector3d(ramp[0].data[i], ramp[1].data[i], ramp[2].data[i]) - kCentre).norm() <
        kRho;
  const double voxel = std::pow(0.4, 3), ball = 4.0 / 3.0 * M_PI * std::pow(kRho, 3);
  return std::cbrt(double(inside) * voxel / ball);
}

struct From_files {
  double zoom = 0; // the ball's volume ratio^(1/3), from deformation.l4d
  std::size_t inverted = 0, focus = 0, context = 0;
  double focus_ratio = 0, focus_zoom = 0, context_ratio = 0, context_zoom = 0;
};

// Every figure from deformation.l4d: per cell A = D_out D_phi^-1.
From_files measure_files(const std::string& dir) {
  const L4::Deformation_3 d = L4::read_deformation(dir + "/deformation.l4d");
  From_files f;
  std::vector<std::size_t> near_ball;
  std::vector<Eigen::Matrix3d> inv_p(d.cells.size());
  std::vector<double> volume_ratio(d.cells.size());
  double focus_w = 0, context_w = 0;
  for (std::size_t ci = 0; ci < d.cells.size(); ++ci) {
    const L4::Cell& c = d.cells[ci];
    Eigen::Matrix3d Dp, Do;
    for (int k = 0; k < 3; ++k) {
      Dp.col(k) = d.texture[c[k + 1]] - d.texture[c[0]];
      Do.col(k) = d.points[c[k + 1]] - d.points[c[0]];
    }
    BOOST_REQUIRE(Dp.determinant() > 0); // no fold in the texture in these runs
    inv_p[ci] = Dp.inverse();
    const Eigen::Matrix3d A = Do * inv_p[ci];
    volume_ratio[ci] = A.determinant();
    if (Do.determinant() <= 0) {
      ++f.inverted;
      continue;
    }
    const Eigen::Vector3d s = Eigen::JacobiSVD<Eigen::Matrix3d>(A).singularValues();
    const double ratio = s[0] / s[2], zoom = std::cbrt(s[0] * s[1] * s[2]), w = Dp.determinant();
    const Eigen::Vector3d co =
        0.25 * (d.points[c[0]] + d.points[c[1]] + d.points[c[2]] + d.points[c[3]]);
    const double dist = (co - kCentre).norm() / kRadius;
    if (dist < 0.5) {
      ++f.focus;
      f.focus_ratio += ratio;
      f.focus_zoom += w * zoom;
      focus_w += w;
    } else if (dist >= 1) {
      ++f.context;
      f.context_ratio += ratio;
      f.context_zoom += w * zoom;
      context_w += w;
    }
    bool near = false;
    for (L4::Index v : c)
      near = near || (d.texture[v] - kCentre).norm() < kRho + 5.0; // cells are < 5 mm across
    if (near) near_ball.push_back(ci);
  }
  f.focus_ratio /= double(f.focus);
  f.focus_zoom /= focus_w;
  f.context_ratio /= double(f.context);
  f.context_zoom /= context_w;
  // the ball on a lattice of spacing rho / 40, each point in the texture cell that holds it
  const int n = 40;
  const double h = kRho / n;
  double sum = 0;
  std::size_t points = 0;
  for (int i = -n; i <= n; ++i)
    for (int j = -n; j <= n; ++j)
      for (int k = -n; k <= n; ++k) {
        const Eigen::Vector3d y = kCentre + h * Eigen::Vector3d(i + 0.5, j + 0.5, k + 0.5);
        if ((y - kCentre).norm() >= kRho) continue;
        for (std::size_t ci : near_ball) {
          const Eigen::Vector3d b = inv_p[ci] * (y - d.texture[d.cells[ci][0]]);
          if (b.minCoeff() >= 0 && b.sum() <= 1) {
            sum += volume_ratio[ci];
            ++points;
            break;
          }
        }
      }
  BOOST_REQUIRE(points > 200000);
  f.zoom = std::cbrt(sum / double(points));
  return f;
}

// Checks every figure of `dir`/report.json against the files; returns the zoom from the files.
double check_report_against_files(const std::string& dir) {
  const std::string rep = read_all(dir + "/report.json");
  const std::size_t results = rep.find("\"results\"");
  BOOST_REQUIRE(results != std::string::npos);
  const From_files f = measure_files(dir);
  const double reported = report_number(rep, "centre_magnification", results);
  const double ramps = zoom_from_ramps(dir);
  BOOST_TEST_MESSAGE(dir << ": reported centre zoom " << reported << ", from deformation.l4d "
                         << f.zoom << ", from the resampled ramps " << ramps << "; focus s1/s3 "
                         << f.focus_ratio << " over " << f.focus << " cells");
  BOOST_TEST(std::abs(reported / f.zoom - 1) < 0.002);
  BOOST_TEST(std::abs(ramps / f.zoom - 1) < 0.04);
  const std::size_t focus = rep.find("\"focus\"", results),
                    context = rep.find("\"context\"", results);
  const auto tol = boost::test_tools::tolerance(1e-6);
  BOOST_TEST(report_number(rep, "cells", focus) == double(f.focus));
  BOOST_TEST(report_number(rep, "distortion_mean", focus) == f.focus_ratio, tol);
  BOOST_TEST(report_number(rep, "magnification_mean", focus) == f.focus_zoom, tol);
  BOOST_TEST(report_number(rep, "cells", context) == double(f.context));
  BOOST_TEST(report_number(rep, "distortion_mean", context) == f.context_ratio, tol);
  BOOST_TEST(report_number(rep, "magnification_mean", context) == f.context_zoom, tol);
  BOOST_TEST(report_number(rep, "inverted_cells_output", results) == double(f.inverted));
  BOOST_TEST(f.focus_ratio > 1.01); // the lens distorts: the figures are not trivial
  return f.zoom;
}

} // namespace

BOOST_AUTO_TEST_SUITE(program_zoom)

BOOST_AUTO_TEST_CASE(reported_figures_are_the_ones_measured_from_the_output_files) {
  input_volume();
  const std::string lens = " --centre-mm 17.3,18.1,16.6 --radius-mm 14 --mesh-resolution 16 "
                           "--no-pictures --no-mesh -q -o ";
  const std::string run1 = "zoom_height", run2 = "zoom_target";
  std::filesystem::remove_all(run1);
  std::filesystem::remove_all(run2);
  BOOST_TEST_REQUIRE(lens4d("magnify zoom_input.nii" + lens + run1) == 0, read_all("zoom_err.txt"));
  const double z1 = check_report_against_files(run1);
  BOOST_TEST(z1 > 1.3);
  // a target 1.5% above the zoom of the default height, where the search starts
  std::ostringstream target;
  target.precision(17);
  target << 1.015 * z1;
  BOOST_TEST_REQUIRE(
      lens4d("magnify zoom_input.nii --magnification " + target.str() + lens + run2) == 0,
      read_all("zoom_err.txt"));
  const double z2 = check_report_against_files(run2);
  const double requested = std::stod(target.str());
  BOOST_TEST(std::abs(z2 / requested - 1) <= 0.02); // the search met its tolerance
  // the case tells the reached zoom from the requested one (else choose another target)
  BOOST_TEST(std::abs(z2 / requested - 1) > 0.006);
}

BOOST_AUTO_TEST_SUITE_END()
