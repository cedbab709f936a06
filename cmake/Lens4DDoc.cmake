# The reference manual (doc/Doxyfile): target `doc` builds it into <build>/doc/html, and the
# ctest `doc_build` builds it with every doxygen warning an error (an undocumented public
# entity, a broken reference, a missing image or example all fail the test).
find_package(Doxygen QUIET)
if(NOT DOXYGEN_FOUND)
  message(STATUS "doxygen not found: no `doc` target, no doc_build test (apt-get install doxygen)")
  return()
endif()
set(lens4d_doc_command ${CMAKE_COMMAND} -DDOXYGEN=${DOXYGEN_EXECUTABLE}
    -DSOURCE_DIR=${CMAKE_CURRENT_SOURCE_DIR} -P ${CMAKE_CURRENT_SOURCE_DIR}/cmake/run_doxygen.cmake)
add_custom_target(doc
  COMMAND ${lens4d_doc_command} -DOUTPUT_DIR=${CMAKE_BINARY_DIR}/doc
  WORKING_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR}
  COMMENT "Reference manual: ${CMAKE_BINARY_DIR}/doc/html/index.html" VERBATIM)
if(CGAL_LENS4D_BUILD_TESTS)
  # Its own output folder, so that the test and the target do not race.
  add_test(NAME doc_build COMMAND ${CMAKE_COMMAND} -DDOXYGEN=${DOXYGEN_EXECUTABLE}
           -DSOURCE_DIR=${CMAKE_CURRENT_SOURCE_DIR} -DOUTPUT_DIR=${CMAKE_BINARY_DIR}/doc_test
           -P ${CMAKE_CURRENT_SOURCE_DIR}/cmake/run_doxygen.cmake)
endif()
