// Copyright (c) 2026 CGAL_Lens4D developers.
// SPDX-License-Identifier: LGPL-3.0-or-later
//
// Shared by the libFuzzer harnesses of the file readers (issue 14): the readers take a path,
// so each input is written to a file in /dev/shm (memory) with the extension that picks the
// format, and the reader is called inside try/catch: an Error is a correct answer, anything
// else (a crash, a sanitizer report, another exception) is a bug.

#ifndef CGAL_LENS4D_TEST_FUZZ_COMMON_H
#define CGAL_LENS4D_TEST_FUZZ_COMMON_H

#include <CGAL_Lens4D/Error.h>

#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <string>

#include <sys/stat.h>
#include <unistd.h>

namespace lens4d_fuzz {

/// The folder of this process's fuzz files (/dev/shm if it exists, else /tmp).
inline const std::string& folder() {
  static const std::string f = [] {
    struct stat st;
    const std::string base = ::stat("/dev/shm", &st) == 0 ? "/dev/shm" : "/tmp";
    const std::string d = base + "/lens4d_fuzz_" + std::to_string(::getpid());
    ::mkdir(d.c_str(), 0700);
    return d;
  }();
  return f;
}

/// Writes `size` bytes of `data` to folder()/`name` and returns that path.
inline std::string write_file(const std::uint8_t* data, std::size_t size, const std::string& name) {
  const std::string path = folder() + "/" + name;
  std::FILE* f = std::fopen(path.c_str(), "wb");
  if (f == nullptr) std::abort();
  if (size > 0 && std::fwrite(data, 1, size, f) != size) std::abort();
  if (std::fclose(f) != 0) std::abort();
  return path;
}

/// Writes the fuzz input to folder()/input`extension` and returns that path.
inline std::string write_input(const std::uint8_t* data, std::size_t size,
                               const std::string& extension) {
  return write_file(data, size, "input" + extension);
}

/// libFuzzer's set-up hook: the readers keep stderr (see Stderr_capture), so that a sanitizer
/// report from inside a format library reaches the fuzzer's log.
extern "C" int LLVMFuzzerInitialize(int*, char***) {
  ::setenv("CGAL_LENS4D_KEEP_STDERR", "1", 1);
  return 0;
}

/// Calls `read()`; our Error is fine, any other exception aborts (libFuzzer reports it).
template <typename Read>
void run(Read read) {
  try {
    read();
  } catch (const CGAL::Lens4D::Error&) {
  }
}

} // namespace lens4d_fuzz

#endif // CGAL_LENS4D_TEST_FUZZ_COMMON_H
