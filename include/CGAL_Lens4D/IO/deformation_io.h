// Copyright (c) 2026 CGAL_Lens4D developers.
// SPDX-License-Identifier: LGPL-3.0-or-later
//
// Deformation files: a computed lens kept to resample other volumes on the same grid later.

#ifndef CGAL_LENS4D_IO_DEFORMATION_IO_H
#define CGAL_LENS4D_IO_DEFORMATION_IO_H

#include <CGAL_Lens4D/Deformation_3.h>

#include <CGAL_Lens4D/named_parameters.h>

#include <cstdint>
#include <string>

/// \file
/// \ingroup PkgLens4DIO
/// \brief Deformation files: a computed lens kept to resample other volumes on the same grid later.

namespace CGAL {
namespace Lens4D {
/// \addtogroup PkgLens4DIO
/// @{

/// The two forms of a deformation file.
///
/// BINARY (the default, version 1), every number little endian whatever the host:
/// - header: the 8 bytes "L4DDEFB\n", uint32 version (1), uint32 flags (bit 0: per-cell
///   distortion and magnification follow), uint32 dims[3], float64 voxel_to_world[16] (row by
///   row), uint64 vertex count NV, uint64 cell count NC;
/// - payload: NV x float64[6] (deformed position x y z, texture phi x y z), NC x uint32[4]
///   (vertex indices), with flag bit 0 NC x float64[2] (s1/s3, magnification);
/// - trailer: uint64 FNV-1a (64 bits) of every byte before it.
/// Positions are float64 so that a written and read deformation resamples a volume
/// bit-identically to the one in memory (float32 would move phi by up to 1e-5 mm at 200 mm and
/// change output voxels). The ch2 default deformation is 10.4 MB (text: 20.9 MB).
///
/// TEXT ("CGAL_Lens4D deformation 1" first line, then the same numbers with 17 digits): readable
/// and diffable, and exactly the same doubles once read.
enum class Deformation_format {
  BINARY, ///< versioned binary with a checksum (the default)
  TEXT    ///< text, 17 significant digits
};

/// "binary" or "text"; else throws INVALID_PARAMETER.
Deformation_format parse_deformation_format(const std::string& name);

/// Writes a deformation, completely or not at all (a temporary file renamed at the end).
void write_deformation(const Deformation_3& d, const std::string& path,
                       Deformation_format format = Deformation_format::BINARY);

/// Reads a deformation in either form (told apart by the first bytes). Throws IO_ERROR (missing
/// file) or MALFORMED_FILE naming the file and the problem: bad magic or version, counts that do
/// not fit the file size (checked before anything is allocated: a truncated file), a checksum
/// mismatch (a changed byte), an index out of range, a non-finite position; UNSUPPORTED_FORMAT
/// when the counts need more memory than the budget (`default_maximum_memory()`).
Deformation_3 read_deformation(const std::string& path);

namespace internal {
/// `read_deformation()` with a memory budget of `maximum_memory` bytes (0: the default).
Deformation_3 read_deformation(const std::string& path, std::uint64_t maximum_memory);
} // namespace internal

/// `read_deformation()` with named parameters.
/// \cgalNamedParamsBegin
///   \cgalParamNBegin{maximum_memory}
///     \cgalParamDescription{the memory budget in bytes for what the file's counts claim:
///       more is refused with UNSUPPORTED_FORMAT before anything is allocated}
///     \cgalParamType{`std::uint64_t`}
///     \cgalParamDefault{`default_maximum_memory()` (half the physical memory)}
///   \cgalParamNEnd
/// \cgalNamedParamsEnd
template <typename NP>
Deformation_3 read_deformation(const std::string& path, const NP& np) {
  return internal::read_deformation(
      path, parameters::choose_parameter(parameters::get_parameter(np, internal_np::maximum_memory),
                                         std::uint64_t(0)));
}

/// @}
} // namespace Lens4D
} // namespace CGAL

#endif
