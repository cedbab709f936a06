lens4d_program(magnify_grid magnify_grid.cpp)
if(CGAL_LENS4D_BUILD_TESTS)
  add_test(NAME example_magnify_grid COMMAND magnify_grid 12)
endif()
