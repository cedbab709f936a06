// Copyright (c) 2026 CGAL_Lens4D developers.
// SPDX-License-Identifier: LGPL-3.0-or-later
//
// Hostile inputs against the readers (issue 14), as one table: each row makes its input in a
// scratch folder, calls a reader, and expects an Error with a code and a message fragment (or,
// for the rows that must be accepted, no error and the expected volume). Every message must be
// one line. The rows cover the crashes found by hand (NIfTI-2 dims wrapping past 2^64, a long
// NRRD line reaching Teem's stack buffer), the weak spots of the format libraries (vox_offset
// clamped by libnifti, detached data files anywhere), sizes claimed beyond the file or the
// memory budget (checked before allocating), and what the fuzzers found.

#include "test_io_helpers.h"

#include <CGAL_Lens4D/IO/deformation_io.h>
#include <CGAL_Lens4D/IO/surface_io.h>
#include <CGAL_Lens4D/volume_mesh.h>

#include <nifti/nifti1.h>
#include <nifti/nifti2.h>
#include <zlib.h>

#include <cstring>
#include <functional>

#include <sys/stat.h>
#include <unistd.h>

using namespace lens4d_test;
namespace P = CGAL::Lens4D::parameters;

namespace {

bool ends_with(const std::string& s, const std::string& t) {
  return s.size() >= t.size() && s.compare(s.size() - t.size(), t.size(), t) == 0;
}

/// A NIfTI-1 single file (.nii, or gzip-compressed for .nii.gz): the header with these
/// fields, the 4-byte extender, then `data_bytes` bytes of data.
void make_nifti1(const std::string& path, const std::array<int, 4>& dims, int datatype, int bitpix,
                 float vox_offset, std::size_t data_bytes) {
  nifti_1_header h;
  std::memset(&h, 0, sizeof(h));
  h.sizeof_hdr = 348;
  h.dim[0] = short(dims[0]);
  for (int d = 1; d <= 3; ++d)
    h.dim[d] = short(dims[d]);
  for (int d = 4; d <= 7; ++d)
    h.dim[d] = 1;
  h.datatype = short(datatype);
  h.bitpix = short(bitpix);
  for (int d = 0; d < 8; ++d)
    h.pixdim[d] = 1.0f;
  h.vox_offset = vox_offset;
  std::memcpy(h.magic, "n+1", 4);
  std::vector<char> bytes(sizeof(h) + 4 + data_bytes, 0);
  std::memcpy(bytes.data(), &h, sizeof(h));
  if (ends_with(path, ".gz")) {
    gzFile f = gzopen(path.c_str(), "wb");
    gzwrite(f, bytes.data(), unsigned(bytes.size()));
    gzclose(f);
  } else
    write_bytes(path, bytes);
}

/// A NIfTI-2 single file with 64-bit dims.
void make_nifti2(const std::string& path, const std::array<std::int64_t, 4>& dims,
                 std::size_t data_bytes, short datatype = DT_UINT8) {
  nifti_2_header h;
  std::memset(&h, 0, sizeof(h));
  h.sizeof_hdr = 540;
  std::memcpy(h.magic, "n+2\0\r\n\032\n", 8);
  h.datatype = datatype;
  h.bitpix = 8;
  h.dim[0] = dims[0];
  for (int d = 1; d <= 3; ++d)
    h.dim[d] = dims[d];
  for (int d = 4; d <= 7; ++d)
    h.dim[d] = 1;
  for (int d = 0; d < 8; ++d)
    h.pixdim[d] = 1.0;
  h.vox_offset = 544;
  h.scl_slope = 1.0;
  std::vector<char> bytes(sizeof(h) + 4 + data_bytes, 0);
  std::memcpy(bytes.data(), &h, sizeof(h));
  write_bytes(path, bytes);
}

void make_text(const std::string& path, const std::string& text) {
  write_bytes(path, std::vector<char>(text.begin(), text.end()));
}

std::string nrrd_header(const std::string& fields) {
  return "NRRD0004\n" + fields;
}

/// A small INR header claiming `x` x `y` x `z` uint8 voxels, followed by `data_bytes` bytes.
void make_inr(const std::string& path, int x, int y, int z, std::size_t data_bytes) {
  std::string h = "#INRIMAGE-4#{\nXDIM=" + std::to_string(x) + "\nYDIM=" + std::to_string(y) +
                  "\nZDIM=" + std::to_string(z) +
                  "\nVDIM=1\nTYPE=unsigned fixed\nPIXSIZE=8 bits\nSCALE=2**0\nCPU=decm\n"
                  "VX=1\nVY=1\nVZ=1\n";
  h += std::string(252 - h.size(), '\n') + "##}\n";
  h += std::string(data_bytes, '\1');
  make_text(path, h);
}

std::string deformation_text(const std::string& counts_and_body) {
  return "CGAL_Lens4D deformation 1\ndims 2 2 2\nvoxel_to_world 1 0 0 0 0 1 0 0 0 0 1 0 0 0 0 "
         "1\n" +
         counts_and_body;
}

/// One row of the table: `make(dir)` writes the input and returns its path, `call(path)`
/// reads it. `fragment` empty: the call must succeed (it checks what it read itself).
struct Row {
  const char* name;
  std::function<std::string(const std::string&)> make;
  std::function<void(const std::string&)> call;
  Error_code code;
  const char* fragment;
};

const std::uint64_t big_budget = std::uint64_t(1) << 50; // past the machine: file checks first

void read_big(const std::string& p) {
  read_volume(p, P::maximum_memory(big_budget));
}
void read_small(const std::string& p) {
  read_volume(p, P::maximum_memory(std::uint64_t(1) << 20));
}
void read_default(const std::string& p) {
  read_volume(p);
}

using E = Error_code;

std::vector<Row> nifti_rows() {
  return {
      {"nifti2 dims 2^30 x 2^30 x 16 wrap past 2^64",
       [](const std::string& d) {
         make_nifti2(d + "/wrap.nii", {3, std::int64_t(1) << 30, std::int64_t(1) << 30, 16}, 8);
         return d + "/wrap.nii";
       },
       read_default, E::MALFORMED_FILE, "past 2^64"},
      {"nifti2 dim[0] = 1876326489246100992 (libnifti overflowed its stack; fuzz_nifti)",
       [](const std::string& d) {
         make_nifti2(d + "/dim0.nii", {1876326489246100992, 4, 3, 2}, 24);
         return d + "/dim0.nii";
       },
       read_default, E::MALFORMED_FILE, "dim[0] = 1876326489246100992 is not"},
      {"nifti2 datatype 7170 and a huge dim[0] (fuzz_nifti)",
       [](const std::string& d) {
         make_nifti2(d + "/type.nii", {1876326489246100992, 4, 3, 2}, 24, 7170);
         return d + "/type.nii";
       },
       read_default, E::UNSUPPORTED_FORMAT, "NIfTI datatype 7170"},
      {"nifti2 dim 2^40 in one axis",
       [](const std::string& d) {
         make_nifti2(d + "/long.nii", {3, std::int64_t(1) << 40, 1, 1}, 8);
         return d + "/long.nii";
       },
       read_big, E::MALFORMED_FILE, "more than 2^30 voxels"},
      {"nifti1 vox_offset 100 (libnifti clamps it to 352)",
       [](const std::string& d) {
         make_nifti1(d + "/off.nii", {3, 2, 2, 2}, DT_UINT8, 8, 100.0f, 8);
         return d + "/off.nii";
       },
       read_default, E::MALFORMED_FILE, "vox_offset = 100"},
      {"nifti1 vox_offset 352.5 (not whole)",
       [](const std::string& d) {
         make_nifti1(d + "/half.nii", {3, 2, 2, 2}, DT_UINT8, 8, 352.5f, 8);
         return d + "/half.nii";
       },
       read_default, E::MALFORMED_FILE, "vox_offset = 352.5"},
      {"nifti1 1024^3 claimed in a 33 KB file",
       [](const std::string& d) {
         make_nifti1(d + "/big.nii", {3, 1024, 1024, 1024}, DT_UINT8, 8, 352.0f, 33000);
         return d + "/big.nii";
       },
       read_big, E::MALFORMED_FILE, "bytes of data after offset 352, but the file has 33352"},
      {"nifti1 64^3 over a 1 MiB budget",
       [](const std::string& d) {
         make_nifti1(d + "/budget.nii", {3, 64, 64, 64}, DT_UINT8, 8, 352.0f, 64 * 64 * 64);
         return d + "/budget.nii";
       },
       read_small, E::UNSUPPORTED_FORMAT, "the memory budget is 1.0 MiB"},
      {"nifti1.gz 256^3 claimed, header only (streamed)",
       [](const std::string& d) {
         make_nifti1(d + "/short.nii.gz", {3, 256, 256, 256}, DT_UINT8, 8, 352.0f, 100);
         return d + "/short.nii.gz";
       },
       read_big, E::MALFORMED_FILE, "the file holds 100"},
      {"nifti1 bitpix 16 for uint8",
       [](const std::string& d) {
         make_nifti1(d + "/bitpix.nii", {3, 2, 2, 2}, DT_UINT8, 16, 352.0f, 8);
         return d + "/bitpix.nii";
       },
       read_default, E::MALFORMED_FILE, "bitpix = 16"},
      {"nifti1 dim[0] = 0",
       [](const std::string& d) {
         make_nifti1(d + "/dim0.nii", {0, 2, 2, 2}, DT_UINT8, 8, 352.0f, 8);
         return d + "/dim0.nii";
       },
       read_default, E::MALFORMED_FILE, "dim[0] = 0"},
      {"nifti1 dim[2] = -3",
       [](const std::string& d) {
         make_nifti1(d + "/neg.nii", {3, 2, -3, 2}, DT_UINT8, 8, 352.0f, 8);
         return d + "/neg.nii";
       },
       read_default, E::MALFORMED_FILE, "dim[2] = -3"},
  };
}

std::vector<Row> nrrd_rows() {
  const std::string long_line(1000, 'x');
  return {
      {"nrrd unknown line of 1000 characters (Teem's stack buffer)",
       [long_line](const std::string& d) {
         make_text(d + "/long.nrrd",
                   nrrd_header("type: uchar\n" + long_line + "\ndimension: 3\nsizes: 1 1 1\n\n\1"));
         return d + "/long.nrrd";
       },
       read_default, E::MALFORMED_FILE, "1000 characters (a NRRD header line may have at most"},
      {"nhdr known field with a 1000-character value",
       [long_line](const std::string& d) {
         make_text(d + "/long.nhdr", nrrd_header("type: uchar\ndimension: 3\nsizes: " + long_line +
                                                 "\ndata file: d.raw\n"));
         return d + "/long.nhdr";
       },
       read_default, E::MALFORMED_FILE, "line 4: 1007 characters"},
      {"nrrd data file given twice (Teem leaked its list of names; fuzz_nrrd)",
       [](const std::string& d) {
         make_text(d + "/twice.nrrd", nrrd_header("datafile: a.raw\n# c\ndatafile: b%d 1 2 1\n"
                                                  "type: short\ndimension: 3\nsizes: 1 1 1\n\n"));
         return d + "/twice.nrrd";
       },
       read_default, E::MALFORMED_FILE, "line 4: the NRRD field 'datafile' is given twice"},
      {"nrrd byte skip and byteskip both given",
       [](const std::string& d) {
         make_text(d + "/skip.nrrd", nrrd_header("type: uchar\ndimension: 3\nsizes: 1 1 1\n"
                                                 "byte skip: 0\nbyteskip: 0\n\n\1"));
         return d + "/skip.nrrd";
       },
       read_default, E::MALFORMED_FILE, "'byteskip' is given twice"},
      {"nrrd unknown field",
       [](const std::string& d) {
         make_text(d + "/field.nrrd",
                   nrrd_header("type: uchar\nfrobnicate: 3\ndimension: 3\nsizes: 1 1 1\n\n\1"));
         return d + "/field.nrrd";
       },
       read_default, E::MALFORMED_FILE, "unknown NRRD field 'frobnicate'"},
      {"nrrd sizes multiply past 2^64",
       [](const std::string& d) {
         make_text(d + "/wrap.nrrd", nrrd_header("type: uchar\ndimension: 3\nsizes: 4294967296 "
                                                 "4294967296 16\nencoding: raw\n\n\1"));
         return d + "/wrap.nrrd";
       },
       read_default, E::MALFORMED_FILE, "past 2^64"},
      {"nrrd 1024^3 raw claimed with 8 bytes",
       [](const std::string& d) {
         make_text(d + "/big.nrrd", nrrd_header("type: uchar\ndimension: 3\nsizes: 1024 1024 "
                                                "1024\nencoding: raw\n\n12345678"));
         return d + "/big.nrrd";
       },
       read_big, E::MALFORMED_FILE, "claims 1073741824 bytes of data"},
      {"nrrd gzip 512^3 over a 1 MiB budget",
       [](const std::string& d) {
         make_text(d + "/gz.nrrd", nrrd_header("type: uchar\ndimension: 3\nsizes: 512 512 "
                                               "512\nencoding: gzip\n\n"));
         return d + "/gz.nrrd";
       },
       read_small, E::UNSUPPORTED_FORMAT, "the memory budget is 1.0 MiB"},
      {"nhdr data file /etc/passwd",
       [](const std::string& d) {
         make_text(d + "/abs.nhdr", nrrd_header("type: uchar\ndimension: 3\nsizes: 4 2 "
                                                "1\nencoding: raw\ndata file: /etc/passwd\n"));
         return d + "/abs.nhdr";
       },
       read_default, E::UNSUPPORTED_FORMAT, "is outside the header's folder"},
      {"nhdr data file ../../../../etc/passwd",
       [](const std::string& d) {
         make_text(d + "/up.nhdr",
                   nrrd_header("type: uchar\ndimension: 3\nsizes: 4 2 1\nencoding: raw\ndata "
                               "file: ../../../../etc/passwd\n"));
         return d + "/up.nhdr";
       },
       read_default, E::UNSUPPORTED_FORMAT, "'../../../../etc/passwd' is outside"},
      {"nhdr data file LIST with one file outside",
       [](const std::string& d) {
         make_text(d + "/in.raw", "1234");
         make_text(d + "/list.nhdr",
                   nrrd_header("type: uchar\ndimension: 3\nsizes: 4 1 2\nencoding: raw\ndata "
                               "file: LIST\nin.raw\n/etc/passwd\n"));
         return d + "/list.nhdr";
       },
       read_default, E::UNSUPPORTED_FORMAT, "'/etc/passwd' is outside"},
      {"nhdr data file through a symbolic link leading out",
       [](const std::string& d) {
         fs::create_directories(d + "/outside");
         fs::create_directories(d + "/inside");
         make_text(d + "/outside/d.raw", "12345678");
         std::error_code ec;
         fs::remove(d + "/inside/link.raw", ec);
         fs::create_symlink(d + "/outside/d.raw", d + "/inside/link.raw");
         make_text(d + "/inside/l.nhdr", nrrd_header("type: uchar\ndimension: 3\nsizes: 2 2 "
                                                     "2\nencoding: raw\ndata file: link.raw\n"));
         return d + "/inside/l.nhdr";
       },
       read_default, E::UNSUPPORTED_FORMAT, "'link.raw' is outside"},
      {"nhdr data file outside, allowed with allow_external_data",
       [](const std::string& d) {
         fs::create_directories(d + "/data");
         fs::create_directories(d + "/headers");
         make_text(d + "/data/d.raw", "12345678");
         make_text(d + "/headers/ok.nhdr",
                   nrrd_header("type: uchar\ndimension: 3\nsizes: 2 2 2\nencoding: raw\ndata "
                               "file: ../data/d.raw\n"));
         return d + "/headers/ok.nhdr";
       },
       [](const std::string& p) {
         const Volume_3 v = read_volume(p, P::allow_external_data(true));
         BOOST_CHECK(v.dims == (std::array<int, 3>{{2, 2, 2}}));
         BOOST_CHECK_EQUAL(v.data[7], double('8'));
       },
       E::IO_ERROR, ""},
      {"nhdr data file outside, refused by default",
       [](const std::string& d) {
         fs::create_directories(d + "/data");
         fs::create_directories(d + "/headers");
         make_text(d + "/data/d.raw", "12345678");
         make_text(d + "/headers/no.nhdr",
                   nrrd_header("type: uchar\ndimension: 3\nsizes: 2 2 2\nencoding: raw\ndata "
                               "file: ../data/d.raw\n"));
         return d + "/headers/no.nhdr";
       },
       read_default, E::UNSUPPORTED_FORMAT, "allow_external_data / --allow-external-data"},
      {"nhdr LIST naming a file with NUL bytes (Teem read past a buffer; fuzz_nhdr)",
       [](const std::string& d) {
         make_text(d + "/nul.nhdr", nrrd_header("type: ushort\ndimension: 3\nsizes: 2 2 "
                                                "2\nencoding: raw\ndata file: LIST\nd.e\n") +
                                        std::string("endian:\0\0\0 big\n", 16));
         return d + "/nul.nhdr";
       },
       read_default, E::MALFORMED_FILE, "a control character"},
      {"nhdr LIST naming a missing file",
       [](const std::string& d) {
         make_text(d + "/list_missing.nhdr",
                   nrrd_header("type: uchar\ndimension: 3\nsizes: 2 2 2\nencoding: raw\ndata "
                               "file: LIST\nsiZess: 2 2 2\n"));
         return d + "/list_missing.nhdr";
       },
       read_default, E::IO_ERROR, "'siZess: 2 2 2' does not exist"},
      {"nhdr data file pattern with %s (Teem's sprintf)",
       [](const std::string& d) {
         make_text(d + "/fmt.nhdr", nrrd_header("type: uchar\ndimension: 3\nsizes: 2 2 "
                                                "2\nencoding: raw\ndata file: %s%s%n 1 2 1\n"));
         return d + "/fmt.nhdr";
       },
       read_default, E::MALFORMED_FILE, "is not a name with one %d"},
      {"nhdr data file missing",
       [](const std::string& d) {
         make_text(d + "/missing.nhdr",
                   nrrd_header("type: uchar\ndimension: 3\nsizes: 2 2 2\nencoding: raw\ndata "
                               "file: nothing.raw\n"));
         return d + "/missing.nhdr";
       },
       read_default, E::IO_ERROR, "nothing.raw' does not exist"},
  };
}

std::vector<Row> other_rows() {
  return {
      {"inr 1024^3 claimed in 260 bytes",
       [](const std::string& d) {
         make_inr(d + "/big.inr", 1024, 1024, 1024, 4);
         return d + "/big.inr";
       },
       read_big, E::MALFORMED_FILE, "the header claims 1073741824 bytes of data"},
      {"inr 128^3 over a 1 MiB budget",
       [](const std::string& d) {
         make_inr(d + "/budget.inr", 128, 128, 128, 4);
         return d + "/budget.inr";
       },
       read_small, E::UNSUPPORTED_FORMAT, "128 x 128 x 128 voxels of uint8"},
      {"raw dims 2^30 x 2^30 x 16 wrap past 2^64",
       [](const std::string& d) {
         make_text(d + "/wrap.raw", "12345678");
         return d + "/wrap.raw";
       },
       [](const std::string& p) {
         read_raw_volume(p, {{1 << 30, 1 << 30, 16}}, Voxel_type::UINT8);
       },
       E::MALFORMED_FILE, "past 2^64"},
      {"deformation claiming 4e8 cells in a small file",
       [](const std::string& d) {
         make_text(d + "/cells.def",
                   deformation_text("vertices 4\n0 0 0 0 0 0\n1 0 0 1 0 0\n0 1 0 0 1 0\n0 0 1 0 "
                                    "0 1\ncells 400000000 0\n0 1 2 3\nend\n"));
         return d + "/cells.def";
       },
       [](const std::string& p) { read_deformation(p); }, E::MALFORMED_FILE,
       "claims 400000000 cells, more than its"},
      {"deformation claiming 2^31 vertices in a small file",
       [](const std::string& d) {
         make_text(d + "/vertices.def", deformation_text("vertices 2147483648\n0 0 0 0 0 0\n"));
         return d + "/vertices.def";
       },
       [](const std::string& p) { read_deformation(p); }, E::MALFORMED_FILE,
       "claims 2147483648 vertices"},
      {"deformation with a NaN vertex is not 'truncated'",
       [](const std::string& d) {
         make_text(d + "/nan.def", deformation_text("vertices 4\nnan 0 0 0 0 0\n1 0 0 1 0 0\n0 "
                                                    "1 0 0 1 0\n0 0 1 0 0 1\ncells 1 0\n0 1 2 "
                                                    "3\nend\n"));
         return d + "/nan.def";
       },
       [](const std::string& p) { read_deformation(p); }, E::MALFORMED_FILE,
       "unreadable number at vertex 0"},
      {"memory size 4G, 512M, 1000 and 2KiB", [](const std::string&) { return std::string(); },
       [](const std::string&) {
         BOOST_CHECK_EQUAL(parse_memory_size("4G"), std::uint64_t(4) << 30);
         BOOST_CHECK_EQUAL(parse_memory_size("512M"), std::uint64_t(512) << 20);
         BOOST_CHECK_EQUAL(parse_memory_size("1000"), std::uint64_t(1000));
         BOOST_CHECK_EQUAL(parse_memory_size("2KiB"), std::uint64_t(2048));
         BOOST_CHECK_GT(default_maximum_memory(), std::uint64_t(0));
       },
       E::IO_ERROR, ""},
      {"make_volume_mesh resolution 3000 on a 32^3 volume",
       [](const std::string&) { return std::string(); },
       [](const std::string&) {
         internal::make_volume_mesh(make_volume({{32, 32, 32}}, {{1, 1, 1}},
                                                Eigen::Vector3d::Zero(), Voxel_type::UINT8, 0.0),
                                    3000);
       },
       E::INVALID_PARAMETER, "lower the mesh resolution"},
      {"memory size 20000000T (past 2^64)", [](const std::string&) { return std::string(); },
       [](const std::string&) { parse_memory_size("20000000T"); }, E::INVALID_PARAMETER,
       "memory size '20000000T'"},
      {"memory size -1G", [](const std::string&) { return std::string(); },
       [](const std::string&) { parse_memory_size("-1G"); }, E::INVALID_PARAMETER,
       "is not a positive number of bytes"},
  };
}

/// A deformation of `nv` vertices on a line (one cell), written as text or binary.
std::string make_long_deformation(const std::string& path, std::size_t nv,
                                  Deformation_format format) {
  Deformation_3 d;
  d.dims = {{2, 2, 2}};
  d.voxel_to_world.setIdentity();
  for (std::size_t i = 0; i < nv; ++i)
    d.points.push_back(Point_3(double(i), double(i % 2), double(i % 3)));
  d.texture = d.points;
  d.cells = {{{0, 1, 2, 3}}};
  write_deformation(d, path, format);
  return path;
}

void read_surface(const std::string& p) {
  read_triangle_surface(p);
}

const std::string kPlyHead = "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\n"
                             "property float y\nproperty float z\n";

// What the surface fuzzers found and what OpenMesh does not check (surface_io.cpp's pre-scan),
// and the memory budget reaching the deformation reader and the grid mesh source.
std::vector<Row> surface_and_budget_rows() {
  const std::uint64_t mib = std::uint64_t(1) << 20;
  return {
      {"ply header without end_header (OpenMesh looped for ever; fuzz_surface_ply)",
       [](const std::string& d) {
         make_text(d + "/noend.ply", "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\n"
                                     "frobnicate\n");
         return d + "/noend.ply";
       },
       read_surface, E::MALFORMED_FILE, "unknown PLY header keyword 'frobnicate'"},
      {"ply format version '$.0' (OpenMesh's header loop never ended; fuzz_surface_ply)",
       [](const std::string& d) {
         make_text(d + "/version.ply", "ply\nformat binary_little_endian $.0\nelement vertex 3\n"
                                       "property float x\nend_header\n" +
                                           std::string(12, '\0'));
         return d + "/version.ply";
       },
       read_surface, E::MALFORMED_FILE, "not 'format binary_little_endian $.0'"},
      {"ply element other than vertex/face (OpenMesh's header loop never ended; fuzz_surface_ply)",
       [](const std::string& d) {
         make_text(d + "/element.ply", "ply\nformat ascii 1.0\nelement vert3xp 3\n"
                                       "property float x\nend_header\n0\n0\n0\n");
         return d + "/element.ply";
       },
       read_surface, E::MALFORMED_FILE, "PLY element 'vert3xp' is not read"},
      {"ply header cut before end_header",
       [](const std::string& d) {
         make_text(d + "/cut.ply", kPlyHead);
         return d + "/cut.ply";
       },
       read_surface, E::MALFORMED_FILE, "no 'end_header' line"},
      {"ply 2^30 vertices claimed in a short file",
       [](const std::string& d) {
         make_text(d + "/count.ply", "ply\nformat binary_little_endian 1.0\nelement vertex "
                                     "1073741824\n" +
                                         kPlyHead.substr(38) + "end_header\n0000");
         return d + "/count.ply";
       },
       read_surface, E::MALFORMED_FILE, "claims elements of at least 12884901888 bytes"},
      {"ply face list counted by a 32-bit int",
       [](const std::string& d) {
         make_text(d + "/list.ply", kPlyHead + "element face 1\nproperty list int int "
                                               "vertex_indices\nend_header\n0 0 0\n1 0 0\n0 1 "
                                               "0\n3 0 1 2\n");
         return d + "/list.ply";
       },
       read_surface, E::MALFORMED_FILE, "a PLY list count of type 'int' is not read"},
      {"ply accepted: uchar list count", // the rule above refuses nothing usual
       [](const std::string& d) {
         make_text(d + "/ok.ply", kPlyHead + "element face 1\nproperty list uchar int "
                                             "vertex_indices\nend_header\n0 0 0\n1 0 0\n0 1 "
                                             "0\n3 0 1 2\n");
         return d + "/ok.ply";
       },
       [](const std::string& p) {
         BOOST_CHECK_EQUAL(read_triangle_surface(p).triangles.size(), 1u);
       },
       E::IO_ERROR, ""},
      {"off 2^30 faces claimed in a short file",
       [](const std::string& d) {
         make_text(d + "/count.off", "OFF\n3 1073741824 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n");
         return d + "/count.off";
       },
       read_surface, E::MALFORMED_FILE, "more than its"},
      {"off face claiming 4 billion vertices",
       [](const std::string& d) {
         make_text(d + "/face.off", "OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n4000000000 0 1 2\n");
         return d + "/face.off";
       },
       read_surface, E::MALFORMED_FILE, "face 0 claims 4000000000 vertices"},
      {"off negative vertex count",
       [](const std::string& d) {
         make_text(d + "/neg.off", "OFF\n-3 1 0\n0 0 0\n");
         return d + "/neg.off";
       },
       read_surface, E::MALFORMED_FILE, "bad OFF vertex count '-3'"},
      {"off binary",
       [](const std::string& d) {
         make_text(d + "/bin.off", std::string("OFF BINARY\n") + std::string(12, '\0'));
         return d + "/bin.off";
       },
       read_surface, E::UNSUPPORTED_FORMAT, "binary OFF is not read"},
      {"obj whose mtllib is a FIFO (opening it would block for ever)",
       [](const std::string& d) {
         ::unlink((d + "/m.mtl").c_str());
         BOOST_REQUIRE(::mkfifo((d + "/m.mtl").c_str(), 0600) == 0);
         make_text(d + "/fifo.obj", "mtllib m.mtl\nv 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n");
         return d + "/fifo.obj";
       },
       read_surface, E::MALFORMED_FILE, "material library 'm.mtl' is not a regular file"},
      {"obj face naming a vertex past the file's (OpenMesh asserted; fuzz_surface_obj)",
       [](const std::string& d) {
         make_text(d + "/index.obj", "v 0 0 0\nv 0 0 0\nvvt 0 0\nvn 0 0 1\nf 1 3 2\n"
                                     "f 1/1/1 2/1/1 4/1/1\n");
         return d + "/index.obj";
       },
       read_surface, E::MALFORMED_FILE, "face vertex 3 is not one of the file's 2 vertices"},
      {"coff with a float colour of 10 (OpenMesh's byte cast; fuzz_surface_off)",
       [](const std::string& d) {
         make_text(d + "/colour.off", "COFF\n3 1 0\n0 0 0 255 0 0 255\n1 0 0 0 255 0 255\n"
                                      "0 1 0 0 0 255 255\n3 0 1 2 10 20 0 255 0 255\n");
         return d + "/colour.off";
       },
       [](const std::string& p) {
         BOOST_CHECK_EQUAL(read_triangle_surface(p).triangles.size(), 1u); // colours not read
       },
       E::IO_ERROR, ""},
      {"text deformation of 30000 vertices over a 1 MiB budget",
       [](const std::string& d) {
         return make_long_deformation(d + "/long.txt", 30000, Deformation_format::TEXT);
       },
       [mib](const std::string& p) { read_deformation(p, P::maximum_memory(mib)); },
       E::UNSUPPORTED_FORMAT, "the memory budget is 1.0 MiB"},
      {"binary deformation of 30000 vertices over a 1 MiB budget",
       [](const std::string& d) {
         return make_long_deformation(d + "/long.l4d", 30000, Deformation_format::BINARY);
       },
       [mib](const std::string& p) { read_deformation(p, P::maximum_memory(mib)); },
       E::UNSUPPORTED_FORMAT, "the memory budget is 1.0 MiB"},
      {"both deformations of 30000 vertices read with the default budget",
       [](const std::string& d) { return d; },
       [](const std::string& d) {
         BOOST_CHECK_EQUAL(read_deformation(d + "/long.txt").points.size(), 30000u);
         BOOST_CHECK_EQUAL(
             read_deformation(d + "/long.l4d", P::maximum_memory(64 << 20)).points.size(), 30000u);
       },
       E::IO_ERROR, ""},
      {"inr with a '#' line and no CPU (CGAL leaked its '#' lines; fuzz_inr)",
       [](const std::string& d) {
         std::string h = "#INRIMAGE-4#{\nXDIM=2\nYDIM=2\nZDIM=2\nTYPE=unsigned fixed\n#user\n";
         make_text(d + "/nocpu.inr",
                   h + std::string(252 - h.size(), '\n') + "##}\n" + std::string(8, '\1'));
         return d + "/nocpu.inr";
       },
       read_default, E::MALFORMED_FILE, "no valid CPU"},
      {"inr TYPE after a '#' line, where CGAL reads no keys (it leaked its '#' lines; fuzz_inr)",
       [](const std::string& d) {
         std::string h = "#INRIMAGE-4#{\nXDIM=2\nYDIM=2\nZDIM=2\n#user\nTYPE=float\n"
                         "PIXSIZE=32 bits\nCPU=decm\n";
         make_text(d + "/late.inr",
                   h + std::string(252 - h.size(), '\n') + "##}\n" + std::string(32, '\1'));
         return d + "/late.inr";
       },
       read_default, E::MALFORMED_FILE,
       "no valid TYPE (float, unsigned fixed or signed fixed) before"},
      {"inr '##}' read by CGAL as the rest of a 256-byte '#' line",
       [](const std::string& d) {
         std::string h = "#INRIMAGE-4#{\nXDIM=2\nYDIM=2\nZDIM=2\nTYPE=unsigned fixed\n"
                         "CPU=decm\n#" +
                         std::string(255, 'u') + "##}\n";
         make_text(d + "/cont.inr", h + std::string(8, '\1'));
         return d + "/cont.inr";
       },
       read_default, E::MALFORMED_FILE, "no '##}' end"},
      {"inr header with a '#' user line read fully (control: still accepted)",
       [](const std::string& d) {
         std::string h = "#INRIMAGE-4#{\nXDIM=2\nYDIM=2\nZDIM=2\nVDIM=1\nTYPE=unsigned fixed\n"
                         "PIXSIZE=8 bits\nCPU=decm\n#" +
                         std::string(300, 'u') + "\n";
         make_text(d + "/user.inr",
                   h + std::string(508 - h.size(), '\n') + "##}\n" + std::string(8, '\1'));
         return d + "/user.inr";
       },
       [](const std::string& p) { BOOST_CHECK_EQUAL(read_volume(p).number_of_voxels(), 8u); },
       E::IO_ERROR, ""},
      {"inr header without its ##} end",
       [](const std::string& d) {
         make_text(d + "/noend.inr", "#INRIMAGE-4#{\nXDIM=2\nYDIM=2\nZDIM=2\n#user\n");
         return d + "/noend.inr";
       },
       read_default, E::MALFORMED_FILE, "no '##}' end"},
      {"make_volume_mesh resolution 40 over a 1 MiB budget",
       [](const std::string&) { return std::string(); },
       [mib](const std::string&) {
         make_volume_mesh(make_volume({{32, 32, 32}}, {{1, 1, 1}}, Eigen::Vector3d::Zero(),
                                      Voxel_type::UINT8, 0.0),
                          P::mesh_resolution(40).maximum_memory(mib));
       },
       E::INVALID_PARAMETER, "the memory budget is 1.0 MiB"},
  };
}

} // namespace

BOOST_AUTO_TEST_CASE(hostile_reader_table) {
  const std::string dir = scratch_dir("hostile_readers");
  std::vector<Row> table = nifti_rows();
  for (const auto& more : {nrrd_rows(), other_rows(), surface_and_budget_rows()})
    table.insert(table.end(), more.begin(), more.end());
  BOOST_CHECK_GE(table.size(), std::size_t(15));
  for (const Row& row : table) {
    BOOST_TEST_CONTEXT(row.name) {
      const std::string path = row.make(dir);
      if (row.fragment[0] == '\0') {
        BOOST_CHECK_NO_THROW(row.call(path));
        continue;
      }
      check_refused([&] { row.call(path); }, row.code, row.fragment, row.name);
    }
  }
}
