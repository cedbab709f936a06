// lens4d magnify: the request checked against the data before any computation (issue 14): the
// mesh it asks for against the volume and the memory budget, the lenses against the mesh.
#ifndef LENS4D_MAGNIFY_CHECKS_H
#define LENS4D_MAGNIFY_CHECKS_H

#include "lens4d_options.h"

#include <CGAL_Lens4D/Lens_3.h>
#include <CGAL_Lens4D/Tetrahedral_mesh_3.h>
#include <CGAL_Lens4D/Volume_3.h>

namespace lens4d {

/// The mesh of the run against the volume and the budget, before it is made:
/// - grid: at most max(default resolution, voxels along the longest axis) vertices along that
///   axis, i.e. cells no smaller than a voxel (Usage_error, exit 2), and within --max-memory
///   (exit 1);
/// - mesh3: --mesh-size at least 4 voxel spacings (exit 2), and Mesh_3's estimated cell count
///   (`estimate_mesh_3_cells`) within --max-memory (exit 1);
/// - the lens radius (`radius_mm`; sphere lens) no smaller than one cell (exit 2), a warning when
///   it exceeds the volume's diagonal.
/// `labels` is the --labels volume (mesh3), `mesh_size` the Mesh_3 size in mm.
void check_mesh_request(const Magnify_request& r, const CGAL::Lens4D::Volume_3& volume,
                        const CGAL::Lens4D::Volume_3& labels, double mesh_size, double radius_mm);

/// Mesh_3's cell count for the --labels volume `labels` meshed at `mesh_size` mm (cell size,
/// facet size / 2, facet distance / 8, the background meshed too), estimated from the box volume
/// and the faces between voxels of different labels; fitted on liver.inr.gz (within 1% from 3.2
/// to 9.6 mm), 13% and 9% low on the 116 AAL labels at 12 and 8 mm (83 753 against 96 825,
/// 208 472 against 229 156 cells).
double estimate_mesh_3_cells(const CGAL::Lens4D::Volume_3& labels, double mesh_size);

/// The lenses against the grid mesh (not made yet): each lens must hold a grid vertex that is
/// free to move (not on the volume's fixed boundary), else it cannot magnify (Usage_error, exit
/// 2, naming the lens, the grid and the volume's extent); a warning when the sphere lens covers
/// the whole volume along an axis (the fixed boundary cuts it: it magnifies less).
void check_lenses_on_grid(const Magnify_request& r, const CGAL::Lens4D::Volume_3& volume,
                          const CGAL::Lens4D::Lens_set_3& lenses);

/// The lenses against the Mesh_3 mesh `mesh` (made, not yet magnified): each lens must hold a
/// vertex off the mesh's boundary (Usage_error, exit 2).
void check_lenses_on_mesh(const CGAL::Lens4D::Tetrahedral_mesh_3& mesh,
                          const CGAL::Lens4D::Lens_set_3& lenses);

} // namespace lens4d

#endif
