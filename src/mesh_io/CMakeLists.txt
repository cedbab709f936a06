# Mesh I/O area of CGAL_Lens4D: Medit .mesh (read, write), VTK XML .vtu (write), JSON reports
# (header-only IO/json_writer.h). Standard library only: no further dependency.
# Added to the CGAL_Lens4D target by the top-level CMakeLists.txt when listed in
# CGAL_LENS4D_EXTRA_AREAS.
target_sources(CGAL_Lens4D PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/mesh_io.cpp)
