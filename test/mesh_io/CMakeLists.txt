# Tests of the mesh I/O area (Medit .mesh, .vtu, atomic files): one executable.
# Scratch files go to ${CMAKE_CURRENT_BINARY_DIR}/output, one subdirectory per test case.
find_package(Boost REQUIRED COMPONENTS unit_test_framework)

add_executable(test_mesh_io
  test_mesh_io_main.cpp
  test_atomic_file.cpp
  test_medit.cpp
  test_vtu.cpp)
target_link_libraries(test_mesh_io PRIVATE CGAL_Lens4D::CGAL_Lens4D Boost::unit_test_framework)
target_compile_definitions(test_mesh_io PRIVATE BOOST_TEST_DYN_LINK
  LENS4D_MESH_IO_OUTPUT_DIR="${CMAKE_CURRENT_BINARY_DIR}/output")
target_compile_options(test_mesh_io PRIVATE -Wall -Wextra)
add_test(NAME mesh_io COMMAND test_mesh_io --report_level=short)
