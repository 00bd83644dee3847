#!/usr/bin/env bash
# The whole test suite: setup, build, then CTest (GoogleTest). Extra args go to ctest.
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
"$root/scripts/build.sh"
cd "${GROVE_BUILD_DIR:-$root/build}"
ctest --output-on-failure -j "$(nproc)" "$@"
