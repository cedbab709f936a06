// Copyright (c) 2026 CGAL_Lens4D developers.
// SPDX-License-Identifier: LGPL-3.0-or-later
//
// NRRD (.nrrd, .nhdr) through Teem's nrrd library.

#include "volume_io_internal.h"

#include <teem/nrrd.h>

#include <cmath>
#include <cstdlib>
#include <cstring>
#include <memory>
#include <sstream>

namespace CGAL {
namespace Lens4D {
namespace internal {

namespace {

struct Nrrd_nuker {
  void operator()(Nrrd* n) const {
    if (n != nullptr) nrrdNuke(n);
  }
};
struct Nrrd_nixer { // frees the struct, not the data it wraps
  void operator()(Nrrd* n) const {
    if (n != nullptr) nrrdNix(n);
  }
};
struct Nio_nixer {
  void operator()(NrrdIoState* n) const {
    if (n != nullptr) nrrdIoStateNix(n);
  }
};

/// Teem's error message (biff) for the last nrrd failure, on one line.
std::string teem_error() {
  char* e = biffGetDone(NRRD);
  std::string s = e != nullptr ? e : "unknown error";
  std::free(e);
  for (char& c : s)
    if (c == '\n') c = ' ';
  while (!s.empty() && s.back() == ' ')
    s.pop_back();
  return s;
}

bool voxel_type_of_nrrd(int type, Voxel_type& v) {
  switch (type) {
  case nrrdTypeUChar:
    v = Voxel_type::UINT8;
    return true;
  case nrrdTypeShort:
    v = Voxel_type::INT16;
    return true;
  case nrrdTypeUShort:
    v = Voxel_type::UINT16;
    return true;
  case nrrdTypeInt:
    v = Voxel_type::INT32;
    return true;
  case nrrdTypeFloat:
    v = Voxel_type::FLOAT32;
    return true;
  case nrrdTypeDouble:
    v = Voxel_type::FLOAT64;
    return true;
  default:
    return false;
  }
}

int nrrd_type_of(Voxel_type type) {
  switch (type) {
  case Voxel_type::UINT8:
    return nrrdTypeUChar;
  case Voxel_type::INT16:
    return nrrdTypeShort;
  case Voxel_type::UINT16:
    return nrrdTypeUShort;
  case Voxel_type::INT32:
    return nrrdTypeInt;
  case Voxel_type::FLOAT32:
    return nrrdTypeFloat;
  case Voxel_type::FLOAT64:
    return nrrdTypeDouble;
  }
  return nrrdTypeUnknown;
}

} // namespace

Volume_3 read_nrrd(const std::string& path, const Volume_read_limits& limits) {
  require_readable_file(path);
  scan_nrrd_header(path, limits);
  std::unique_ptr<Nrrd, Nrrd_nuker> nrrd(nrrdNew());
  Stderr_capture capture;
  if (nrrdLoad(nrrd.get(), path.c_str(), nullptr) != 0)
    fail(Error_code::MALFORMED_FILE,
         with_library_text("'" + path + "': not a readable NRRD file: " + teem_error(), capture));
  capture.text();
  const unsigned int dim = nrrd->dim;
  if (dim > 3)
    fail(Error_code::UNSUPPORTED_FORMAT,
         "'" + path + "': " + std::to_string(dim) +
             " axes (multi-component or 4D data); only 3D scalar volumes are supported");
  for (unsigned int a = 0; a < dim; ++a) {
    const int kind = nrrd->axis[a].kind;
    if (kind != nrrdKindUnknown && !nrrdKindIsDomain(kind))
      fail(Error_code::UNSUPPORTED_FORMAT, "'" + path + "': axis " + std::to_string(a) +
                                               " has kind '" + airEnumStr(nrrdKind, kind) +
                                               "' (several components per voxel); only scalar "
                                               "volumes are supported");
  }
  Volume_3 v;
  if (!voxel_type_of_nrrd(nrrd->type, v.type))
    fail(Error_code::UNSUPPORTED_FORMAT,
         "'" + path + "': NRRD type '" + airEnumStr(nrrdType, nrrd->type) +
             "' is not supported (supported: uchar, short, ushort, int, float, double)");
  for (unsigned int a = 0; a < 3; ++a) {
    const std::size_t size = a < dim ? nrrd->axis[a].size : 1;
    if (size < 1 || size > (std::size_t(1) << 30))
      fail(Error_code::MALFORMED_FILE, "'" + path + "': invalid size of axis " + std::to_string(a));
    v.dims[a] = int(size);
  }

  Eigen::Matrix4d m = Eigen::Matrix4d::Identity();
  if (nrrd->spaceDim > 0) {
    if (nrrd->spaceDim != 3)
      fail(Error_code::UNSUPPORTED_FORMAT, "'" + path + "': a " + std::to_string(nrrd->spaceDim) +
                                               "-dimensional space; only 3D is supported");
    for (unsigned int a = 0; a < 3; ++a)
      for (int r = 0; r < 3; ++r)
        m(r, a) = a < dim ? nrrd->axis[a].spaceDirection[r] : double(r == int(a));
    for (int r = 0; r < 3; ++r)
      m(r, 3) = std::isnan(nrrd->spaceOrigin[r]) ? 0.0 : nrrd->spaceOrigin[r];
    // World coordinates are RAS: flip the axes of LPS (DICOM, ITK) and LAS (Analyze) spaces.
    const int space = nrrd->space;
    if (space == nrrdSpaceLeftPosteriorSuperior || space == nrrdSpaceLeftPosteriorSuperiorTime ||
        space == nrrdSpaceScannerXYZ || space == nrrdSpaceScannerXYZTime) {
      m.row(0) *= -1.0;
      m.row(1) *= -1.0;
    } else if (space == nrrdSpaceLeftAnteriorSuperior || space == nrrdSpaceLeftAnteriorSuperiorTime)
      m.row(0) *= -1.0;
    m.row(3) = Eigen::RowVector4d(0, 0, 0, 1);
  } else {
    for (unsigned int a = 0; a < 3; ++a) {
      double spacing = a < dim ? nrrd->axis[a].spacing : 1.0;
      if (std::isnan(spacing)) spacing = 1.0; // no spacing given: 1 mm
      if (!(spacing > 0.0) || !std::isfinite(spacing))
        fail(Error_code::MALFORMED_FILE, "'" + path + "': spacing of axis " + std::to_string(a) +
                                             " = " + std::to_string(spacing) +
                                             " is not a positive voxel size");
      m(a, a) = spacing;
      const double min = a < dim ? nrrd->axis[a].min : 0.0;
      m(a, 3) = std::isfinite(min) ? min : 0.0;
    }
  }
  set_geometry_read(v, m, path);
  v.data = decode_values(nrrd->data, v.type, v.number_of_voxels());
  return v;
}

void write_nrrd(const Volume_3& v, const std::string& path, Out_of_range_policy policy) {
  // `path` is the temporary file of write_volume(); its name does not end in .nrrd.
  std::vector<unsigned char> bytes = encode_values(v, policy);
  const int type = nrrd_type_of(v.type);
  std::unique_ptr<Nrrd, Nrrd_nixer> nrrd(nrrdNew());
  const std::size_t sizes[3] = {std::size_t(v.dims[0]), std::size_t(v.dims[1]),
                                std::size_t(v.dims[2])};
  if (nrrdWrap_nva(nrrd.get(), bytes.data(), type, 3, sizes) != 0 ||
      nrrdSpaceSet(nrrd.get(), nrrdSpaceRightAnteriorSuperior) != 0)
    fail(Error_code::IO_ERROR, "cannot set up the NRRD header of '" + path + "': " + teem_error());
  double origin[NRRD_SPACE_DIM_MAX] = {v.voxel_to_world(0, 3), v.voxel_to_world(1, 3),
                                       v.voxel_to_world(2, 3)};
  if (nrrdSpaceOriginSet(nrrd.get(), origin) != 0)
    fail(Error_code::IO_ERROR, "cannot set the NRRD space origin: " + teem_error());
  double directions[NRRD_DIM_MAX][NRRD_SPACE_DIM_MAX];
  std::memset(directions, 0, sizeof(directions));
  for (int a = 0; a < 3; ++a)
    for (int r = 0; r < 3; ++r)
      directions[a][r] = v.voxel_to_world(r, a);
  nrrdAxisInfoSet_nva(nrrd.get(), nrrdAxisInfoSpaceDirection, directions);
  const int kinds[NRRD_DIM_MAX] = {nrrdKindSpace, nrrdKindSpace, nrrdKindSpace};
  nrrdAxisInfoSet_nva(nrrd.get(), nrrdAxisInfoKind, kinds);

  std::unique_ptr<NrrdIoState, Nio_nixer> nio(nrrdIoStateNew());
  nio->format = nrrdFormatNRRD; // attached header, whatever the case of the extension
  nio->encoding = nrrdEncodingRaw;
  if (nrrdSave(path.c_str(), nrrd.get(), nio.get()) != 0)
    fail(Error_code::IO_ERROR, "cannot write the NRRD file '" + path + "': " + teem_error());

  // Teem does not check fclose(): read the file back to know that it is complete.
  std::unique_ptr<Nrrd, Nrrd_nuker> back(nrrdNew());
  const bool loaded = nrrdLoad(back.get(), path.c_str(), nullptr) == 0;
  if (!loaded) teem_error(); // clears Teem's error stack
  if (!loaded || back->type != type || back->dim != 3 ||
      nrrdElementNumber(back.get()) != v.number_of_voxels() ||
      std::memcmp(back->data, bytes.data(), bytes.size()) != 0)
    fail(Error_code::IO_ERROR,
         "writing the NRRD file '" + path + "' failed (it does not read back as written)");
}

} // namespace internal
} // namespace Lens4D
} // namespace CGAL
