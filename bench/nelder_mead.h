// Nelder-Mead minimisation, shared by the benchmarks that optimise a few parameters.
#ifndef CGAL_LENS4D_BENCH_NELDER_MEAD_H
#define CGAL_LENS4D_BENCH_NELDER_MEAD_H

#include <algorithm>
#include <cstddef>
#include <functional>
#include <vector>

/// Nelder-Mead minimisation of f from x0 (initial step `step`), `budget` evaluations.
inline std::vector<double> nelder_mead(const std::function<double(const std::vector<double>&)>& f,
                                       std::vector<double> x0, double step, int budget) {
  const std::size_t n = x0.size();
  std::vector<std::vector<double>> s(n + 1, x0);
  std::vector<double> v(n + 1);
  for (std::size_t i = 0; i < n; ++i)
    s[i + 1][i] += step;
  for (std::size_t i = 0; i <= n; ++i)
    v[i] = f(s[i]);
  int used = static_cast<int>(n + 1);
  auto lerp = [&](const std::vector<double>& a, const std::vector<double>& b, double t) {
    std::vector<double> r(n);
    for (std::size_t i = 0; i < n; ++i)
      r[i] = a[i] + t * (b[i] - a[i]);
    return r;
  };
  while (used < budget) {
    std::vector<std::size_t> o(n + 1);
    for (std::size_t i = 0; i <= n; ++i)
      o[i] = i;
    std::sort(o.begin(), o.end(), [&](std::size_t a, std::size_t b) { return v[a] < v[b]; });
    const std::size_t best = o[0], worst = o[n], second = o[n - 1];
    std::vector<double> c(n, 0.0);
    for (std::size_t i = 0; i <= n; ++i)
      if (i != worst)
        for (std::size_t k = 0; k < n; ++k)
          c[k] += s[i][k] / n;
    const std::vector<double> xr = lerp(c, s[worst], -1.0);
    const double fr = f(xr);
    ++used;
    if (fr < v[best]) {
      const std::vector<double> xe = lerp(c, s[worst], -2.0);
      const double fe = f(xe);
      ++used;
      if (fe < fr)
        s[worst] = xe, v[worst] = fe;
      else
        s[worst] = xr, v[worst] = fr;
    } else if (fr < v[second]) {
      s[worst] = xr, v[worst] = fr;
    } else {
      const std::vector<double> xc = lerp(c, s[worst], fr < v[worst] ? -0.5 : 0.5);
      const double fc = f(xc);
      ++used;
      if (fc < std::min(fr, v[worst])) {
        s[worst] = xc, v[worst] = fc;
      } else {
        for (std::size_t i = 0; i <= n; ++i)
          if (i != best) {
            s[i] = lerp(s[best], s[i], 0.5);
            v[i] = f(s[i]);
            ++used;
          }
      }
    }
  }
  std::size_t b = 0;
  for (std::size_t i = 1; i <= n; ++i)
    if (v[i] < v[b]) b = i;
  return s[b];
}

#endif
