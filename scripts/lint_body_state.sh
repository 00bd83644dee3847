#!/usr/bin/env bash
# The body-state format (13 floats per body: position, quaternion xyzw, linear and angular
# velocity) is spelled only in engine/model/body_state.h. In engine/, render/, app/ and tests/
# this flags
#   - a literal 13 (issue references "#13" aside) and a literal field offset written after
#     the width ("kBodyStateWidth + 2");
#   - another name for the width ("constexpr int W = kBodyStateWidth;"), which would let
#     "W + 2" and "s[b * W + 6]" through;
#   - in a file that handles body states (it names body_states, BodyStateView, state_embeds,
#     kBodyStateWidth or includes body_state.h), a literal subscript 6..12 ("s[6]", "bi[7]"):
#     the quaternion's w and the velocities of a row read by offset.
# Use kBodyStateWidth, body_state::kPos/kQuat/kQuatW/kLinVel/kAngVel, body_index(),
# row_quat_wxyz()/row_vec3() or BodyStateView instead. A line that is no body state (a body
# index, a raw ODE snapshot row, 1e-13) carries the comment "lint: not a body state".
# The header and its own test (which spells the layout to check it) are exempt.
# Exit 1 with the offending lines. Run by tests/engine/model/body_state_test.cpp.
set -euo pipefail
# An optional argument names another tree to check (the lint's own test gives it a fixture).
root=${1:-$(cd "$(dirname "$0")/.." && pwd)}
cd "$root"
dirs=()
for d in engine render app tests; do [ -d "$d" ] && dirs+=("$d"); done
src=(--include='*.cpp' --include='*.h')
width=$(grep -rnE "${src[@]}" '(^|[^0-9A-Za-z_.#])13([^0-9A-Za-z_.]|$)|kBodyStateWidth\)? *\+ *[0-9]' "${dirs[@]}" || true)
alias=$(grep -rnE "${src[@]}" '[A-Za-z_][A-Za-z_0-9]* *= *(model::)?(kBodyStateWidth|body_state::kWidth) *;' "${dirs[@]}" |
        grep -vE '(^|[^A-Za-z_])kBodyStateWidth *= *(model::|body_state::kWidth)' || true)
handlers=$(grep -rlE "${src[@]}" 'body_states|BodyStateView|state_embeds|kBodyStateWidth|model/body_state\.h' "${dirs[@]}" || true)
offset=""
if [ -n "$handlers" ]; then
  offset=$(echo "$handlers" | xargs grep -nHE '[A-Za-z0-9_)]\[(6|7|8|9|10|11|12)\]' || true)
fi
bad=$(printf '%s\n%s\n%s\n' "$width" "$alias" "$offset" | grep -v '^$' | grep -vE '^(engine/model/body_state.h|tests/engine/model/body_state_test.cpp):' |
      grep -v 'lint: not a body state' || true)
if [ -n "$bad" ]; then
  echo "$bad"
  echo "lint_body_state: body-state width or offset spelled outside engine/model/body_state.h (above)" >&2
  exit 1
fi
echo "lint_body_state: ok"
