// The CSV reading and the drawing of bench/make_results (the results page), shared by its
// sections (make_results.cpp, results_frontier.cpp).
#ifndef CGAL_LENS4D_BENCH_RESULTS_SUPPORT_H
#define CGAL_LENS4D_BENCH_RESULTS_SUPPORT_H

#include <CGAL_Lens4D/IO/pictures.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <limits>
#include <map>
#include <sstream>
#include <string>
#include <vector>

namespace results {
namespace L4 = CGAL::Lens4D;

inline const double kNaN = std::numeric_limits<double>::quiet_NaN();

// ---- CSV ------------------------------------------------------------------------------------
struct Record {
  std::map<std::string, std::string> f;
  std::string str(const std::string& k) const {
    auto it = f.find(k);
    return it == f.end() ? std::string() : it->second;
  }
  double num(const std::string& k) const {
    const std::string s = str(k);
    if (s.empty()) return kNaN;
    char* end = nullptr;
    const double v = std::strtod(s.c_str(), &end);
    return end == s.c_str() ? kNaN : v;
  }
  bool ok() const { return str("status") == "ok"; }
};

// One CSV line (RFC 4180 quoting, no line breaks inside fields).
inline std::vector<std::string> split(const std::string& line) {
  std::vector<std::string> out;
  std::string cur;
  bool in_quotes = false;
  for (std::size_t i = 0; i < line.size(); ++i) {
    const char c = line[i];
    if (in_quotes) {
      if (c == '"' && i + 1 < line.size() && line[i + 1] == '"') {
        cur += '"';
        ++i;
      } else if (c == '"') {
        in_quotes = false;
      } else {
        cur += c;
      }
    } else if (c == '"') {
      in_quotes = true;
    } else if (c == ',') {
      out.push_back(cur);
      cur.clear();
    } else if (c != '\r') {
      cur += c;
    }
  }
  out.push_back(cur);
  return out;
}

inline std::vector<Record> read_csv(const std::string& path) {
  std::ifstream s(path);
  if (!s) throw L4::Error(L4::Error_code::IO_ERROR, "make_results: cannot read " + path);
  std::vector<Record> out;
  std::vector<std::string> header;
  std::string line;
  while (std::getline(s, line)) {
    if (line.empty() || line[0] == '#') continue;
    std::vector<std::string> v = split(line);
    if (header.empty()) {
      header = v;
      continue;
    }
    Record r;
    for (std::size_t i = 0; i < header.size() && i < v.size(); ++i)
      r.f[header[i]] = v[i];
    out.push_back(r);
  }
  return out;
}

inline std::string fmt(double v, int decimals = 3) {
  if (!std::isfinite(v)) return "-";
  char b[64];
  std::snprintf(b, sizeof b, "%.*f", decimals, v);
  return b;
}

// ---- drawing --------------------------------------------------------------------------------
inline const L4::Rgb_colour kWhite{255, 255, 255}, kBlack{0, 0, 0}, kGrid{225, 225, 225},
    kAxis{60, 60, 60};

inline void fill_rect(L4::Rgb_image& im, int x0, int y0, int w, int h, L4::Rgb_colour c) {
  for (int y = y0; y < y0 + h; ++y)
    for (int x = x0; x < x0 + w; ++x)
      if (im.contains(x, y)) im.set_pixel(x, y, c);
}

inline void line(L4::Rgb_image& im, int x0, int y0, int x1, int y1, L4::Rgb_colour c,
                 int thick = 1) {
  const int dx = std::abs(x1 - x0), sx = x0 < x1 ? 1 : -1;
  const int dy = -std::abs(y1 - y0), sy = y0 < y1 ? 1 : -1;
  int err = dx + dy;
  for (;;) {
    fill_rect(im, x0 - (thick - 1) / 2, y0 - (thick - 1) / 2, thick, thick, c);
    if (x0 == x1 && y0 == y1) break;
    const int e2 = 2 * err;
    if (e2 >= dy) {
      err += dy;
      x0 += sx;
    }
    if (e2 <= dx) {
      err += dx;
      y0 += sy;
    }
  }
}

inline void marker(L4::Rgb_image& im, int x, int y, int kind, L4::Rgb_colour c) {
  if (kind == 0) { // filled square
    fill_rect(im, x - 3, y - 3, 7, 7, c);
  } else { // filled diamond
    for (int k = -4; k <= 4; ++k)
      fill_rect(im, x - (4 - std::abs(k)), y + k, 2 * (4 - std::abs(k)) + 1, 1, c);
  }
}

struct Series {
  std::string label;
  L4::Rgb_colour colour;
  int marker = 0;
  std::vector<std::pair<double, double>> points; // (x, y); y NaN: no value (out of reach)
};

inline double nice_step(double range) {
  const double raw = range / 4, p = std::pow(10.0, std::floor(std::log10(raw)));
  for (double m : {1.0, 2.0, 2.5, 5.0, 10.0})
    if (m * p >= raw) return m * p;
  return 10 * p;
}

inline L4::Rgb_image plot(const std::string& title, const std::string& ylabel,
                          const std::vector<Series>& series, const std::vector<double>& xticks) {
  const int W = 460, H = 320, left = 62, right = 14, top = 34, bottom = 44;
  L4::Rgb_image im(W, H, kWhite);
  double ymin = std::numeric_limits<double>::infinity(), ymax = -ymin;
  for (const Series& s : series)
    for (const auto& p : s.points)
      if (std::isfinite(p.second)) {
        ymin = std::min(ymin, p.second);
        ymax = std::max(ymax, p.second);
      }
  if (!std::isfinite(ymin)) ymin = 0, ymax = 1;
  if (ymax - ymin < 1e-9) ymax = ymin + 1e-3;
  const double step = nice_step(ymax - ymin);
  ymin = std::floor(ymin / step - 1e-9) * step;
  ymax = std::ceil(ymax / step + 1e-9) * step;
  const double xmin = xticks.front() - 0.25, xmax = xticks.back() + 0.25;
  const auto X = [&](double x) {
    return int(std::lround(left + (x - xmin) / (xmax - xmin) * (W - left - right)));
  };
  const auto Y = [&](double y) {
    return int(std::lround(H - bottom - (y - ymin) / (ymax - ymin) * (H - top - bottom)));
  };
  const int decimals =
      std::max(0, int(std::ceil(-std::log10(step) - 1e-9)) +
                      (step / std::pow(10.0, std::floor(std::log10(step))) == 2.5 ? 1 : 0));
  for (double y = ymin; y <= ymax + 1e-9 * step; y += step) {
    line(im, left, Y(y), W - right, Y(y), kGrid);
    const std::string t = fmt(y, decimals);
    L4::draw_label(im, left - 6 - L4::text_width(t, 1), Y(y) - 3, t, kBlack, 1);
  }
  for (double x : xticks) {
    line(im, X(x), top, X(x), H - bottom, kGrid);
    const std::string t = fmt(x, x == std::floor(x) ? 0 : 1);
    L4::draw_label(im, X(x) - L4::text_width(t, 1) / 2, H - bottom + 6, t, kBlack, 1);
  }
  line(im, left, top, left, H - bottom, kAxis);
  line(im, left, H - bottom, W - right, H - bottom, kAxis);
  L4::draw_label(im, (W - L4::text_width(title, 2)) / 2, 8, title, kBlack, 2);
  const std::string xl = "measured centre zoom";
  L4::draw_label(im, left + (W - left - right - L4::text_width(xl, 1)) / 2, H - 16, xl, kBlack, 1);
  L4::draw_label(im, 4, top - 14, ylabel, kBlack, 1);
  for (const Series& s : series) {
    for (std::size_t i = 0; i + 1 < s.points.size(); ++i)
      if (std::isfinite(s.points[i].second) && std::isfinite(s.points[i + 1].second))
        line(im, X(s.points[i].first), Y(s.points[i].second), X(s.points[i + 1].first),
             Y(s.points[i + 1].second), s.colour, 2);
    for (const auto& p : s.points)
      if (std::isfinite(p.second)) marker(im, X(p.first), Y(p.second), s.marker, s.colour);
  }
  return im;
}

inline L4::Rgb_image legend(const std::vector<Series>& series, int width) {
  const int columns = 3, row_h = 22;
  const int rows = int(series.size() + columns - 1) / columns;
  L4::Rgb_image im(width, rows * row_h + 12, kWhite);
  for (std::size_t i = 0; i < series.size(); ++i) {
    const int cx = 20 + int(i % columns) * (width / columns), cy = 10 + int(i / columns) * row_h;
    line(im, cx, cy + 7, cx + 30, cy + 7, series[i].colour, 2);
    marker(im, cx + 15, cy + 7, series[i].marker, series[i].colour);
    L4::draw_label(im, cx + 40, cy, series[i].label, kBlack, 2);
  }
  return im;
}

inline L4::Rgb_image upscale(const L4::Rgb_image& im, int k) {
  L4::Rgb_image out(im.width * k, im.height * k);
  for (int y = 0; y < out.height; ++y)
    for (int x = 0; x < out.width; ++x)
      out.set_pixel(x, y, im.pixel(x / k, y / k));
  return out;
}

inline L4::Rgb_image titled(const L4::Rgb_image& im, const std::string& title) {
  const int strip = L4::text_height(title, 2) + 12;
  L4::Rgb_image out(im.width, im.height + strip, kBlack);
  L4::draw_label(out, std::max(2, (im.width - L4::text_width(title, 2)) / 2), 6, title, kWhite, 2);
  for (int y = 0; y < im.height; ++y)
    for (int x = 0; x < im.width; ++x)
      out.set_pixel(x, y + strip, im.pixel(x, y));
  return out;
}

/// Short names for legends and picture titles.
inline std::string short_label(const std::string& method, const std::string& label) {
  static const std::map<std::string, std::string> names = {
      {"4d_default", "4D default (Gaussian)"},  {"4d_smooth_bump", "4D bump"},
      {"4d_spherical_cap", "4D spherical cap"}, {"4d_plateau", "4D plateau"},
      {"4d_paper_profile", "4D paper profile"}, {"lamar_linear", "LaMar linear"},
      {"lamar_cubic", "LaMar cubic"},           {"fisheye", "fisheye"}};
  auto it = names.find(method);
  return it == names.end() ? label : it->second;
}

/// The frontier section of the page (results_frontier.cpp): reads DATA/frontier.csv, writes
/// DOC/images/results_frontier.png; nothing when the CSV is absent.
void frontier_section(const std::string& data, const std::string& doc, std::ostringstream& md);

/// The refinement section (results_refinement.cpp, issue 13): reads DATA/refinement.csv
/// (bench_refinement); nothing when the CSV is absent.
void refinement_section(const std::string& data, std::ostringstream& md);

} // namespace results

#endif
