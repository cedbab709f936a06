# The reference manual (doc/Doxyfile): target `doc` builds it into <build>/doc/html, and the
# ctest `doc_build` builds it with every doxygen warning an error (an undocumented public
# entity, a broken reference, a missing image or example all fail the test).
find_package(Doxygen QUIET)
if(NOT DOXYGEN_FOUND)
  message(STATUS "doxygen not found: no `doc` target, no doc_build test (apt-get install doxygen)")
  return()
endif()
function(lens4d_doc_command out_var output_dir)
  set(${out_var} ${CMAKE_COMMAND} -DDOXYGEN=${DOXYGEN_EXECUTABLE}
      -DSOURCE_DIR=${CMAKE_CURRENT_SOURCE_DIR} -DOUTPUT_DIR=${output_dir}
      -P ${CMAKE_CURRENT_SOURCE_DIR}/cmake/run_doxygen.cmake PARENT_SCOPE)
endfunction()
lens4d_doc_command(lens4d_doc ${CMAKE_BINARY_DIR}/doc)
add_custom_target(doc COMMAND ${lens4d_doc} WORKING_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR}
  COMMENT "Reference manual: ${CMAKE_BINARY_DIR}/doc/html/index.html" VERBATIM)
if(CGAL_LENS4D_BUILD_TESTS)
  # Its own output folder, so that the test and the target do not race.
  lens4d_doc_command(lens4d_doc_test ${CMAKE_BINARY_DIR}/doc_test)
  add_test(NAME doc_build COMMAND ${lens4d_doc_test})
endif()
