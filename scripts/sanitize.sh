#!/usr/bin/env bash
# The sanitized test run of CI (issue 14): clang with AddressSanitizer and UndefinedBehavior-
# Sanitizer (float-cast-overflow included, every report fatal) in build-asan/: the library and
# the io, core and measurements suites, run with ctest; then the libFuzzer harnesses of the
# readers (test/fuzz), each for a bounded number of inputs (FUZZ_RUNS, default 20000).
#   scripts/sanitize.sh            # build + run everything
#   SANITIZE_TESTS="io" FUZZ_RUNS=2000 scripts/sanitize.sh
set -euo pipefail
here="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
build="${ASAN_BUILD_DIR:-$here/build-asan}"
tests="${SANITIZE_TESTS:-io core measurements}"
runs="${FUZZ_RUNS:-20000}"
jobs="${JOBS:-2}"
flags="-fsanitize=address,undefined,float-cast-overflow -fno-sanitize-recover=all -fno-omit-frame-pointer"
start=$(date +%s)
cmake -S "$here" -B "$build" -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo \
  -DCMAKE_CXX_COMPILER=clang++ \
  -DCMAKE_CXX_FLAGS="$flags" -DCMAKE_CXX_FLAGS_RELWITHDEBINFO="-O1 -g" \
  -DCMAKE_EXE_LINKER_FLAGS="-fsanitize=address,undefined" \
  -DCGAL_LENS4D_BUILD_TESTS=ON -DCGAL_LENS4D_BUILD_BENCHMARKS=OFF -DCGAL_LENS4D_BUILD_EXAMPLES=ON \
  -DCGAL_LENS4D_BUILD_FUZZERS=ON -DLENS4D_FUZZ_RUNS="$runs" > "$build.configure.log"
targets=""
for t in $tests; do targets="$targets test_$t"; done
fuzzers="fuzz_nifti fuzz_inr fuzz_nrrd fuzz_nhdr fuzz_deformation fuzz_medit fuzz_surface"
ninja -C "$build" -j"$jobs" $targets $fuzzers
built=$(date +%s)
export ASAN_OPTIONS="detect_leaks=1:abort_on_error=1:strict_string_checks=1"
export UBSAN_OPTIONS="print_stacktrace=1:halt_on_error=1"
regex="^($(echo $tests | tr ' ' '|'))\$"
(cd "$build" && ctest --output-on-failure -R "$regex" && ctest --output-on-failure -L fuzz)
end=$(date +%s)
echo "sanitize.sh: build $((built - start)) s, run $((end - built)) s (tests: $tests; fuzz runs: $runs)"
