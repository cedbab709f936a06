// Copyright (c) 2026 CGAL_Lens4D developers.
// SPDX-License-Identifier: LGPL-3.0-or-later
//
// libFuzzer harness of the text readers other than volumes, compiled once per reader:
// LENS4D_FUZZ_READER is 1 (text deformation), 2 (Medit .mesh), 3 (Medit .sol solution, needs
// src/solid; not built by default) or
// 4 (triangle surfaces through OpenMesh: the first byte picks .off, .obj, .ply or .stl).

#include "fuzz_common.h"

#include <CGAL_Lens4D/IO/deformation_io.h>
#include <CGAL_Lens4D/IO/mesh_io.h>
#include <CGAL_Lens4D/IO/solid_io.h>
#include <CGAL_Lens4D/IO/surface_io.h>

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
#else
  if (size == 0) return 0;
  static const char* const extensions[] = {".off", ".obj", ".ply", ".stl"};
  const std::string path = lens4d_fuzz::write_input(data + 1, size - 1, extensions[data[0] % 4]);
  lens4d_fuzz::run([&] { L4::read_triangle_surface(path); });
#endif
  return 0;
}
