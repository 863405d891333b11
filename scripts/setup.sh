#!/usr/bin/env bash
# scripts/setup.sh - install the Debian 12 packages sphfsi needs (if missing), configure and
# build into build/ (the executable is build/sphfsi). Idempotent: quick when all is done.
# Usage: scripts/setup.sh [extra cmake -D options]
set -euo pipefail
cd "$(dirname "$0")/.."

PKGS="cmake gcc make pkg-config libopenmpi-dev openmpi-bin libhdf5-openmpi-dev hdf5-tools
libsundials-dev libyaml-dev libmuparser-dev libcmocka-dev python3-matplotlib python3-h5py
python3-numpy clang libclang-rt-14-dev"
missing=""
for p in $PKGS; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "ok installed" || missing="$missing $p"
done
if [ -n "$missing" ]; then
  echo "setup: installing:$missing"
  SUDO=""
  [ "$(id -u)" = 0 ] || SUDO="sudo"
  $SUDO apt-get update -qq
  DEBIAN_FRONTEND=noninteractive $SUDO apt-get install -y -qq $missing
fi

BUILD=${FSI_BUILD_DIR:-build}
if [ ! -f "$BUILD/CMakeCache.txt" ]; then
  cmake -S . -B "$BUILD" -DCMAKE_BUILD_TYPE=Release -DFSI_WERROR=ON "$@"
elif [ $# -gt 0 ]; then
  cmake -S . -B "$BUILD" "$@"
fi
# FSI_BUILD_TARGET: one target only (scripts/test.sh builds just the fuzzer in build-fuzz)
cmake --build "$BUILD" -j"$(nproc)" ${FSI_BUILD_TARGET:+--target "$FSI_BUILD_TARGET"}
