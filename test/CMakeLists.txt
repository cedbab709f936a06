find_package(Boost REQUIRED COMPONENTS unit_test_framework)
# One executable per area (never one per test case): compile time is the scarce resource.
add_executable(test_core test_main.cpp test_mesh.cpp test_weights.cpp test_pipeline.cpp test_parameters.cpp)
target_link_libraries(test_core PRIVATE CGAL_Lens4D::CGAL_Lens4D Boost::unit_test_framework)
target_compile_definitions(test_core PRIVATE BOOST_TEST_DYN_LINK)
target_compile_options(test_core PRIVATE -Wall -Wextra)
add_test(NAME core COMMAND test_core --log_level=test_suite --report_level=short)

foreach(area io)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${area}/CMakeLists.txt)
    add_subdirectory(${area})
  endif()
endforeach()
