#!/usr/bin/env bash
# The front ends keep only presentation: the trainer, the authors, the play loop and the
# render batch are assembled in engine/project (session.h, training.h, policy_player.h,
# reward_setup.h, throughput.h for the benchmarks) and render/. In app/ (benchmarks included)
# this flags building an algorithm, a Trainer or a VecEnv, constructing an
# author, loading a policy checkpoint, making HTTP calls, and, in the studio, running an
# external program. Also the layering below them: render/ includes nothing from engine/project,
# engine/learn or engine/plan (the renderer sits below the project layer; a run's media are
# composed in app/cli/run_media.cpp). Exit 1 with the offending lines. Run by
# tests/app/front_ends_test.cpp.
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
cd "$root"
assembly='make_algorithm|learn::Trainer[^A-Za-z_]|env::VecEnv[^A-Za-z_]|OfflineAuthor|LlmAuthor|load_algorithm_from_checkpoint|httplib|set_env_state_hooks|RegenerationDriver'
bad=$(grep -rnE --include='*.cpp' --include='*.h' "$assembly" app || true)
external=$(grep -rnE --include='*.cpp' --include='*.h' 'std::system|popen|execv|execl|fork\(' app/studio app/panels || true)
layering=$(grep -rnE --include='*.cpp' --include='*.h' '#include "engine/(project|learn|plan)/' render || true)
if [ -n "$bad$external$layering" ]; then
  [ -n "$bad" ] && echo "$bad"
  [ -n "$external" ] && echo "$external"
  [ -n "$layering" ] && echo "$layering"
  echo "lint_front_ends: engine assembly or an external program in a front end (above)" >&2
  exit 1
fi
echo "lint_front_ends: ok"
