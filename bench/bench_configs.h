// The configurations that the comparison benchmarks measure (bench_compare's tables and
// bench_distortion_bar's frontier): the 4D lens in its default set-up and with one factor
// changed at a time, and the classical lenses users would pick instead, on the sphere ROI of
// radius 0.3 at the centre of the unit box.
#ifndef CGAL_LENS4D_BENCH_CONFIGS_H
#define CGAL_LENS4D_BENCH_CONFIGS_H

#include <CGAL_Lens4D/comparison_lenses.h>
#include <CGAL_Lens4D/magnify.h>

#include <string>
#include <vector>

namespace bench {
namespace L4 = CGAL::Lens4D;

const L4::Point_3 kCentre(0.5, 0.5, 0.5);
constexpr double kRadius = 0.3;

/// A configuration of the 4D lens: the default with one factor changed.
struct Config {
  std::string method, label;
  L4::Lens_profile profile = L4::Lens_profile::CUT_GAUSSIAN; // the default, width 1
  bool transfer = true;
  L4::Laplacian_weights laplacian = L4::Laplacian_weights::FEM;
  L4::Flattening_weights flattening = L4::Flattening_weights::COTANGENT;
};

inline std::vector<Config> configs() {
  std::vector<Config> v;
  v.push_back({"4d_default", "4D cut_gaussian w=1 (default)"});
  for (L4::Lens_profile p : {L4::Lens_profile::SMOOTH_BUMP, L4::Lens_profile::SPHERICAL_CAP,
                             L4::Lens_profile::PLATEAU, L4::Lens_profile::PAPER}) {
    Config c;
    c.method =
        std::string("4d_") + L4::profile_name(p) + (p == L4::Lens_profile::PAPER ? "_profile" : "");
    c.label =
        std::string("4D ") + L4::profile_name(p) + (p == L4::Lens_profile::PAPER ? " profile" : "");
    c.profile = p;
    v.push_back(c);
  }
  {
    Config c;
    c.method = "4d_no_transfer";
    c.label = "4D default, no texture transfer";
    c.transfer = false;
    v.push_back(c);
  }
  {
    Config c;
    c.method = "4d_paper_laplacian";
    c.label = "4D default, paper Laplacian";
    c.laplacian = L4::Laplacian_weights::PAPER_STRING;
    v.push_back(c);
  }
  for (L4::Flattening_weights w :
       {L4::Flattening_weights::SCALED_COTANGENT, L4::Flattening_weights::PAPER,
        L4::Flattening_weights::UNIFORM}) {
    Config c;
    c.method = std::string("4d_flatten_") + L4::flattening_weights_name(w);
    c.label = std::string("4D default, ") + L4::flattening_weights_name(w) + " flattening";
    c.flattening = w;
    v.push_back(c);
  }
  return v;
}

/// A classical lens on the same sphere, with its table label.
struct Classical {
  L4::Comparison_lens lens;
  std::string label;
};

/// LaMar et al. 2001 (linear and C1 cubic border, focus radius r/2) and the Sarkar-Brown fisheye.
inline std::vector<Classical> classical_lenses() {
  return {{L4::Comparison_lens::lamar(kCentre, 0.5 * kRadius, kRadius, 1.0),
           "LaMar 2001, linear border, r_f = r/2"},
          {L4::Comparison_lens::lamar(kCentre, 0.5 * kRadius, kRadius, 1.0,
                                      L4::Comparison_lens_kind::LAMAR_CUBIC),
           "LaMar, cubic C1 border, r_f = r/2"},
          {L4::Comparison_lens::fisheye(kCentre, kRadius, 0.0), "Sarkar-Brown fisheye"}};
}

} // namespace bench

#endif
