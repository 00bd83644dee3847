#!/usr/bin/env bash
# Setup (missing packages), configure and build Grove Studio into build/ (Release).
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
"$root/scripts/setup.sh"
build="${GROVE_BUILD_DIR:-$root/build}"
launcher=(); command -v ccache >/dev/null && launcher=(-DCMAKE_CXX_COMPILER_LAUNCHER=ccache)
if [ ! -f "$build/CMakeCache.txt" ]; then
  cmake -S "$root" -B "$build" -DCMAKE_BUILD_TYPE=Release "${launcher[@]}" "$@" >/dev/null
fi
# The build's own status, read before anything else runs: grep exits 1 when it prints nothing,
# and an `|| true` after the pipeline would replace PIPESTATUS with true's (a failed build
# then passed as built).
set +e
cmake --build "$build" -j "$(nproc)" -- --no-print-directory 2>&1 | grep -vE '^\[ *[0-9]+%\] (Building|Linking|Built)|^Consolidate|^-- '
status=("${PIPESTATUS[@]}")
set -e
if [ "${status[0]}" -ne 0 ]; then
  echo "build failed (cmake --build exit ${status[0]}); see the errors above" >&2
  exit 1
fi
