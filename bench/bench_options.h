// The command line shared by the comparison benchmarks: [--quick] [--csv DIR].
#ifndef CGAL_LENS4D_BENCH_OPTIONS_H
#define CGAL_LENS4D_BENCH_OPTIONS_H

#include <cstdio>
#include <cstring>
#include <string>

struct Bench_options {
  bool quick = false;  ///< the reduced mode the test suite runs
  std::string csv_dir; ///< where to write CSV files; empty: none
};

/// Parses argv; prints the usage line of `program` and returns false on anything else.
inline bool parse_bench_options(int argc, char** argv, const char* program, Bench_options& o) {
  for (int i = 1; i < argc; ++i) {
    if (std::strcmp(argv[i], "--quick") == 0)
      o.quick = true;
    else if (std::strcmp(argv[i], "--csv") == 0 && i + 1 < argc)
      o.csv_dir = argv[++i];
    else {
      std::fprintf(stderr, "usage: %s [--quick] [--csv DIR]\n", program);
      return false;
    }
  }
  return true;
}

/// Removes every `flag` from argv (argc updated) and says whether it was there: a program's own
/// switch, taken out before parse_bench_options().
inline bool take_flag(int& argc, char** argv, const char* flag) {
  int kept = 0;
  bool found = false;
  for (int i = 0; i < argc; ++i)
    if (i > 0 && std::strcmp(argv[i], flag) == 0)
      found = true;
    else
      argv[kept++] = argv[i];
  argc = kept;
  return found;
}

#endif
