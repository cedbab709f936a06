# cmake -DDOXYGEN=doxygen -DSOURCE_DIR=<repo> -DOUTPUT_DIR=<dir> -P run_doxygen.cmake
# Runs doxygen on doc/Doxyfile (paths relative to the repository root) with the output in
# OUTPUT_DIR, and fails when doxygen reports any warning (WARN_AS_ERROR = FAIL_ON_WARNINGS,
# and the warning log must be empty), printing every warning.
foreach(v DOXYGEN SOURCE_DIR OUTPUT_DIR)
  if(NOT DEFINED ${v})
    message(FATAL_ERROR "run_doxygen.cmake: -D${v}=... is required")
  endif()
endforeach()
file(REMOVE_RECURSE ${OUTPUT_DIR}/html)
file(MAKE_DIRECTORY ${OUTPUT_DIR})
set(log ${OUTPUT_DIR}/warnings.log)
file(WRITE ${OUTPUT_DIR}/Doxyfile.build
  "@INCLUDE = ${SOURCE_DIR}/doc/Doxyfile\n"
  "OUTPUT_DIRECTORY = \"${OUTPUT_DIR}\"\n"
  "WARN_AS_ERROR = FAIL_ON_WARNINGS\n"
  "WARN_LOGFILE = \"${log}\"\n")
string(TIMESTAMP t0 "%s")
execute_process(COMMAND ${DOXYGEN} ${OUTPUT_DIR}/Doxyfile.build
                WORKING_DIRECTORY ${SOURCE_DIR} RESULT_VARIABLE rc)
string(TIMESTAMP t1 "%s")
math(EXPR seconds "${t1} - ${t0}")
set(warnings "")
if(EXISTS ${log})
  file(READ ${log} warnings)
endif()
if(NOT rc EQUAL 0 OR NOT warnings STREQUAL "")
  message("${warnings}")
  message(FATAL_ERROR "doxygen failed (exit ${rc}) or warned: see the lines above (${log})")
endif()
message(STATUS "manual built in ${seconds} s: ${OUTPUT_DIR}/html/index.html")
