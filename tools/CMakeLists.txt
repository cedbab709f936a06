# The lens4d command-line program (the main job).
lens4d_program(lens4d lens4d.cpp)
install(TARGETS lens4d RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
