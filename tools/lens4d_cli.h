// lens4d: the options of a subcommand as rows, read through CLI11 (lens4d_cli.cpp) and printed
// in its --help. A row is either a named parameter of the one list
// (include/CGAL_Lens4D/internal/parameter_list.h: its flag, aliases, value name, range and help
// come from the list's row) or an option of the program alone. The rows that several
// subcommands share are made here once (`core_parameter`, `shared_option`), so that `lens4d
// magnify`, `solid`, `surface` and `apply` cannot spell, check or document them differently.
#ifndef LENS4D_CLI_H
#define LENS4D_CLI_H

#include "lens4d_common.h"

#include <CGAL_Lens4D/Error.h>
#include <CGAL_Lens4D/IO/volume_io.h>
#include <CGAL_Lens4D/internal/options.h>
#include <CGAL_Lens4D/internal/parameter_list.h>
#include <CGAL_Lens4D/internal/segmentation_options.h>
#include <CGAL_Lens4D/named_parameters.h>

#include <functional>
#include <initializer_list>
#include <optional>
#include <stdexcept>
#include <string>
#include <type_traits>
#include <vector>

namespace lens4d {

using Parameter_info = CGAL::Lens4D::internal::Parameter_info;

/// What the subcommands that run `magnify()` share: the library's named parameters (defaults:
/// the library's) and the lens height or zoom as given (not given: empty).
struct Lens_request {
  CGAL::Lens4D::internal::Options library;
  CGAL::Lens4D::internal::Segmentation_options segmentation;
  /// --max-memory, --allow-external-data (reader hardening, issue 14)
  CGAL::Lens4D::Volume_read_limits read_limits;
  std::optional<double> height_rel, height_mm, magnification;
  bool overwrite = false;   ///< replace a non-empty OUTDIR whole
  bool allow_folds = false; ///< write a result with inverted cells (else exit status 3)
  bool quiet = false;
  std::string outdir;
  bool outdir_given = false;
  /// --height, 1 (H = r) when not given
  double height() const { return height_rel.value_or(1.0); }
};

/// The checks of --height, --lens-height and --magnification together (usage errors).
void check_lens_request(const Lens_request& r);

/// One option of a subcommand, whatever request it fills: its names (the named parameter's
/// flag first, then today's aliases), the name of its value ("" for a switch), its --help text;
/// `parameter`: its row in the list (null for an option of the program alone).
struct Option_text {
  std::vector<std::string> names;
  std::string value;
  std::string help;
  const Parameter_info* parameter = nullptr;
  bool takes_value() const { return !value.empty(); }
};

template <typename R>
using Setter = std::function<void(R&, const std::string& name, const std::string& v)>;
/// A setter of a named parameter, made with its row (for its range).
template <typename R>
using Make_setter = std::function<Setter<R>(const Parameter_info&)>;

/// An option that fills a request of type R.
template <typename R>
struct Option : Option_text {
  Setter<R> set;
};

namespace detail {
template <typename T>
struct First_argument;
template <typename C, typename Result, typename A, typename... Rest>
struct First_argument<Result (C::*)(A, Rest...) const> {
  using type = std::decay_t<A>;
};
} // namespace detail
/// The request type of a setter or field accessor (the type of its first argument).
template <typename F>
using Request_of = typename detail::First_argument<decltype(&F::operator())>::type;

/// The text of the option that sets the named parameter `name` (a row of the list): flag,
/// aliases, value name and help from the row; `extra` is added to the help (choices, a note);
/// `default_here`: this subcommand's default when it is not the library's (null: the row's).
Option_text parameter_text(const char* name, const std::string& extra, const char* default_here);

/// The option that sets the named parameter `name` (see parameter_text()).
template <typename R>
Option<R> param(const char* name, const Make_setter<R>& make, const std::string& extra = "",
                const char* default_here = nullptr) {
  Option<R> o;
  static_cast<Option_text&>(o) = parameter_text(name, extra, default_here);
  o.set = make(*o.parameter);
  return o;
}

/// An option of the program alone (no named parameter): names, value name, help, setter.
template <typename S>
Option<Request_of<S>> program(std::vector<std::string> names, const std::string& value,
                              const std::string& help, S set) {
  Option<Request_of<S>> o;
  o.names = std::move(names);
  o.value = value;
  o.help = help;
  o.set = std::move(set);
  return o;
}

template <typename S>
Make_setter<Request_of<S>> fixed(S s) {
  const Setter<Request_of<S>> set = s;
  return [set](const Parameter_info&) { return set; };
}

/// A number (an int field: an integer) of the library's options or a segmentation option,
/// checked against its row's range.
template <typename Field>
Make_setter<Request_of<Field>> number(Field field) {
  using R = Request_of<Field>;
  return [field](const Parameter_info& p) -> Setter<R> {
    const CGAL::Lens4D::internal::Parameter_range range = p.range;
    return [field, range](R& r, const std::string& n, const std::string& v) {
      using T = std::decay_t<decltype(field(r))>;
      const T x = std::is_integral<T>::value ? T(parse_int(n, v)) : T(parse_number(n, v));
      if (!range.contains(x)) throw Usage_error(n + ": '" + v + "' must be " + range.text);
      field(r) = x;
    };
  };
}

template <typename Field>
Make_setter<Request_of<Field>> boolean(Field field) {
  using R = Request_of<Field>;
  return fixed(
      [field](R& r, const std::string& n, const std::string& v) { field(r) = parse_bool(n, v); });
}

/// The setter of a choice, through the library's reader of its names.
template <typename Field, typename From_name>
Make_setter<Request_of<Field>> choice(Field field, From_name from_name) {
  using R = Request_of<Field>;
  return fixed([field, from_name](R& r, const std::string&, const std::string& v) {
    field(r) = from_name(v);
  });
}

/// `make`'s setter, that also records in `given` that the option was given.
template <typename R>
Make_setter<R> marking(const Make_setter<R>& make, bool R::*given) {
  return [make, given](const Parameter_info& p) -> Setter<R> {
    const Setter<R> set = make(p);
    return [set, given](R& r, const std::string& n, const std::string& v) {
      set(r, n, v);
      r.*given = true;
    };
  };
}

template <typename R>
Setter<R> positive(std::optional<double> R::*field) {
  return [field](R& r, const std::string& n, const std::string& v) {
    r.*field = parse_positive(n, v);
  };
}

template <typename R>
Setter<R> text(std::string R::*field) {
  return [field](R& r, const std::string&, const std::string& v) { r.*field = v; };
}

template <typename R>
Setter<R> list3(std::vector<double> R::*field) {
  return
      [field](R& r, const std::string& n, const std::string& v) { r.*field = parse_list(n, v, 3); };
}

template <typename R>
Setter<R> flag(bool R::*field) {
  return [field](R& r, const std::string&, const std::string&) { r.*field = true; };
}

/// The row of the named parameter `name` that every subcommand running `magnify()` shares
/// (lens_height, magnification, lens_profile, plateau_fraction, gaussian_width, the weights, the
/// solver and its tolerances, the flattening's threshold and iterations, texture_transfer,
/// centre_radius_fraction, magnification_tolerance, refinement_stretch_ratio, preserved_axis,
/// interpolation): one setter, one range, one help line. R derives from Lens_request.
/// `default_here` as for param(); `extra`: this subcommand's note instead of the row's own
/// (null: the row's).
template <typename R>
Option<R> core_parameter(const char* name, const char* default_here = nullptr,
                         const char* extra = nullptr);

/// The rows of the weights, the solver and the flattening, in this order (core_parameter()):
/// laplacian_weights, flattening_weights, linear_solver, solver_tolerance,
/// convergence_threshold, number_of_iterations.
template <typename R>
std::vector<Option<R>> solver_parameters() {
  std::vector<Option<R>> rows;
  for (const char* name : {"laplacian_weights", "flattening_weights", "linear_solver",
                           "solver_tolerance", "convergence_threshold", "number_of_iterations"})
    rows.push_back(core_parameter<R>(name));
  return rows;
}

/// The option lists `parts`, one after the other.
template <typename R>
std::vector<Option<R>> joined(std::initializer_list<std::vector<Option<R>>> parts) {
  std::vector<Option<R>> all;
  for (const std::vector<Option<R>>& part : parts)
    all.insert(all.end(), part.begin(), part.end());
  return all;
}

/// The library's named parameters of the core that `o` holds (the rows of core_parameter()
/// but lens_height, magnification, interpolation, refinement_stretch_ratio and preserved_axis,
/// which each subcommand passes as it uses them), chained after `np`.
template <typename NP>
auto core_named_parameters(const CGAL::Lens4D::internal::Options& o, const NP& np) {
  return np.lens_profile(o.profile)
      .plateau_fraction(o.shape.plateau_fraction)
      .gaussian_width(o.shape.gaussian_width)
      .laplacian_weights(o.laplacian_weights)
      .flattening_weights(o.flattening_weights)
      .linear_solver(o.linear_solver)
      .solver_tolerance(o.solver_tolerance)
      .convergence_threshold(o.convergence_threshold)
      .number_of_iterations(o.number_of_iterations)
      .texture_transfer(o.texture_transfer)
      .centre_radius_fraction(o.centre_radius_fraction)
      .magnification_tolerance(o.magnification_tolerance);
}

/// The program options that several subcommands share, by their first name: --height, -o
/// (--output), --overwrite, --allow-folds, -q (--quiet), --max-memory, --allow-external-data.
/// `help`, `value`: this subcommand's help text and value name ("" for the common ones).
template <typename R>
Option<R> shared_option(const std::string& name, const std::string& help = "",
                        const std::string& value = "");

/// The arguments of a subcommand as CLI11 read them: the positional arguments, and the first
/// unknown option ("" when none; a positional that starts with '-' is one).
struct Command_line {
  std::vector<std::string> positionals;
  std::string unknown;
};

/// One spelling of an option and what to do with its value.
struct Bound_option {
  std::string name;
  bool takes_value;
  std::function<void(const std::string&)> set;
};

/// Reads `args` through CLI11, one CLI11 option per spelling, each callback run as it is read
/// (values set and checked in the order given; the last of repeated options counts). Throws
/// Usage_error "NAME needs a value" when the last argument lacks its value.
Command_line read_command_line(const std::vector<Bound_option>& options,
                               const std::vector<std::string>& args);

/// read_command_line() on `options` filling `r`; a library error on a value (an unknown
/// choice) is a usage error naming the spelling given.
template <typename R>
Command_line read_command_line(const std::vector<Option<R>>& options, R& r,
                               const std::vector<std::string>& args) {
  std::vector<Bound_option> bound;
  for (const Option<R>& o : options)
    for (const std::string& name : o.names)
      bound.push_back({name, o.takes_value(), [&r, &o, name](const std::string& v) {
                         try {
                           o.set(r, name, v);
                         } catch (const CGAL::Lens4D::Error& e) {
                           if (e.code() == CGAL::Lens4D::Error_code::INVALID_PARAMETER)
                             throw Usage_error(name + ": " + e.what());
                           throw;
                         }
                       }});
  return read_command_line(bound, args);
}

/// The --help block of one option: "  --flag VALUE  help; alias ...", wrapped at 99 columns.
std::string option_help(const Option_text& o);

template <typename R>
std::string options_help(const std::vector<Option<R>>& options) {
  std::string h;
  for (const Option<R>& o : options)
    h += option_help(o);
  return h;
}

/// The named parameters that `options` set (their list names, in order), for report.json.
template <typename R>
std::vector<std::string> parameter_names(const std::vector<Option<R>>& options) {
  std::vector<std::string> names;
  for (const Option<R>& o : options)
    if (o.parameter) names.push_back(o.parameter->name);
  return names;
}

// ---- the shared rows ------------------------------------------------------------------------

#define LENS4D_CORE_FIELD(expr)                                                                    \
  [](R & r) -> auto& {                                                                             \
    return r.expr;                                                                                 \
  }

template <typename R>
Option<R> core_parameter(const char* name, const char* default_here, const char* extra_here) {
  namespace L4 = CGAL::Lens4D;
  const std::string n = name;
  const auto p = [&](const Make_setter<R>& make, const std::string& extra = "") {
    return param<R>(name, make, extra_here ? extra_here : extra, default_here);
  };
  if (n == "lens_height")
    return p(fixed([](R& r, const std::string& o, const std::string& v) {
               r.height_mm = parse_number(o, v);
               if (*r.height_mm < 0) throw Usage_error(o + ": '" + v + "' must be >= 0 (mm)");
             }),
             "not with --height");
  if (n == "magnification")
    return p(fixed([](R& r, const std::string& o, const std::string& v) {
               r.magnification = parse_number(o, v);
               if (!(*r.magnification > 1))
                 throw Usage_error(o + ": '" + v + "' must be > 1 (a zoom of the lens centre)");
               r.library.magnification = *r.magnification;
             }),
             "instead of a height: the run fails with \"out of reach\" when M needs inverted "
             "cells");
  if (n == "preserved_axis")
    return p(fixed([](R& r, const std::string& o, const std::string& v) {
               bool ok = true;
               r.library.preserved_axis = L4::preserved_axis_from_name(v, &ok);
               if (!ok) throw Usage_error(o + ": unknown '" + v + "' (none, x, y, z)");
             }),
             "none | x | y | z");
  if (n == "lens_profile")
    return p(choice(LENS4D_CORE_FIELD(library.profile), L4::profile_from_name),
             "smooth_bump | cut_gaussian | spherical_cap | plateau | paper");
  if (n == "laplacian_weights")
    return p(choice(LENS4D_CORE_FIELD(library.laplacian_weights), L4::laplacian_weights_from_name),
             "fem | paper");
  if (n == "flattening_weights")
    return p(
        choice(LENS4D_CORE_FIELD(library.flattening_weights), L4::flattening_weights_from_name),
        "cotangent | scaled_cotangent | paper | uniform");
  if (n == "linear_solver")
    return p(choice(LENS4D_CORE_FIELD(library.linear_solver), L4::linear_solver_from_name),
             "auto | cg | cg_ssor | ldlt | lu");
  if (n == "texture_transfer") return p(boolean(LENS4D_CORE_FIELD(library.texture_transfer)));
  if (n == "interpolation")
    return p(fixed([](R& r, const std::string&, const std::string& v) {
               r.library.interpolation = parse_interpolation(v);
             }),
             "auto | trilinear | nearest; auto: nearest for label images");
  if (n == "plateau_fraction") return p(number(LENS4D_CORE_FIELD(library.shape.plateau_fraction)));
  if (n == "gaussian_width") return p(number(LENS4D_CORE_FIELD(library.shape.gaussian_width)));
  if (n == "magnification_tolerance")
    return p(number(LENS4D_CORE_FIELD(library.magnification_tolerance)));
  if (n == "refinement_stretch_ratio")
    return p(number(LENS4D_CORE_FIELD(library.refinement_stretch_ratio)));
  if (n == "centre_radius_fraction")
    return p(number(LENS4D_CORE_FIELD(library.centre_radius_fraction)));
  if (n == "solver_tolerance") return p(number(LENS4D_CORE_FIELD(library.solver_tolerance)));
  if (n == "convergence_threshold")
    return p(number(LENS4D_CORE_FIELD(library.convergence_threshold)));
  if (n == "number_of_iterations")
    return p(number(LENS4D_CORE_FIELD(library.number_of_iterations)));
  throw std::logic_error(std::string("lens4d: no shared row for the parameter ") + name);
}
#undef LENS4D_CORE_FIELD

template <typename R>
Option<R> shared_option(const std::string& name, const std::string& help,
                        const std::string& value) {
  const auto h = [&help](const char* common) { return help.empty() ? std::string(common) : help; };
  if (name == "--height")
    return program({"--height"}, "H",
                   h("lens height H relative to the radius (1; 1.0, i.e. H = r)"),
                   [](R& r, const std::string& n, const std::string& v) {
                     r.height_rel = parse_number(n, v);
                     if (*r.height_rel < 0) throw Usage_error(n + ": '" + v + "' must be >= 0");
                   });
  if (name == "-o")
    return program({"-o", "--output"}, value.empty() ? "OUTDIR" : value,
                   h("output folder, created if needed"),
                   [](R& r, const std::string&, const std::string& v) {
                     r.outdir = v;
                     r.outdir_given = true;
                   });
  if (name == "--overwrite")
    return program({"--overwrite"}, "",
                   h("replace a non-empty OUTDIR whole (never mixed with the old files)"),
                   flag<R>(&R::overwrite));
  if (name == "--allow-folds")
    return program({"--allow-folds"}, "",
                   h("write a result that has inverted cells (else exit status 3)"),
                   flag<R>(&R::allow_folds));
  if (name == "-q")
    return program({"-q", "--quiet"}, "", h("no progress lines on stderr"), flag<R>(&R::quiet));
  if (name == "--max-memory")
    return program({"--max-memory"}, "SIZE",
                   h("refuse inputs whose voxels need more (bytes, or 512M, 4G; half the RAM)"),
                   [](R& r, const std::string& n, const std::string& v) {
                     try {
                       r.read_limits.maximum_memory = CGAL::Lens4D::parse_memory_size(v);
                     } catch (const CGAL::Lens4D::Error& e) {
                       throw Usage_error(n + ": " + e.what());
                     }
                   });
  if (name == "--allow-external-data")
    return program({"--allow-external-data"}, "",
                   h("let an .nhdr read a data file outside its folder (-; no)"),
                   [](R& r, const std::string&, const std::string&) {
                     r.read_limits.allow_external_data = true;
                   });
  throw std::logic_error("lens4d: no shared option " + name);
}

} // namespace lens4d

#endif
