# Segmentation area of CGAL_Lens4D: object boundaries (Mesh_3), skeletons (mean curvature flow),
# skeleton lenses, Mesh_3 meshes of labelled volumes. Added to the CGAL_Lens4D target by the
# top-level CMakeLists.txt when this file exists.
#
# Compile time (DESIGN.md 4): every Mesh_3 call is in mesh_3.cpp and every skeleton call in
# skeleton.cpp; no public header includes their CGAL headers, so nothing else recompiles them.
target_sources(CGAL_Lens4D PRIVATE
  ${CMAKE_CURRENT_SOURCE_DIR}/mesh_3.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/skeleton.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/segmentation_checks.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/skeleton_lens.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/skeleton_centring.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/object_boundary.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/labeled_mesh.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/region_magnification.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/object_lens.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/object_lens_offset.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/object_lens_similarity.cpp
)
# The mean curvature flow's default sparse solver is Eigen's (CGAL_EIGEN3_ENABLED), and Eigen3
# is already a public dependency of CGAL_Lens4D.
set_property(SOURCE ${CMAKE_CURRENT_SOURCE_DIR}/skeleton.cpp
  APPEND PROPERTY COMPILE_DEFINITIONS CGAL_EIGEN3_ENABLED)
