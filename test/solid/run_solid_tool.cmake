# Runs `lens4d solid` (issue 11): the default watermelon writes every output; a usage error exits
# with 2, a bad surface with 1, and neither writes anything.
# -DPROGRAM=lens4d -DDIR=scratch folder -DOPEN=an open surface
file(REMOVE_RECURSE ${DIR})
execute_process(COMMAND ${PROGRAM} solid -q -o ${DIR}/melon RESULT_VARIABLE rc OUTPUT_VARIABLE out)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "lens4d solid: exit ${rc}: ${out}")
endif()
message(STATUS "${out}")
foreach(f deformed.mesh deformed.sol deformed.vtu deformed.node deformed.ele report.json cuts.png)
  if(NOT EXISTS ${DIR}/melon/${f})
    message(FATAL_ERROR "lens4d solid did not write ${f}")
  endif()
endforeach()
if(NOT out MATCHES "inverted 0")
  message(FATAL_ERROR "lens4d solid: inverted cells: ${out}")
endif()
execute_process(COMMAND ${PROGRAM} solid --mesher nonsense -o ${DIR}/usage RESULT_VARIABLE rc
  ERROR_VARIABLE err)
if(NOT rc EQUAL 2 OR EXISTS ${DIR}/usage)
  message(FATAL_ERROR "a usage error gave exit ${rc} (expected 2): ${err}")
endif()
execute_process(COMMAND ${PROGRAM} solid ${OPEN} -o ${DIR}/open RESULT_VARIABLE rc ERROR_VARIABLE err)
if(NOT rc EQUAL 1 OR EXISTS ${DIR}/open OR NOT err MATCHES "one triangle only")
  message(FATAL_ERROR "an open surface gave exit ${rc} (expected 1): ${err}")
endif()
execute_process(COMMAND ${PROGRAM} solid --centre 100,100,100 -o ${DIR}/outside
  RESULT_VARIABLE rc ERROR_VARIABLE err)
if(NOT rc EQUAL 2 OR EXISTS ${DIR}/outside OR NOT err MATCHES "outside the solid model")
  message(FATAL_ERROR "a lens outside the model gave exit ${rc} (expected 2): ${err}")
endif()
# A tetrahedral INPUT with its texture coordinates (issue 11 item 3): the melon's output magnified
# again, its phi read from deformed.sol and carried through; the fixed surface keeps its phi.
execute_process(COMMAND ${PROGRAM} solid ${DIR}/melon/deformed.mesh
  --texture-coordinates ${DIR}/melon/deformed.sol -q -o ${DIR}/chain
  RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT rc EQUAL 0 OR NOT out MATCHES "inverted 0" OR NOT out MATCHES "none \\(tetrahedral input\\)")
  message(FATAL_ERROR "a tetrahedral input with texture coordinates: exit ${rc}: ${out} ${err}")
endif()
file(READ ${DIR}/chain/report.json report)
if(NOT report MATCHES "\"texture_coordinates\": *\"[^\"]*melon/deformed.sol\"")
  message(FATAL_ERROR "the report does not name the texture coordinates: ${report}")
endif()
file(READ ${DIR}/melon/deformed.sol sol1)
file(READ ${DIR}/chain/deformed.sol sol2)
if(sol1 STREQUAL sol2)
  message(FATAL_ERROR "the second magnification left the texture coordinates unchanged")
endif()
execute_process(COMMAND ${PROGRAM} solid --texture-coordinates ${DIR}/melon/deformed.sol
  -o ${DIR}/tc_surface RESULT_VARIABLE rc ERROR_VARIABLE err)
if(NOT rc EQUAL 2 OR EXISTS ${DIR}/tc_surface OR NOT err MATCHES "needs a tetrahedral INPUT")
  message(FATAL_ERROR "--texture-coordinates with a surface gave exit ${rc}: ${err}")
endif()
file(WRITE ${DIR}/three.sol "MeshVersionFormatted 2\nDimension 3\nSolAtVertices\n3\n1 2\n0 0 0\n1 0 0\n0 1 0\nEnd\n")
execute_process(COMMAND ${PROGRAM} solid ${DIR}/melon/deformed.mesh --texture-coordinates
  ${DIR}/three.sol -o ${DIR}/tc_count RESULT_VARIABLE rc ERROR_VARIABLE err)
if(NOT rc EQUAL 1 OR EXISTS ${DIR}/tc_count OR NOT err MATCHES "has 3 texture coordinates but")
  message(FATAL_ERROR "a .sol of the wrong size gave exit ${rc}: ${err}")
endif()
# A volume file as the texture (--texture FILE), placed in the model's box.
if(EXISTS "${VOLUME}")
  execute_process(COMMAND ${PROGRAM} solid ${DIR}/melon/deformed.mesh --texture ${VOLUME} -q
    -o ${DIR}/volume_texture RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
  if(NOT rc EQUAL 0 OR NOT out MATCHES "\\(volume" OR NOT EXISTS ${DIR}/volume_texture/cuts.png)
    message(FATAL_ERROR "--texture ${VOLUME}: exit ${rc}: ${out} ${err}")
  endif()
endif()
