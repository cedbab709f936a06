lens4d_program(magnify_grid magnify_grid.cpp)
if(CGAL_LENS4D_BUILD_TESTS)
  add_test(NAME example_magnify_grid COMMAND magnify_grid 12)
endif()
lens4d_program(skeleton_lens_hippocampus skeleton_lens_hippocampus.cpp)
lens4d_program(liver_mesh3_skeleton_lens liver_mesh3_skeleton_lens.cpp)
if(CGAL_LENS4D_BUILD_TESTS)
  # cliwork2 (issue 10 item 1): the skeleton-lens examples on mricron-data's AAL/ch2, on the
  # liver of CGAL's data (extracted below); each exits non-zero when its checks fail
  add_test(NAME example_skeleton_lens_hippocampus COMMAND skeleton_lens_hippocampus
    /usr/share/mricron/templates/aal.nii.gz /usr/share/mricron/templates/ch2.nii.gz 37 1.5 plateau 40)
  add_test(NAME example_liver_mesh3_skeleton_lens COMMAND liver_mesh3_skeleton_lens
    data/images/liver.inr.gz ${CMAKE_CURRENT_BINARY_DIR}/liver_magnified.inr.gz
    WORKING_DIRECTORY ${CMAKE_BINARY_DIR})
endif()
# A segmented object magnified as a scaled copy of itself (the similarity object lens), on
# mricron-data's AAL/ch2; exits non-zero when its checks fail
lens4d_program(object_similarity_hippocampus object_similarity_hippocampus.cpp)
if(CGAL_LENS4D_BUILD_TESTS)
  add_test(NAME example_object_similarity_hippocampus COMMAND object_similarity_hippocampus
    /usr/share/mricron/templates/aal.nii.gz /usr/share/mricron/templates/ch2.nii.gz 37 2
    ${CMAKE_CURRENT_BINARY_DIR}/hippocampus_similarity.nii.gz)
endif()
lens4d_program(lens_flipbook lens_flipbook.cpp)
if(CGAL_LENS4D_BUILD_TESTS)
  add_test(NAME example_lens_flipbook COMMAND lens_flipbook ${CMAKE_CURRENT_BINARY_DIR}/flipbook 3
           /usr/share/mricron/templates/ch2.nii.gz 20)
endif()
# The polycube lens on surface-only meshes (issue 12); the meshes are extracted by test/surface
lens4d_program(surface_man_head surface_man_head.cpp)
lens4d_program(surface_armadillo_point surface_armadillo_point.cpp)
if(CGAL_LENS4D_BUILD_TESTS)
  add_test(NAME example_surface_man_head COMMAND surface_man_head
    ${CMAKE_BINARY_DIR}/data/meshes/man.off ${CMAKE_CURRENT_BINARY_DIR}/man_head_magnified.off)
  add_test(NAME example_surface_armadillo_point COMMAND surface_armadillo_point
    ${CMAKE_BINARY_DIR}/data/meshes/armadillo.off ${CMAKE_CURRENT_BINARY_DIR}/armadillo_magnified.off)
endif()

# Interop examples (include/CGAL_Lens4D/interop/): C3T3, Surface_mesh, OpenMesh, Eigen V/T, on
# CGAL's own data (Debian package libcgal-demo), extracted into the build tree.
set(LENS4D_EXAMPLES_CGAL_DATA_ARCHIVE "/usr/share/doc/libcgal-dev/data.tar.gz" CACHE FILEPATH
  "CGAL's data archive (Debian package libcgal-demo)")
set(lens4d_example_data data/images/liver.inr.gz data/meshes/elephant.off data/meshes/cube_quad.off)
set(lens4d_example_missing)
foreach(f ${lens4d_example_data})
  if(NOT EXISTS ${CMAKE_BINARY_DIR}/${f})
    list(APPEND lens4d_example_missing ${f})
  endif()
endforeach()
if(lens4d_example_missing AND EXISTS ${LENS4D_EXAMPLES_CGAL_DATA_ARCHIVE})
  execute_process(COMMAND ${CMAKE_COMMAND} -E tar xzf ${LENS4D_EXAMPLES_CGAL_DATA_ARCHIVE}
    ${lens4d_example_missing} WORKING_DIRECTORY ${CMAKE_BINARY_DIR})
endif()
lens4d_program(interop_c3t3 interop_c3t3.cpp)
lens4d_program(interop_surface_mesh interop_surface_mesh.cpp)
lens4d_program(interop_openmesh interop_openmesh.cpp)
lens4d_program(interop_eigen interop_eigen.cpp)
# OpenMesh's VectorT leaves its coordinates uninitialised by design (see test/interop)
set_source_files_properties(interop_openmesh.cpp PROPERTIES COMPILE_OPTIONS -Wno-maybe-uninitialized)
if(CGAL_LENS4D_BUILD_TESTS)
  foreach(ex interop_c3t3 interop_surface_mesh interop_openmesh)
    add_test(NAME example_${ex} COMMAND ${ex} WORKING_DIRECTORY ${CMAKE_BINARY_DIR})
  endforeach()
  add_test(NAME example_interop_openmesh_quads COMMAND interop_openmesh data/meshes/cube_quad.off
    WORKING_DIRECTORY ${CMAKE_BINARY_DIR})
  add_test(NAME example_interop_eigen COMMAND interop_eigen 10)
endif()
# Solid textured models (issue 11), on ellipsoid.off of CGAL's demo data.
include(${PROJECT_SOURCE_DIR}/cmake/Lens4DDemoMeshes.cmake)
lens4d_extract_demo_meshes(ellipsoid)
foreach(example solid_watermelon solid_kiwi)
  lens4d_program(${example} ${example}.cpp)
  target_compile_definitions(${example} PRIVATE LENS4D_DEMO_MESH_DIR="${LENS4D_DEMO_MESH_DIR}")
  if(CGAL_LENS4D_BUILD_TESTS)
    add_test(NAME example_${example} COMMAND ${example} ${LENS4D_DEMO_MESH_DIR}/ellipsoid.off
      ${CMAKE_CURRENT_BINARY_DIR}/${example}.png)
  endif()
endforeach()
