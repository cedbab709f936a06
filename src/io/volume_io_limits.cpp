// Copyright (c) 2026 CGAL_Lens4D developers.
// SPDX-License-Identifier: LGPL-3.0-or-later
//
// The limits every volume reader applies before it allocates (issue 14): overflow-safe sizes,
// sizes against the file and the memory budget, and stderr of the format libraries captured
// into our one-line messages.

#include "volume_io_internal.h"

#include <cctype>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <sstream>

#include <unistd.h>

namespace CGAL {
namespace Lens4D {

std::uint64_t default_maximum_memory() {
  const long pages = ::sysconf(_SC_PHYS_PAGES);
  const long page_size = ::sysconf(_SC_PAGE_SIZE);
  std::uint64_t total = 0;
  if (pages <= 0 || page_size <= 0 ||
      __builtin_mul_overflow(std::uint64_t(pages), std::uint64_t(page_size), &total))
    return std::uint64_t(4) << 30;
  return total / 2;
}

std::uint64_t parse_memory_size(const std::string& text) {
  const auto bad = [&]() {
    internal::fail(Error_code::INVALID_PARAMETER,
                   "memory size '" + text +
                       "' is not a positive number of bytes with an optional K, M, G or T "
                       "suffix (for example 512M or 4G)");
  };
  std::size_t i = 0;
  std::uint64_t value = 0;
  while (i < text.size() && std::isdigit(static_cast<unsigned char>(text[i]))) {
    if (__builtin_mul_overflow(value, std::uint64_t(10), &value) ||
        __builtin_add_overflow(value, std::uint64_t(text[i] - '0'), &value))
      bad();
    ++i;
  }
  if (i == 0 || value == 0) bad();
  std::string suffix = internal::lower_case(text.substr(i));
  if (suffix == "b") suffix.clear();
  if (suffix.size() == 3 && suffix.compare(1, 2, "ib") == 0) suffix.resize(1);
  if (suffix.size() == 2 && suffix[1] == 'b') suffix.resize(1);
  int shift = 0;
  if (suffix == "k")
    shift = 10;
  else if (suffix == "m")
    shift = 20;
  else if (suffix == "g")
    shift = 30;
  else if (suffix == "t")
    shift = 40;
  else if (!suffix.empty())
    bad();
  if (shift > 0 && value > (~std::uint64_t(0) >> shift)) bad();
  return value << shift;
}

std::string memory_size_string(std::uint64_t bytes) {
  static const char* const units[] = {"bytes", "KiB", "MiB", "GiB", "TiB", "PiB", "EiB"};
  double x = double(bytes);
  int u = 0;
  while (x >= 1024.0 && u < 6) {
    x /= 1024.0;
    ++u;
  }
  std::ostringstream os;
  if (u == 0)
    os << bytes << " bytes";
  else {
    os.setf(std::ios::fixed);
    os.precision(1);
    os << x << ' ' << units[u] << " (" << bytes << " bytes)";
  }
  return os.str();
}

namespace internal {

std::uint64_t budget_of(const Volume_read_limits& limits) {
  return limits.maximum_memory > 0 ? limits.maximum_memory : default_maximum_memory();
}

std::uint64_t check_volume_size(const std::vector<std::uint64_t>& dims, Voxel_type type,
                                const Volume_read_limits& limits, const std::string& path) {
  return check_volume_size(dims, voxel_type_size(type), voxel_type_name(type), limits, path);
}

std::uint64_t check_volume_size(const std::vector<std::uint64_t>& dims, std::size_t word,
                                const std::string& type_name, const Volume_read_limits& limits,
                                const std::string& path) {
  std::ostringstream claim;
  std::uint64_t n = 1;
  bool wrapped = false;
  for (std::size_t d = 0; d < dims.size(); ++d) {
    claim << (d > 0 ? " x " : "") << dims[d];
    if (dims[d] < 1)
      fail(Error_code::MALFORMED_FILE, "'" + path + "': dimension " + std::to_string(d + 1) +
                                           " is " + std::to_string(dims[d]) + " (not >= 1)");
    wrapped = wrapped || __builtin_mul_overflow(n, dims[d], &n);
  }
  std::uint64_t stored = 0, held = 0;
  wrapped = wrapped || __builtin_mul_overflow(n, std::uint64_t(word), &stored) ||
            __builtin_mul_overflow(n, std::uint64_t(word + sizeof(double)), &held);
  if (wrapped)
    fail(Error_code::MALFORMED_FILE, "'" + path + "': the header claims " + claim.str() +
                                         " voxels, a count past 2^64 (corrupt header)");
  for (std::size_t d = 0; d < dims.size() && d < 3; ++d)
    if (dims[d] > (std::uint64_t(1) << 30))
      fail(Error_code::MALFORMED_FILE, "'" + path + "': dimension " + std::to_string(d + 1) +
                                           " = " + std::to_string(dims[d]) +
                                           " is more than 2^30 voxels");
  const std::uint64_t budget = budget_of(limits);
  if (held > budget)
    fail(Error_code::UNSUPPORTED_FORMAT,
         "'" + path + "': the header claims " + claim.str() + " voxels of " + type_name +
             ", which need " + memory_size_string(held) + "; the memory budget is " +
             memory_size_string(budget) + " (maximum_memory, --max-memory)");
  return stored;
}

bool is_gzip_file(const std::string& path) {
  std::FILE* f = std::fopen(path.c_str(), "rb");
  if (f == nullptr) return false;
  unsigned char magic[2] = {0, 0};
  const bool gz = std::fread(magic, 1, 2, f) == 2 && magic[0] == 0x1f && magic[1] == 0x8b;
  std::fclose(f);
  return gz;
}

void check_data_fits_file(std::uint64_t bytes, std::uint64_t offset, const std::string& data_path,
                          const std::string& path) {
  std::error_code ec;
  const std::uint64_t size = std::filesystem::file_size(data_path, ec);
  if (ec) fail(Error_code::IO_ERROR, "cannot read the size of '" + data_path + "'");
  std::uint64_t end = 0;
  if (__builtin_add_overflow(bytes, offset, &end) || end > size) {
    std::ostringstream os;
    os << "'" << path << "': the header claims " << bytes << " bytes of data";
    if (offset > 0) os << " after offset " << offset;
    os << ", but " << (data_path == path ? "the file" : "'" + data_path + "'") << " has " << size
       << " bytes (truncated file or corrupt header)";
    fail(Error_code::MALFORMED_FILE, os.str());
  }
}

// ---- stderr capture ------------------------------------------------------------------------

Stderr_capture::Stderr_capture() {
  // The fuzzers keep stderr: a sanitizer report from inside a library must stay visible.
  if (std::getenv("CGAL_LENS4D_KEEP_STDERR") != nullptr) return;
  std::fflush(stderr);
  file_ = std::tmpfile();
  if (file_ == nullptr) return;
  saved_ = ::dup(2);
  if (saved_ < 0 || ::dup2(::fileno(file_), 2) < 0) {
    if (saved_ >= 0) ::close(saved_);
    saved_ = -1;
  }
}

Stderr_capture::~Stderr_capture() {
  restore();
  if (file_ != nullptr) std::fclose(file_);
}

void Stderr_capture::restore() {
  if (saved_ < 0) return;
  std::fflush(stderr);
  ::dup2(saved_, 2);
  ::close(saved_);
  saved_ = -1;
}

std::string Stderr_capture::text() {
  restore();
  if (file_ == nullptr) return "";
  std::string s;
  std::rewind(file_);
  char buffer[512];
  std::size_t got;
  while ((got = std::fread(buffer, 1, sizeof(buffer), file_)) > 0 && s.size() < 4096)
    s.append(buffer, got);
  std::string line;
  for (char c : s) {
    const bool blank = c == '\n' || c == '\r' || c == '\t' || c == ' ';
    if (blank && (line.empty() || line.back() == ' ')) continue;
    line += blank ? ' ' : (std::isprint(static_cast<unsigned char>(c)) ? c : '?');
  }
  while (!line.empty() && line.back() == ' ')
    line.pop_back();
  if (line.size() > 300) line = line.substr(0, 300) + "...";
  return line;
}

std::string with_library_text(const std::string& message, Stderr_capture& capture) {
  const std::string t = capture.text();
  return t.empty() ? message : message + " (library said: " + t + ")";
}

} // namespace internal
} // namespace Lens4D
} // namespace CGAL
