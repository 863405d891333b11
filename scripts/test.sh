#!/usr/bin/env bash
# scripts/test.sh - set up (packages, build) and run the whole test suite: the Release build with
# -Werror, then the same suite (without the `slow` label) under AddressSanitizer +
# UndefinedBehaviorSanitizer, then the deck fuzzer (tests/fuzz).
# Usage: scripts/test.sh [--no-asan] [extra ctest arguments]
set -euo pipefail
cd "$(dirname "$0")/.."
asan=1
if [ "${1:-}" = "--no-asan" ]; then asan=0; shift; fi
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1 OMPI_MCA_rmaps_base_oversubscribe=1

scripts/setup.sh
(cd build && ctest --output-on-failure -j2 "$@")

if [ $asan = 1 ]; then
  FSI_BUILD_DIR=build-asan scripts/setup.sh -DCMAKE_BUILD_TYPE=Debug -DFSI_SANITIZE=ON -DFSI_WERROR=ON
  # Open MPI and HDF5 keep some allocations to process exit; those are suppressed by name only
  export LSAN_OPTIONS="suppressions=$PWD/tests/lsan.supp:print_suppressions=0:fast_unwind_on_malloc=0"
  export OMPI_MCA_mca_base_component_disable_dlclose=1
  export ASAN_OPTIONS="detect_leaks=1:abort_on_error=0"
  export UBSAN_OPTIONS="print_stacktrace=1:halt_on_error=1"
  # every test but the `slow` label (cantilever_3d: three resolutions of a 3D beam, ~100 s in
  # Release, > 10 min under the sanitizers); the Release pass above runs it
  (cd build-asan && ctest --output-on-failure -j2 -LE slow "$@")

  # the deck reader under libFuzzer (clang, ASan + UBSan): a fixed-seed bounded run from the
  # decks of cases/ and tests/bad_decks/; any crash, leak, UB or unlocated refusal fails
  CC=clang FSI_BUILD_DIR=build-fuzz scripts/setup.sh -DCMAKE_BUILD_TYPE=Debug -DFSI_FUZZ=ON
  (cd build-fuzz && ctest --output-on-failure -L fuzz)
fi
echo "test.sh: all tests passed"
