// lens4d magnify: the lens of one object of --lens-labels (--object-lens skeleton, gauge, shape,
// offset or similarity).
#ifndef LENS4D_OBJECTS_H
#define LENS4D_OBJECTS_H

#include "lens4d_options.h"

#include <CGAL_Lens4D/IO/report.h>
#include <CGAL_Lens4D/Lens_3.h>
#include <CGAL_Lens4D/Volume_3.h>

namespace lens4d {

/// Adds to `set` the lens of object `id` of the --lens-labels volume `objects` (on the input's
/// grid), of the kind `r.object_lens`, at `strength`, and fills its report `o` (kind-specific
/// fields). Throws Usage_error for a kind that needs another profile.
void add_object_lens(const Magnify_request& r, const CGAL::Lens4D::Volume_3& objects, int id,
                     double strength, CGAL::Lens4D::Lens_set_3& set,
                     CGAL::Lens4D::Object_lens_report& o);

} // namespace lens4d

#endif
