// Prints a digest of the skeleton lens of one object, `skeleton_digest <labels> <id> <noise>`,
// or of the Mesh_3 mesh of the labelled volume, `skeleton_digest <labels> mesh <noise>`.
// `noise` (>= 0) first leaves a pattern of heap blocks allocated that depends on it, so that two
// runs with different values compute the skeleton on differently laid out heaps. The ctest
// segmentation_determinism (and segmentation_mesh_determinism) run it twice (noise 0 and 5, two
// processes) and require identical output (issue 4).
#include "skeleton_digest.h"

#include <CGAL_Lens4D/Error.h>

#include <cstdio>
#include <cstdlib>
#include <exception>
#include <memory>
#include <string>
#include <vector>

int main(int argc, char** argv) {
  if (argc != 4) {
    std::fprintf(stderr, "usage: %s <label volume> <label id> <heap noise>\n", argv[0]);
    return 2;
  }
  try {
    const CGAL::Lens4D::Volume_3 v = CGAL::Lens4D::read_volume(argv[1]);
    std::vector<std::unique_ptr<char[]>> noise = segmentation_test::heap_noise(std::atoi(argv[3]));
    if (std::string(argv[2]) == "mesh") {
      const CGAL::Lens4D::Labeled_tetrahedral_mesh m =
          CGAL::Lens4D::make_labeled_tetrahedral_mesh(v);
      std::printf("%s\n", segmentation_test::mesh_digest(m.mesh).c_str());
    } else {
      const CGAL::Lens4D::Skeleton_lens_result s =
          CGAL::Lens4D::make_skeleton_lens(v, {std::atoi(argv[2])});
      std::printf("%s\n", segmentation_test::skeleton_digest(s).c_str());
    }
  } catch (const std::exception& e) {
    std::fprintf(stderr, "%s\n", e.what());
    return 1;
  }
  return 0;
}
