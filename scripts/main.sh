#!/usr/bin/env bash
# The main job: build, then open the studio on the quickstart project where a display exists,
# otherwise run the project headless (video + report into runs/).
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
"$root/scripts/build.sh"
bin="${GROVE_BUILD_DIR:-$root/build}/app"
project="${1:-$root/projects/quickstart.toml}"
if [ -n "${DISPLAY:-}" ] && [ -x "$bin/grove-studio" ]; then
  exec "$bin/grove-studio" "$project"
fi
exec "$bin/grove" run "$project"
