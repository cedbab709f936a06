# Extracts closed surfaces of CGAL's demo data (Debian package libcgal-demo) into
# ${CMAKE_BINARY_DIR}/data/meshes at configure time; LENS4D_DEMO_MESH_DIR names the folder.
set(LENS4D_CGAL_DATA_ARCHIVE "/usr/share/doc/libcgal-dev/data.tar.gz" CACHE FILEPATH
  "CGAL's data archive (Debian package libcgal-demo)")
set(LENS4D_DEMO_MESH_DIR ${CMAKE_BINARY_DIR}/data/meshes)
# members of the archive (data/images/liver.inr.gz, ...) into ${CMAKE_BINARY_DIR}/MEMBER
function(lens4d_extract_cgal_data)
  foreach(member ${ARGN})
    if(NOT EXISTS ${CMAKE_BINARY_DIR}/${member} AND EXISTS ${LENS4D_CGAL_DATA_ARCHIVE})
      execute_process(COMMAND ${CMAKE_COMMAND} -E tar xzf ${LENS4D_CGAL_DATA_ARCHIVE} ${member}
        WORKING_DIRECTORY ${CMAKE_BINARY_DIR})
    endif()
  endforeach()
endfunction()
function(lens4d_extract_demo_meshes)
  foreach(name ${ARGN})
    lens4d_extract_cgal_data(data/meshes/${name}.off)
  endforeach()
endfunction()
