# Extracts closed surfaces of CGAL's demo data (Debian package libcgal-demo) into
# ${CMAKE_BINARY_DIR}/data/meshes at configure time; LENS4D_DEMO_MESH_DIR names the folder.
set(LENS4D_CGAL_DATA_ARCHIVE "/usr/share/doc/libcgal-dev/data.tar.gz" CACHE FILEPATH
  "CGAL's data archive (Debian package libcgal-demo)")
set(LENS4D_DEMO_MESH_DIR ${CMAKE_BINARY_DIR}/data/meshes)
function(lens4d_extract_demo_meshes)
  foreach(name ${ARGN})
    if(NOT EXISTS ${LENS4D_DEMO_MESH_DIR}/${name}.off AND EXISTS ${LENS4D_CGAL_DATA_ARCHIVE})
      execute_process(COMMAND ${CMAKE_COMMAND} -E tar xzf ${LENS4D_CGAL_DATA_ARCHIVE}
        data/meshes/${name}.off WORKING_DIRECTORY ${CMAKE_BINARY_DIR})
    endif()
  endforeach()
endfunction()
