// Table 1 of Li, Zhao & Qin (the paper's timings and average distortions), shared by the
// benchmarks that print our figures next to it.
#ifndef CGAL_LENS4D_BENCH_PAPER_TABLE1_H
#define CGAL_LENS4D_BENCH_PAPER_TABLE1_H

struct Paper_row {
  const char* model;
  const char* vertices;
  double seconds;
  double distortion;
};
// On a 3 GHz Pentium IV with 4 GB.
const Paper_row kPaper[] = {{"Melon", "600", 1.5, 0.05},     {"Kiwi", "880", 2.1, 0.08},
                            {"Aneurism", "30^3", 315, 0.07}, {"Bonsai", "40x20^2", 127, 0.03},
                            {"Fuel", "25^3", 110, 0.08},     {"Body", "30^3", 275, 0.03},
                            {"Smoke", "30^3", 340, 0.04}};

#endif
