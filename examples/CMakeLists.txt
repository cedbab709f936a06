lens4d_program(magnify_grid magnify_grid.cpp)
