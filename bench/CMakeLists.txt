lens4d_program(bench_core bench_core.cpp)
lens4d_program(bench_volume bench_volume.cpp)
