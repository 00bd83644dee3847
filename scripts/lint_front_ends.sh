#!/usr/bin/env bash
# The front ends keep only presentation: the trainer, the authors, the play loop and the
# render batch are assembled in engine/project (session.h, training.h, policy_player.h,
# reward_setup.h, throughput.h for the benchmarks) and app/media (the render batch). Three checks:
#   1. assembly: in app/ (benchmarks included) building an algorithm, a Trainer or a VecEnv,
#      constructing an author, loading a policy checkpoint, driving regeneration or making
#      HTTP calls;
#   2. external programs: in what the studio compiles (app/studio, app/panels, app/media)
#      std::system / system(), popen, the exec family, fork / vfork or posix_spawn;
#   3. layering: render/ includes nothing from engine/project, engine/learn, engine/plan or
#      app/ (the renderer sits below the project layer; a run's media are composed in
#      app/media and app/cli/run_media.cpp), and engine/ includes nothing from render/ or app/.
# Exit 1 with the offending lines. Run by tests/app/front_ends_test.cpp.
set -euo pipefail
# An optional argument names another tree to check (the lint's own test gives it fixtures).
root=${1:-$(cd "$(dirname "$0")/.." && pwd)}
cd "$root"
# Only the folders that exist (a fixture tree has a few of them).
existing() { for d in "$@"; do [ -d "$d" ] && echo "$d"; done; return 0; }
studio=$(existing app/studio app/panels app/media)
assembly='make_algorithm|learn::Trainer[^A-Za-z_]|env::VecEnv[^A-Za-z_]|OfflineAuthor|LlmAuthor|load_algorithm_from_checkpoint|httplib|set_env_state_hooks|RegenerationDriver'
bad=$(grep -rnE --include='*.cpp' --include='*.h' "$assembly" $(existing app) /dev/null || true)
external=$(grep -rnE --include='*.cpp' --include='*.h' \
  'std::system|(^|[^A-Za-z_:.>])system *\(|popen|exec[lv]p?e?\(|execvpe|fork *\(|posix_spawn' \
  $studio /dev/null || true)
layering=$( { grep -rnE --include='*.cpp' --include='*.h' '#include "(engine/(project|learn|plan)|app)/' $(existing render) /dev/null
             grep -rnE --include='*.cpp' --include='*.h' '#include "(render|app)/' $(existing engine) /dev/null; } || true)
if [ -n "$bad$external$layering" ]; then
  [ -n "$bad" ] && echo "$bad"
  [ -n "$external" ] && echo "$external"
  [ -n "$layering" ] && echo "$layering"
  echo "lint_front_ends: engine assembly or an external program in a front end (above)" >&2
  exit 1
fi
echo "lint_front_ends: ok"
