// lens4d magnify: the lens of one object of --lens-labels, of the kind --object-lens names
// (split out of lens4d_magnify.cpp).
#include "lens4d_objects.h"

#include <CGAL_Lens4D/Object_lens_3.h>
#include <CGAL_Lens4D/Skeleton_lens_3.h>
#include <CGAL_Lens4D/segmentation.h>

#include <cmath>
#include <memory>
#include <string>
#include <vector>

namespace L4 = CGAL::Lens4D;
namespace P = CGAL::Lens4D::parameters;

namespace lens4d {

namespace {

/// --object-lens similarity (issue 13 item 1): the library's lens of the user's named parameters
/// (its zoom from object_magnification or magnification, its rings, its lift), the lift at its
/// factor times the strength (0: none).
void add_similarity_lens(const Magnify_request& r, const L4::Volume_3& objects, L4::Lens_set_3& set,
                         L4::Object_lens_report& o, int id, double strength) {
  const L4::internal::Segmentation_options& s = r.segmentation;
  const L4::Object_similarity_lens_3 lens =
      L4::make_object_similarity_lens(objects, {id},
                                      P::object_magnification(s.object_magnification)
                                          .magnification(r.library.magnification)
                                          .object_similarity_rings(s.object_similarity_rings)
                                          .object_lift_height_factor(s.object_lift_height_factor)
                                          .object_band_width(s.object_band_width)
                                          .plateau_fraction(r.library.shape.plateau_fraction));
  o.similarity_zoom = lens.zoom();
  set.add(lens);
  set.set_strength(set.size() - 1, lens.lift_height_factor() * strength); // 0: no lift
}

} // namespace

void add_object_lens(const Magnify_request& r, const L4::Volume_3& objects, int id, double strength,
                     L4::Lens_set_3& set, L4::Object_lens_report& o) {
  const L4::internal::Segmentation_options& s = r.segmentation;
  if (r.object_lens == "gauge" || r.object_lens == "shape") { // object lenses (issue 13)
    // shape: the gauge lens in its shape-keeping mode (height exponent 1), plateau only
    if (r.object_lens == "shape" && r.library.profile != L4::Lens_profile::PLATEAU)
      throw Usage_error("--object-lens shape needs --profile plateau (its heights are the "
                        "plateau profile's)");
    // the library's lenses of the user's named parameters (objnp)
    const auto np = P::object_lens_scale(s.object_lens_scale)
                        .plateau_fraction(r.library.shape.plateau_fraction);
    set.add(r.object_lens == "shape" ? L4::make_object_shape_lens(objects, {id}, np)
                                     : L4::make_object_gauge_lens(objects, {id}, np),
            strength);
  } else if (r.object_lens == "similarity") { // objshape: phi fixed to a similarity on it
    add_similarity_lens(r, objects, set, o, id, strength);
  } else if (r.object_lens == "offset") { // objcli: the band of constant width around it
    set.add(L4::make_object_offset_lens(objects, {id},
                                        P::object_band_width(s.object_band_width)
                                            .object_core_margin(s.object_core_margin)
                                            .object_band(s.object_band)
                                            .object_band_axis_weights(s.object_band_axis_weights)
                                            .plateau_fraction(r.library.shape.plateau_fraction)),
            strength);
  } else {
    L4::Skeleton_lens_result sk = L4::make_skeleton_lens(objects, {id},
                                                         P::lens_margin(s.lens_margin)
                                                             .centre_skeleton(s.centre_skeleton)
                                                             .extend_skeleton(s.extend_skeleton));
    set.add(sk.lens, strength);
    o.statistics = sk.statistics;
  }
}

} // namespace lens4d
