// Copyright (c) 2026 CGAL_Lens4D developers.
// SPDX-License-Identifier: LGPL-3.0-or-later
//
// Lenses: where the 3D mesh is lifted into the fourth dimension, and by how much.
//
// A lens is a region given by a *normalized distance* d(p) >= 0: 0 at its core (the centre of
// a sphere, the skeleton of an object), 1 on its border, > 1 outside. A *profile* maps d to a
// relative height in [0, 1]; the height of a vertex is h = s * H * profile(d), where H is the
// lens height (named parameter `lens_height`, default: the lens radius) and s the lens's own
// relative strength. Several lenses combine by the maximum of their heights. Any class derived
// from `Lens_3` plugs into the pipeline (the sphere here; the skeleton lens of an object).

#ifndef CGAL_LENS4D_LENS_3_H
#define CGAL_LENS4D_LENS_3_H

#include <CGAL_Lens4D/Tetrahedral_mesh_3.h>

#include <iosfwd>
#include <memory>
#include <string>
#include <vector>

/// \file
/// \ingroup PkgLens4DLenses
/// \brief Lenses: where the 3D mesh is lifted into the fourth dimension, and by how much.

namespace CGAL {
namespace Lens4D {
/// \addtogroup PkgLens4DLenses
/// @{

/// Height profiles over the normalized distance d (0 at the core, 1 on the lens border).
enum class Lens_profile {
  PAPER,         ///< the paper's literal exp(-(1 - d)^2): largest at d = 1, not zero outside
  CUT_GAUSSIAN,  ///< (exp(-(d/w)^2) - exp(-1/w^2)) / (1 - exp(-1/w^2)) for d < 1, else 0
  SPHERICAL_CAP, ///< sqrt(1 - d^2) for d < 1 (the paper's 4D sphere sqrt(r^2 - d^2) when H = r)
  SMOOTH_BUMP,   ///< (1 - d^2)^3 for d < 1: compact and C^2
  PLATEAU        ///< 1 for d < t, then a C^2 smooth step down to 0 at d = 1 (flat 3D top)
};

/// "paper", "cut_gaussian", "spherical_cap", "smooth_bump", "plateau".
const char* profile_name(Lens_profile p);
/// Inverse of `profile_name()`; throws `Error` (INVALID_PARAMETER) for an unknown name.
Lens_profile profile_from_name(const std::string& name);

/// Prints `profile_name(p)`.
std::ostream& operator<<(std::ostream& s, Lens_profile p);

/// Shape parameters of the profiles that have one.
struct Profile_shape {
  double gaussian_width = 1.0;   ///< w of CUT_GAUSSIAN, in units of the lens radius
  double plateau_fraction = 0.5; ///< t of PLATEAU: the flat top covers d < t
};

/// The relative height profile(d) in [0, 1].
double profile_value(Lens_profile p, double d, const Profile_shape& shape = Profile_shape());

/// The interface every lens implements.
class Lens_3 {
public:
  virtual ~Lens_3() = default;
  /// 0 at the core, 1 on the border, > 1 outside; finite for every finite p.
  virtual double normalized_distance(const Point_3& p) const = 0;
  /// The lens's characteristic length (radius of a sphere, d_m of a skeleton lens), > 0.
  virtual double radius() const = 0;
  /// A point of the core (the centre of a sphere): used for reports and pictures.
  virtual Point_3 centre() const = 0;
  /// A short description for reports ("sphere c=(..) r=..").
  virtual std::string description() const = 0;
  /// An axis-aligned box containing every point with normalized distance < 1, or false when
  /// the lens cannot tell. Used to skip the lens far from it, so that the cost of heights and
  /// regions does not grow with the number of lenses.
  virtual bool support_box(Point_3& lo, Point_3& hi) const {
    (void)lo;
    (void)hi;
    return false;
  }
};

/// A ball lens with centre c and radius r > 0: d(p) = |p - c| / r.
class Sphere_lens_3 : public Lens_3 {
public:
  /// Throws `Error` (INVALID_LENS) for a non-finite centre or a radius that is not > 0.
  Sphere_lens_3(const Point_3& centre, double radius);
  double normalized_distance(const Point_3& p) const override { return (p - c_).norm() / r_; }
  double radius() const override { return r_; }
  Point_3 centre() const override { return c_; }
  std::string description() const override;
  bool support_box(Point_3& lo, Point_3& hi) const override {
    lo = c_ - Point_3::Constant(r_);
    hi = c_ + Point_3::Constant(r_);
    return true;
  }

private:
  Point_3 c_;
  double r_;
};

/// One or more lenses, each with a relative strength s > 0 (default 1). A single lens converts
/// implicitly, so `magnify(mesh, Sphere_lens_3(c, r))` works.
class Lens_set_3 {
public:
  struct Entry {
    std::shared_ptr<const Lens_3> lens;
    double strength = 1.0;
    bool has_box = false; ///< `lo`, `hi` bound the points with normalized distance < 1
    Point_3 lo, hi;
    bool may_contain(const Point_3& p) const {
      return !has_box || (p[0] >= lo[0] && p[1] >= lo[1] && p[2] >= lo[2] && p[0] <= hi[0] &&
                          p[1] <= hi[1] && p[2] <= hi[2]);
    }
  };
  Lens_set_3() = default;
  template <typename Lens, typename = std::enable_if_t<std::is_base_of<Lens_3, Lens>::value>>
  Lens_set_3(const Lens& lens) { // NOLINT: implicit on purpose
    add(lens);
  }
  /// Adds a copy of `lens`. Throws `Error` (INVALID_PARAMETER) unless strength is finite, > 0.
  template <typename Lens>
  Lens_set_3& add(const Lens& lens, double strength = 1.0) {
    return add_shared(std::make_shared<Lens>(lens), strength);
  }
  Lens_set_3& add_shared(std::shared_ptr<const Lens_3> lens, double strength = 1.0);

  std::size_t size() const { return entries_.size(); }
  bool empty() const { return entries_.empty(); }
  /// Lens i and its strength (not checked).
  const Entry& operator[](std::size_t i) const { return entries_[i]; }
  const std::vector<Entry>& entries() const { return entries_; }
  void set_strength(std::size_t i, double s);
  /// min over lenses of the normalized distance, and which lens attains it. Lenses whose
  /// support box excludes p are skipped (their distance is >= 1); when every lens is skipped the
  /// value returned is 2 (outside every lens) and `which` the first lens.
  double normalized_distance(const Point_3& p, std::size_t* which = nullptr) const;

private:
  std::vector<Entry> entries_;
};

namespace internal {
/// Per-vertex heights (see `compute_lens_heights()` in lens_heights.h); `lens_height` < 0:
/// each lens's radius.
std::vector<double> compute_lens_heights(const std::vector<Point_3>& points,
                                         const Lens_set_3& lenses, Lens_profile profile,
                                         double lens_height, const Profile_shape& shape);
} // namespace internal

/// The 4D embedding p4 = (x, y, z, h).
std::vector<Point_4> lift_to_4d(const std::vector<Point_3>& points,
                                const std::vector<double>& heights);


/// \struct Lens_set_3::Entry
/// One lens of a set, its strength and its support box.
/// \var Lens_set_3::Entry::lens
/// The lens (shared, immutable).
/// \var Lens_set_3::Entry::strength
/// Its relative strength s > 0.
/// \var Lens_set_3::Entry::lo
/// Low corner of the support box.
/// \var Lens_set_3::Entry::hi
/// High corner of the support box.
/// \var Lens_set_3::Entry::may_contain
/// False only when `p` is outside the support box (normalized distance >= 1 there).
/// \fn Lens_set_3::Lens_set_3(const Lens &lens)
/// A set of the single lens `lens`, of strength 1 (implicit, so that one lens is accepted where a set is).
/// \var Lens_set_3::add_shared
/// Adds a shared lens; throws `Error` (INVALID_PARAMETER) unless strength is finite and > 0.
/// \var Lens_set_3::size
/// The number of lenses.
/// \var Lens_set_3::empty
/// True for no lens.
/// \var Lens_set_3::entries
/// Every lens and its strength.
/// \var Lens_set_3::set_strength
/// Sets the strength of lens i; throws `Error` (INVALID_PARAMETER) unless s is finite and > 0.
/// @}
} // namespace Lens4D
} // namespace CGAL

#endif
