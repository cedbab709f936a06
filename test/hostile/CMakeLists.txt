# Hostile command lines against the lens4d program (issue 14): one table, one executable.
add_executable(test_hostile test_hostile.cpp)
target_link_libraries(test_hostile PRIVATE CGAL_Lens4D::CGAL_Lens4D Boost::unit_test_framework)
target_compile_definitions(test_hostile PRIVATE BOOST_TEST_DYN_LINK
  LENS4D_PROGRAM="$<TARGET_FILE:lens4d>")
target_compile_options(test_hostile PRIVATE -Wall -Wextra)
add_dependencies(test_hostile lens4d)
add_test(NAME hostile COMMAND test_hostile --report_level=short)
set_tests_properties(hostile PROPERTIES WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR} TIMEOUT 120)
