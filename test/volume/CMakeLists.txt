# Tests of the lens on volumes and of the lens4d program: one executable, test_volume.
set(LENS4D_MRICRON_DIR "/usr/share/mricron/templates" CACHE PATH
  "Directory of ch2.nii.gz and aal.nii.gz (Debian package mricron-data)")
add_executable(test_volume test_volume_main.cpp test_volume_lens.cpp test_lens4d_program.cpp
  test_deformation_io.cpp test_lens4d_compare.cpp test_resampling_reference.cpp
  test_field_views.cpp)
target_link_libraries(test_volume PRIVATE CGAL_Lens4D::CGAL_Lens4D Boost::unit_test_framework)
target_compile_definitions(test_volume PRIVATE BOOST_TEST_DYN_LINK
  LENS4D_MRICRON_DIR="${LENS4D_MRICRON_DIR}"
  LENS4D_PROGRAM="$<TARGET_FILE:lens4d>")
target_compile_options(test_volume PRIVATE -Wall -Wextra)
add_dependencies(test_volume lens4d)
add_test(NAME volume COMMAND test_volume --report_level=short)
set_tests_properties(volume PROPERTIES WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
# lens4d magnify --compare: its own entry (each entry < 60 s; the suite is disabled in `volume`)
add_test(NAME volume_compare COMMAND test_volume --report_level=short --run_test=lens4d_compare)
# its own working directory, so that `ctest -j` never lets the two entries share scratch files
file(MAKE_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}/compare)
set_tests_properties(volume_compare PROPERTIES
  WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}/compare)
# the program tests read report.json with nlohmann-json (Debian nlohmann-json3-dev)
find_package(nlohmann_json 3 REQUIRED)
target_link_libraries(test_volume PRIVATE nlohmann_json::nlohmann_json)
