# The lens on volumes: volume meshes, deformations, resampling (needs the io area).
target_sources(CGAL_Lens4D PRIVATE
  ${CMAKE_CURRENT_SOURCE_DIR}/volume_mesh.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/deformation.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/deformation_binary.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/resampling.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/deformed_views.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/grid_transfer.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/volume_lens.cpp)
