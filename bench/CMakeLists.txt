lens4d_program(bench_core bench_core.cpp)
