#!/usr/bin/env bash
# Installs every Debian package CGAL_Lens4D needs to build, test and run on its real data.
# Debian 12, as root (or through sudo). Nothing else is downloaded.
set -euo pipefail
SUDO=""
if [ "$(id -u)" -ne 0 ]; then SUDO="sudo"; fi
export DEBIAN_FRONTEND=noninteractive
PKGS=(
  g++ cmake ninja-build pkg-config
  libcgal-dev libeigen3-dev libboost-test-dev libtet1.5-dev libopenmesh-dev
  libnifti2-dev libteem-dev zlib1g-dev libpng-dev nlohmann-json3-dev libcli11-dev
  mricron-data libcgal-demo
  doxygen  # the reference manual (doc/Doxyfile; ctest doc_build fails on any doxygen warning)
  # scripts/sanitize.sh (issue 14): clang 14 (clang++) with the ASan, UBSan and libFuzzer runtimes
  clang clang-14 libclang-rt-14-dev
)
missing=()
for p in "${PKGS[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -gt 0 ]; then
  echo "[install-deps] installing: ${missing[*]}" >&2
  $SUDO apt-get update
  $SUDO apt-get install -y --no-install-recommends "${missing[@]}"
else
  echo "[install-deps] all packages present" >&2
fi
