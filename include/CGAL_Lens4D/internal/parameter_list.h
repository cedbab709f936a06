// Copyright (c) 2026 CGAL_Lens4D developers.
// SPDX-License-Identifier: LGPL-3.0-or-later
//
// Internal: THE list of the user-facing named parameters of the volume lens (`magnify`,
// `magnify_volume`, skeleton lenses), each declared once: name, C++ type, default, the default
// as the manual writes it, unit, valid range, `lens4d magnify` flag and its aliases, the value's
// name and default in `lens4d --help`, and the one-line documentation; and, in the same columns,
// the list of the surface lens's own parameters (polycube cover, `magnify_surface`), which only
// `lens4d surface` sets (CGAL_LENS4D_SURFACE_PARAMETER_LIST, `surface_parameters`).
//
// Made from this list (or checked against it):
//   - the ranges that Options::validate() checks (`ranges::NAME`, src/options.cpp), with their
//     messages, and the ranges the command line checks (exit status 2);
//   - the option lines of `lens4d magnify --help`, `lens4d solid --help`, `lens4d surface
//     --help` and `lens4d apply --help`, and the flag names and aliases that their parsers
//     accept (tools/lens4d_cli.h makes each shared row once, core_parameter(NAME); the
//     subcommands list the rows they set);
//   - checked by test_hostile's suite `options_list` (test/hostile/test_options_list.cpp): the
//     defaults of internal::Options and internal::Segmentation_options (`defaults::NAME`), the
//     manual's named-parameter table (doc/named_parameters.doxy, rows \np_NAME, used in
//     doc/pages/named_parameters.md), each subcommand's --help, and the keys of the reports'
//     "parameters" (magnify, solid, surface), which each flag and alias reaches.
//
// To add a named parameter that `lens4d magnify` sets:
//   1. one row X(...) below (in a commented block of your area, like the segmentation block);
//      FLAG is "--" + NAME with '_' -> '-' (e.g. --lens-margin); ALIASES: today's other names,
//      space-separated ("" for none); FLAG "" when the program does not set it;
//   2. its tag in named_parameters.h, its field in internal::Options (default: the row's) and
//      its reading in read_options();
//   3. one row `param("NAME", setter)` in magnify_options() of tools/lens4d_options.cpp, or,
//      when other subcommands set it too, its setter in core_parameter() (tools/lens4d_cli.h)
//      and `core_parameter<R>("NAME")` in each subcommand's list (and the test's
//      subcommand_rows());
//   4. its \np_NAME row in doc/named_parameters.doxy with the same description, type and
//      default text, its key in report.json's "parameters" (src/mesh_io/report.cpp), and a
//      test value in test/hostile/test_options_list.cpp (the test fails until all are there).
// A program option that sets no named parameter (an input, an output, a switch of the program)
// is only a row `program({"--flag"}, "VALUE", help, setter)` in magnify_options().

#ifndef CGAL_LENS4D_INTERNAL_PARAMETER_LIST_H
#define CGAL_LENS4D_INTERNAL_PARAMETER_LIST_H

#include <CGAL_Lens4D/Lens_3.h>
#include <CGAL_Lens4D/options_enums.h>

#include <cmath>
#include <cstddef>
#include <cstring>
#include <iosfwd>
#include <limits>

// Ranges (column RANGE): which values validate() and the command line accept.
#define CGAL_LENS4D_ANY_VALUE ::CGAL::Lens4D::internal::Parameter_range::any()
#define CGAL_LENS4D_FINITE ::CGAL::Lens4D::internal::Parameter_range::finite()
// low < v (open) or low <= v, v < high or v <= high; the text completes "it must be ..."
#define CGAL_LENS4D_RANGE(low, low_open, high, high_open, text)                                    \
  ::CGAL::Lens4D::internal::Parameter_range {                                                      \
    low, high, low_open, high_open, false, text                                                    \
  }
// the same, or exactly -1 (the documented "omitted")
#define CGAL_LENS4D_RANGE_OR_OMITTED(low, low_open, high, high_open, text)                         \
  ::CGAL::Lens4D::internal::Parameter_range {                                                      \
    low, high, low_open, high_open, true, text                                                     \
  }
// the same, or exactly 0 (the documented "off", e.g. focus_zoom's "no search")
#define CGAL_LENS4D_RANGE_OR_ZERO(low, low_open, high, high_open, text)                            \
  ::CGAL::Lens4D::internal::Parameter_range {                                                      \
    low, high, low_open, high_open, false, text, true                                              \
  }
#define CGAL_LENS4D_INF std::numeric_limits<double>::infinity()

// X(NAME, TYPE, DEFAULT, MANUAL_DEFAULT, UNIT, RANGE, FLAG, ALIASES, VALUE, HELP_DEFAULT, DOC)
//   UNIT: "mm", "1" (a pure number), "-" (a choice, a switch or a count)
#define CGAL_LENS4D_USER_PARAMETER_LIST(X)                                                         \
  X(lens_profile, Lens_profile, Lens_profile::CUT_GAUSSIAN, "`Lens_profile::CUT_GAUSSIAN`", "-",   \
    CGAL_LENS4D_ANY_VALUE, "--lens-profile", "--profile", "NAME", "cut_gaussian",                  \
    "the height profile over the normalized distance d (`Lens_profile`)")                          \
  X(lens_height, double, -1.0, "`-1` (each lens's radius)", "mm",                                  \
    CGAL_LENS4D_RANGE_OR_OMITTED(0, false, CGAL_LENS4D_INF, true, "finite and >= 0 (or omitted)"), \
    "--lens-height", "--height-mm", "H", "the radius",                                             \
    "the lens height H, in the mesh's length unit (mm for volumes), finite and >= 0; `-1`: each "  \
    "lens's radius")                                                                               \
  X(gaussian_width, double, 1.0, "`1`", "1",                                                       \
    CGAL_LENS4D_RANGE(0, true, CGAL_LENS4D_INF, true, "finite and > 0"), "--gaussian-width", "",   \
    "W", "1", "the width w of `CUT_GAUSSIAN`, in lens radii, > 0")                                 \
  X(plateau_fraction, double, 0.5, "`0.5`", "1",                                                   \
    CGAL_LENS4D_RANGE(0, false, 1, true, "in [0, 1)"), "--plateau-fraction", "", "T", "0.5",       \
    "the flat top d < t of `PLATEAU`, t in [0, 1)")                                                \
  X(laplacian_weights, Laplacian_weights, Laplacian_weights::FEM, "`Laplacian_weights::FEM`", "-", \
    CGAL_LENS4D_ANY_VALUE, "--laplacian-weights", "--laplacian", "NAME", "fem",                    \
    "the edge weights of the transfer's Laplacian")                                                \
  X(flattening_weights, Flattening_weights, Flattening_weights::COTANGENT,                         \
    "`Flattening_weights::COTANGENT`", "-", CGAL_LENS4D_ANY_VALUE, "--flattening-weights",         \
    "--flattening", "NAME", "cotangent",                                                           \
    "the weights of the flattening energy and its local step")                                     \
  X(linear_solver, Linear_solver, Linear_solver::AUTOMATIC,                                        \
    "`Linear_solver::AUTOMATIC` (SSOR-preconditioned block CG for FEM systems, else LDLT)", "-",   \
    CGAL_LENS4D_ANY_VALUE, "--linear-solver", "--solver", "NAME", "auto",                          \
    "the sparse solver of the transfer and flattening systems")                                    \
  X(solver_tolerance, double, 1e-8, "`1e-8`", "1",                                                 \
    CGAL_LENS4D_RANGE(0, true, 1, true, "in (0, 1)"), "--solver-tolerance", "", "EPS", "1e-8",     \
    "relative residual at which the iterative solvers stop, in (0, 1)")                            \
  X(convergence_threshold, double, 1e-4, "`1e-4`", "1",                                            \
    CGAL_LENS4D_RANGE(0, true, CGAL_LENS4D_INF, true, "finite and > 0"),                           \
    "--convergence-threshold", "--tolerance", "EPS", "1e-4",                                       \
    "the flattening stops when the largest vertex move of an iteration, over the bounding-box "    \
    "diagonal, is below it; > 0")                                                                  \
  X(number_of_iterations, int, 100, "`100`", "-",                                                  \
    CGAL_LENS4D_RANGE(1, false, CGAL_LENS4D_INF, true, ">= 1"), "--number-of-iterations",          \
    "--iterations", "N", "100",                                                                    \
    "(CGAL's parameter) the largest number of flattening iterations, >= 1")                        \
  X(texture_transfer, bool, true, "`true`", "-", CGAL_LENS4D_ANY_VALUE, "--texture-transfer", "",  \
    "B", "true",                                                                                   \
    "run the harmonic texture transfer; `false` keeps the rest texture (the paper's Fig. 4 "       \
    "ablation: the centre is then not magnified)")                                                 \
  X(centre_radius_fraction, double, 0.1, "`0.1`", "1",                                             \
    CGAL_LENS4D_RANGE(0, true, 1, false, "in (0, 1]"), "--centre-radius-fraction",                 \
    "--center-radius-fraction", "F", "0.1",                                                        \
    "the texture ball d < f, in lens radii, over which the centre magnification is measured; in "  \
    "(0, 1]")                                                                                      \
  X(magnification, double, -1.0, "`-1` (no search)", "1",                                          \
    CGAL_LENS4D_RANGE_OR_OMITTED(1, false, CGAL_LENS4D_INF, true, ">= 1 (or omitted)"),            \
    "--magnification", "", "M", "-",                                                               \
    "a target centre zoom m >= 1: each lens's strength is searched until its measured centre "     \
    "magnification is within `magnification_tolerance` of m (but a lens that fixes phi, such as "  \
    "the similarity object lens, whose zoom is its own); `-1`: no search (the heights follow "     \
    "`lens_height`)")                                                                              \
  X(magnification_tolerance, double, 0.02, "`0.02`", "1",                                          \
    CGAL_LENS4D_RANGE(0, true, 0.5, true, "in (0, 0.5)"), "--magnification-tolerance", "", "T",    \
    "0.02", "relative tolerance of the `magnification` search, in (0, 0.5)")                       \
  /* ---- slice-preserving mode (issue 13) ---- */                                                 \
  X(preserved_axis, Preserved_axis, Preserved_axis::NONE, "`Preserved_axis::NONE`", "-",           \
    CGAL_LENS4D_ANY_VALUE, "--preserved-axis", "--preserve-axis", "A", "none",                     \
    "`Preserved_axis::X`, `Y` or `Z`: that coordinate of every vertex (output and "                \
    "texture) stays at its rest value exactly, so each slice across the axis is an "               \
    "in-plane magnification of the same input slice; the distortion adds in-plane "                \
    "figures and a `magnification` target is the in-plane centre zoom; `NONE`: the 3D "            \
    "lens")                                                                                        \
  /* ---- refinement of over-stretched cells (refinement.h, issue 13) ---- */                      \
  X(refinement_stretch_ratio, double, 0.0, "`0` (off)", "1",                                       \
    CGAL_LENS4D_RANGE(1, true, CGAL_LENS4D_INF, true, "finite and > 1"),                           \
    "--refinement-stretch-ratio", "", "R", "off",                                                  \
    "split the cells whose 4D edges are longer than R times their rest lengths before the "        \
    "transfer (longest-edge bisection, conforming); the result is on the refined mesh; `0`: off")  \
  X(refinement_maximum_cells, std::size_t, 0, "`0` (4 times the input's cells)", "-",              \
    CGAL_LENS4D_ANY_VALUE, "", "", "", "",                                                         \
    "cap on the refined mesh's cell count; `0`: 4 times the input's cells")                        \
  /* ---- refinement where the lift is curved (refine2, issue 13 item 2) ---- */                   \
  X(refinement_curvature, double, 0.0, "`0` (off)", "1",                                           \
    CGAL_LENS4D_RANGE(0, false, CGAL_LENS4D_INF, true, "finite and >= 0"),                         \
    "--refinement-curvature", "", "K", "off",                                                      \
    "split, before the transfer, the cells with an edge whose lifted midpoint deviates from its "  \
    "lifted chord by more than K times its length (the lens's curvature, not resolved by grid or " \
    "stretch; edges across a profile kink excluded), with refinement_stretch_ratio or alone; "     \
    "`0`: off")                                                                                    \
  X(progress_stream, std::ostream*, nullptr, "`nullptr`", "-", CGAL_LENS4D_ANY_VALUE, "", "", "",  \
    "", "where one progress line per stage (with its time) is written; `nullptr`: nowhere")        \
  X(warm_start, bool, true, "`true`", "-", CGAL_LENS4D_ANY_VALUE, "", "", "", "",                  \
    "start the solves of `magnify(precomputation, ...)` from its previous solution (shifted with " \
    "the lens when every lens moved by one translation)")                                          \
  /* ---- volumes ---- */                                                                          \
  X(mesh_resolution, int, 40, "`40`", "-",                                                         \
    CGAL_LENS4D_RANGE(2, false, CGAL_LENS4D_INF, true, ">= 2"), "--mesh-resolution", "", "N",      \
    "40", "vertices of the grid mesh along the volume's longest axis (world extent), >= 2")        \
  X(interpolation, Interpolation, Interpolation::AUTOMATIC,                                        \
    "`Interpolation::AUTOMATIC` (nearest for label images, else trilinear)", "-",                  \
    CGAL_LENS4D_ANY_VALUE, "--interpolation", "", "NAME", "auto",                                  \
    "how the input volume is sampled at the texture position of an output voxel")                  \
  X(background_value, double, 0.0, "none: such voxels keep their input value", "input units",      \
    CGAL_LENS4D_FINITE, "--background-value", "--background", "V", "0",                            \
    "the value of output voxels that lie in no deformed cell (finite)")                            \
  /* ---- segmented objects (skeleton lenses; defaults: internal::Segmentation_options) ---- */    \
  X(lens_margin, double, 0.0, "`0`", "mm",                                                         \
    CGAL_LENS4D_RANGE(0, false, CGAL_LENS4D_INF, true, "finite and >= 0"), "--lens-margin", "",    \
    "MM", "0", "millimetres added to the skeleton lens's radius d_m, >= 0")                        \
  X(centre_skeleton, bool, true, "`true`", "-", CGAL_LENS4D_ANY_VALUE, "--centre-skeleton",        \
    "--center-skeleton", "B", "true",                                                              \
    "move the mean-curvature-flow skeleton onto the object's medial ridge (spurs removed)")        \
  X(extend_skeleton, bool, true, "`true`", "-", CGAL_LENS4D_ANY_VALUE, "--extend-skeleton", "",    \
    "B", "true",                                                                                   \
    "extend the skeleton's leaf ends to the object's surface along the cross-sections")            \
  /* ---- offset object lens (issue 13 item 1, objcli): --object-lens offset ---- */               \
  X(object_band_width, double, 12.0, "`12`", "mm",                                                 \
    CGAL_LENS4D_RANGE(0, true, CGAL_LENS4D_INF, true, "finite and > 0"), "--object-band-width",    \
    "", "W", "12",                                                                                 \
    "width of the offset object lens's fall-off band around each object (--object-lens offset), "  \
    "> 0")                                                                                         \
  /* ---- offset object lens: core margin, per-axis band widths (issue 13, cliwork) ---- */        \
  X(object_core_margin, double, 0.0, "`0`", "mm",                                                  \
    CGAL_LENS4D_RANGE(0, false, CGAL_LENS4D_INF, true, "finite and >= 0"), "--object-core-margin", \
    "", "M", "0",                                                                                  \
    "millimetres by which the offset object lens's flat top extends beyond each object "           \
    "(--object-lens offset), >= 0")                                                                \
  X(object_band_axis_weights, Axis_weights_3, (Axis_weights_3{{1.0, 1.0, 1.0}}), "`(1, 1, 1)`",    \
    "1", CGAL_LENS4D_RANGE(0, true, CGAL_LENS4D_INF, true, "three values finite and > 0"),         \
    "--object-band-axis-weights", "", "W1,W2,W3", "1,1,1",                                         \
    "weights w of the object's moment axes (largest semi-axis first): the offset lens's band is "  \
    "w_i / max w times its width along axis i (distance band only); equal weights: none")          \
  /* ---- the gauge, shape and offset object lenses' entry points (objnp) ---- */                  \
  X(object_lens_scale, double, 2.0, "`2`", "1",                                                    \
    CGAL_LENS4D_RANGE(1, true, CGAL_LENS4D_INF, true, "finite and > 1"), "--object-lens-scale",    \
    "", "K", "2",                                                                                  \
    "the gauge and shape object lenses' border: each object scaled by K about its centre "         \
    "(--object-lens gauge, shape), > 1")                                                           \
  X(object_band, Object_band, Object_band::DISTANCE, "`Object_band::DISTANCE`", "-",               \
    CGAL_LENS4D_ANY_VALUE, "--object-band", "", "NAME", "distance",                                \
    "the coordinate across the offset object lens's band: `distance` beyond the object over the "  \
    "width, or the band's `harmonic` coordinate (--object-lens offset)")                           \
  /* ---- similarity object lens (simparams, issue 10): make_object_similarity_lens() ---- */      \
  X(object_similarity_rings, int, 1, "`1`", "-",                                                   \
    CGAL_LENS4D_RANGE(0, false, 16, false, "in [0, 16]"), "--object-similarity-rings", "", "N",    \
    "1",                                                                                           \
    "rings of cells around each object on which the similarity lens also fixes phi to its "        \
    "similarity (--object-lens similarity), an integer in [0, 16]")                                \
  X(object_lift_height_factor, double, 0.0, "`0` (no lift)", "1",                                  \
    CGAL_LENS4D_RANGE(0, false, CGAL_LENS4D_INF, true, "finite and >= 0"),                         \
    "--object-lift-height-factor", "", "F", "0",                                                   \
    "the similarity lens's lift (the object's offset lens, band `object_band_width`) is F times "  \
    "the lens height (--object-lens similarity); `0`: no lift")                                    \
  X(object_magnification, double, 0.0, "`0` (none)", "1",                                          \
    CGAL_LENS4D_RANGE_OR_ZERO(1, true, CGAL_LENS4D_INF, true, "0 (none) or finite and > 1"),       \
    "--object-magnification", "", "V", "none",                                                     \
    "the volume ratio V of every object: the similarity lens's linear zoom is cbrt(V), without "   \
    "search; for the other object lenses lens4d magnify searches the heights until each object's " \
    "voxel count is within 2% of V; `0`: none (the similarity lens's zoom is then "                \
    "`magnification`, or cbrt(2))")                                                                \
  /* ---- the comparison lenses' own parameters (comparison_lenses.h, cliwork2, issue 10) ---- */  \
  X(lamar_focus_radius_fraction, double, 0.5, "`0.5`", "1",                                        \
    CGAL_LENS4D_RANGE(0, true, 1, true, "in (0, 1)"), "--lamar-focus-radius-fraction", "", "F",    \
    "0.5",                                                                                         \
    "LaMar's focus radius over its outer radius (the lens radius), in (0, 1) (--method lamar, "    \
    "lamar_cubic)")                                                                                \
  X(fisheye_distortion, double, 0.0, "`0` (searched from `magnification`)", "1",                   \
    CGAL_LENS4D_RANGE_OR_ZERO(0, true, CGAL_LENS4D_INF, true, "0 (searched) or finite and > 0"),   \
    "--fisheye-distortion", "", "D", "searched",                                                   \
    "the fisheye's distortion factor d > 0 (centre point zoom d + 1), applied as given, without "  \
    "`magnification` (--method fisheye); `0`: d is searched until the centre zoom is "             \
    "`magnification`")

// ---- volspeed (issue 10 item 2): the surface lens's own named parameters ----------------------
// The rows of `make_polycube_cover()` / `make_bounding_box_cover()` (polycube_cover.h) and of
// `magnify_surface()` (surface_lens.h), which `lens4d surface` alone sets; same columns. DEFAULT
// and MANUAL_DEFAULT are the library's; HELP_DEFAULT is the default of `lens4d surface`, which
// differs (a finer cover, a zoom search by default); test_hostile's options_list checks both.
#define CGAL_LENS4D_SURFACE_PARAMETER_LIST(X)                                                      \
  X(polycube_resolution, int, 32, "`32`", "-",                                                     \
    CGAL_LENS4D_RANGE(1, false, 1024, false, "in [1, 1024]"), "--polycube-resolution", "", "N",    \
    "48", "grid cubes along the longest axis of the surface's bounding box, in [1, 1024]")         \
  X(polycube_layers, int, 1, "`1`", "-", CGAL_LENS4D_RANGE(0, false, 64, false, "in [0, 64]"),     \
    "--polycube-layers", "", "K", "4",                                                             \
    "dilations of the cover by the 26 neighbours of each cube, in [0, 64]")                        \
  X(lens_support, double, 1.5, "`1.5`", "1",                                                       \
    CGAL_LENS4D_RANGE(1, false, CGAL_LENS4D_INF, true, "finite and >= 1"), "--lens-support", "",   \
    "S", "1.5",                                                                                    \
    "cover cells with a vertex at normalized lens distance below it move; the others stay "        \
    "bit-exactly")                                                                                 \
  X(focus_fraction, double, 0.3, "`0.3`", "1", CGAL_LENS4D_RANGE(0, true, 1, false, "in (0, 1]"),  \
    "--focus-fraction", "", "F", "0.5",                                                            \
    "the focus patch: triangles whose input centroid has normalized lens distance below it")       \
  X(focus_zoom, double, 0.0, "`0` (no search)", "1",                                               \
    CGAL_LENS4D_RANGE_OR_ZERO(1, false, CGAL_LENS4D_INF, true,                                     \
                              "0 (no search) or finite and >= 1"),                                 \
    "--focus-zoom", "--magnification", "Z", "1.5",                                                 \
    "a target area zoom z >= 1 of the focus patch: the core's `magnification` is searched until "  \
    "the patch's area zoom is within 1% of z; `0`: no search")

namespace CGAL {
namespace Lens4D {
namespace internal {

/// The values a numeric parameter accepts.
struct Parameter_range {
  double low, high;
  bool low_open, high_open;
  bool or_omitted;      ///< -1 (the documented "omitted") is accepted too
  const char* text;     ///< completes "it must be ..." ("" for any value)
  bool or_zero = false; ///< 0 (the documented "off") is accepted too

  static constexpr Parameter_range any() {
    return {-std::numeric_limits<double>::infinity(),
            std::numeric_limits<double>::infinity(),
            false,
            false,
            false,
            ""};
  }
  static constexpr Parameter_range finite() {
    return {-std::numeric_limits<double>::infinity(),
            std::numeric_limits<double>::infinity(),
            true,
            true,
            false,
            "finite"};
  }
  bool is_any() const { return text[0] == '\0'; }
  bool contains(double v) const {
    if (is_any()) return true;
    if (or_omitted && v == -1.0) return true;
    if (or_zero && v == 0.0) return true;
    if (std::isnan(v)) return false;
    if (low_open ? !(v > low) : !(v >= low)) return false;
    if (high_open ? !(v < high) : !(v <= high)) return false;
    return true;
  }
};

/// One row of the list, as text (for the help, the manual check and the report check).
struct Parameter_info {
  const char* name;
  const char* type;
  const char* manual_default;
  const char* unit;
  Parameter_range range;
  const char* flag;    ///< "" when `lens4d magnify` does not set it
  const char* aliases; ///< space-separated older flag names
  const char* value;   ///< the value's name in --help
  const char* help_default;
  const char* doc;
};

/// The defaults, one constant per parameter (`defaults::solver_tolerance`).
namespace defaults {
#define CGAL_LENS4D_DEFAULT_CONSTANT(N, T, D, ...) inline constexpr T N = D;
CGAL_LENS4D_USER_PARAMETER_LIST(CGAL_LENS4D_DEFAULT_CONSTANT)
CGAL_LENS4D_SURFACE_PARAMETER_LIST(CGAL_LENS4D_DEFAULT_CONSTANT)
#undef CGAL_LENS4D_DEFAULT_CONSTANT
} // namespace defaults

/// The ranges, one constant per parameter (`ranges::solver_tolerance`).
namespace ranges {
#define CGAL_LENS4D_RANGE_CONSTANT(N, T, D, MD, U, R, ...) inline constexpr Parameter_range N = R;
CGAL_LENS4D_USER_PARAMETER_LIST(CGAL_LENS4D_RANGE_CONSTANT)
CGAL_LENS4D_SURFACE_PARAMETER_LIST(CGAL_LENS4D_RANGE_CONSTANT)
#undef CGAL_LENS4D_RANGE_CONSTANT
} // namespace ranges

/// Every row, in the order of the list.
#define CGAL_LENS4D_INFO_ROW(N, T, D, MD, U, R, F, A, V, HD, DOC)                                  \
  {#N, #T, MD, U, R, F, A, V, HD, DOC},
inline constexpr Parameter_info user_parameters[] = {
    CGAL_LENS4D_USER_PARAMETER_LIST(CGAL_LENS4D_INFO_ROW)};
/// Every row of the surface lens's list, in its order.
inline constexpr Parameter_info surface_parameters[] = {
    CGAL_LENS4D_SURFACE_PARAMETER_LIST(CGAL_LENS4D_INFO_ROW)};
#undef CGAL_LENS4D_INFO_ROW

/// The row named `name` in either list, or null.
inline const Parameter_info* find_user_parameter(const char* name) {
  for (const Parameter_info& p : user_parameters)
    if (std::strcmp(p.name, name) == 0) return &p;
  for (const Parameter_info& p : surface_parameters)
    if (std::strcmp(p.name, name) == 0) return &p;
  return nullptr;
}

} // namespace internal
} // namespace Lens4D
} // namespace CGAL

#endif // CGAL_LENS4D_INTERNAL_PARAMETER_LIST_H
