find_package(Boost REQUIRED COMPONENTS unit_test_framework)
include_directories(${CMAKE_CURRENT_SOURCE_DIR}) # test/common/
# White-box tests of implementation-only headers (src/internal/, not installed).
include_directories(${PROJECT_SOURCE_DIR}/src)
# One executable per area (never one per test case): compile time is the scarce resource.
add_executable(test_core test_main.cpp test_mesh.cpp test_weights.cpp test_pipeline.cpp test_parameters.cpp test_target_zoom.cpp test_comparison.cpp test_precomputation.cpp test_refinement.cpp
  test_slice.cpp)
target_link_libraries(test_core PRIVATE CGAL_Lens4D::CGAL_Lens4D Boost::unit_test_framework)
target_compile_definitions(test_core PRIVATE BOOST_TEST_DYN_LINK)
target_compile_options(test_core PRIVATE -Wall -Wextra)
add_test(NAME core COMMAND test_core --log_level=test_suite --report_level=short)

foreach(area io mesh_io pictures volume segmentation surface interop solid measurements hostile ${CGAL_LENS4D_EXTRA_AREAS})
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${area}/CMakeLists.txt AND NOT area IN_LIST CGAL_LENS4D_SKIP_AREAS AND NOT area IN_LIST CGAL_LENS4D_SKIP_TEST_AREAS)
    add_subdirectory(${area})
  endif()
endforeach()

# The benchmark programs run in a reduced mode so that they cannot rot.
if(TARGET bench_core)
  add_test(NAME bench_core_quick COMMAND bench_core --quick)
endif()
if(TARGET bench_compare)
  add_test(NAME bench_compare_quick COMMAND bench_compare --quick)
endif()
if(TARGET bench_refinement) # issue 13: refinement of stretched cells
  add_test(NAME bench_refinement_quick COMMAND bench_refinement --quick)
endif()
if(TARGET bench_distortion_bar)
  add_test(NAME bench_distortion_bar_quick COMMAND bench_distortion_bar --quick)
endif()
if(TARGET bench_interactive)
  add_test(NAME bench_interactive_quick COMMAND bench_interactive --quick)
endif()
if(TARGET bench_volume)
  add_test(NAME bench_volume_quick COMMAND bench_volume --quick)
endif()
if(TARGET bench_solid)
  add_test(NAME bench_solid_quick COMMAND bench_solid --quick)
endif()
