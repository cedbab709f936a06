# ctest helper: runs `PROGRAM VOLUME LABEL <noise>` for NOISE_A then NOISE_B, in two processes,
# and fails unless both succeed with identical standard output.
foreach(noise ${NOISE_A} ${NOISE_B})
  execute_process(COMMAND ${PROGRAM} ${VOLUME} ${LABEL} ${noise} RESULT_VARIABLE rc
                  OUTPUT_VARIABLE out ERROR_VARIABLE err)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "${PROGRAM} ${VOLUME} ${LABEL} ${noise} failed (${rc}): ${err}")
  endif()
  message(STATUS "heap noise ${noise}: ${out}")
  list(APPEND outs "${out}")
endforeach()
list(GET outs 0 a)
list(GET outs 1 b)
if(NOT a STREQUAL b)
  message(FATAL_ERROR "the two runs differ:\n  ${a}  ${b}")
endif()
