#!/usr/bin/env bash
# The README's main-job command: installs what is needed, builds, and runs `lens4d` on the
# default real volume (ch2.nii.gz from mricron-data). Outputs and pictures land in
# ${OUT_DIR:-lens4d_output}/ (magnified.nii.gz, slices.png, distortion.png, mip.png, report.json, ...).
# Extra arguments go to `lens4d magnify` (e.g. --radius-mm 25 --height 0.8).
set -euo pipefail
here="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
build="${BUILD_DIR:-$here/build}"
"$here/scripts/install-deps.sh"
BUILD_DIR="$build" "$here/scripts/build.sh" -DCGAL_LENS4D_BUILD_TESTS=OFF -DCGAL_LENS4D_BUILD_BENCHMARKS=OFF -DCGAL_LENS4D_BUILD_EXAMPLES=ON
"$build/tools/lens4d" magnify "$@" -o "${OUT_DIR:-$here/lens4d_output}"
