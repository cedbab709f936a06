#!/usr/bin/env bash
# The README's test command: installs what is needed, builds, runs every test, and checks that a
# separate project can find_package(CGAL_Lens4D) from an install prefix.
set -euo pipefail
here="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
build="${BUILD_DIR:-$here/build}"
"$here/scripts/install-deps.sh"
BUILD_DIR="$build" "$here/scripts/build.sh" -DCGAL_LENS4D_BUILD_TESTS=ON -DCGAL_LENS4D_BUILD_BENCHMARKS=ON
(cd "$build" && ctest --output-on-failure --timeout 1500)
# Install into a scratch prefix and build a tiny consumer project against it.
prefix="$build/install-test/prefix"
rm -rf "$build/install-test"
cmake --install "$build" --prefix "$prefix" > /dev/null
cmake -S "$here/test/consumer" -B "$build/install-test/consumer" -G Ninja -DCMAKE_BUILD_TYPE=Release \
  -DCMAKE_PREFIX_PATH="$prefix" > /dev/null
cmake --build "$build/install-test/consumer" > /dev/null
"$build/install-test/consumer/consumer"
# The ASan+UBSan suites and the bounded fuzz runs of every reader (issue 14; about 10 minutes on
# two cores without ccache, see scripts/sanitize.sh). LENS4D_SANITIZE=0 skips them.
[ "${LENS4D_SANITIZE:-1}" = 0 ] || ASAN_BUILD_DIR="$build-asan" "$here/scripts/sanitize.sh"
