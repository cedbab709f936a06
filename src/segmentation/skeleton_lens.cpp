// Copyright (c) 2026 CGAL_Lens4D developers.
// SPDX-License-Identifier: LGPL-3.0-or-later
//
// The skeleton lens: its distance structure (distance to the skeleton polylines) and the lens.

#include "segmentation_common.h"
#include "segmentation_internal.h"

#include <CGAL_Lens4D/Skeleton_lens_3.h>

#include <Eigen/Dense>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <iomanip>
#include <limits>
#include <map>
#include <ostream>
#include <set>
#include <sstream>

namespace CGAL {
namespace Lens4D {

namespace internal {

// ---- the distance structure of the skeleton lens ---------------------------------------------

class Polyline_distance_3 {
public:
  Polyline_distance_3(const std::vector<std::vector<Point_3>>& polylines, double reach)
      : polylines_(polylines) {
    for (const auto& pl : polylines_)
      for (std::size_t i = 0; i + 1 < pl.size(); ++i) {
        Segment s;
        s.a = pl[i];
        s.d = pl[i + 1] - pl[i];
        const double l2 = s.d.squaredNorm();
        s.inv = l2 > 0 ? 1.0 / l2 : 0.0;
        segs_.push_back(s);
      }
    if (segs_.empty()) fail(Error_code::INVALID_LENS, "the skeleton has no segment");
    // chunks of consecutive segments with their bounding spheres
    const int chunk = 8;
    for (int b = 0; b < int(segs_.size()); b += chunk) {
      const int e = std::min<int>(int(segs_.size()), b + chunk);
      Point_3 lo = segs_[b].a, hi = lo;
      for (int i = b; i < e; ++i)
        for (const Point_3& q : {segs_[i].a, Point_3(segs_[i].a + segs_[i].d)}) {
          lo = lo.cwiseMin(q);
          hi = hi.cwiseMax(q);
        }
      Chunk c{0.5 * (lo + hi), 0, b, e};
      for (int i = b; i < e; ++i)
        c.r = std::max({c.r, (segs_[i].a - c.c).norm(), (segs_[i].a + segs_[i].d - c.c).norm()});
      chunks_.push_back(c);
    }
    // the grid: skeleton box grown by `reach`, cells holding their candidate segments
    Point_3 lo = segs_[0].a, hi = lo;
    for (const Segment& s : segs_) {
      lo = lo.cwiseMin(s.a).cwiseMin(s.a + s.d);
      hi = hi.cwiseMax(s.a).cwiseMax(s.a + s.d);
    }
    lo.array() -= reach;
    hi.array() += reach;
    const Point_3 ext = hi - lo;
    const double budget = std::min(262144.0, std::max(4096.0, 4e7 / double(segs_.size())));
    h_ = std::max(ext.maxCoeff() / 96.0, std::cbrt(ext.prod() / budget));
    if (!(h_ > 0)) h_ = 1.0;
    for (int a = 0; a < 3; ++a)
      n_[a] = std::max(1, int(std::ceil(ext[a] / h_)));
    lo_ = lo;
    const double r = 0.5 * std::sqrt(3.0) * h_;
    const std::size_t ncell = std::size_t(n_[0]) * n_[1] * n_[2];
    begin_.assign(ncell + 1, 0);
    std::vector<double> d2(segs_.size());
    for (int k = 0; k < n_[2]; ++k)
      for (int j = 0; j < n_[1]; ++j)
        for (int i = 0; i < n_[0]; ++i) {
          const Point_3 c = lo_ + h_ * Point_3(i + 0.5, j + 0.5, k + 0.5);
          double best = std::numeric_limits<double>::infinity();
          for (std::size_t s = 0; s < segs_.size(); ++s) {
            d2[s] = seg_d2(segs_[s], c);
            best = std::min(best, d2[s]);
          }
          const double lim = std::sqrt(best) + 2 * r;
          const double lim2 = lim * lim * (1 + 1e-12);
          for (std::size_t s = 0; s < segs_.size(); ++s)
            if (d2[s] <= lim2) cand_.push_back(int(s));
          begin_[cell(i, j, k) + 1] = cand_.size();
        }
  }

  const std::vector<std::vector<Point_3>>& polylines() const { return polylines_; }
  std::size_t number_of_segments() const { return segs_.size(); }

  /// Squared distance to the skeleton; `which` = nearest segment.
  double distance2(const Point_3& p, int* which = nullptr) const {
    double best = std::numeric_limits<double>::infinity();
    int w = 0;
    const Point_3 u = (p - lo_) / h_;
    if (u[0] >= 0 && u[1] >= 0 && u[2] >= 0 && u[0] < n_[0] && u[1] < n_[1] && u[2] < n_[2]) {
      const std::size_t c = cell(int(u[0]), int(u[1]), int(u[2]));
      for (std::size_t q = begin_[c]; q < begin_[c + 1]; ++q) {
        const double d = seg_d2(segs_[cand_[q]], p);
        if (d < best) {
          best = d;
          w = cand_[q];
        }
      }
    } else {
      // far from the skeleton: the chunk nearest by its sphere first, then the others that can
      // still be nearer
      std::size_t first = 0;
      double first_lb = std::numeric_limits<double>::infinity();
      for (std::size_t c = 0; c < chunks_.size(); ++c) {
        const double lb = (p - chunks_[c].c).norm() - chunks_[c].r;
        if (lb < first_lb) {
          first_lb = lb;
          first = c;
        }
      }
      auto scan = [&](const Chunk& ch) {
        for (int s = ch.begin; s < ch.end; ++s) {
          const double d = seg_d2(segs_[s], p);
          if (d < best) {
            best = d;
            w = s;
          }
        }
      };
      scan(chunks_[first]);
      for (std::size_t c = 0; c < chunks_.size(); ++c) {
        if (c == first) continue;
        const double lb = (p - chunks_[c].c).norm() - chunks_[c].r;
        if (lb <= 0 || lb * lb < best) scan(chunks_[c]);
      }
    }
    if (which) *which = w;
    return best;
  }

  Point_3 closest_point(const Point_3& p) const {
    int w = 0;
    distance2(p, &w);
    const Segment& s = segs_[w];
    const double t = std::min(1.0, std::max(0.0, (p - s.a).dot(s.d) * s.inv));
    return s.a + t * s.d;
  }

private:
  struct Segment {
    Point_3 a, d;
    double inv;
  };
  struct Chunk {
    Point_3 c;
    double r;
    int begin, end;
  };
  static double seg_d2(const Segment& s, const Point_3& p) {
    const Point_3 w = p - s.a;
    const double t = std::min(1.0, std::max(0.0, w.dot(s.d) * s.inv));
    return (w - t * s.d).squaredNorm();
  }
  std::size_t cell(int i, int j, int k) const {
    return std::size_t(i) + std::size_t(n_[0]) * (std::size_t(j) + std::size_t(n_[1]) * k);
  }

  std::vector<std::vector<Point_3>> polylines_;
  std::vector<Segment> segs_;
  std::vector<Chunk> chunks_;
  Point_3 lo_;
  double h_ = 1;
  int n_[3] = {1, 1, 1};
  std::vector<std::size_t> begin_;
  std::vector<int> cand_;
};

} // namespace internal

// ---- the skeleton lens -----------------------------------------------------------------------

Skeleton_lens_3::Skeleton_lens_3(const std::vector<std::vector<Point_3>>& polylines, double radius,
                                 const Point_3& centre_hint, const std::string& name)
    : dm_(radius), name_(name) {
  if (!(radius > 0) || !std::isfinite(radius)) {
    std::ostringstream s;
    s << "skeleton lens radius d_m must be finite and > 0, got " << radius;
    fail(Error_code::INVALID_LENS, s.str());
  }
  std::size_t segments = 0;
  for (const auto& pl : polylines) {
    for (const Point_3& p : pl)
      if (!p.allFinite()) fail(Error_code::INVALID_LENS, "a skeleton point is not finite");
    segments += pl.size() > 1 ? pl.size() - 1 : 0;
  }
  if (segments == 0)
    fail(Error_code::INVALID_LENS, "the skeleton is empty (no polyline with two points)");
  if (!centre_hint.allFinite()) fail(Error_code::INVALID_LENS, "the centre hint is not finite");
  index_ = std::make_shared<const internal::Polyline_distance_3>(polylines, 2.0 * radius);
  centre_ = index_->closest_point(centre_hint);
}

double Skeleton_lens_3::distance(const Point_3& p) const {
  return std::sqrt(index_->distance2(p));
}

Point_3 Skeleton_lens_3::closest_point(const Point_3& p) const {
  return index_->closest_point(p);
}

const std::vector<std::vector<Point_3>>& Skeleton_lens_3::polylines() const {
  return index_->polylines();
}

std::string Skeleton_lens_3::description() const {
  std::ostringstream s;
  s << "skeleton" << (name_.empty() ? "" : " " + name_) << ": " << index_->polylines().size()
    << " polylines, " << index_->number_of_segments() << " segments, d_m=" << dm_
    << " mm, centre=" << str(centre_);
  return s.str();
}

} // namespace Lens4D
} // namespace CGAL
