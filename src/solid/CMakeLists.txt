# Solid area of CGAL_Lens4D (issue 11): closed surfaces meshed by TetGen or Mesh_3, solid
# textures, outputs of solid models. Added to the CGAL_Lens4D target by the top-level
# CMakeLists.txt. Mesh_3 and TetGen each stay in one translation unit (compile time, licence).
target_sources(CGAL_Lens4D PRIVATE surface.cpp solid_mesh.cpp mesh_3.cpp solid_texture.cpp
  seed_tracking.cpp texture_composition.cpp solid_io.cpp)
if(CGAL_LENS4D_WITH_TETGEN)
  find_path(LENS4D_TETGEN_INCLUDE_DIR tetgen.h)
  find_library(LENS4D_TETGEN_LIBRARY tet)
  if(NOT LENS4D_TETGEN_INCLUDE_DIR OR NOT LENS4D_TETGEN_LIBRARY)
    message(FATAL_ERROR "CGAL_LENS4D_WITH_TETGEN: tetgen.h / libtet not found "
      "(Debian package libtet1.5-dev), or configure with -DCGAL_LENS4D_WITH_TETGEN=OFF")
  endif()
  target_sources(CGAL_Lens4D PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/tetgen.cpp)
  if(NOT LENS4D_TETGEN_INCLUDE_DIR STREQUAL "/usr/include") # -I/usr/include breaks #include_next
    target_include_directories(CGAL_Lens4D PRIVATE ${LENS4D_TETGEN_INCLUDE_DIR})
  endif()
  set_property(SOURCE ${CMAKE_CURRENT_SOURCE_DIR}/solid_mesh.cpp TARGET_DIRECTORY CGAL_Lens4D
    APPEND PROPERTY COMPILE_DEFINITIONS CGAL_LENS4D_WITH_TETGEN)
  target_link_libraries(CGAL_Lens4D PUBLIC ${LENS4D_TETGEN_LIBRARY})
endif()
