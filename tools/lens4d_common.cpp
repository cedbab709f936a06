#include "lens4d_common.h"

#include <CGAL_Lens4D/Error.h>
#include <CGAL_Lens4D/internal/atomic_file.h>

#include <cmath>
#include <cstdlib>
#include <iomanip>
#include <iostream>
#include <sstream>

namespace L4 = CGAL::Lens4D;

namespace lens4d {

namespace {
const char* g_stage = "starting";
}

void set_stage(const char* what) {
  g_stage = what;
}

const char* current_stage() {
  return g_stage;
}

Progress::Progress(bool on) : on_(on), t_(std::chrono::steady_clock::now()) {}

void Progress::stage(const std::string& name, const std::string& detail) {
  const auto now = std::chrono::steady_clock::now();
  if (on_)
    std::cerr << "[lens4d] " << std::left << std::setw(12) << name << std::right << std::fixed
              << std::setprecision(3) << std::chrono::duration<double>(now - t_).count() << " s"
              << (detail.empty() ? "" : "  " + detail) << std::endl;
  t_ = now;
}

void Progress::reset() {
  t_ = std::chrono::steady_clock::now();
}

std::ostream* Progress::stream() {
  return on_ ? &std::cerr : nullptr;
}

L4::Interpolation parse_interpolation(const std::string& s) {
  try {
    return L4::interpolation_from_name(s);
  } catch (const L4::Error& e) {
    throw Usage_error(std::string("--interpolation: ") + e.what());
  }
}

std::vector<double> parse_list(const std::string& opt, const std::string& s, std::size_t n) {
  std::vector<double> v;
  std::stringstream ss(s);
  std::string item;
  while (std::getline(ss, item, ',')) {
    char* end = nullptr;
    const double x = std::strtod(item.c_str(), &end);
    if (item.empty() || *end != '\0' || !std::isfinite(x))
      throw Usage_error(opt + ": '" + s + "' is not a list of finite numbers");
    v.push_back(x);
  }
  if (v.size() != n)
    throw Usage_error(opt + " needs " + std::to_string(n) + " comma-separated numbers");
  return v;
}

double parse_number(const std::string& opt, const std::string& s) {
  char* end = nullptr;
  const double x = std::strtod(s.c_str(), &end);
  if (s.empty() || *end != '\0') throw Usage_error(opt + ": '" + s + "' is not a number");
  if (!std::isfinite(x)) throw Usage_error(opt + ": '" + s + "' is not a finite number");
  return x;
}

double parse_positive(const std::string& opt, const std::string& s) {
  const double x = parse_number(opt, s);
  if (!(x > 0)) throw Usage_error(opt + ": '" + s + "' must be > 0");
  return x;
}

int parse_int(const std::string& opt, const std::string& s) {
  const double x = parse_number(opt, s);
  if (x != std::floor(x) || std::abs(x) > 1e9)
    throw Usage_error(opt + ": '" + s + "' is not an integer");
  return int(x);
}

bool parse_bool(const std::string& opt, const std::string& s) {
  if (s == "true" || s == "1" || s == "yes" || s == "on") return true;
  if (s == "false" || s == "0" || s == "no" || s == "off") return false;
  throw Usage_error(opt + ": '" + s + "' is not true or false");
}

void write_text_file(const std::string& path, const std::string& text) {
  L4::internal::Atomic_output_file file(path);
  file.stream().write(text.data(), static_cast<std::streamsize>(text.size()));
  file.commit();
}

} // namespace lens4d
