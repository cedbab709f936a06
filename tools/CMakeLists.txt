# The lens4d command-line program (the main job): dispatch, option parsing, one file per
# subcommand.
lens4d_program(lens4d lens4d.cpp lens4d_common.cpp lens4d_options.cpp lens4d_magnify.cpp
  lens4d_apply.cpp lens4d_surface.cpp)
install(TARGETS lens4d RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
