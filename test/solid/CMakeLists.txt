# Tests of the solid area (issue 11): closed surfaces meshed by TetGen and Mesh_3, solid
# textures, outputs. One executable, test_solid.
find_package(Boost REQUIRED COMPONENTS unit_test_framework)
include(${PROJECT_SOURCE_DIR}/cmake/Lens4DDemoMeshes.cmake)
lens4d_extract_demo_meshes(sphere ellipsoid elephant)
add_executable(test_solid test_solid_main.cpp test_solid_mesh.cpp test_solid_texture.cpp
  test_solid_texture_coordinates.cpp)
target_link_libraries(test_solid PRIVATE CGAL_Lens4D::CGAL_Lens4D Boost::unit_test_framework)
target_compile_definitions(test_solid PRIVATE BOOST_TEST_DYN_LINK
  LENS4D_SOLID_MESH_DIR="${LENS4D_DEMO_MESH_DIR}"
  LENS4D_SOLID_SCRATCH="${CMAKE_CURRENT_BINARY_DIR}/scratch")
target_compile_options(test_solid PRIVATE -Wall -Wextra)
add_test(NAME solid COMMAND test_solid --report_level=short)
# The lens4d solid subcommand: outputs, exit codes, nothing written on errors.
if(TARGET lens4d)
  file(WRITE ${CMAKE_CURRENT_BINARY_DIR}/open.off "OFF\n4 3 0\n0 0 0\n1 0 0\n0 1 0\n0 0 1\n3 0 2 1\n3 0 1 3\n3 0 3 2\n")
  add_test(NAME solid_tool COMMAND ${CMAKE_COMMAND} -DPROGRAM=$<TARGET_FILE:lens4d>
    -DDIR=${CMAKE_CURRENT_BINARY_DIR}/tool -DOPEN=${CMAKE_CURRENT_BINARY_DIR}/open.off
    -DVOLUME=${LENS4D_MRICRON_DIR}/ch2.nii.gz
    -P ${CMAKE_CURRENT_SOURCE_DIR}/run_solid_tool.cmake)
endif()
