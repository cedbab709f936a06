# The lens4d command-line program (the main job): dispatch, option parsing, one file per
# subcommand.
include(${PROJECT_SOURCE_DIR}/cmake/Lens4DDemoMeshes.cmake)
lens4d_extract_demo_meshes(ellipsoid)
lens4d_program(lens4d lens4d.cpp lens4d_common.cpp lens4d_cli.cpp lens4d_options.cpp lens4d_magnify.cpp lens4d_magnify_checks.cpp lens4d_objects.cpp
  lens4d_apply.cpp lens4d_surface.cpp lens4d_solid.cpp lens4d_output.cpp lens4d_compare.cpp)
set_property(SOURCE lens4d_solid.cpp APPEND PROPERTY COMPILE_DEFINITIONS
  LENS4D_DEFAULT_MESH_DIR="${LENS4D_DEMO_MESH_DIR}")
# report.json of `lens4d solid` and `lens4d surface`, and the --compare section of `lens4d magnify`,
# through nlohmann-json (nlohmann-json3-dev);
# the command line of `lens4d magnify` through CLI11 (libcli11-dev, header-only)
find_package(nlohmann_json 3 REQUIRED)
find_package(CLI11 2 REQUIRED)
target_link_libraries(lens4d PRIVATE nlohmann_json::nlohmann_json CLI11::CLI11)
install(TARGETS lens4d RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
