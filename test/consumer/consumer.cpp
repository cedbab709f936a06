// Built against an installed CGAL_Lens4D: one small magnification, checked.
#include <CGAL_Lens4D/grid_tetrahedralization.h>
#include <CGAL_Lens4D/magnify.h>

#include <cstdio>

int main() {
  namespace L4 = CGAL::Lens4D;
  const L4::Tetrahedral_mesh_3 m = L4::make_grid_tetrahedral_mesh({0, 0, 0}, {1, 1, 1}, 10, 10, 10);
  const L4::Magnification_result r = L4::magnify(m, L4::Sphere_lens_3({0.5, 0.5, 0.5}, 0.3));
  const bool ok = r.centre_magnification() > 1.2 && r.distortion.inverted_in_output == 0;
  std::printf("consumer of the installed CGAL_Lens4D: centre magnification %.3f -> %s\n",
              r.centre_magnification(), ok ? "ok" : "FAILED");
  return ok ? 0 : 1;
}
