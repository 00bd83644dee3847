#!/usr/bin/env bash
# The body-state format (13 floats per body: position, quaternion xyzw, linear and angular
# velocity) is spelled only in engine/model/body_state.h. In engine/, render/ and app/ this
# flags a literal 13 and a literal field offset written after the width
# ("kBodyStateWidth + 2"); use kBodyStateWidth, body_state::kPos/kQuat/kQuatW/kLinVel/kAngVel,
# body_index() or BodyStateView instead. A 13 that is no body state (a body index, 1e-13)
# carries the comment "lint: not a body state". Exit 1 with the offending lines.
# Run by tests/engine/model/body_state_test.cpp.
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
cd "$root"
bad=$(grep -rnE --include='*.cpp' --include='*.h' '(^|[^0-9A-Za-z_.])13([^0-9A-Za-z_.]|$)|kBodyStateWidth\)? *\+ *[0-9]' engine render app |
      grep -v '^engine/model/body_state.h:' | grep -v 'lint: not a body state' || true)
if [ -n "$bad" ]; then
  echo "$bad"
  echo "lint_body_state: body-state width or offset spelled outside engine/model/body_state.h (above)" >&2
  exit 1
fi
echo "lint_body_state: ok"
