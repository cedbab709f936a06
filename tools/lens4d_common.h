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

/// The result would contain inverted cells (folds) and --allow-folds was not given: main prints
/// "lens4d: error: ..." and returns 3.
struct Fold_error : std::runtime_error {
  using std::runtime_error::runtime_error;
};

/// What the program is doing now ("reading the input", "magnifying", ...), for the one-line
/// message of an out-of-memory failure (std::bad_alloc names nothing).
void set_stage(const char* what);
const char* current_stage();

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
/// A finite number (NaN and infinities are usage errors).
double parse_number(const std::string& opt, const std::string& s);
/// A finite number > 0 (a length, a radius, a height).
double parse_positive(const std::string& opt, const std::string& s);
int parse_int(const std::string& opt, const std::string& s);
bool parse_bool(const std::string& opt, const std::string& s);

/// Writes `text` to `path` completely or not at all (report.json, an extracted file); throws
/// `Error` (IO_ERROR) naming `path`.
void write_text_file(const std::string& path, const std::string& text);

} // namespace lens4d

#endif
