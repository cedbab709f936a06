# Mesh I/O area of CGAL_Lens4D: Medit .mesh (read, write), VTK XML .vtu (write), and the JSON
# report of a volume magnification (below, through nlohmann-json).
# Added to the CGAL_Lens4D target by the top-level CMakeLists.txt when listed in
# CGAL_LENS4D_EXTRA_AREAS.
target_sources(CGAL_Lens4D PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/mesh_io.cpp)

# The volume report (IO/report.h) through nlohmann-json (Debian nlohmann-json3-dev); private:
# the public header does not include it.
find_package(nlohmann_json 3 REQUIRED)
target_sources(CGAL_Lens4D PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/report.cpp)
target_link_libraries(CGAL_Lens4D PRIVATE $<BUILD_INTERFACE:nlohmann_json::nlohmann_json>)
