// Copyright (c) 2026 CGAL_Lens4D developers.
// SPDX-License-Identifier: LGPL-3.0-or-later
//
// The typed choices that the named parameters take.

#ifndef CGAL_LENS4D_OPTIONS_ENUMS_H
#define CGAL_LENS4D_OPTIONS_ENUMS_H

#include <array>
#include <iosfwd>
#include <string>

/// \file
/// \ingroup PkgLens4DErrors
/// \brief The typed choices that the named parameters take.

namespace CGAL {
namespace Lens4D {
/// \addtogroup PkgLens4DErrors
/// @{

/// Three values, one per moment axis of an object, largest semi-axis first (named parameter
/// `object_band_axis_weights` of the offset object lens,
/// `Object_offset_lens_3::with_axis_weights()`).
using Axis_weights_3 = std::array<double, 3>;

/// Edge weights of the Laplacian of the texture transfer (named parameter `laplacian_weights`).
enum class Laplacian_weights {
  FEM,         ///< (1/6) sum l_opp cot(theta_opp): the P1 finite-element Laplacian (default)
  PAPER_STRING ///< the paper's string energy sum cot(theta_opp): not linearly precise
};

/// Weights of the flattening energy (named parameter `flattening_weights`).
enum class Flattening_weights {
  COTANGENT,        ///< each cell's FEM stiffness; weighted local step: standard ARAP (default)
  SCALED_COTANGENT, ///< the same scaled per cell by (1 + mean height)
  PAPER,            ///< the paper's (1 + h) V k_uv per edge, unweighted 6-edge local step
  UNIFORM           ///< 1 per edge and cell, unweighted local step
};

/// Sparse solver of the harmonic and flattening systems (named parameter `linear_solver`).
enum class Linear_solver {
  AUTOMATIC, ///< CONJUGATE_GRADIENT_SSOR for the (positive definite) FEM systems, else LDLT
  CONJUGATE_GRADIENT, ///< block CG (3 right-hand sides), diagonal preconditioner, warm-started
  SIMPLICIAL_LDLT,    ///< Eigen SimplicialLDLT, factorized once per system
  SPARSE_LU,          ///< Eigen SparseLU: for systems that are not positive definite
  /// block CG, symmetric SOR preconditioner (w = 1.5), warm-started; it stops at a residual of
  /// 0.1 `solver_tolerance` (its error is then below the diagonal preconditioner's)
  CONJUGATE_GRADIENT_SSOR
};

/// Sampling of the input volume at the texture positions (named parameter `interpolation`).
enum class Interpolation {
  AUTOMATIC, ///< NEAREST for label images (`Volume_3::is_label_image`), TRILINEAR otherwise
  TRILINEAR, ///< for intensities
  NEAREST    ///< for labels: the output holds only input values
};

/// "fem", "paper".
const char* laplacian_weights_name(Laplacian_weights w);
/// "cotangent", "scaled_cotangent", "paper", "uniform".
const char* flattening_weights_name(Flattening_weights w);
/// "auto", "cg", "ldlt", "lu", "cg_ssor".
const char* linear_solver_name(Linear_solver s);
const char* interpolation_name(Interpolation i); ///< "auto", "trilinear", "nearest"
/// Inverses of the names above; throw `Error` (INVALID_PARAMETER) for an unknown name.
Laplacian_weights laplacian_weights_from_name(const std::string& s);
/// Inverse of `flattening_weights_name()`; throws `Error` (INVALID_PARAMETER) for an unknown name.
Flattening_weights flattening_weights_from_name(const std::string& s);
/// Inverse of `linear_solver_name()`; throws `Error` (INVALID_PARAMETER) for an unknown name.
Linear_solver linear_solver_from_name(const std::string& s);
/// Inverse of `interpolation_name()`; throws `Error` (INVALID_PARAMETER) for an unknown name.
Interpolation interpolation_from_name(const std::string& s);

/// Print the names above (for logs and test messages).
std::ostream& operator<<(std::ostream& s, Laplacian_weights w);
/// Prints `flattening_weights_name(w)`.
std::ostream& operator<<(std::ostream& s, Flattening_weights w);
/// Prints `linear_solver_name(v)`.
std::ostream& operator<<(std::ostream& s, Linear_solver v);

// ---- the offset object lens's band (objnp): named parameter `object_band` ------------------

/// The coordinate across the offset object lens's fall-off band (`Object_offset_lens_3`).
enum class Object_band {
  DISTANCE, ///< the distance beyond the (dilated) object over the band's width
  HARMONIC  ///< the band's harmonic coordinate (0 on the object, 1 at the offset surface)
};
/// "distance", "harmonic".
const char* object_band_name(Object_band b);
/// Inverse of `object_band_name()`; throws `Error` (INVALID_PARAMETER) for an unknown name.
Object_band object_band_from_name(const std::string& s);
/// Prints `object_band_name(b)`.
std::ostream& operator<<(std::ostream& s, Object_band b);

// ---- slice-preserving mode (issue 13): the coordinate every vertex keeps ---------------------

/// The axis whose coordinate every vertex keeps at its rest value (named parameter
/// `preserved_axis`): with `Z`, each axial slice z = c of the output is an in-plane
/// magnification of the input slice z = c (the output's and the texture's z are the rest z,
/// exactly). `NONE`: the 3D lens (default).
enum class Preserved_axis { NONE = -1, X = 0, Y = 1, Z = 2 };

/// "none", "x", "y", "z".
inline const char* preserved_axis_name(Preserved_axis a) {
  switch (a) {
  case Preserved_axis::X:
    return "x";
  case Preserved_axis::Y:
    return "y";
  case Preserved_axis::Z:
    return "z";
  default:
    return "none";
  }
}
/// Inverse of `preserved_axis_name()`; `ok` is set to false (and NONE returned) for an unknown
/// name.
inline Preserved_axis preserved_axis_from_name(const std::string& s, bool* ok = nullptr) {
  if (ok) *ok = true;
  if (s == "x") return Preserved_axis::X;
  if (s == "y") return Preserved_axis::Y;
  if (s == "z") return Preserved_axis::Z;
  if (ok && s != "none") *ok = false;
  return Preserved_axis::NONE;
}

/// @}
} // namespace Lens4D
} // namespace CGAL

#endif
