# Pictures area of CGAL_Lens4D: slices, projections, lens outlines, heat maps with a colour bar,
# labels and before / after figures, written as PNG (libpng).
# Added to the CGAL_Lens4D target by the top-level CMakeLists.txt when this file exists.

find_package(PNG REQUIRED)

target_sources(CGAL_Lens4D PRIVATE
  ${CMAKE_CURRENT_SOURCE_DIR}/pictures.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/layout.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/field_views.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/comparison_figure.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/font.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/png_writer.cpp
)
# The public header IO/pictures.h does not include png.h. PUBLIC: CGAL_Lens4D is a static
# library, so its users link libpng too.
target_link_libraries(CGAL_Lens4D PUBLIC PNG::PNG)
