lens4d_program(magnify_grid magnify_grid.cpp)
if(CGAL_LENS4D_BUILD_TESTS)
  add_test(NAME example_magnify_grid COMMAND magnify_grid 12)
endif()
lens4d_program(skeleton_lens_hippocampus skeleton_lens_hippocampus.cpp)
lens4d_program(liver_mesh3_skeleton_lens liver_mesh3_skeleton_lens.cpp)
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
