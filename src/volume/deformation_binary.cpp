// Copyright (c) 2026 CGAL_Lens4D developers.
// SPDX-License-Identifier: LGPL-3.0-or-later
//
// The binary deformation file. Every number is little endian whatever the host; the reader
// checks the counts against the file size before it allocates, then the checksum, the vertex
// indices and the finiteness of the positions.

#include "deformation_binary.h"

#include <CGAL_Lens4D/IO/deformation_io.h>
#include <CGAL_Lens4D/IO/volume_io.h>
#include <CGAL_Lens4D/internal/atomic_file.h>

#include <cmath>
#include <cstdint>
#include <cstring>
#include <fstream>
#include <limits>
#include <vector>

namespace CGAL {
namespace Lens4D {

namespace internal {

namespace {

const char kBinaryMagic[8] = {'L', '4', 'D', 'D', 'E', 'F', 'B', '\n'};
const std::uint32_t kBinaryVersion = 1;
// magic 8, version 4, flags 4, dims 3x4, voxel_to_world 16x8, vertex count 8, cell count 8
const std::size_t kHeaderBytes = 8 + 4 + 4 + 12 + 128 + 8 + 8;
const std::size_t kChecksumBytes = 8;
const std::uint32_t kHasCellData = 1;

/// FNV-1a, 64 bits, of the bytes [p, p + n), continuing from `h`.
std::uint64_t fnv1a(const unsigned char* p, std::size_t n,
                    std::uint64_t h = 14695981039346656037ull) {
  for (std::size_t i = 0; i < n; ++i) {
    h ^= p[i];
    h *= 1099511628211ull;
  }
  return h;
}

/// Appends and reads little-endian numbers into / from a byte buffer.
struct Byte_writer {
  unsigned char* p;
  void u(std::uint64_t x, int n) {
    for (int i = 0; i < n; ++i)
      *p++ = (unsigned char)(x >> (8 * i));
  }
  void f64(double x) {
    std::uint64_t b;
    std::memcpy(&b, &x, 8);
    u(b, 8);
  }
};

struct Byte_reader {
  const unsigned char* p;
  std::uint64_t u(int n) {
    std::uint64_t x = 0;
    for (int i = 0; i < n; ++i)
      x |= std::uint64_t(p[i]) << (8 * i);
    p += n;
    return x;
  }
  double f64() {
    const std::uint64_t b = u(8);
    double x;
    std::memcpy(&x, &b, 8);
    return x;
  }
};

} // namespace

bool is_binary_deformation_file(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  char m[8];
  return in && in.read(m, 8) && std::memcmp(m, kBinaryMagic, 8) == 0;
}

void write_binary_deformation(const Deformation_3& d, const std::string& path) {
  if (d.points.size() != d.texture.size())
    throw Error(Error_code::INVALID_MESH, "write_deformation: points and texture sizes differ");
  if (d.points.size() > std::numeric_limits<std::uint32_t>::max())
    throw Error(Error_code::INVALID_MESH, "write_deformation: more than 2^32 vertices");
  const bool has_cd =
      d.cell_distortion.size() == d.cells.size() && d.cell_magnification.size() == d.cells.size();
  const std::size_t nv = d.points.size(), nc = d.cells.size();
  std::vector<unsigned char> bytes(kHeaderBytes + nv * 48 + nc * (has_cd ? 32 : 16) +
                                   kChecksumBytes);
  std::memcpy(bytes.data(), kBinaryMagic, 8);
  Byte_writer w{bytes.data() + 8};
  w.u(kBinaryVersion, 4);
  w.u(has_cd ? kHasCellData : 0, 4);
  for (int a = 0; a < 3; ++a)
    w.u(std::uint32_t(d.dims[a]), 4);
  for (int i = 0; i < 4; ++i)
    for (int j = 0; j < 4; ++j)
      w.f64(d.voxel_to_world(i, j));
  w.u(nv, 8);
  w.u(nc, 8);
  for (std::size_t i = 0; i < nv; ++i)
    for (int a = 0; a < 6; ++a)
      w.f64(a < 3 ? d.points[i][a] : d.texture[i][a - 3]);
  for (const Cell& c : d.cells)
    for (int k = 0; k < 4; ++k)
      w.u(std::uint32_t(c[k]), 4);
  if (has_cd)
    for (std::size_t c = 0; c < nc; ++c) {
      w.f64(d.cell_distortion[c]);
      w.f64(d.cell_magnification[c]);
    }
  w.u(fnv1a(bytes.data(), bytes.size() - kChecksumBytes), 8);
  Atomic_output_file file(path);
  file.stream().write(reinterpret_cast<const char*>(bytes.data()), std::streamsize(bytes.size()));
  file.commit();
}

namespace {

/// Reads the header and checks the counts against the file size (nothing else is allocated
/// before); returns the whole file's bytes.
std::vector<unsigned char> read_checked_bytes(const std::string& path, std::ifstream& in,
                                              std::uint64_t budget, Deformation_3& d,
                                              std::uint64_t& nv, std::uint64_t& nc, bool& has_cd) {
  auto bad = [&](const std::string& what) {
    throw Error(Error_code::MALFORMED_FILE, "deformation file '" + path + "': " + what);
  };
  in.seekg(0, std::ios::end);
  const std::streamoff size = in.tellg();
  in.seekg(0);
  if (size < std::streamoff(kHeaderBytes + kChecksumBytes))
    bad("truncated header (" + std::to_string(size) + " bytes)");
  unsigned char header[kHeaderBytes];
  if (!in.read(reinterpret_cast<char*>(header), kHeaderBytes)) bad("cannot read the header");
  Byte_reader r{header + 8};
  const std::uint64_t version = r.u(4), flags = r.u(4);
  if (version != kBinaryVersion)
    bad("format version " + std::to_string(version) + " (this reader knows version 1)");
  if (flags & ~std::uint64_t(kHasCellData)) bad("unknown flags " + std::to_string(flags));
  has_cd = (flags & kHasCellData) != 0;
  for (int a = 0; a < 3; ++a) {
    const std::uint64_t n = r.u(4);
    if (n < 1 || n > std::uint64_t(std::numeric_limits<int>::max()))
      bad("grid size " + std::to_string(n) + " out of range");
    d.dims[a] = int(n);
  }
  for (int i = 0; i < 4; ++i)
    for (int j = 0; j < 4; ++j)
      d.voxel_to_world(i, j) = r.f64();
  nv = r.u(8);
  nc = r.u(8);
  // counts against the file size, with products that cannot wrap
  const std::uint64_t avail = std::uint64_t(size) - kHeaderBytes - kChecksumBytes;
  const std::uint64_t cell_bytes = has_cd ? 32 : 16;
  if (nv == 0 || nc == 0 || nv > avail / 48 || nc > (avail - nv * 48) / cell_bytes ||
      nv * 48 + nc * cell_bytes != avail)
    bad("the header claims " + std::to_string(nv) + " vertices and " + std::to_string(nc) +
        " cells, which do not fit the file's " + std::to_string(size) +
        " bytes (truncated or corrupted)");
  if (nv > std::numeric_limits<std::uint32_t>::max()) bad("more than 2^32 vertices");
  // the file's bytes, then the vertices (2 x 3 doubles) and cells (4 indices, 2 doubles)
  const std::uint64_t memory = std::uint64_t(size) + nv * 2 * sizeof(Point_3) +
                               nc * (sizeof(Cell) + (has_cd ? 2 * sizeof(double) : 0));
  if (memory > budget)
    throw Error(Error_code::UNSUPPORTED_FORMAT,
                "deformation file '" + path + "': " + std::to_string(nv) + " vertices and " +
                    std::to_string(nc) + " cells need " + memory_size_string(memory) +
                    "; the memory budget is " + memory_size_string(budget) + " (--max-memory)");
  std::vector<unsigned char> bytes(static_cast<std::size_t>(size));
  std::memcpy(bytes.data(), header, kHeaderBytes);
  if (!in.read(reinterpret_cast<char*>(bytes.data() + kHeaderBytes),
               std::streamsize(size) - std::streamsize(kHeaderBytes)))
    bad("cannot read the file (truncated)");
  Byte_reader c{bytes.data() + bytes.size() - kChecksumBytes};
  if (c.u(8) != fnv1a(bytes.data(), bytes.size() - kChecksumBytes))
    bad("checksum mismatch (the file is corrupted)");
  return bytes;
}

} // namespace

Deformation_3 read_binary_deformation(const std::string& path, std::uint64_t maximum_memory) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw Error(Error_code::IO_ERROR, "cannot open deformation file '" + path + "'");
  auto bad = [&](const std::string& what) {
    throw Error(Error_code::MALFORMED_FILE, "deformation file '" + path + "': " + what);
  };
  Deformation_3 d;
  std::uint64_t nv = 0, nc = 0;
  bool has_cd = false;
  const std::vector<unsigned char> bytes = read_checked_bytes(
      path, in, maximum_memory ? maximum_memory : default_maximum_memory(), d, nv, nc, has_cd);
  Byte_reader r{bytes.data() + kHeaderBytes};
  d.points.resize(nv);
  d.texture.resize(nv);
  for (std::size_t i = 0; i < nv; ++i) {
    for (int a = 0; a < 3; ++a)
      d.points[i][a] = r.f64();
    for (int a = 0; a < 3; ++a)
      d.texture[i][a] = r.f64();
    if (!d.points[i].allFinite() || !d.texture[i].allFinite())
      bad("non-finite vertex " + std::to_string(i));
  }
  d.cells.resize(nc);
  for (std::size_t c = 0; c < nc; ++c)
    for (int k = 0; k < 4; ++k) {
      const std::uint64_t x = r.u(4);
      if (x >= nv) bad("cell " + std::to_string(c) + " has a vertex index out of range");
      d.cells[c][k] = Index(x);
    }
  if (has_cd) {
    d.cell_distortion.resize(nc);
    d.cell_magnification.resize(nc);
    for (std::size_t c = 0; c < nc; ++c) {
      d.cell_distortion[c] = r.f64();
      d.cell_magnification[c] = r.f64();
    }
  }
  return d;
}

} // namespace internal

void write_deformation(const Deformation_3& d, const std::string& path, Deformation_format format) {
  if (format == Deformation_format::TEXT)
    internal::write_text_deformation(d, path);
  else
    internal::write_binary_deformation(d, path);
}

Deformation_format parse_deformation_format(const std::string& name) {
  if (name == "binary") return Deformation_format::BINARY;
  if (name == "text") return Deformation_format::TEXT;
  throw Error(Error_code::INVALID_PARAMETER,
              "unknown deformation format '" + name + "' (binary | text)");
}

} // namespace Lens4D
} // namespace CGAL
