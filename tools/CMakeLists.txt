# The lens4d command-line program (the main job).
lens4d_program(lens4d lens4d.cpp lens4d_surface.cpp)
install(TARGETS lens4d RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
