# Tests that pin each measurement to an independent value (issue 15): the distortion figures on
# known affine maps, inverted-cell counts, the flattening's stopping rule, region statistics, the
# lens4d program's reported zoom against a zoom measured from its output files, and the checks
# of the readers and writers that the mutation check (scripts/mutation-check.sh) found untested.
# One executable, test_measurements.
find_package(Boost REQUIRED COMPONENTS unit_test_framework)
add_executable(test_measurements
  test_measurements_main.cpp
  test_distortion_values.cpp
  test_flattening_stop.cpp
  test_checks_and_files.cpp
  test_program_zoom.cpp
  test_profiles.cpp)
target_link_libraries(test_measurements PRIVATE CGAL_Lens4D::CGAL_Lens4D Boost::unit_test_framework)
target_compile_definitions(test_measurements PRIVATE BOOST_TEST_DYN_LINK
  LENS4D_PROGRAM="$<TARGET_FILE:lens4d>"
  LENS4D_MEASUREMENTS_OUTPUT_DIR="${CMAKE_CURRENT_BINARY_DIR}/output")
target_compile_options(test_measurements PRIVATE -Wall -Wextra)
add_dependencies(test_measurements lens4d)
add_test(NAME measurements COMMAND test_measurements --report_level=short)
set_tests_properties(measurements PROPERTIES WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
