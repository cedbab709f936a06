// Copyright (c) 2026 CGAL_Lens4D developers.
// SPDX-License-Identifier: LGPL-3.0-or-later
//
// Solid textures (paper Figs. 1, 5, 6): a colour for every texture position phi of a solid
// model. Procedural watermelon and kiwi textures fill an ellipsoid inscribed in a box (the
// model's bounding box) and know where their seeds are; a volume texture places a volume file
// in the box. A texture is looked up through a (magnified) mesh: the output shows, at a point x
// of a deformed cell, the colour of the phi interpolated there.

#ifndef CGAL_LENS4D_SOLID_TEXTURE_H
#define CGAL_LENS4D_SOLID_TEXTURE_H

#include <CGAL_Lens4D/IO/pictures.h>
#include <CGAL_Lens4D/Tetrahedral_mesh_3.h>

#include <Eigen/Core>

#include <memory>
#include <string>
#include <vector>

/// \file
/// \ingroup PkgLens4DSolids
/// \brief Solid textures (paper Figs. 1, 5, 6): a colour for every texture position phi of a solid
/// model.

namespace CGAL {
namespace Lens4D {
/// \addtogroup PkgLens4DSolids
/// @{

/// A seed: the solid ellipsoid {p : |axes^-1 (p - centre)| <= 1} (columns of `axes` are the
/// three semi-axis vectors, mutually orthogonal).
struct Solid_seed {
  Point_3 centre;
  Eigen::Matrix3d axes = Eigen::Matrix3d::Identity();
  bool contains(const Point_3& p) const;
  double largest_semi_axis() const; ///< the length of the longest column of `axes`
};

/// A 3D texture looked up by phi.
class Solid_texture_3 {
public:
  virtual ~Solid_texture_3() = default;
  /// The colour at texture position phi.
  virtual Rgb_colour colour(const Point_3& phi) const = 0;
  /// A scalar for volume outputs and heat maps (the material number, or the volume's value).
  virtual double value(const Point_3& phi) const = 0;
  /// The seeds of a procedural texture (empty for a volume texture).
  const std::vector<Solid_seed>& seeds() const { return seeds_; }
  /// The index of the seed containing phi, or -1.
  int seed_at(const Point_3& phi) const;
  /// "watermelon", "kiwi", "volume FILE".
  virtual std::string description() const = 0;

protected:
  std::vector<Solid_seed> seeds_;
};

/// The materials of the procedural textures (their `value()`).
enum class Fruit_material {
  OUTSIDE = 0, ///< beyond the ellipsoid
  SKIN = 1,    ///< watermelon: striped green rind; kiwi: brown hairy skin
  LAYER = 2,   ///< watermelon: white layer under the rind; kiwi: (unused)
  FLESH = 3,   ///< watermelon: red; kiwi: green with radial streaks
  CORE = 4,    ///< kiwi: the white core
  SEED = 5     ///< black seeds
};

/// A watermelon filling the ellipsoid inscribed in [lo, hi]: striped dark/light green rind
/// (outer 7 % of the ellipsoidal radius), a white layer (next 8 %), red flesh, and `seed_count`
/// black seeds (ellipsoids of semi-axes 9 %, 5 %, 3 % of the smallest semi-axis, the long axis
/// radial) in the flesh between 25 % and 75 % of the radius, at positions drawn from `seed`
/// (std::mt19937, rejection of overlaps: the same seed gives the same seeds on every machine).
class Watermelon_texture_3 : public Solid_texture_3 {
public:
  /// Throws INVALID_PARAMETER for an empty box or seed_count < 0.
  Watermelon_texture_3(const Point_3& lo, const Point_3& hi, unsigned seed = 1,
                       int seed_count = 150);
  Rgb_colour colour(const Point_3& phi) const override;
  double value(const Point_3& phi) const override;
  std::string description() const override { return "watermelon"; }
  Fruit_material material(const Point_3& phi) const;

private:
  Point_3 c_, a_;
};

/// A kiwi filling the ellipsoid inscribed in [lo, hi], its axis the longest box axis: brown
/// skin (outer 4 %), green flesh with light radial streaks, a white core (an ellipsoid of 22 %
/// of the cross-section radius, 80 % of the length), and rings of small black seeds around the
/// core (`seed_count` of them, angles and positions along the axis drawn from `seed`).
class Kiwi_texture_3 : public Solid_texture_3 {
public:
  Kiwi_texture_3(const Point_3& lo, const Point_3& hi, unsigned seed = 1, int seed_count = 200);
  Rgb_colour colour(const Point_3& phi) const override;
  double value(const Point_3& phi) const override;
  std::string description() const override { return "kiwi"; }
  Fruit_material material(const Point_3& phi) const;

private:
  Point_3 c_, a_;
  int axis_; ///< the long axis
};

/// A volume placed in the box [lo, hi]: voxel (0, 0, 0) at lo, voxel (dims - 1) at hi (so the
/// volume's own spacing and orientation are ignored), sampled trilinearly; gray in `window`
/// (default: `percentile_window`). Outside the box: NaN value, `invalid_value_colour`.
class Volume_texture_3 : public Solid_texture_3 {
public:
  Volume_texture_3(Volume_3 volume, const Point_3& lo, const Point_3& hi);
  Rgb_colour colour(const Point_3& phi) const override;
  double value(const Point_3& phi) const override;
  std::string description() const override { return "volume"; }

private:
  Volume_3 v_;
  Point_3 lo_, hi_;
  std::pair<double, double> window_;
};

/// "watermelon" or "kiwi" for the box [lo, hi], else a volume file (`read_volume`) placed in
/// it. Throws the errors of `read_volume()` for a file.
std::unique_ptr<Solid_texture_3> make_solid_texture(const std::string& name_or_file,
                                                    const Point_3& lo, const Point_3& hi,
                                                    unsigned seed = 1);

/// Where a seed ended up after a magnification.
struct Seed_track {
  std::size_t seed = 0;       ///< index in `Solid_texture_3::seeds()`
  Point_3 before;             ///< its centre (texture position = rest position)
  Point_3 after;              ///< the output position showing its centre
  bool located = false;       ///< its centre lies in a cell of the texture mesh
  std::size_t samples = 0;    ///< output sample points (of a grid around `after`) in the seed
  std::size_t components = 0; ///< their 6-connected components (1: one piece)
};

/// Tracks each seed of `texture` through the map phi -> out of a mesh (`cells`, texture
/// positions `phi`, output positions `out`, e.g. `Magnification_result::points` and
/// `Magnification_result::texture`): `after` interpolates `out` at the seed centre's barycentric coordinates in
/// the phi-cell containing it; then a grid of `n`^3 sample points over a cube of side
/// 4 * zoom * (largest semi-axis) centred at `after` is looked up through the deformed mesh
/// (`zoom`: e.g. the lens's centre magnification) and the samples showing the seed are counted
/// and split into 6-connected components. Throws INVALID_MESH for inconsistent sizes.
std::vector<Seed_track> track_seeds(const Solid_texture_3& texture, const std::vector<Cell>& cells,
                                    const std::vector<Point_3>& phi,
                                    const std::vector<Point_3>& out, double zoom = 1.0, int n = 24);

/// What `compose_texture_coordinates()` did.
struct Texture_composition_statistics {
  std::size_t at_rest = 0; ///< vertices whose rest-space position is their own rest point
  std::size_t located = 0; ///< vertices located in a rest cell (barycentric interpolation)
  std::size_t nearest = 0; ///< vertices in no rest cell: the nearest rest vertex's phi
};

/// Texture coordinates of a magnified solid model whose rest texture coordinates `phi` are given
/// per vertex (e.g. read from a Medit .sol file with `read_medit_solution()`).
///
/// The magnification of a mesh whose texture is its rest positions gives, for each vertex, the
/// rest-space position `psi` it shows (`Magnification_result::texture`). The model's own texture
/// coordinates there are `phi` interpolated at `psi` in the rest mesh (barycentric, in the rest
/// cell containing it; a vertex whose `psi` is exactly its rest point gets its own `phi`, so the
/// fixed outer surface keeps its coordinates bit-exactly). For `phi` = the rest positions this
/// is `psi` itself (up to rounding), i.e. the paper's transfer; for any other `phi` it keeps the
/// model's own parametrization inside (re-solving phi harmonically from its boundary values, as
/// the paper writes it, would replace the interior by the harmonic extension of the surface's).
/// A `psi` in no rest cell (it can lie just outside a non-convex model) takes the nearest rest
/// vertex's phi; `stats` counts each case. Throws INVALID_MESH for sizes that do not match the
/// mesh and INVALID_PARAMETER for a non-finite phi or psi.
std::vector<Point_3> compose_texture_coordinates(const Tetrahedral_mesh_3& rest,
                                                 const std::vector<Point_3>& phi,
                                                 const std::vector<Point_3>& psi,
                                                 Texture_composition_statistics* stats = nullptr);


/// \var Solid_seed::centre
/// The ellipsoid's centre.
/// \var Solid_seed::axes
/// Its semi-axis vectors, as columns.
/// \var Solid_seed::contains
/// True when `p` is in the ellipsoid.
/// \var Solid_texture_3::seeds_
/// The seeds of the texture (empty for a texture without seeds).
/// \var Watermelon_texture_3::material
/// The material at `phi` (rind, white layer, flesh, seed, outside).
/// \var Kiwi_texture_3::Kiwi_texture_3
/// A kiwi in the ellipsoid inscribed in [lo, hi], `seed_count` seeds drawn from `seed`.
/// \var Kiwi_texture_3::material
/// The material at `phi`.
/// \var Volume_texture_3::Volume_texture_3
/// The volume `volume` placed in the box [lo, hi].
/// @}
} // namespace Lens4D
} // namespace CGAL

#endif // CGAL_LENS4D_SOLID_TEXTURE_H
