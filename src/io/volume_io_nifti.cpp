// Copyright (c) 2026 CGAL_Lens4D developers.
// SPDX-License-Identifier: LGPL-3.0-or-later
//
// NIfTI-1 and NIfTI-2 (.nii, .nii.gz) through libnifti2 (nifti2_io), which reads both versions
// into one `nifti_image` with 64-bit dims and double-precision geometry.
//
// Two behaviours of libnifti2 2.1 (Debian 12) shape this file:
// - nifti_image_load() / nifti_read_buffer() silently replace NaN and infinite float voxels by 0,
//   so the data are read here with libnifti's own znz I/O (open, seek to vox_offset, read, swap)
//   to be able to reject them;
// - nifti_image_write() always writes NIfTI-1 (NIfTI-2 only when the dims do not fit) and
//   reports no error, so the header is made by nifti_convert_nim2n1hdr / nim2n2hdr and written,
//   with the 4-byte extender and the data, through znz, checking every write and the close.

#include "volume_io_internal.h"

#include <nifti/nifti2_io.h>

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <memory>
#include <sstream>

namespace CGAL {
namespace Lens4D {
namespace internal {

namespace {

struct Nifti_deleter {
  void operator()(nifti_image* nim) const {
    if (nim != nullptr) nifti_image_free(nim);
  }
};
using Nifti_ptr = std::unique_ptr<nifti_image, Nifti_deleter>;

bool voxel_type_of_datatype(int datatype, Voxel_type& type) {
  switch (datatype) {
  case DT_UINT8:
    type = Voxel_type::UINT8;
    return true;
  case DT_INT16:
    type = Voxel_type::INT16;
    return true;
  case DT_UINT16:
    type = Voxel_type::UINT16;
    return true;
  case DT_INT32:
    type = Voxel_type::INT32;
    return true;
  case DT_FLOAT32:
    type = Voxel_type::FLOAT32;
    return true;
  case DT_FLOAT64:
    type = Voxel_type::FLOAT64;
    return true;
  default:
    return false;
  }
}

int datatype_of(Voxel_type type) {
  switch (type) {
  case Voxel_type::UINT8:
    return DT_UINT8;
  case Voxel_type::INT16:
    return DT_INT16;
  case Voxel_type::UINT16:
    return DT_UINT16;
  case Voxel_type::INT32:
    return DT_INT32;
  case Voxel_type::FLOAT32:
    return DT_FLOAT32;
  case Voxel_type::FLOAT64:
    return DT_FLOAT64;
  }
  return DT_UNKNOWN;
}

Eigen::Matrix4d to_eigen(const nifti_dmat44& m) {
  Eigen::Matrix4d r;
  for (int i = 0; i < 4; ++i)
    for (int j = 0; j < 4; ++j)
      r(i, j) = m.m[i][j];
  return r;
}

nifti_dmat44 to_nifti(const Eigen::Matrix4d& m) {
  nifti_dmat44 r;
  for (int i = 0; i < 4; ++i)
    for (int j = 0; j < 4; ++j)
      r.m[i][j] = m(i, j);
  return r;
}

/// Millimetres per unit of the NIfTI spatial unit code (unknown counts as mm).
double mm_per_unit(int xyz_units) {
  switch (xyz_units) {
  case NIFTI_UNITS_METER:
    return 1000.0;
  case NIFTI_UNITS_MICRON:
    return 0.001;
  default:
    return 1.0;
  }
}

void copy_text(char* to, std::size_t capacity, const std::string& from) {
  std::memset(to, 0, capacity);
  std::strncpy(to, from.c_str(), capacity - 1);
}

std::string text_of(const char* field, std::size_t capacity) {
  return std::string(field, strnlen(field, capacity));
}

bool same_matrix(const Eigen::Matrix4d& a, const Eigen::Matrix4d& b) {
  const double scale = 1.0 + std::max(a.cwiseAbs().maxCoeff(), b.cwiseAbs().maxCoeff());
  return (a - b).cwiseAbs().maxCoeff() <= 1e-9 * scale;
}

/// The header fields checked before libnifti reads the file, as stored (byte-swapped to the
/// CPU order).
struct Stored_header {
  int version = 0;
  std::int64_t dim[8] = {0, 0, 0, 0, 0, 0, 0, 0};
  double pixdim[8] = {0, 0, 0, 0, 0, 0, 0, 0};
  int datatype = 0, bitpix = 0;
  double vox_offset = 0.0;
  bool single_file = false; // magic "n+1" / "n+2" (data in the same file)
};

template <typename Header>
void copy_fields(const Header& h, int version, Stored_header& s) {
  s.version = version;
  for (int d = 0; d < 8; ++d) {
    s.dim[d] = h.dim[d];
    s.pixdim[d] = h.pixdim[d];
  }
  s.datatype = h.datatype;
  s.bitpix = h.bitpix;
  s.vox_offset = h.vox_offset;
  s.single_file = h.magic[0] == 'n' && h.magic[1] == '+';
}

/// Reads and byte-swaps the first 540 bytes of `path` (gzip or not) as a NIfTI-1 or -2 header.
Stored_header read_stored_header(const std::string& path) {
  unsigned char buffer[sizeof(nifti_2_header)] = {};
  znzFile fp = znzopen(path.c_str(), "rb", nifti_is_gzfile(path.c_str()));
  if (znz_isnull(fp)) fail(Error_code::IO_ERROR, "cannot open '" + path + "'");
  const std::size_t got = znzread(buffer, 1, sizeof(buffer), fp);
  znzclose(fp);
  const auto bad = [&]() {
    fail(Error_code::MALFORMED_FILE, "'" + path +
                                         "': not a readable NIfTI-1 or NIfTI-2 file (bad or "
                                         "truncated header)");
  };
  if (got < sizeof(nifti_1_header) || got > sizeof(buffer)) bad();
  std::int32_t size = 0;
  std::memcpy(&size, buffer, 4);
  const std::int32_t swapped = std::int32_t(__builtin_bswap32(std::uint32_t(size)));
  Stored_header s;
  if (size == 348 || swapped == 348) {
    nifti_1_header h;
    std::memcpy(&h, buffer, sizeof(h));
    if (swapped == 348) nifti_swap_as_nifti1(&h);
    copy_fields(h, 1, s);
  } else if ((size == 540 || swapped == 540) && got == sizeof(nifti_2_header)) {
    nifti_2_header h;
    std::memcpy(&h, buffer, sizeof(h));
    if (swapped == 540) nifti_swap_as_nifti2(&h);
    copy_fields(h, 2, s);
  } else
    bad();
  return s;
}

/// The voxel type of the stored header of `path`; throws UNSUPPORTED_FORMAT for more than 3
/// dimensions or a datatype we do not read (before libnifti sees the header).
Voxel_type check_stored_layout(const Stored_header& s, const std::string& path) {
  for (int d = 4; d <= 7 && d <= s.dim[0]; ++d)
    if (s.dim[d] > 1) {
      std::ostringstream os;
      os << "'" << path << "': dim[" << d << "] = " << s.dim[d] << " > 1: "
         << (d == 4 ? "a 4D (time series) volume"
                    : "a multi-component (vector, tensor, ...) volume")
         << "; only 3D scalar volumes are supported (extract one 3D volume first)";
      fail(Error_code::UNSUPPORTED_FORMAT, os.str());
    }
  Voxel_type type;
  if (!voxel_type_of_datatype(s.datatype, type)) {
    const bool multi = s.datatype == DT_RGB24 || s.datatype == DT_RGBA32 ||
                       s.datatype == DT_COMPLEX64 || s.datatype == DT_COMPLEX128 ||
                       s.datatype == DT_COMPLEX256;
    fail(Error_code::UNSUPPORTED_FORMAT,
         "'" + path + "': NIfTI datatype " + std::to_string(s.datatype) + " (" +
             nifti_datatype_string(s.datatype) + ") is not supported" +
             (multi ? ": several components per voxel" : "") +
             "; supported: uint8, int16, uint16, int32, float32, float64");
  }
  return type;
}

/// Validates dim, datatype, bitpix, pixdim and vox_offset of the stored header of `path` and
/// the data size against the file (uncompressed) and the budget; returns the data bytes.
std::uint64_t check_stored_header(const Stored_header& s, Voxel_type type,
                                  const Volume_read_limits& limits, const std::string& path) {
  if (s.dim[0] < 1 || s.dim[0] > 7)
    fail(Error_code::MALFORMED_FILE, "'" + path + "': dim[0] = " + std::to_string(s.dim[0]) +
                                         " is not a number of dimensions (1 to 7)");
  std::vector<std::uint64_t> dims;
  for (int d = 1; d <= 7; ++d) {
    const std::int64_t n = d <= s.dim[0] ? s.dim[d] : 1;
    if (n < 1)
      fail(Error_code::MALFORMED_FILE, "'" + path + "': dim[" + std::to_string(d) +
                                           "] = " + std::to_string(n) + " is not >= 1");
    dims.push_back(std::uint64_t(n));
  }
  const std::uint64_t bytes = check_volume_size(dims, type, limits, path);
  if (s.bitpix != int(8 * voxel_type_size(type)))
    fail(Error_code::MALFORMED_FILE, "'" + path + "': bitpix = " + std::to_string(s.bitpix) +
                                         " does not match datatype " + std::to_string(s.datatype) +
                                         " (" + voxel_type_name(type) + ", " +
                                         std::to_string(8 * voxel_type_size(type)) + " bits)");
  for (int d = 1; d <= 3; ++d)
    if (!(s.pixdim[d] > 0.0) || !std::isfinite(s.pixdim[d]))
      fail(Error_code::MALFORMED_FILE, "'" + path + "': pixdim[" + std::to_string(d) +
                                           "] = " + std::to_string(s.pixdim[d]) +
                                           " is not a positive voxel size");
  const double minimum = s.version == 2 ? 544.0 : 352.0;
  if (s.single_file && !(s.vox_offset >= minimum && s.vox_offset < 9.0e18 &&
                         s.vox_offset == std::floor(s.vox_offset))) {
    std::ostringstream os;
    os << "'" << path << "': vox_offset = " << s.vox_offset
       << " is not a whole number >= " << minimum << " (the data would overlap the NIfTI-"
       << s.version << " header)";
    fail(Error_code::MALFORMED_FILE, os.str());
  }
  if (s.single_file && !is_gzip_file(path))
    check_data_fits_file(bytes, std::uint64_t(s.vox_offset), path, path);
  return bytes;
}

/// The `size` voxel bytes of `nim` (header read with nifti_image_read(path, 0)), in CPU byte
/// order. Read in chunks, so a short compressed file fails after reading what it holds.
std::vector<unsigned char> read_nifti_data(const nifti_image& nim, std::uint64_t size,
                                           const std::string& path) {
  const char* data_file = nim.iname != nullptr ? nim.iname : path.c_str();
  znzFile fp = znzopen(data_file, "rb", nifti_is_gzfile(data_file));
  if (znz_isnull(fp)) fail(Error_code::IO_ERROR, "cannot open '" + path + "'");
  std::vector<unsigned char> bytes;
  bool ok = nim.iname_offset >= 0 && znzseek(fp, znz_off_t(nim.iname_offset), SEEK_SET) >= 0;
  const std::uint64_t chunk = std::uint64_t(1) << 24;
  while (ok && bytes.size() < size) {
    const std::size_t want = std::size_t(std::min<std::uint64_t>(chunk, size - bytes.size()));
    const std::size_t old = bytes.size();
    bytes.resize(old + want);
    const std::size_t got = znzread(bytes.data() + old, 1, want, fp);
    if (got > want) { // gzread's -1: corrupt compressed stream
      znzclose(fp);
      fail(Error_code::MALFORMED_FILE, "'" + path + "': corrupt compressed NIfTI data (after " +
                                           std::to_string(old) + " bytes)");
    }
    bytes.resize(old + got);
    ok = got == want;
  }
  znzclose(fp);
  if (!ok) {
    std::ostringstream os;
    os << "'" << path << "': truncated NIfTI data (the header claims " << size
       << " bytes after offset " << nim.iname_offset << ", the file holds " << bytes.size() << ")";
    fail(Error_code::MALFORMED_FILE, os.str());
  }
  if (nim.swapsize > 1 && nim.byteorder != nifti_short_order())
    nifti_swap_Nbytes(std::int64_t(bytes.size()) / nim.swapsize, nim.swapsize, bytes.data());
  return bytes;
}

} // namespace

Volume_3 read_nifti(const std::string& path, const Volume_read_limits& limits) {
  require_readable_file(path);
  const Stored_header stored = read_stored_header(path);
  const Voxel_type type = check_stored_layout(stored, path);
  const std::uint64_t bytes = check_stored_header(stored, type, limits, path);
  nifti_set_debug_level(0); // errors are reported by the exceptions below
  Stderr_capture capture;
  Nifti_ptr nim(nifti_image_read(path.c_str(), 0));
  if (!nim)
    fail(Error_code::MALFORMED_FILE,
         with_library_text("'" + path +
                               "': not a readable NIfTI-1 or NIfTI-2 file (bad or truncated "
                               "header)",
                           capture));
  capture.text(); // libnifti's warnings on a header it accepted are not ours to print
  Volume_3 v;
  v.type = type;
  const std::int64_t n[3] = {nim->nx, nim->ny, nim->nz};
  for (int d = 0; d < 3; ++d)
    if (n[d] < 1 || n[d] > std::int64_t(1) << 30)
      fail(Error_code::MALFORMED_FILE,
           "'" + path + "': invalid dim[" + std::to_string(d + 1) + "] = " + std::to_string(n[d]));
  v.dims = {{int(n[0]), int(n[1]), int(n[2])}};
  if (std::size_t(nim->nvox) != v.number_of_voxels())
    fail(Error_code::MALFORMED_FILE, "'" + path + "': inconsistent dims and voxel count");

  // pixdim is the voxel size for the qform and for files without transform; a spacing that is
  // zero, negative or not finite is a malformed header whatever the transform.
  const int version = stored.version;
  Eigen::Matrix4d m = nim->sform_code > 0 ? to_eigen(nim->sto_xyz) : to_eigen(nim->qto_xyz);
  m.block<3, 4>(0, 0) *= mm_per_unit(nim->xyz_units);
  set_geometry_read(v, m, path);

  const std::vector<unsigned char> data = read_nifti_data(*nim, bytes, path);
  v.data = decode_values(data.data(), v.type, v.number_of_voxels(), nim->scl_slope, nim->scl_inter);
  v.is_label_image = nim->intent_code == NIFTI_INTENT_LABEL && is_integer_voxel_type(v.type);

  Nifti_header h;
  h.version = version;
  h.datatype = nim->datatype;
  for (int d = 0; d < 8; ++d) {
    h.dim[d] = nim->dim[d];
    h.pixdim[d] = nim->pixdim[d];
  }
  h.qform_code = nim->qform_code;
  h.sform_code = nim->sform_code;
  h.quatern_b = nim->quatern_b;
  h.quatern_c = nim->quatern_c;
  h.quatern_d = nim->quatern_d;
  h.qoffset_x = nim->qoffset_x;
  h.qoffset_y = nim->qoffset_y;
  h.qoffset_z = nim->qoffset_z;
  h.qfac = nim->qfac;
  h.qform = to_eigen(nim->qto_xyz);
  h.sform = to_eigen(nim->sto_xyz);
  h.scl_slope = nim->scl_slope;
  h.scl_inter = nim->scl_inter;
  h.cal_min = nim->cal_min;
  h.cal_max = nim->cal_max;
  h.xyz_units = nim->xyz_units;
  h.time_units = nim->time_units;
  h.intent_code = nim->intent_code;
  h.intent_p1 = nim->intent_p1;
  h.intent_p2 = nim->intent_p2;
  h.intent_p3 = nim->intent_p3;
  h.intent_name = text_of(nim->intent_name, sizeof(nim->intent_name));
  h.descrip = text_of(nim->descrip, sizeof(nim->descrip));
  h.aux_file = text_of(nim->aux_file, sizeof(nim->aux_file));
  h.toffset = nim->toffset;
  h.freq_dim = nim->freq_dim;
  h.phase_dim = nim->phase_dim;
  h.slice_dim = nim->slice_dim;
  h.slice_code = nim->slice_code;
  h.slice_start = nim->slice_start;
  h.slice_end = nim->slice_end;
  h.slice_duration = nim->slice_duration;
  h.voxel_to_world_read = v.voxel_to_world;
  v.nifti = h;
  return v;
}

void write_nifti(const Volume_3& v, const std::string& path, const std::string& file,
                 Out_of_range_policy policy) {
  const Nifti_header* h = v.nifti ? &*v.nifti : nullptr;
  const int datatype = datatype_of(v.type);
  const bool same_type = h != nullptr && h->datatype == datatype;
  const double slope = same_type ? h->scl_slope : 0.0;
  const double inter = same_type ? h->scl_inter : 0.0;
  std::vector<unsigned char> bytes = encode_values(v, policy, slope, inter);

  std::int64_t dims[8] = {3, v.dims[0], v.dims[1], v.dims[2], 1, 1, 1, 1};
  bool same_geometry = h != nullptr && same_matrix(v.voxel_to_world, h->voxel_to_world_read);
  if (same_geometry) {
    for (int d = 1; d <= 3; ++d)
      same_geometry = same_geometry && h->dim[d] == dims[d];
    for (int d = 4; d <= 7; ++d)
      same_geometry = same_geometry && h->dim[d] <= 1;
  }
  if (same_geometry)
    for (int d = 0; d < 8; ++d)
      dims[d] = h->dim[d];

  Nifti_ptr nim(nifti_make_new_nim(dims, datatype, 0));
  if (!nim) fail(Error_code::IO_ERROR, "cannot create a NIfTI header for '" + path + "'");
  // nifti_make_new_nim() zeroes dim[i] for i > dim[0]; the header is written from ndim, nx..nw
  nim->ndim = dims[0];
  std::int64_t* sizes[7] = {&nim->nx, &nim->ny, &nim->nz, &nim->nt, &nim->nu, &nim->nv, &nim->nw};
  for (int d = 0; d < 8; ++d)
    nim->dim[d] = dims[d];
  for (int d = 1; d < 8; ++d)
    *sizes[d - 1] = dims[d];

  if (same_geometry) {
    for (int d = 0; d < 8; ++d)
      nim->pixdim[d] = h->pixdim[d];
    nim->qform_code = h->qform_code;
    nim->sform_code = h->sform_code;
    nim->quatern_b = h->quatern_b;
    nim->quatern_c = h->quatern_c;
    nim->quatern_d = h->quatern_d;
    nim->qoffset_x = h->qoffset_x;
    nim->qoffset_y = h->qoffset_y;
    nim->qoffset_z = h->qoffset_z;
    nim->qfac = h->qfac;
    nim->qto_xyz = to_nifti(h->qform);
    nim->sto_xyz = to_nifti(h->sform);
    nim->xyz_units = h->xyz_units;
  } else {
    // New geometry: the sform is voxel_to_world (mm), the qform its rigid-plus-scaling part.
    // Both transforms are written; each keeps its code if it had one, else takes the other's,
    // else NIFTI_XFORM_SCANNER_ANAT.
    int code = NIFTI_XFORM_SCANNER_ANAT;
    if (h != nullptr && h->sform_code > 0)
      code = h->sform_code;
    else if (h != nullptr && h->qform_code > 0)
      code = h->qform_code;
    nim->sform_code = code;
    nim->qform_code = (h != nullptr && h->qform_code > 0) ? h->qform_code : code;
    nim->sto_xyz = to_nifti(v.voxel_to_world);
    double dx = 0, dy = 0, dz = 0, qfac = 1;
    nifti_dmat44_to_quatern(nim->sto_xyz, &nim->quatern_b, &nim->quatern_c, &nim->quatern_d,
                            &nim->qoffset_x, &nim->qoffset_y, &nim->qoffset_z, &dx, &dy, &dz,
                            &qfac);
    nim->qfac = qfac;
    nim->qto_xyz =
        nifti_quatern_to_dmat44(nim->quatern_b, nim->quatern_c, nim->quatern_d, nim->qoffset_x,
                                nim->qoffset_y, nim->qoffset_z, dx, dy, dz, qfac);
    nim->pixdim[0] = qfac;
    nim->pixdim[1] = v.spacing[0];
    nim->pixdim[2] = v.spacing[1];
    nim->pixdim[3] = v.spacing[2];
    if (h != nullptr)
      for (int d = 4; d < 8; ++d)
        nim->pixdim[d] = h->pixdim[d];
    nim->xyz_units = NIFTI_UNITS_MM;
  }
  nim->dx = nim->pixdim[1];
  nim->dy = nim->pixdim[2];
  nim->dz = nim->pixdim[3];
  nim->dt = nim->pixdim[4];
  nim->du = nim->pixdim[5];
  nim->dv = nim->pixdim[6];
  nim->dw = nim->pixdim[7];

  nim->scl_slope = slope;
  nim->scl_inter = inter;
  nim->intent_code = 0;
  if (h != nullptr) {
    nim->cal_min = h->cal_min;
    nim->cal_max = h->cal_max;
    nim->time_units = h->time_units;
    nim->intent_code = h->intent_code;
    nim->intent_p1 = h->intent_p1;
    nim->intent_p2 = h->intent_p2;
    nim->intent_p3 = h->intent_p3;
    copy_text(nim->intent_name, sizeof(nim->intent_name), h->intent_name);
    copy_text(nim->descrip, sizeof(nim->descrip), h->descrip);
    copy_text(nim->aux_file, sizeof(nim->aux_file), h->aux_file);
    nim->toffset = h->toffset;
    nim->freq_dim = h->freq_dim;
    nim->phase_dim = h->phase_dim;
    nim->slice_dim = h->slice_dim;
    nim->slice_code = h->slice_code;
    nim->slice_start = h->slice_start;
    nim->slice_end = h->slice_end;
    nim->slice_duration = h->slice_duration;
  }
  if (v.is_label_image && nim->intent_code == 0) nim->intent_code = NIFTI_INTENT_LABEL;
  if (!v.is_label_image && nim->intent_code == NIFTI_INTENT_LABEL) nim->intent_code = 0;

  nifti_set_debug_level(0);
  if (nifti_set_filenames(nim.get(), path.c_str(), 0, 1) != 0)
    fail(Error_code::IO_ERROR, "cannot use '" + path + "' as a NIfTI file name");
  // The header: NIfTI-1 unless NIfTI-2 is asked for or the dims do not fit in 16 bits.
  nifti_1_header n1;
  nifti_2_header n2;
  bool version_2 = h != nullptr && h->version == 2;
  if (!version_2) {
    nim->nifti_type = NIFTI_FTYPE_NIFTI1_1;
    nim->iname_offset = 352; // 348-byte header + 4-byte extender
    version_2 = nifti_convert_nim2n1hdr(nim.get(), &n1) != 0;
  }
  if (version_2) {
    nim->nifti_type = NIFTI_FTYPE_NIFTI2_1;
    nim->iname_offset = 544; // 540-byte header + 4-byte extender
    if (nifti_convert_nim2n2hdr(nim.get(), &n2) != 0)
      fail(Error_code::IO_ERROR, "cannot make a NIfTI header for '" + path + "'");
  }
  // .nii.gz: zlib's run-length strategy ("R"), a valid gzip stream that any reader inflates to
  // the same bytes; on ch2 it deflates 4x faster than the default level 6 for a 5% larger file.
  const bool gzip = nifti_is_gzfile(path.c_str());
  znzFile fp = znzopen(file.c_str(), gzip ? "wb1R" : "wb", gzip);
  if (znz_isnull(fp))
    fail(Error_code::IO_ERROR, "cannot create '" + path + "': " + std::strerror(errno));
  const std::size_t header_size = version_2 ? sizeof(n2) : sizeof(n1);
  const char extender[4] = {0, 0, 0, 0};
  bool ok = znzwrite(version_2 ? static_cast<const void*>(&n2) : static_cast<const void*>(&n1), 1,
                     header_size, fp) == header_size;
  ok = ok && znzwrite(extender, 1, 4, fp) == 4;
  ok = ok && znzwrite(bytes.data(), 1, bytes.size(), fp) == bytes.size();
  const int closed = Xznzclose(&fp);
  if (!ok || closed != 0) fail(Error_code::IO_ERROR, "cannot write the NIfTI file '" + path + "'");
}

} // namespace internal
} // namespace Lens4D
} // namespace CGAL
