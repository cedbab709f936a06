#!/usr/bin/env bash
# The sanitized part of CI (issue 14), run by scripts/test.sh unless LENS4D_SANITIZE=0: clang
# with AddressSanitizer and UndefinedBehaviorSanitizer (float-cast-overflow included, every
# report fatal) in build-asan/, then
#   - the io suite (readers, writers, the hostile-reader table) and a subset of the core suite
#     (SANITIZE_CORE_TESTS, Boost.Test --run_test names), each with ctest;
#   - the libFuzzer harnesses of every reader (test/fuzz), each for FUZZ_RUNS inputs at most
#     (default 10000) and FUZZ_SECONDS seconds at most (default 60).
# To stay within CI's time (compile time dominates, there is no ccache on CI) only what these
# need is built: the library without the Mesh_3 / skeleton (segmentation) and solid areas, at
# -O1 with line tables only, and the fuzzers link that library (compiled with
# -fsanitize=fuzzer-no-link) instead of compiling the readers a second time.
#   scripts/sanitize.sh
#   SANITIZE_CORE_TESTS="mesh" FUZZ_RUNS=2000 scripts/sanitize.sh
set -euo pipefail
here="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
build="${ASAN_BUILD_DIR:-$here/build-asan}"
core="${SANITIZE_CORE_TESTS-mesh:named_parameters:weights}"
runs="${FUZZ_RUNS:-10000}"
seconds="${FUZZ_SECONDS:-60}"
jobs="${JOBS:-2}"
sanitizers="address,undefined,float-cast-overflow"
flags="-fsanitize=$sanitizers,fuzzer-no-link -fno-sanitize-recover=all -fno-omit-frame-pointer"
start=$(date +%s)
cmake -S "$here" -B "$build" -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo \
  -DCMAKE_CXX_COMPILER=clang++ \
  -DCMAKE_CXX_FLAGS="$flags" -DCMAKE_CXX_FLAGS_RELWITHDEBINFO="-O1 -gline-tables-only" \
  -DCMAKE_EXE_LINKER_FLAGS="-fsanitize=$sanitizers" \
  -DCGAL_LENS4D_SKIP_AREAS="segmentation;solid" \
  -DCGAL_LENS4D_SKIP_TEST_AREAS="mesh_io;pictures;volume;segmentation;surface;interop;solid;measurements;hostile;mutation" \
  -DCGAL_LENS4D_BUILD_TESTS=ON -DCGAL_LENS4D_BUILD_BENCHMARKS=OFF -DCGAL_LENS4D_BUILD_EXAMPLES=OFF \
  -DCGAL_LENS4D_BUILD_FUZZERS=ON -DCGAL_LENS4D_FUZZ_WITH_LIBRARY=ON \
  -DLENS4D_FUZZ_RUNS="$runs" -DLENS4D_FUZZ_SECONDS="$seconds" > "$build.configure.log"
fuzzers=$(sed -n 's/^lens4d_fuzzer(\([a-z_]*\) .*/\1/p' "$here/test/fuzz/CMakeLists.txt")
fuzzers="$fuzzers fuzz_surface_off fuzz_surface_obj fuzz_surface_ply fuzz_surface_stl"
targets="test_io"
[ -z "$core" ] || targets="$targets test_core"
ninja -C "$build" -j"$jobs" $targets $fuzzers
built=$(date +%s)
export ASAN_OPTIONS="detect_leaks=1:abort_on_error=1:strict_string_checks=1"
export UBSAN_OPTIONS="print_stacktrace=1:halt_on_error=1"
(cd "$build" && ctest --output-on-failure -R '^io$')
if [ -n "$core" ]; then
  "$build/test/test_core" --run_test="$core" --report_level=short
fi
tested=$(date +%s)
(cd "$build" && ctest --output-on-failure -L fuzz)
end=$(date +%s)
echo "sanitize.sh: build $((built - start)) s, tests $((tested - built)) s, fuzzers" \
  "$((end - tested)) s (core: ${core:-none}; fuzz: $runs inputs or $seconds s each)"
