# Hostile command lines against the lens4d program (issue 14): one table, one executable.
# test_options_list.cpp: the one list of named parameters against --help, the manual's table
# and report.json (issue 10); it reads report.json with nlohmann-json (nlohmann-json3-dev).
find_package(nlohmann_json 3 REQUIRED)
# liver.inr.gz for the Mesh_3 budget row (also extracted by test/io and test/segmentation)
include(${PROJECT_SOURCE_DIR}/cmake/Lens4DDemoMeshes.cmake)
lens4d_extract_cgal_data(data/images/liver.inr.gz)
add_executable(test_hostile test_hostile.cpp test_hostile_mesh.cpp test_options_list.cpp
  test_object_options.cpp)
target_link_libraries(test_hostile PRIVATE CGAL_Lens4D::CGAL_Lens4D Boost::unit_test_framework
  nlohmann_json::nlohmann_json)
set(LENS4D_MRICRON_DIR "/usr/share/mricron/templates" CACHE PATH
  "Directory of ch2.nii.gz and aal.nii.gz (Debian package mricron-data)")
target_compile_definitions(test_hostile PRIVATE BOOST_TEST_DYN_LINK
  LENS4D_PROGRAM="$<TARGET_FILE:lens4d>" LENS4D_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  LENS4D_MRICRON_DIR="${LENS4D_MRICRON_DIR}"
  LENS4D_LIVER_PATH="${CMAKE_BINARY_DIR}/data/images/liver.inr.gz")
target_compile_options(test_hostile PRIVATE -Wall -Wextra)
add_dependencies(test_hostile lens4d)
add_test(NAME hostile COMMAND test_hostile --report_level=short --run_test=!options_list)
add_test(NAME options_list COMMAND test_hostile --report_level=short --run_test=options_list)
# One working directory each: both spawn lens4d with the same scratch names (child.err, rows/...),
# so under `ctest -j` they would read each other's output.
file(MAKE_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}/hostile ${CMAKE_CURRENT_BINARY_DIR}/options_list)
set_tests_properties(hostile PROPERTIES WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}/hostile
  TIMEOUT 120)
set_tests_properties(options_list PROPERTIES
  WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}/options_list TIMEOUT 120)
