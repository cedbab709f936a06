lens4d_program(bench_core bench_core.cpp)
lens4d_program(bench_volume bench_volume.cpp)
lens4d_program(bench_compare bench_compare.cpp)
lens4d_program(make_results make_results.cpp)
