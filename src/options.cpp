// Copyright (c) 2026 CGAL_Lens4D developers.
// SPDX-License-Identifier: LGPL-3.0-or-later

#include <CGAL_Lens4D/internal/options.h>
#include <CGAL_Lens4D/internal/parameter_list.h>

#include <cmath>
#include <ostream>
#include <sstream>

namespace CGAL {
namespace Lens4D {

const char* laplacian_weights_name(Laplacian_weights w) {
  switch (w) {
  case Laplacian_weights::FEM:
    return "fem";
  case Laplacian_weights::PAPER_STRING:
    return "paper";
  }
  return "unknown";
}
const char* flattening_weights_name(Flattening_weights w) {
  switch (w) {
  case Flattening_weights::COTANGENT:
    return "cotangent";
  case Flattening_weights::SCALED_COTANGENT:
    return "scaled_cotangent";
  case Flattening_weights::PAPER:
    return "paper";
  case Flattening_weights::UNIFORM:
    return "uniform";
  }
  return "unknown";
}
const char* linear_solver_name(Linear_solver s) {
  switch (s) {
  case Linear_solver::AUTOMATIC:
    return "auto";
  case Linear_solver::CONJUGATE_GRADIENT:
    return "cg";
  case Linear_solver::SIMPLICIAL_LDLT:
    return "ldlt";
  case Linear_solver::SPARSE_LU:
    return "lu";
  case Linear_solver::CONJUGATE_GRADIENT_SSOR:
    return "cg_ssor";
  }
  return "unknown";
}

const char* interpolation_name(Interpolation i) {
  switch (i) {
  case Interpolation::AUTOMATIC:
    return "auto";
  case Interpolation::TRILINEAR:
    return "trilinear";
  case Interpolation::NEAREST:
    return "nearest";
  }
  return "unknown";
}

namespace {
template <typename E, typename F>
E from_name(const std::string& s, F name, std::initializer_list<E> all, const char* what) {
  std::string list;
  for (E e : all) {
    if (s == name(e)) return e;
    list += (list.empty() ? "" : ", ") + std::string(name(e));
  }
  throw Error(Error_code::INVALID_PARAMETER,
              std::string("unknown ") + what + " '" + s + "' (expected " + list + ")");
}
} // namespace

Laplacian_weights laplacian_weights_from_name(const std::string& s) {
  return from_name(s, laplacian_weights_name,
                   {Laplacian_weights::FEM, Laplacian_weights::PAPER_STRING}, "Laplacian weights");
}
Flattening_weights flattening_weights_from_name(const std::string& s) {
  return from_name(s, flattening_weights_name,
                   {Flattening_weights::COTANGENT, Flattening_weights::SCALED_COTANGENT,
                    Flattening_weights::PAPER, Flattening_weights::UNIFORM},
                   "flattening weights");
}
Linear_solver linear_solver_from_name(const std::string& s) {
  return from_name(s, linear_solver_name,
                   {Linear_solver::AUTOMATIC, Linear_solver::CONJUGATE_GRADIENT,
                    Linear_solver::CONJUGATE_GRADIENT_SSOR, Linear_solver::SIMPLICIAL_LDLT,
                    Linear_solver::SPARSE_LU},
                   "linear solver");
}

std::ostream& operator<<(std::ostream& s, Laplacian_weights w) {
  return s << laplacian_weights_name(w);
}
std::ostream& operator<<(std::ostream& s, Flattening_weights w) {
  return s << flattening_weights_name(w);
}
std::ostream& operator<<(std::ostream& s, Linear_solver v) {
  return s << linear_solver_name(v);
}

const char* object_band_name(Object_band b) {
  return b == Object_band::HARMONIC ? "harmonic" : "distance";
}
Object_band object_band_from_name(const std::string& s) {
  return from_name(s, object_band_name, {Object_band::DISTANCE, Object_band::HARMONIC},
                   "object_band");
}
std::ostream& operator<<(std::ostream& s, Object_band b) {
  return s << object_band_name(b);
}

Interpolation interpolation_from_name(const std::string& s) {
  return from_name(s, interpolation_name,
                   {Interpolation::AUTOMATIC, Interpolation::TRILINEAR, Interpolation::NEAREST},
                   "interpolation");
}

namespace internal {

void Options::validate() const {
  // each value against its range in the one list (internal/parameter_list.h)
  auto check = [](const char* name, double v, const Parameter_range& range) {
    if (range.contains(v)) return;
    std::ostringstream s;
    s << "parameter " << name << " = " << v << " is invalid: it must be " << range.text;
    throw Error(std::isnan(v) ? Error_code::NON_FINITE_INPUT : Error_code::INVALID_PARAMETER,
                s.str());
  };
  check("lens_height", lens_height, ranges::lens_height);
  check("gaussian_width", shape.gaussian_width, ranges::gaussian_width);
  check("plateau_fraction", shape.plateau_fraction, ranges::plateau_fraction);
  check("solver_tolerance", solver_tolerance, ranges::solver_tolerance);
  check("convergence_threshold", convergence_threshold, ranges::convergence_threshold);
  check("number_of_iterations", number_of_iterations, ranges::number_of_iterations);
  check("centre_radius_fraction", centre_radius_fraction, ranges::centre_radius_fraction);
  check("magnification", magnification, ranges::magnification);
  check("mesh_resolution", mesh_resolution, ranges::mesh_resolution);
  check("background_value", background_value, ranges::background_value);
  // the comparison lenses' own parameters (cliwork2, issue 10 item 3)
  check("lamar_focus_radius_fraction", lamar_focus_radius_fraction,
        ranges::lamar_focus_radius_fraction);
  check("fisheye_distortion", fisheye_distortion, ranges::fisheye_distortion);
  check("magnification_tolerance", magnification_tolerance, ranges::magnification_tolerance);
}

} // namespace internal
} // namespace Lens4D
} // namespace CGAL
