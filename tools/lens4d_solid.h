// lens4d solid (issue 11): the subcommand's entry point, called by tools/lens4d.cpp.
#ifndef CGAL_LENS4D_TOOLS_LENS4D_SOLID_H
#define CGAL_LENS4D_TOOLS_LENS4D_SOLID_H

#include <string>
#include <vector>

/// Runs `lens4d solid ARGS`; returns the exit status (0, 1 data/environment, 2 usage). Errors
/// of the library (`CGAL::Lens4D::Error`) propagate to the caller (exit status 1).
int run_solid(const std::vector<std::string>& args);

#endif
