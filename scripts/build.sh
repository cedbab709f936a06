#!/usr/bin/env bash
# Configures and builds CGAL_Lens4D (Release, Ninja) into ${BUILD_DIR:-build}.
set -euo pipefail
here="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
build="${BUILD_DIR:-$here/build}"
cmake -S "$here" -B "$build" -G Ninja -DCMAKE_BUILD_TYPE=Release "$@"
# Two cores that behave like one for compiles (DESIGN.md 4): two jobs, no more.
cmake --build "$build" -j 2
