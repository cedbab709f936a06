// Deformation files: the binary form (round trip, truncation, changed bytes, hostile counts, a
// wrong grid) and its agreement with the text form.
#include "volume_test_support.h"

#include <cstdio>
#include <fstream>
#include <iterator>
#include <vector>

using namespace volume_test;
namespace P = CGAL::Lens4D::parameters;

namespace {

// A 24 x 20 x 16 float volume (anisotropic, shifted origin) and a lens on it.
const L4::Volume_magnification& small_magnification() {
  static const L4::Volume_magnification m = [] {
    L4::Volume_3 v = L4::make_volume({{24, 20, 16}}, {{1.0, 1.25, 1.5}}, Eigen::Vector3d(-7, 3, 11),
                                     L4::Voxel_type::FLOAT32);
    for (std::size_t i = 0; i < v.data.size(); ++i)
      v.data[i] = double((i * 2654435761u) % 1000) / 7.0;
    const L4::Sphere_lens_3 lens = L4::sphere_lens_in_voxels(v, {12, 10, 8}, 5);
    return L4::magnify_volume(v, lens, P::mesh_resolution(10));
  }();
  return m;
}

std::vector<char> bytes_of(const std::string& path) {
  std::ifstream f(path, std::ios::binary);
  return std::vector<char>(std::istreambuf_iterator<char>(f), std::istreambuf_iterator<char>());
}

void write_bytes(const std::string& path, const std::vector<char>& b) {
  std::ofstream f(path, std::ios::binary);
  f.write(b.data(), std::streamsize(b.size()));
}

// Reading `path` fails with MALFORMED_FILE and a message containing `words`.
void expect_malformed(const std::string& path, const std::string& words) {
  try {
    L4::read_deformation(path);
    BOOST_ERROR("reading " << path << " did not fail (expected: " << words << ")");
  } catch (const L4::Error& e) {
    BOOST_TEST((e.code() == L4::Error_code::MALFORMED_FILE), e.what());
    BOOST_TEST(std::string(e.what()).find(words) != std::string::npos, e.what());
    BOOST_TEST(std::string(e.what()).find('\n') == std::string::npos, e.what());
  }
}

} // namespace

BOOST_AUTO_TEST_SUITE(deformation_io)

BOOST_AUTO_TEST_CASE(binary_round_trip_is_exact_and_agrees_with_text) {
  const L4::Volume_magnification& m = small_magnification();
  const L4::Deformation_3& d0 = m.deformation;
  BOOST_TEST_REQUIRE(d0.cell_distortion.size() == d0.cells.size());
  L4::write_deformation(d0, "round.l4d"); // the default: binary
  L4::write_deformation(d0, "round_text.l4d", L4::Deformation_format::TEXT);
  BOOST_TEST((L4::parse_deformation_format("text") == L4::Deformation_format::TEXT));
  check_error([] { L4::parse_deformation_format("xml"); }, L4::Error_code::INVALID_PARAMETER);
  const std::vector<char> bin = bytes_of("round.l4d");
  BOOST_TEST_REQUIRE(bin.size() > 8u);
  BOOST_TEST(std::string(bin.data(), 8) == "L4DDEFB\n");
  BOOST_TEST(bin.size() < bytes_of("round_text.l4d").size());
  for (const char* path : {"round.l4d", "round_text.l4d"}) {
    BOOST_TEST_CONTEXT(path) {
      const L4::Deformation_3 d = L4::read_deformation(path);
      BOOST_TEST((d.dims == d0.dims));
      BOOST_TEST((d.voxel_to_world == d0.voxel_to_world));
      BOOST_TEST((d.cells == d0.cells));
      BOOST_TEST((d.points == d0.points));
      BOOST_TEST((d.texture == d0.texture));
      BOOST_TEST((d.cell_distortion == d0.cell_distortion));
      BOOST_TEST((d.cell_magnification == d0.cell_magnification));
      // the file resamples exactly like the deformation in memory
      BOOST_TEST((L4::resample_volume(m.output, d).data == L4::resample_volume(m.output, d0).data));
    }
  }
  // without per-cell data
  L4::Deformation_3 bare = d0;
  bare.cell_distortion.clear();
  bare.cell_magnification.clear();
  L4::write_deformation(bare, "round.l4d");
  const L4::Deformation_3 b = L4::read_deformation("round.l4d");
  BOOST_TEST((b.points == d0.points && b.cells == d0.cells));
  BOOST_TEST(b.cell_distortion.empty());
  std::remove("round.l4d");
  std::remove("round_text.l4d");
}

BOOST_AUTO_TEST_CASE(damaged_binary_files_are_refused) {
  L4::write_deformation(small_magnification().deformation, "good.l4d");
  const std::vector<char> good = bytes_of("good.l4d");
  const std::size_t header = 172, payload = good.size() - header - 8;
  // truncated: in the payload, in the header, by the checksum's last byte
  for (std::size_t keep : {header + payload / 2, std::size_t(100), good.size() - 1}) {
    write_bytes("bad.l4d", std::vector<char>(good.begin(), good.begin() + long(keep)));
    expect_malformed("bad.l4d", "truncated");
  }
  // one flipped bit in the payload, in the header's matrix, in the checksum
  for (std::size_t at : {header + payload / 3, std::size_t(40), good.size() - 3}) {
    std::vector<char> b = good;
    b[at] = char(b[at] ^ 0x10);
    write_bytes("bad.l4d", b);
    expect_malformed("bad.l4d", "checksum");
  }
  // counts that do not fit the file (a hostile header) are refused before any allocation
  {
    std::vector<char> b = good;
    b[header - 16 + 5] = char(0x40); // vertex count ~ 2^46
    write_bytes("bad.l4d", b);
    expect_malformed("bad.l4d", "do not fit");
  }
  // another version
  {
    std::vector<char> b = good;
    b[8] = 2;
    write_bytes("bad.l4d", b);
    expect_malformed("bad.l4d", "version");
  }
  std::remove("bad.l4d");
  std::remove("good.l4d");
}

BOOST_AUTO_TEST_CASE(a_deformation_applied_to_another_grid_is_refused) {
  const L4::Volume_magnification& m = small_magnification();
  L4::write_deformation(m.deformation, "grid.l4d");
  const L4::Deformation_3 d = L4::read_deformation("grid.l4d");
  std::remove("grid.l4d");
  L4::Volume_3 other = L4::make_volume({{24, 20, 17}}, {{1.0, 1.25, 1.5}},
                                       Eigen::Vector3d(-7, 3, 11), L4::Voxel_type::FLOAT32);
  check_error([&] { L4::resample_volume(other, d); }, L4::Error_code::INVALID_PARAMETER);
  L4::Volume_3 moved = m.output;
  Eigen::Matrix4d M = moved.voxel_to_world;
  M(0, 3) += 0.5;
  moved.set_voxel_to_world(M);
  check_error([&] { L4::resample_volume(moved, d); }, L4::Error_code::INVALID_PARAMETER);
}

BOOST_AUTO_TEST_SUITE_END()
