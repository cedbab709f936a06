// lens4d: what every subcommand shares: the usage error (exit status 2), the progress lines,
// and the parsers of option values.
#ifndef LENS4D_COMMON_H
#define LENS4D_COMMON_H

#include <CGAL_Lens4D/options_enums.h>

#include <chrono>
#include <iosfwd>
#include <stdexcept>
#include <string>
#include <vector>

namespace lens4d {

/// A wrong command line: main prints "lens4d: usage error: ..." and returns 2.
struct Usage_error : std::runtime_error {
  using std::runtime_error::runtime_error;
};

/// One "[lens4d] stage  seconds  detail" line per stage on stderr (none when off).
class Progress {
public:
  explicit Progress(bool on);
  void stage(const std::string& name, const std::string& detail = "");
  void reset();
  std::ostream* stream();

private:
  bool on_;
  std::chrono::steady_clock::time_point t_;
};

/// The library's names (auto, trilinear, nearest); anything else is a usage error.
CGAL::Lens4D::Interpolation parse_interpolation(const std::string& s);
std::vector<double> parse_list(const std::string& opt, const std::string& s, std::size_t n);
double parse_number(const std::string& opt, const std::string& s);
int parse_int(const std::string& opt, const std::string& s);
bool parse_bool(const std::string& opt, const std::string& s);

} // namespace lens4d

#endif
