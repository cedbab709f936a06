# The lens on surface-only triangle meshes (issue 12): OpenMesh file IO, the polycube cover,
# carrying the surface through the cover's deformation, surface measures and comparisons.
target_sources(CGAL_Lens4D PRIVATE surface_io.cpp surface_scan.cpp)
target_link_libraries(CGAL_Lens4D PUBLIC OpenMeshCore)
target_sources(CGAL_Lens4D PRIVATE polycube_cover.cpp surface_lens.cpp surface_measures.cpp)
target_sources(CGAL_Lens4D PRIVATE surface_pictures.cpp surface_comparison.cpp)
# Surface_mesh_deformation's default sparse solver is Eigen's (CGAL/config.h defines
# CGAL_EIGEN3_ENABLED when Eigen's headers are found).
# GCC 12 false positive inside OpenMesh's Property.hh (vector resize with a default value);
# GCC only: clang (the sanitized build) does not know the option and warns about it
if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
  set_property(SOURCE ${CMAKE_CURRENT_SOURCE_DIR}/surface_io.cpp TARGET_DIRECTORY CGAL_Lens4D
    APPEND PROPERTY COMPILE_OPTIONS -Wno-maybe-uninitialized)
endif()
