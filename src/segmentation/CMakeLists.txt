# Segmentation area of CGAL_Lens4D: object boundaries (Mesh_3), skeletons (mean curvature flow),
# skeleton lenses, Mesh_3 meshes of labelled volumes. Added to the CGAL_Lens4D target by the
# top-level CMakeLists.txt when this file exists.
#
# Compile time (DESIGN.md 4): every Mesh_3 call is in mesh_3.cpp and every skeleton call in
# skeleton.cpp; no public header includes their CGAL headers, so nothing else recompiles them.
target_sources(CGAL_Lens4D PRIVATE mesh_3.cpp skeleton.cpp segmentation_checks.cpp skeleton_lens.cpp
  skeleton_centring.cpp object_boundary.cpp labeled_mesh.cpp region_magnification.cpp
  object_lens.cpp object_lens_offset.cpp object_lens_similarity.cpp)
