// Copyright (c) 2026 CGAL_Lens4D developers.
// SPDX-License-Identifier: LGPL-3.0-or-later
//
// Round trips of synthetic volumes through every format and voxel type: dims, spacing, the 4x4
// voxel-to-world matrix and every value must come back exactly.

#include "test_io_helpers.h"

#include "internal/rounding.h"

#include <cfloat>
#include <cmath>
#include <cstring>
#include <limits>
#include <random>

using namespace lens4d_test;

BOOST_AUTO_TEST_SUITE(volume_roundtrip)

BOOST_AUTO_TEST_CASE(volume_helpers) {
  Volume_3 v = synthetic_volume(Voxel_type::INT16);
  BOOST_CHECK_EQUAL(v.number_of_voxels(), 60u);
  BOOST_CHECK_EQUAL(v.index(1, 2, 1), 1u + 5u * (2u + 4u * 1u));
  BOOST_CHECK_EQUAL(v.at(4, 3, 2), v.data.back());
  BOOST_CHECK_EXCEPTION(v.at(5, 0, 0), Error, has_code(Error_code::INVALID_PARAMETER));
  BOOST_CHECK_EXCEPTION(v.at(0, -1, 0), Error, has_code(Error_code::INVALID_PARAMETER));
  const Eigen::Vector3d p = v.world_of_voxel(2, 3, 1);
  BOOST_CHECK_SMALL((p - Eigen::Vector3d(-10.5 + 1.0, 20.25 + 3.75, 3.0 + 2.0)).norm(), 1e-12);
  BOOST_CHECK_SMALL((v.voxel_of_world(p) - Eigen::Vector3d(2, 3, 1)).norm(), 1e-12);
  BOOST_CHECK_SMALL((v.origin() - Eigen::Vector3d(-10.5, 20.25, 3.0)).norm(), 0.0);
  const auto range = v.value_range();
  BOOST_CHECK_EQUAL(range.first, -32768.0);
  BOOST_CHECK_EQUAL(range.second, 32767.0);

  v.set_voxel_to_world(rotated_voxel_to_world(false));
  BOOST_CHECK_CLOSE(v.spacing[0], 0.8, 1e-10);
  BOOST_CHECK_CLOSE(v.spacing[1], 1.1, 1e-10);
  BOOST_CHECK_CLOSE(v.spacing[2], 2.5, 1e-10);
  BOOST_CHECK_SMALL(
      (v.voxel_of_world(v.world_of_voxel(0.5, 1.5, 2.5)) - Eigen::Vector3d(0.5, 1.5, 2.5)).norm(),
      1e-12);
  BOOST_CHECK_NO_THROW(check_volume(v));
  Eigen::Matrix4d singular = Eigen::Matrix4d::Identity();
  singular(2, 2) = 0.0;
  BOOST_CHECK_EXCEPTION(v.set_voxel_to_world(singular), Error,
                        has_code(Error_code::INVALID_PARAMETER));
  BOOST_CHECK_EXCEPTION(
      make_volume({{0, 1, 1}}, {{1, 1, 1}}, Eigen::Vector3d::Zero(), Voxel_type::UINT8), Error,
      has_code(Error_code::INVALID_PARAMETER));
  BOOST_CHECK_EXCEPTION(
      make_volume({{1, 1, 1}}, {{1, -1, 1}}, Eigen::Vector3d::Zero(), Voxel_type::UINT8), Error,
      has_code(Error_code::INVALID_PARAMETER));
  BOOST_CHECK_EQUAL(voxel_type_size(Voxel_type::FLOAT64), 8u);
  BOOST_CHECK(is_integer_voxel_type(Voxel_type::UINT16));
  BOOST_CHECK(!is_integer_voxel_type(Voxel_type::FLOAT32));
}

// Every format and every voxel type, axis-aligned geometry (the one that INR and raw can store).
BOOST_AUTO_TEST_CASE(axis_aligned_all_formats_all_types) {
  const std::string dir = scratch_dir("axis_aligned");
  const char* extensions[] = {".nii", ".nii.gz", ".inr", ".inr.gz", ".nrrd"};
  for (Voxel_type type : all_voxel_types)
    for (const char* ext : extensions) {
      BOOST_TEST_CONTEXT("type " << voxel_type_name(type) << ", format " << ext) {
        const Volume_3 v = synthetic_volume(type);
        const std::string path = dir + "/v_" + voxel_type_name(type) + ext;
        write_volume(v, path);
        const Volume_3 back = read_volume(path);
        check_same_volume(v, back);
        BOOST_CHECK_EQUAL(back.is_label_image, false);
      }
    }
  // nothing but the written files (no temporary left)
  BOOST_CHECK_EQUAL(entries(dir).size(), 6u * 5u);
}

BOOST_AUTO_TEST_CASE(raw_all_types) {
  const std::string dir = scratch_dir("raw");
  for (Voxel_type type : all_voxel_types) {
    BOOST_TEST_CONTEXT("type " << voxel_type_name(type)) {
      const Volume_3 v = synthetic_volume(type);
      const std::string path = dir + "/v_" + voxel_type_name(type) + ".raw";
      write_raw_volume(v, path);
      BOOST_CHECK_EQUAL(fs::file_size(path), v.number_of_voxels() * voxel_type_size(type));
      check_same_volume(v, read_raw_volume(path, v.dims, type, v.spacing, v.origin()));
      // write_volume dispatches .raw to the same writer
      write_volume(v, path);
      check_same_volume(v, read_raw_volume(path, v.dims, type, v.spacing, v.origin()));
    }
  }
  // little-endian, x fastest
  Volume_3 v = make_volume({{2, 1, 1}}, {{1, 1, 1}}, Eigen::Vector3d::Zero(), Voxel_type::UINT16);
  v.data = {0x0102, 0x0304};
  write_raw_volume(v, dir + "/order.raw");
  const std::vector<char> b = file_bytes(dir + "/order.raw");
  BOOST_REQUIRE_EQUAL(b.size(), 4u);
  BOOST_CHECK(b[0] == 0x02 && b[1] == 0x01 && b[2] == 0x04 && b[3] == 0x03);
  BOOST_CHECK_EQUAL(entries(dir).size(), 7u);
}

// A rotated, reflected, anisotropic sform through NIfTI-1 (float32 matrices: exact when the
// entries are float32 values, 1e-5 mm otherwise), NIfTI-2 (double: exact) and NRRD (exact).
BOOST_AUTO_TEST_CASE(rotated_geometry) {
  const std::string dir = scratch_dir("rotated");
  for (Voxel_type type :
       {Voxel_type::UINT8, Voxel_type::INT16, Voxel_type::FLOAT32, Voxel_type::FLOAT64}) {
    BOOST_TEST_CONTEXT("type " << voxel_type_name(type)) {
      Volume_3 v = synthetic_volume(type, {{6, 5, 4}});
      v.set_voxel_to_world(rotated_voxel_to_world(true));
      for (const char* ext : {".nii", ".nii.gz", ".nrrd"}) {
        BOOST_TEST_CONTEXT("format " << ext) {
          const std::string path = dir + "/f_" + voxel_type_name(type) + ext;
          write_volume(v, path);
          const Volume_3 back = read_volume(path);
          check_same_volume(v, back);
          BOOST_CHECK_LT((back.voxel_to_world.block<3, 3>(0, 0).determinant()), 0.0);
        }
      }
      // double-precision matrix
      v.set_voxel_to_world(rotated_voxel_to_world(false));
      write_volume(v, dir + "/d_nrrd.nrrd");
      check_same_volume(v, read_volume(dir + "/d_nrrd.nrrd"));
      write_volume(v, dir + "/d_nifti1.nii");
      check_same_volume(v, read_volume(dir + "/d_nifti1.nii"), 1e-5, 1e-6);
      // NIfTI-2 keeps doubles
      Volume_3 v2 = v;
      v2.nifti = Nifti_header();
      v2.nifti->version = 2;
      write_volume(v2, dir + "/d_nifti2.nii.gz");
      const Volume_3 back2 = read_volume(dir + "/d_nifti2.nii.gz");
      check_same_volume(v, back2);
      BOOST_REQUIRE(back2.nifti);
      BOOST_CHECK_EQUAL(back2.nifti->version, 2);
      BOOST_CHECK_EQUAL(back2.nifti->sform_code, 1);
      BOOST_CHECK_EQUAL(back2.nifti->qform_code, 1);
      BOOST_CHECK_EQUAL(back2.nifti->qfac, -1.0);
      // the qform (rigid + scaling) is the sform here: no shear
      BOOST_CHECK_SMALL((back2.nifti->qform - back2.nifti->sform).cwiseAbs().maxCoeff(), 1e-9);
    }
  }
  // INR cannot store a rotation: refused, nothing written
  Volume_3 v = synthetic_volume(Voxel_type::UINT8);
  v.set_voxel_to_world(rotated_voxel_to_world(true));
  const auto before = entries(dir);
  BOOST_CHECK_EXCEPTION(write_volume(v, dir + "/rotated.inr"), Error,
                        has_code(Error_code::UNSUPPORTED_FORMAT));
  BOOST_CHECK(entries(dir) == before);
}

// A NIfTI read-then-write keeps dims, pixdim, qform, sform, their codes, scl_slope/inter,
// datatype, intent and description.
BOOST_AUTO_TEST_CASE(nifti_header_preserved) {
  const std::string dir = scratch_dir("nifti_header");
  Volume_3 v = synthetic_volume(Voxel_type::INT16);
  v.set_voxel_to_world(rotated_voxel_to_world(true));
  Nifti_header h;
  h.scl_slope = 0.5;
  h.scl_inter = -3.0;
  h.datatype = 4; // DT_INT16
  h.descrip = "CGAL_Lens4D test";
  h.intent_name = "test";
  h.sform_code = 3; // Talairach
  h.qform_code = 2; // aligned
  h.xyz_units = 2;  // mm
  v.nifti = h;
  // values representable as stored * 0.5 - 3
  for (std::size_t i = 0; i < v.data.size(); ++i)
    v.data[i] = double(long(i * 37) % 2000 - 1000) * 0.5 - 3.0;
  write_volume(v, dir + "/a.nii");
  const Volume_3 a = read_volume(dir + "/a.nii");
  check_same_volume(v, a);
  BOOST_REQUIRE(a.nifti);
  BOOST_CHECK_EQUAL(a.nifti->scl_slope, 0.5);
  BOOST_CHECK_EQUAL(a.nifti->scl_inter, -3.0);
  BOOST_CHECK_EQUAL(a.nifti->sform_code, 3);
  BOOST_CHECK_EQUAL(a.nifti->qform_code, 2);
  BOOST_CHECK_EQUAL(a.nifti->descrip, "CGAL_Lens4D test");
  BOOST_CHECK_EQUAL(a.nifti->intent_name, "test");

  // second trip: the header geometry is written unchanged, field by field
  write_volume(a, dir + "/b.nii.gz");
  const Volume_3 b = read_volume(dir + "/b.nii.gz");
  check_same_volume(a, b);
  BOOST_REQUIRE(b.nifti);
  const Nifti_header &ha = *a.nifti, &hb = *b.nifti;
  BOOST_CHECK(ha.dim == hb.dim);
  BOOST_CHECK(ha.pixdim == hb.pixdim);
  BOOST_CHECK_EQUAL(ha.datatype, hb.datatype);
  BOOST_CHECK_EQUAL(ha.quatern_b, hb.quatern_b);
  BOOST_CHECK_EQUAL(ha.quatern_c, hb.quatern_c);
  BOOST_CHECK_EQUAL(ha.quatern_d, hb.quatern_d);
  BOOST_CHECK_EQUAL(ha.qoffset_x, hb.qoffset_x);
  BOOST_CHECK_EQUAL(ha.qoffset_y, hb.qoffset_y);
  BOOST_CHECK_EQUAL(ha.qoffset_z, hb.qoffset_z);
  BOOST_CHECK_EQUAL(ha.qfac, hb.qfac);
  BOOST_CHECK(ha.qform == hb.qform);
  BOOST_CHECK(ha.sform == hb.sform);
  BOOST_CHECK_EQUAL(hb.scl_slope, 0.5);

  // changing the storage type drops the scaling; changing the geometry rewrites the sform
  Volume_3 c = a;
  c.type = Voxel_type::FLOAT32;
  Eigen::Matrix4d m = c.voxel_to_world;
  m.block<3, 1>(0, 3) += Eigen::Vector3d(1, 2, 3);
  c.set_voxel_to_world(m);
  write_volume(c, dir + "/c.nii");
  const Volume_3 cb = read_volume(dir + "/c.nii");
  check_same_volume(c, cb, 1e-5, 1e-6);
  BOOST_CHECK_EQUAL(cb.nifti->datatype, 16); // DT_FLOAT32
  BOOST_CHECK_EQUAL(cb.nifti->scl_slope, 0.0);
  BOOST_CHECK_EQUAL(cb.nifti->sform_code, 3);
}

BOOST_AUTO_TEST_CASE(label_image_intent) {
  const std::string dir = scratch_dir("label");
  Volume_3 v = synthetic_volume(Voxel_type::UINT8);
  v.is_label_image = true;
  write_volume(v, dir + "/labels.nii.gz");
  const Volume_3 back = read_volume(dir + "/labels.nii.gz");
  BOOST_CHECK(back.is_label_image);
  BOOST_CHECK_EQUAL(back.nifti->intent_code, 1002); // NIFTI_INTENT_LABEL
  check_same_volume(v, back);
  Volume_3 f = synthetic_volume(Voxel_type::FLOAT32);
  f.is_label_image = true;
  BOOST_CHECK_EXCEPTION(write_volume(f, dir + "/f.nii"), Error,
                        has_code(Error_code::INVALID_PARAMETER));
}

// Integer storage: values are rounded; out of range values throw (default) or are clamped.
BOOST_AUTO_TEST_CASE(value_conversion) {
  const std::string dir = scratch_dir("conversion");
  Volume_3 v = make_volume({{4, 1, 1}}, {{1, 1, 1}}, Eigen::Vector3d::Zero(), Voxel_type::UINT8);
  v.data = {0.4, 1.5, 254.6, 17.0};
  write_volume(v, dir + "/rounded.nrrd");
  const Volume_3 r = read_volume(dir + "/rounded.nrrd");
  BOOST_CHECK(r.data == std::vector<double>({0.0, 2.0, 255.0, 17.0}));
  v.data = {-3.0, 1.0, 300.0, 255.6};
  BOOST_CHECK_EXCEPTION(write_volume(v, dir + "/out_of_range.nii"), Error,
                        (Has_code_and_text{Error_code::INVALID_PARAMETER, "3 of 4 values"}));
  BOOST_CHECK(!fs::exists(dir + "/out_of_range.nii"));
  write_volume(v, dir + "/clamped.nii", Out_of_range_policy::CLAMP);
  BOOST_CHECK(read_volume(dir + "/clamped.nii").data == std::vector<double>({0, 1, 255, 255}));
  // float32 storage of doubles rounds to float
  Volume_3 f = make_volume({{2, 1, 1}}, {{1, 1, 1}}, Eigen::Vector3d::Zero(), Voxel_type::FLOAT32);
  f.data = {1.0 / 3.0, 1e39};
  BOOST_CHECK_EXCEPTION(write_volume(f, dir + "/big.nrrd"), Error,
                        has_code(Error_code::INVALID_PARAMETER));
  f.data = {1.0 / 3.0, -2.0};
  write_volume(f, dir + "/third.nrrd");
  BOOST_CHECK_EQUAL(read_volume(dir + "/third.nrrd").data[0], double(float(1.0 / 3.0)));
}

// .inr is really uncompressed (CGAL's own writer would gzip it), .inr.gz and .nii.gz are gzip.
BOOST_AUTO_TEST_CASE(compression_follows_the_extension) {
  const std::string dir = scratch_dir("compression");
  const Volume_3 v = synthetic_volume(Voxel_type::INT32);
  write_volume(v, dir + "/a.inr");
  write_volume(v, dir + "/a.inr.gz");
  write_volume(v, dir + "/a.nii");
  write_volume(v, dir + "/a.nii.gz");
  write_volume(v, dir + "/UPPER.NII.GZ");
  BOOST_CHECK(!is_gzip(dir + "/a.inr"));
  BOOST_CHECK(is_gzip(dir + "/a.inr.gz"));
  BOOST_CHECK(!is_gzip(dir + "/a.nii"));
  BOOST_CHECK(is_gzip(dir + "/a.nii.gz"));
  BOOST_CHECK(is_gzip(dir + "/UPPER.NII.GZ"));
  const std::vector<char> inr = file_bytes(dir + "/a.inr");
  BOOST_CHECK_EQUAL(std::string(inr.begin(), inr.begin() + 12), "#INRIMAGE-4#");
  // 256-byte header + data
  BOOST_CHECK_EQUAL(inr.size(), 256u + v.number_of_voxels() * 4u);
  BOOST_CHECK_EQUAL(fs::file_size(dir + "/a.nii"), 352u + v.number_of_voxels() * 4u);
  check_same_volume(v, read_volume(dir + "/UPPER.NII.GZ"));
}

// Writing over an existing file: a failed write leaves the old file untouched.
BOOST_AUTO_TEST_CASE(overwrite_is_atomic) {
  const std::string dir = scratch_dir("overwrite");
  const Volume_3 v = synthetic_volume(Voxel_type::UINT8);
  write_volume(v, dir + "/a.nii.gz");
  const std::vector<char> old = file_bytes(dir + "/a.nii.gz");
  Volume_3 bad = v;
  bad.data[3] = 1000.0;
  BOOST_CHECK_EXCEPTION(write_volume(bad, dir + "/a.nii.gz"), Error,
                        has_code(Error_code::INVALID_PARAMETER));
  BOOST_CHECK(file_bytes(dir + "/a.nii.gz") == old);
  BOOST_CHECK_EQUAL(entries(dir).size(), 1u);
  Volume_3 w = v;
  w.data[3] = 7.0;
  write_volume(w, dir + "/a.nii.gz");
  BOOST_CHECK_EQUAL(read_volume(dir + "/a.nii.gz").data[3], 7.0);
  BOOST_CHECK_EQUAL(entries(dir).size(), 1u);
}

// The writer's rounding of integer-typed volumes (internal::round_half_away) is std::round bit
// for bit: halves both ways, the doubles next to them, -0, the 2^52/2^53 boundaries, huge
// values, infinities, NaN, subnormals, and random values over every exponent.
BOOST_AUTO_TEST_CASE(writer_rounding_is_std_round) {
  using CGAL::Lens4D::internal::round_half_away;
  std::vector<double> xs = {0.0,
                            0.5,
                            1.5,
                            2.5,
                            3.5,
                            0.49999999999999994,
                            1.4999999999999998,
                            2.4999999999999996,
                            0.5000000000000001,
                            4503599627370495.5,
                            4503599627370496.0,
                            4503599627370497.0,
                            9007199254740993.0,
                            2147483647.5,
                            2147483648.5,
                            65535.5,
                            32767.5,
                            255.5,
                            DBL_MAX,
                            DBL_MIN,
                            4.9e-324,
                            1e-300,
                            0.7,
                            1e300,
                            std::numeric_limits<double>::infinity()};
  for (double h = 0.5; h < 1e7; h = 2 * h + 1) // halves and their neighbours
    for (double x : {h, std::nextafter(h, 0.0), std::nextafter(h, 1e300)})
      xs.push_back(x);
  std::mt19937_64 random(7);
  for (int i = 0; i < 200000; ++i) {
    std::uint64_t bits = random();
    double x;
    std::memcpy(&x, &bits, sizeof x); // every exponent
    xs.push_back(x);
    xs.push_back(std::ldexp(double(random() % 4096), -int(random() % 12))); // multiples of 2^-k
  }
  const std::size_t n = xs.size();
  for (std::size_t i = 0; i < n; ++i)
    xs.push_back(-xs[i]);
  xs.push_back(std::numeric_limits<double>::quiet_NaN());
  std::size_t differ = 0;
  for (double x : xs) {
    const double a = round_half_away(x), b = std::round(x);
    if (std::isnan(b) ? !std::isnan(a) : std::memcmp(&a, &b, sizeof a) != 0) {
      if (++differ < 5) BOOST_ERROR("round_half_away(" << x << ") = " << a << ", round: " << b);
    }
  }
  BOOST_CHECK_EQUAL(differ, 0u);
}

BOOST_AUTO_TEST_SUITE_END()
