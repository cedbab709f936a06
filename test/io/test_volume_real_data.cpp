// Copyright (c) 2026 CGAL_Lens4D developers.
// SPDX-License-Identifier: LGPL-3.0-or-later
//
// Real volumes from Debian packages (DATA.md): ch2.nii.gz and aal.nii.gz (mricron-data),
// liver.inr.gz and skull_2.9.inr (libcgal-demo, extracted into the build tree by CMake).

#include "test_io_helpers.h"

using namespace lens4d_test;

BOOST_AUTO_TEST_SUITE(volume_real_data)

BOOST_AUTO_TEST_CASE(ch2_reads_and_round_trips) {
  require_data(LENS4D_CH2_PATH, "mricron-data");
  const std::string dir = scratch_dir("ch2");
  const Volume_3 ch2 = read_volume(LENS4D_CH2_PATH);
  BOOST_CHECK(ch2.dims == (std::array<int, 3>{{181, 217, 181}}));
  BOOST_CHECK(ch2.type == Voxel_type::UINT8);
  BOOST_CHECK(!ch2.is_label_image);
  Eigen::Matrix4d expected;
  expected << 1, 0, 0, -90, 0, 1, 0, -125, 0, 0, 1, -71, 0, 0, 0, 1;
  BOOST_CHECK(ch2.voxel_to_world == expected);
  BOOST_CHECK(ch2.spacing == (std::array<double, 3>{{1.0, 1.0, 1.0}}));
  BOOST_REQUIRE(ch2.nifti);
  BOOST_CHECK_EQUAL(ch2.nifti->version, 1);
  BOOST_CHECK_EQUAL(ch2.nifti->sform_code, 4); // MNI_152
  BOOST_CHECK_EQUAL(ch2.nifti->qform_code, 0);
  BOOST_CHECK_EQUAL(ch2.nifti->descrip, "spm - algebra");
  const auto range = ch2.value_range();
  BOOST_CHECK_EQUAL(range.first, 0.0);
  BOOST_CHECK_GT(range.second, 100.0);
  BOOST_CHECK_LE(range.second, 255.0);

  for (const char* ext : {".nii", ".nii.gz", ".nrrd", ".inr", ".inr.gz"}) {
    BOOST_TEST_CONTEXT("format " << ext) {
      const std::string path = dir + "/ch2" + ext;
      write_volume(ch2, path);
      const Volume_3 back = read_volume(path);
      check_same_volume(ch2, back);
    }
  }
  // NIfTI: the header fields come back unchanged
  const Volume_3 back = read_volume(dir + "/ch2.nii.gz");
  BOOST_REQUIRE(back.nifti);
  const Nifti_header &a = *ch2.nifti, &b = *back.nifti;
  BOOST_CHECK(a.dim == b.dim);
  BOOST_CHECK(a.pixdim == b.pixdim);
  BOOST_CHECK_EQUAL(a.datatype, b.datatype);
  BOOST_CHECK_EQUAL(a.qform_code, b.qform_code);
  BOOST_CHECK_EQUAL(a.sform_code, b.sform_code);
  BOOST_CHECK(a.sform == b.sform);
  BOOST_CHECK(a.qform == b.qform);
  BOOST_CHECK_EQUAL(a.quatern_b, b.quatern_b);
  BOOST_CHECK_EQUAL(a.qoffset_x, b.qoffset_x);
  BOOST_CHECK_EQUAL(a.qfac, b.qfac);
  BOOST_CHECK_EQUAL(a.scl_slope, b.scl_slope);
  BOOST_CHECK_EQUAL(a.scl_inter, b.scl_inter);
  BOOST_CHECK_EQUAL(a.xyz_units, b.xyz_units);
  BOOST_CHECK_EQUAL(a.descrip, b.descrip);
  // raw
  write_raw_volume(ch2, dir + "/ch2.raw");
  check_same_volume(
      ch2, read_raw_volume(dir + "/ch2.raw", ch2.dims, ch2.type, ch2.spacing, ch2.origin()));
  BOOST_CHECK_EQUAL(entries(dir).size(), 6u);
}

BOOST_AUTO_TEST_CASE(truncated_ch2_is_malformed) {
  require_data(LENS4D_CH2_PATH, "mricron-data");
  const std::string dir = scratch_dir("ch2_truncated");
  const std::vector<char> bytes = file_bytes(LENS4D_CH2_PATH);
  write_bytes(dir + "/half.nii.gz",
              std::vector<char>(bytes.begin(), bytes.begin() + bytes.size() / 2));
  BOOST_CHECK_EXCEPTION(read_volume(dir + "/half.nii.gz"), Error,
                        (Has_code_and_text{Error_code::MALFORMED_FILE, "truncated"}));
  write_bytes(dir + "/head.nii.gz", std::vector<char>(bytes.begin(), bytes.begin() + 100));
  BOOST_CHECK_EXCEPTION(read_volume(dir + "/head.nii.gz"), Error,
                        has_code(Error_code::MALFORMED_FILE));
}

BOOST_AUTO_TEST_CASE(aal_is_a_label_image_on_the_ch2_grid) {
  require_data(LENS4D_AAL_PATH, "mricron-data");
  require_data(LENS4D_CH2_PATH, "mricron-data");
  const Volume_3 aal = read_volume(LENS4D_AAL_PATH);
  const Volume_3 ch2 = read_volume(LENS4D_CH2_PATH);
  BOOST_CHECK(aal.dims == ch2.dims);
  BOOST_CHECK(aal.voxel_to_world == ch2.voxel_to_world);
  BOOST_CHECK(aal.is_label_image);
  BOOST_CHECK(is_integer_voxel_type(aal.type));
  std::size_t hippocampus = 0, thalamus = 0, non_integer = 0;
  for (double x : aal.data) {
    if (x != std::round(x)) ++non_integer;
    if (x == 37) ++hippocampus;
    if (x == 77) ++thalamus;
  }
  BOOST_CHECK_EQUAL(non_integer, 0u);
  BOOST_CHECK_GT(hippocampus, 1000u);
  BOOST_CHECK_GT(thalamus, 1000u);
  const std::string dir = scratch_dir("aal");
  write_volume(aal, dir + "/aal.nii.gz");
  const Volume_3 back = read_volume(dir + "/aal.nii.gz");
  check_same_volume(aal, back);
  BOOST_CHECK(back.is_label_image);
}

BOOST_AUTO_TEST_CASE(liver_inr_round_trips) {
  require_data(LENS4D_LIVER_PATH, "libcgal-demo");
  const std::string dir = scratch_dir("liver");
  const Volume_3 liver = read_volume(LENS4D_LIVER_PATH);
  BOOST_CHECK(liver.dims == (std::array<int, 3>{{438, 353, 165}}));
  BOOST_CHECK(liver.type == Voxel_type::UINT8);
  for (int d = 0; d < 3; ++d)
    BOOST_CHECK_GT(liver.spacing[d], 0.0);
  BOOST_CHECK_GT(liver.value_range().second, 0.0);
  write_volume(liver, dir + "/liver.inr");
  BOOST_CHECK(!is_gzip(dir + "/liver.inr"));
  check_same_volume(liver, read_volume(dir + "/liver.inr"));
  write_volume(liver, dir + "/liver.inr.gz");
  BOOST_CHECK(is_gzip(dir + "/liver.inr.gz"));
  check_same_volume(liver, read_volume(dir + "/liver.inr.gz"));
  write_volume(liver, dir + "/liver.nrrd");
  check_same_volume(liver, read_volume(dir + "/liver.nrrd"));
  // NIfTI-1 stores the spacing in float32
  write_volume(liver, dir + "/liver.nii.gz");
  check_same_volume(liver, read_volume(dir + "/liver.nii.gz"), 1e-6, 1e-6);
}

BOOST_AUTO_TEST_CASE(skull_float_inr_round_trips) {
  require_data(LENS4D_SKULL_PATH, "libcgal-demo");
  const std::string dir = scratch_dir("skull");
  const Volume_3 skull = read_volume(LENS4D_SKULL_PATH);
  BOOST_CHECK(skull.dims == (std::array<int, 3>{{64, 64, 64}}));
  BOOST_CHECK(skull.type == Voxel_type::FLOAT32);
  const auto range = skull.value_range();
  BOOST_CHECK(range.first < 2.9 && range.second > 2.9); // the iso-value is inside the range
  for (const char* ext : {".inr", ".nrrd", ".nii"}) {
    BOOST_TEST_CONTEXT("format " << ext) {
      write_volume(skull, dir + "/skull" + ext);
      check_same_volume(skull, read_volume(dir + "/skull" + ext), 1e-6, 1e-6);
    }
  }
}

BOOST_AUTO_TEST_SUITE_END()
