// Copyright (c) 2026 CGAL_Lens4D developers.
// SPDX-License-Identifier: LGPL-3.0-or-later
//
// Bad inputs: each raises its own Error_code, and a failed write leaves no file behind.
// Bad NIfTI files are made with libnifti itself, bad NRRD files with small text headers.

#include "test_io_helpers.h"

#include <nifti/nifti2_io.h>

#include <cstddef>
#include <cstdint>
#include <cstring>
#include <functional>
#include <limits>

using namespace lens4d_test;

namespace {

/// Writes a NIfTI-1 file of zeros with libnifti; `tweak` may change the header and the data.
void make_nifti(const std::string& path, std::array<std::int64_t, 8> dims, int datatype,
                const std::function<void(nifti_image*)>& tweak = {}) {
  nifti_image* nim = nifti_make_new_nim(dims.data(), datatype, 1);
  BOOST_REQUIRE(nim != nullptr);
  nim->qform_code = 0;
  nim->sform_code = 0;
  if (tweak) tweak(nim);
  BOOST_REQUIRE_EQUAL(nifti_set_filenames(nim, path.c_str(), 0, 1), 0);
  nifti_image_write(nim);
  nifti_image_free(nim);
  BOOST_REQUIRE(fs::exists(path));
}

/// Writes an attached NRRD file: `header_fields` (one "key: value" per line) and `data`.
void make_nrrd(const std::string& path, const std::string& header_fields,
               const std::vector<char>& data) {
  std::vector<char> bytes;
  const std::string header = "NRRD0004\n" + header_fields + "encoding: raw\nendian: little\n\n";
  bytes.insert(bytes.end(), header.begin(), header.end());
  bytes.insert(bytes.end(), data.begin(), data.end());
  write_bytes(path, bytes);
}

std::vector<char> float_bytes(const std::vector<float>& values) {
  std::vector<char> b(values.size() * sizeof(float));
  std::memcpy(b.data(), values.data(), b.size());
  return b;
}

/// Keeps the first `n` bytes of a file.
void truncate_file(const std::string& path, std::size_t n) {
  std::vector<char> b = file_bytes(path);
  BOOST_REQUIRE_GT(b.size(), n);
  b.resize(n);
  write_bytes(path, b);
}

/// Replaces the first occurrence of `from` by `to` (same length) in the file.
void patch_file(const std::string& path, const std::string& from, const std::string& to) {
  BOOST_REQUIRE_EQUAL(from.size(), to.size());
  std::vector<char> b = file_bytes(path);
  std::string s(b.begin(), b.end());
  const std::size_t at = s.find(from);
  BOOST_REQUIRE_MESSAGE(at != std::string::npos, "'" << from << "' not in " << path);
  s.replace(at, from.size(), to);
  write_bytes(path, std::vector<char>(s.begin(), s.end()));
}

} // namespace

BOOST_AUTO_TEST_SUITE(volume_errors)

BOOST_AUTO_TEST_CASE(missing_file_is_io_error_naming_the_path) {
  const std::string dir = scratch_dir("missing");
  for (const char* name :
       {"/none.nii", "/none.nii.gz", "/none.inr", "/none.inr.gz", "/none.nrrd", "/none.nhdr"}) {
    const std::string path = dir + name;
    BOOST_CHECK_EXCEPTION(read_volume(path), Error,
                          (Has_code_and_text{Error_code::IO_ERROR, path}));
  }
  BOOST_CHECK_EXCEPTION(read_raw_volume(dir + "/none.raw", {{2, 2, 2}}, Voxel_type::UINT8), Error,
                        (Has_code_and_text{Error_code::IO_ERROR, dir + "/none.raw"}));
  // a directory is not a volume file
  fs::create_directories(dir + "/d.nii");
  BOOST_CHECK_EXCEPTION(read_volume(dir + "/d.nii"), Error, has_code(Error_code::IO_ERROR));
}

BOOST_AUTO_TEST_CASE(unknown_extension_is_unsupported) {
  const std::string dir = scratch_dir("extension");
  write_bytes(dir + "/a.png", {'x'});
  write_bytes(dir + "/a.raw", {'x'});
  BOOST_CHECK_EXCEPTION(read_volume(dir + "/a.png"), Error,
                        has_code(Error_code::UNSUPPORTED_FORMAT));
  BOOST_CHECK_EXCEPTION(read_volume(dir + "/a.raw"), Error,
                        (Has_code_and_text{Error_code::UNSUPPORTED_FORMAT, "read_raw_volume"}));
  const Volume_3 v = synthetic_volume(Voxel_type::UINT8);
  BOOST_CHECK_EXCEPTION(write_volume(v, dir + "/b.png"), Error,
                        has_code(Error_code::UNSUPPORTED_FORMAT));
  BOOST_CHECK_EXCEPTION(write_volume(v, dir + "/b.nhdr"), Error,
                        has_code(Error_code::UNSUPPORTED_FORMAT));
  BOOST_CHECK_EQUAL(entries(dir).size(), 2u);
}

BOOST_AUTO_TEST_CASE(corrupt_and_truncated_files_are_malformed) {
  const std::string dir = scratch_dir("truncated");
  const Volume_3 v = synthetic_volume(Voxel_type::FLOAT32, {{10, 10, 10}});
  for (const char* ext : {".nii", ".nii.gz", ".inr", ".inr.gz", ".nrrd"}) {
    BOOST_TEST_CONTEXT("format " << ext) {
      const std::string path = dir + "/t" + ext;
      write_volume(v, path);
      const std::size_t size = fs::file_size(path);
      truncate_file(path, size - 100); // data cut short
      BOOST_CHECK_EXCEPTION(read_volume(path), Error, has_code(Error_code::MALFORMED_FILE));
      truncate_file(path, 40); // header cut short
      BOOST_CHECK_EXCEPTION(read_volume(path), Error, has_code(Error_code::MALFORMED_FILE));
      write_bytes(path, std::vector<char>(1000, 'z')); // not the format at all
      BOOST_CHECK_EXCEPTION(read_volume(path), Error, has_code(Error_code::MALFORMED_FILE));
      write_bytes(path, {}); // empty
      BOOST_CHECK_EXCEPTION(read_volume(path), Error, has_code(Error_code::MALFORMED_FILE));
    }
  }
}

BOOST_AUTO_TEST_CASE(four_d_and_multi_component_are_unsupported) {
  const std::string dir = scratch_dir("unsupported");
  make_nifti(dir + "/4d.nii.gz", {{4, 4, 4, 4, 3, 1, 1, 1}}, DT_FLOAT32);
  BOOST_CHECK_EXCEPTION(read_volume(dir + "/4d.nii.gz"), Error,
                        (Has_code_and_text{Error_code::UNSUPPORTED_FORMAT, "dim[4] = 3"}));
  make_nifti(dir + "/vector.nii", {{5, 4, 4, 4, 1, 3, 1, 1}}, DT_FLOAT32,
             [](nifti_image* nim) { nim->intent_code = NIFTI_INTENT_VECTOR; });
  BOOST_CHECK_EXCEPTION(read_volume(dir + "/vector.nii"), Error,
                        (Has_code_and_text{Error_code::UNSUPPORTED_FORMAT, "multi-component"}));
  make_nifti(dir + "/rgb.nii", {{3, 4, 4, 4, 1, 1, 1, 1}}, DT_RGB24);
  BOOST_CHECK_EXCEPTION(read_volume(dir + "/rgb.nii"), Error,
                        (Has_code_and_text{Error_code::UNSUPPORTED_FORMAT, "components"}));
  make_nifti(dir + "/int8.nii", {{3, 4, 4, 4, 1, 1, 1, 1}}, DT_INT8);
  BOOST_CHECK_EXCEPTION(read_volume(dir + "/int8.nii"), Error,
                        has_code(Error_code::UNSUPPORTED_FORMAT));

  make_nrrd(dir + "/4d.nrrd", "type: uchar\ndimension: 4\nsizes: 3 2 2 2\n",
            std::vector<char>(24, 1));
  BOOST_CHECK_EXCEPTION(read_volume(dir + "/4d.nrrd"), Error,
                        has_code(Error_code::UNSUPPORTED_FORMAT));
  make_nrrd(dir + "/rgb.nrrd",
            "type: uchar\ndimension: 3\nsizes: 3 2 2\nkinds: RGB-color domain domain\n",
            std::vector<char>(12, 1));
  BOOST_CHECK_EXCEPTION(read_volume(dir + "/rgb.nrrd"), Error,
                        (Has_code_and_text{Error_code::UNSUPPORTED_FORMAT, "RGB-color"}));
  make_nrrd(dir + "/char.nrrd", "type: signed char\ndimension: 3\nsizes: 2 2 2\n",
            std::vector<char>(8, 1));
  BOOST_CHECK_EXCEPTION(read_volume(dir + "/char.nrrd"), Error,
                        has_code(Error_code::UNSUPPORTED_FORMAT));

  // INR with 3 components per voxel: patch the VDIM of a scalar file
  write_volume(synthetic_volume(Voxel_type::UINT8), dir + "/vector.inr");
  patch_file(dir + "/vector.inr", "VDIM=1", "VDIM=3");
  BOOST_CHECK_EXCEPTION(read_volume(dir + "/vector.inr"), Error,
                        (Has_code_and_text{Error_code::UNSUPPORTED_FORMAT, "3 components"}));
}

BOOST_AUTO_TEST_CASE(nan_voxels_are_non_finite_with_their_count) {
  const std::string dir = scratch_dir("nan");
  const float nan = std::numeric_limits<float>::quiet_NaN();
  const float inf = std::numeric_limits<float>::infinity();
  make_nifti(dir + "/nan.nii.gz", {{3, 4, 4, 4, 1, 1, 1, 1}}, DT_FLOAT32, [&](nifti_image* nim) {
    float* d = static_cast<float*>(nim->data);
    d[0] = nan;
    d[5] = nan;
    d[63] = inf;
  });
  BOOST_CHECK_EXCEPTION(read_volume(dir + "/nan.nii.gz"), Error,
                        (Has_code_and_text{Error_code::NON_FINITE_INPUT, "3 of 64"}));
  std::vector<float> values(8, 1.0f);
  values[2] = nan;
  make_nrrd(dir + "/nan.nrrd", "type: float\ndimension: 3\nsizes: 2 2 2\n", float_bytes(values));
  BOOST_CHECK_EXCEPTION(read_volume(dir + "/nan.nrrd"), Error,
                        (Has_code_and_text{Error_code::NON_FINITE_INPUT, "1 of 8"}));
  write_bytes(dir + "/nan.raw", float_bytes(values));
  BOOST_CHECK_EXCEPTION(read_raw_volume(dir + "/nan.raw", {{2, 2, 2}}, Voxel_type::FLOAT32), Error,
                        (Has_code_and_text{Error_code::NON_FINITE_INPUT, "1 of 8"}));
  // INR: a float volume whose first voxel is patched to NaN after the 256-byte header
  write_volume(synthetic_volume(Voxel_type::FLOAT32), dir + "/nan.inr");
  std::vector<char> b = file_bytes(dir + "/nan.inr");
  std::memcpy(b.data() + 256, &nan, sizeof(float));
  write_bytes(dir + "/nan.inr", b);
  BOOST_CHECK_EXCEPTION(read_volume(dir + "/nan.inr"), Error,
                        (Has_code_and_text{Error_code::NON_FINITE_INPUT, "1 of 60"}));
}

BOOST_AUTO_TEST_CASE(zero_or_negative_spacing) {
  const std::string dir = scratch_dir("spacing");
  // pixdim 0 (libnifti writes it; reading it replaces it by 1, we reject it)
  make_nifti(dir + "/zero.nii", {{3, 4, 4, 4, 1, 1, 1, 1}}, DT_UINT8, [](nifti_image* nim) {
    nim->pixdim[2] = 0.0;
    nim->dy = 0.0;
  });
  BOOST_CHECK_EXCEPTION(read_volume(dir + "/zero.nii"), Error,
                        (Has_code_and_text{Error_code::MALFORMED_FILE, "pixdim[2]"}));
  // pixdim -1: libnifti writes |pixdim|, so patch the stored float of pixdim[1]
  make_nifti(dir + "/negative.nii", {{3, 4, 4, 4, 1, 1, 1, 1}}, DT_UINT8);
  std::vector<char> b = file_bytes(dir + "/negative.nii");
  const float minus_one = -1.0f;
  std::memcpy(b.data() + offsetof(nifti_1_header, pixdim) + sizeof(float), &minus_one,
              sizeof(float));
  write_bytes(dir + "/negative.nii", b);
  BOOST_CHECK_EXCEPTION(read_volume(dir + "/negative.nii"), Error,
                        (Has_code_and_text{Error_code::MALFORMED_FILE, "pixdim[1]"}));
  // an sform with a zero column
  make_nifti(dir + "/sform.nii", {{3, 4, 4, 4, 1, 1, 1, 1}}, DT_UINT8, [](nifti_image* nim) {
    nim->sform_code = NIFTI_XFORM_SCANNER_ANAT;
    for (int r = 0; r < 4; ++r)
      for (int c = 0; c < 4; ++c)
        nim->sto_xyz.m[r][c] = (r == c && c != 1) ? 1.0 : 0.0;
  });
  BOOST_CHECK_EXCEPTION(read_volume(dir + "/sform.nii"), Error,
                        has_code(Error_code::MALFORMED_FILE));
  make_nrrd(dir + "/s.nrrd", "type: uchar\ndimension: 3\nsizes: 2 2 2\nspacings: 1 0 1\n",
            std::vector<char>(8, 1));
  BOOST_CHECK_EXCEPTION(read_volume(dir + "/s.nrrd"), Error, has_code(Error_code::MALFORMED_FILE));
  make_nrrd(dir + "/n.nrrd", "type: uchar\ndimension: 3\nsizes: 2 2 2\nspacings: 1 1 -2\n",
            std::vector<char>(8, 1));
  BOOST_CHECK_EXCEPTION(read_volume(dir + "/n.nrrd"), Error, has_code(Error_code::MALFORMED_FILE));
  make_nrrd(dir + "/d.nrrd",
            "type: uchar\ndimension: 3\nsizes: 2 2 2\nspace: right-anterior-superior\n"
            "space directions: (1,0,0) (0,0,0) (0,0,1)\n",
            std::vector<char>(8, 1));
  BOOST_CHECK_EXCEPTION(read_volume(dir + "/d.nrrd"), Error, has_code(Error_code::MALFORMED_FILE));
  write_volume(synthetic_volume(Voxel_type::UINT8), dir + "/s.inr");
  patch_file(dir + "/s.inr", "VX=0.5", "VX=0.0");
  BOOST_CHECK_EXCEPTION(read_volume(dir + "/s.inr"), Error, has_code(Error_code::MALFORMED_FILE));
  // raw: the spacing is a parameter
  write_bytes(dir + "/s.raw", std::vector<char>(8, 1));
  BOOST_CHECK_EXCEPTION(
      read_raw_volume(dir + "/s.raw", {{2, 2, 2}}, Voxel_type::UINT8, {{1.0, 0.0, 1.0}}), Error,
      has_code(Error_code::INVALID_PARAMETER));
  // writing: a spacing that is not positive, or not the matrix's
  Volume_3 v = synthetic_volume(Voxel_type::UINT8);
  v.spacing[1] = 0.0;
  v.voxel_to_world(1, 1) = 0.0;
  BOOST_CHECK_EXCEPTION(write_volume(v, dir + "/w.nii"), Error,
                        has_code(Error_code::INVALID_PARAMETER));
  v = synthetic_volume(Voxel_type::UINT8);
  v.spacing[0] = 3.0;
  BOOST_CHECK_EXCEPTION(write_volume(v, dir + "/w.nii"), Error,
                        has_code(Error_code::INVALID_PARAMETER));
  BOOST_CHECK(!fs::exists(dir + "/w.nii"));
}

BOOST_AUTO_TEST_CASE(raw_size_mismatch_states_both_sizes) {
  const std::string dir = scratch_dir("raw_size");
  write_bytes(dir + "/a.raw", std::vector<char>(119, 0));
  BOOST_CHECK_EXCEPTION(
      read_raw_volume(dir + "/a.raw", {{5, 4, 3}}, Voxel_type::UINT16), Error,
      (Has_code_and_text{Error_code::MALFORMED_FILE, "has 119 bytes, expected 120"}));
  write_bytes(dir + "/a.raw", std::vector<char>(121, 0));
  BOOST_CHECK_EXCEPTION(read_raw_volume(dir + "/a.raw", {{5, 4, 3}}, Voxel_type::UINT16), Error,
                        (Has_code_and_text{Error_code::MALFORMED_FILE, "expected 120"}));
  BOOST_CHECK_EXCEPTION(read_raw_volume(dir + "/a.raw", {{0, 4, 3}}, Voxel_type::UINT16), Error,
                        has_code(Error_code::INVALID_PARAMETER));
}

// NRRD geometry conventions: LPS space is converted to RAS; a detached .nhdr header is read.
BOOST_AUTO_TEST_CASE(nrrd_space_and_detached_header) {
  const std::string dir = scratch_dir("nrrd_space");
  std::vector<char> data(24);
  for (int i = 0; i < 24; ++i)
    data[i] = char(i);
  make_nrrd(dir + "/lps.nrrd",
            "type: uchar\ndimension: 3\nsizes: 2 3 4\nspace: left-posterior-superior\n"
            "space directions: (2,0,0) (0,3,0) (0,0,4)\nspace origin: (10,20,30)\n",
            data);
  const Volume_3 v = read_volume(dir + "/lps.nrrd");
  Eigen::Matrix4d expected;
  expected << -2, 0, 0, -10, 0, -3, 0, -20, 0, 0, 4, 30, 0, 0, 0, 1;
  BOOST_CHECK(v.voxel_to_world == expected);
  BOOST_CHECK(v.dims == (std::array<int, 3>{{2, 3, 4}}));
  BOOST_CHECK_EQUAL(v.at(1, 2, 3), 23.0);
  // spacings only, no space: axis aligned, origin from the axis mins, missing spacing = 1 mm
  make_nrrd(dir + "/spacings.nrrd",
            "type: uchar\ndimension: 3\nsizes: 2 3 4\nspacings: 0.5 nan 2\naxis mins: 1 2 3\n",
            data);
  const Volume_3 s = read_volume(dir + "/spacings.nrrd");
  expected << 0.5, 0, 0, 1, 0, 1, 0, 2, 0, 0, 2, 3, 0, 0, 0, 1;
  BOOST_CHECK(s.voxel_to_world == expected);
  // detached header pointing to raw data
  const std::string text =
      "NRRD0004\ntype: uchar\ndimension: 3\nsizes: 2 3 4\nencoding: raw\ndata file: d.raw\n\n";
  write_bytes(dir + "/d.nhdr", std::vector<char>(text.begin(), text.end()));
  write_bytes(dir + "/d.raw", data);
  const Volume_3 d = read_volume(dir + "/d.nhdr");
  BOOST_CHECK_EQUAL(d.at(1, 2, 3), 23.0);
  write_bytes(dir + "/d.raw", std::vector<char>(data.begin(), data.begin() + 20));
  BOOST_CHECK_EXCEPTION(read_volume(dir + "/d.nhdr"), Error, has_code(Error_code::MALFORMED_FILE));
}

// Failed writes: the right code and nothing left behind (no target, no temporary).
BOOST_AUTO_TEST_CASE(failed_writes_leave_nothing) {
  const std::string dir = scratch_dir("failed_writes");
  const Volume_3 good = synthetic_volume(Voxel_type::INT16);
  const char* extensions[] = {".nii", ".nii.gz", ".inr", ".inr.gz", ".nrrd", ".raw"};
  for (const char* ext : extensions) {
    BOOST_TEST_CONTEXT("format " << ext) {
      // into a directory that does not exist
      const std::string missing = dir + "/no_such_dir/v" + ext;
      BOOST_CHECK_EXCEPTION(write_volume(good, missing), Error,
                            (Has_code_and_text{Error_code::IO_ERROR, "does not exist"}));
      BOOST_CHECK(!fs::exists(dir + "/no_such_dir"));
      // onto a directory
      fs::create_directories(dir + "/isdir" + ext);
      BOOST_CHECK_EXCEPTION(write_volume(good, dir + "/isdir" + ext), Error,
                            has_code(Error_code::IO_ERROR));
      fs::remove(dir + "/isdir" + ext);
      // a name the file system refuses for the temporary file (longer than NAME_MAX)
      const std::string long_name = dir + "/" + std::string(245, 'n') + ext;
      BOOST_CHECK_EXCEPTION(write_volume(good, long_name), Error, has_code(Error_code::IO_ERROR));
      // NaN values
      Volume_3 nan = good;
      nan.data[7] = std::numeric_limits<double>::quiet_NaN();
      BOOST_CHECK_EXCEPTION(write_volume(nan, dir + "/nan" + ext), Error,
                            has_code(Error_code::NON_FINITE_INPUT));
      // an inconsistent volume
      Volume_3 short_data = good;
      short_data.data.pop_back();
      BOOST_CHECK_EXCEPTION(write_volume(short_data, dir + "/short" + ext), Error,
                            has_code(Error_code::INVALID_PARAMETER));
      // values out of the range of the storage type
      Volume_3 big = good;
      big.data[2] = 1e6;
      BOOST_CHECK_EXCEPTION(write_volume(big, dir + "/big" + ext), Error,
                            has_code(Error_code::INVALID_PARAMETER));
      BOOST_CHECK_MESSAGE(
          entries(dir).empty(),
          "left behind: " << (entries(dir).empty() ? std::string() : entries(dir).front()));
    }
  }
  Volume_3 nan = good;
  nan.data[0] = std::numeric_limits<double>::infinity();
  BOOST_CHECK_EXCEPTION(write_raw_volume(nan, dir + "/x.raw"), Error,
                        has_code(Error_code::NON_FINITE_INPUT));
  BOOST_CHECK(entries(dir).empty());
}

BOOST_AUTO_TEST_SUITE_END()
