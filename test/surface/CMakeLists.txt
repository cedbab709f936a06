# Tests of the surface area (issue 12): OpenMesh IO, polycube cover, the lens on surfaces.
find_package(Boost REQUIRED COMPONENTS unit_test_framework)
set(LENS4D_CGAL_DATA_ARCHIVE "/usr/share/doc/libcgal-dev/data.tar.gz" CACHE FILEPATH
  "CGAL's data archive (Debian package libcgal-demo)")
set(LENS4D_SURFACE_MESHES man.off sphere.off armadillo.off elephant.off)
foreach(m ${LENS4D_SURFACE_MESHES})
  if(NOT EXISTS ${CMAKE_BINARY_DIR}/data/meshes/${m} AND EXISTS ${LENS4D_CGAL_DATA_ARCHIVE})
    execute_process(COMMAND ${CMAKE_COMMAND} -E tar xzf ${LENS4D_CGAL_DATA_ARCHIVE}
      data/meshes/${m} WORKING_DIRECTORY ${CMAKE_BINARY_DIR})
  endif()
endforeach()
add_executable(test_surface test_surface.cpp)
target_include_directories(test_surface PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/../common)
target_link_libraries(test_surface PRIVATE CGAL_Lens4D::CGAL_Lens4D Boost::unit_test_framework)
target_compile_definitions(test_surface PRIVATE BOOST_TEST_DYN_LINK
  LENS4D_MESH_DIR="${CMAKE_BINARY_DIR}/data/meshes")
target_compile_options(test_surface PRIVATE -Wall -Wextra)
add_test(NAME surface COMMAND test_surface --report_level=short)
set_tests_properties(surface PROPERTIES WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
