// Copyright (c) 2026 CGAL_Lens4D developers.
// SPDX-License-Identifier: LGPL-3.0-or-later
//
// libFuzzer harness of read_volume(): compiled once per format, LENS4D_FUZZ_EXTENSION names
// the extension (".nii", ".inr", ".nrrd", ".nhdr"). The memory budget is 64 MiB so that a
// header claiming a large volume is refused rather than allocated; for .nhdr a small data file
// "d.raw" lies beside the header, so detached headers have something to read.

#include "fuzz_common.h"

#include <CGAL_Lens4D/IO/volume_io.h>

#ifndef LENS4D_FUZZ_EXTENSION
#error "define LENS4D_FUZZ_EXTENSION"
#endif

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const bool data_file = [] {
    const std::uint8_t bytes[64] = {1, 2, 3, 4, 5, 6, 7, 8};
    lens4d_fuzz::write_file(bytes, sizeof(bytes), "d.raw"); // beside the input
    return true;
  }();
  (void)data_file;
  const std::string path = lens4d_fuzz::write_input(data, size, LENS4D_FUZZ_EXTENSION);
  namespace P = CGAL::Lens4D::parameters;
  lens4d_fuzz::run(
      [&] { CGAL::Lens4D::read_volume(path, P::maximum_memory(std::uint64_t(64) << 20)); });
  return 0;
}
