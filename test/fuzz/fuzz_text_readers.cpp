// Copyright (c) 2026 CGAL_Lens4D developers.
// SPDX-License-Identifier: LGPL-3.0-or-later
//
// libFuzzer harness of the text readers other than volumes, compiled once per reader:
// LENS4D_FUZZ_READER is 1 (text deformation), 2 (Medit .mesh), 3 (Medit .sol solution, needs
// src/solid; not built by default), 4 (a triangle surface through OpenMesh, of the extension
// LENS4D_FUZZ_EXTENSION: .off, .obj, .ply or .stl) or 5 (binary deformation: the input is the
// file after its 8 magic bytes and before its checksum, which the harness appends, so that the
// fuzzer reaches the reader past the checksum test).

#include "fuzz_common.h"

#include <CGAL_Lens4D/IO/deformation_io.h>
#include <CGAL_Lens4D/IO/mesh_io.h>
#include <CGAL_Lens4D/IO/solid_io.h>
#include <CGAL_Lens4D/IO/surface_io.h>

#include <vector>

#ifndef LENS4D_FUZZ_READER
#error "define LENS4D_FUZZ_READER"
#endif

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  namespace L4 = CGAL::Lens4D;
#if LENS4D_FUZZ_READER == 1
  const std::string path = lens4d_fuzz::write_input(data, size, ".deformation");
  lens4d_fuzz::run([&] { L4::read_deformation(path); });
#elif LENS4D_FUZZ_READER == 2
  const std::string path = lens4d_fuzz::write_input(data, size, ".mesh");
  lens4d_fuzz::run([&] { L4::read_medit_mesh(path); });
#elif LENS4D_FUZZ_READER == 3
  const std::string path = lens4d_fuzz::write_input(data, size, ".sol");
  lens4d_fuzz::run([&] { L4::read_medit_solution(path); });
#elif LENS4D_FUZZ_READER == 4
  const std::string path = lens4d_fuzz::write_input(data, size, LENS4D_FUZZ_EXTENSION);
  lens4d_fuzz::run([&] { L4::read_triangle_surface(path); });
#else
  std::vector<std::uint8_t> bytes = {'L', '4', 'D', 'D', 'E', 'F', 'B', '\n'};
  bytes.insert(bytes.end(), data, data + size);
  std::uint64_t h = 14695981039346656037ull; // FNV-1a 64, as deformation_binary.cpp
  for (std::uint8_t b : bytes) {
    h ^= b;
    h *= 1099511628211ull;
  }
  for (int i = 0; i < 8; ++i)
    bytes.push_back(std::uint8_t(h >> (8 * i)));
  const std::string path = lens4d_fuzz::write_input(bytes.data(), bytes.size(), ".l4d");
  lens4d_fuzz::run([&] { L4::read_deformation(path); });
#endif
  return 0;
}
