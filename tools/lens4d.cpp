// lens4d: the 4D geometry lens on volumes, from the command line.
//
//   lens4d magnify [INPUT] [options] -o OUTDIR   magnify a region of a volume (default: ch2.nii.gz)
//   lens4d apply DEFORMATION INPUT -o OUTPUT     resample another volume on the same grid
//   lens4d info INPUT                            print a volume's grid and value range
//   lens4d surface [INPUT] ... -o OUTDIR         the lens on a triangle surface
//   lens4d solid [SURFACE] [options] -o OUTDIR   the lens on a solid textured model
//
// Run `lens4d --help` for every option with its default and unit. This file only dispatches:
// a subcommand is `int NAME_main(const std::vector<std::string>& args)` (the arguments after
// its name) in its own file, declared below and added with one line to `subcommand()`.
#include "lens4d_options.h"
#include "lens4d_solid.h"

#include <CGAL_Lens4D/Error.h>

#include <iostream>
#include <new>
#include <stdexcept>
#include <string>
#include <vector>

namespace lens4d {
int run_magnify(const std::vector<std::string>& args); // lens4d_magnify.cpp
int run_apply(const std::vector<std::string>& args);   // lens4d_apply.cpp
int run_info(const std::vector<std::string>& args);    // lens4d_apply.cpp
const char* apply_help();                              // lens4d_apply.cpp
} // namespace lens4d
int lens4d_surface_main(const std::vector<std::string>& args); // lens4d_surface.cpp

namespace {

using Subcommand = int (*)(const std::vector<std::string>&);

/// The subcommand called `cmd`, or null. A new one is one line here, e.g.
/// `if (cmd == "name") return name_main;` with its declaration above (or one line
/// `if (cmd == "name") return name_main(rest);` in `dispatch()`).
Subcommand subcommand(const std::string& cmd) {
  if (cmd == "magnify") return lens4d::run_magnify;
  if (cmd == "apply") return lens4d::run_apply;
  if (cmd == "info") return lens4d::run_info;
  return nullptr;
}

int dispatch(const std::vector<std::string>& args) {
  if (args.empty()) return lens4d::run_magnify({});
  const std::string cmd = args[0];
  const std::vector<std::string> rest(args.begin() + 1, args.end());
  // subcommands with their own --help
  if (cmd == "surface") return lens4d_surface_main(rest);
  if (cmd == "solid") return run_solid(rest); // solid textured models (lens4d_solid.cpp)
  if (cmd == "--help" || cmd == "-h" || cmd == "help") {
    std::cout << lens4d::lens4d_help();
    return 0;
  }
  for (const std::string& a : rest)
    if (a == "--help" || a == "-h") { // apply and info: their options; the others: all
      std::cout << (cmd == "apply" || cmd == "info" ? lens4d::apply_help() : lens4d::lens4d_help());
      return 0;
    }
  if (const Subcommand run = subcommand(cmd)) return run(rest);
  if (!cmd.empty() && cmd[0] == '-')
    return lens4d::run_magnify(args); // `lens4d -o DIR`: magnify the default
  throw lens4d::Usage_error("unknown command '" + cmd +
                            "' (magnify, apply, info, surface, solid; see lens4d --help)");
}

} // namespace

int main(int argc, char** argv) {
  try {
    return dispatch(std::vector<std::string>(argv + 1, argv + argc));
  } catch (const lens4d::Usage_error& e) {
    std::cerr << "lens4d: usage error: " << e.what() << "\n";
    return 2;
  } catch (const lens4d::Fold_error& e) {
    std::cerr << "lens4d: error: " << e.what() << "\n";
    return 3;
  } catch (const std::length_error&) { // a size beyond what a container can hold
    std::cerr << "lens4d: error: out of memory while " << lens4d::current_stage()
              << " (a size beyond what can be allocated was asked for)\n";
    return 1;
  } catch (const std::bad_alloc&) {
    std::cerr << "lens4d: error: out of memory while " << lens4d::current_stage()
              << " (the data or the options ask for more memory than is available)\n";
    return 1;
  } catch (const CGAL::Lens4D::Error& e) {
    std::cerr << "lens4d: error: " << e.what() << "\n";
    return 1;
  } catch (const std::exception& e) {
    std::cerr << "lens4d: error: " << e.what() << "\n";
    return 1;
  }
}
