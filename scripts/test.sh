#!/usr/bin/env bash
# The whole test suite: setup, build, then CTest (GoogleTest). Extra args go to ctest.
#
#   scripts/test.sh [ctest args]              default Release build in build/
#   scripts/test.sh --sanitize [ctest args]   AddressSanitizer + UndefinedBehaviorSanitizer build
#                                             of everything in build-asan/ (slow: LibTorch code is
#                                             instrumented too; an hour or more on 2 cores from scratch)
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
if [ "${1:-}" = "--sanitize" ]; then
  shift
  export GROVE_BUILD_DIR="${GROVE_BUILD_DIR:-$root/build-asan}"
  # LibTorch and OpenBLAS keep allocations alive until exit by design: leak checks are left
  # to the fuzz targets, which do not link them. UBSan findings fail the test.
  export ASAN_OPTIONS="${ASAN_OPTIONS:-detect_leaks=0:abort_on_error=0:detect_odr_violation=0}"
  export UBSAN_OPTIONS="${UBSAN_OPTIONS:-print_stacktrace=1:halt_on_error=1}"
  export LSAN_OPTIONS="${LSAN_OPTIONS:-suppressions=$root/scripts/lsan.supp}"
  # -O1 -g1 instead of RelWithDebInfo's -O2 -g: -O1 is what the ASan docs recommend, line tables
  # (-g1) keep the reports' stack traces file:line, and the instrumented LibTorch-heavy objects
  # compile much faster without full debug info (see the README's sanitizer section).
  "$root/scripts/build.sh" -DGROVE_SANITIZE=ON -DCMAKE_BUILD_TYPE=RelWithDebInfo \
    -DCMAKE_CXX_FLAGS_RELWITHDEBINFO="-O1 -g1 -DNDEBUG" -DCMAKE_C_FLAGS_RELWITHDEBINFO="-O1 -g1 -DNDEBUG"
else
  "$root/scripts/build.sh"
fi
cd "${GROVE_BUILD_DIR:-$root/build}"
ctest --output-on-failure -j "$(nproc)" "$@"
