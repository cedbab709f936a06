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
# The font's glyphs are a data file; font.cpp includes them as one string literal. configure_file
# rewrites font_5x7.inc only when the text changed, so font.cpp recompiles only then.
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/font_5x7.txt)
file(READ ${CMAKE_CURRENT_SOURCE_DIR}/font_5x7.txt LENS4D_FONT_TEXT)
file(WRITE ${CMAKE_CURRENT_BINARY_DIR}/font_5x7.inc.new
  "// Generated from src/pictures/font_5x7.txt by src/pictures/CMakeLists.txt.\n"
  "const char font_5x7_text[] = R\"lens4dfont(${LENS4D_FONT_TEXT})lens4dfont\";\n")
configure_file(${CMAKE_CURRENT_BINARY_DIR}/font_5x7.inc.new ${CMAKE_CURRENT_BINARY_DIR}/font_5x7.inc COPYONLY)
set_property(SOURCE ${CMAKE_CURRENT_SOURCE_DIR}/font.cpp TARGET_DIRECTORY CGAL_Lens4D
  APPEND PROPERTY INCLUDE_DIRECTORIES ${CMAKE_CURRENT_BINARY_DIR})
# The public header IO/pictures.h does not include png.h. PUBLIC: CGAL_Lens4D is a static
# library, so its users link libpng too.
target_link_libraries(CGAL_Lens4D PUBLIC PNG::PNG)
