// How a project configures its environments and its planner: one answer for `grove run`
// (solve_rl, solve_mpc, evaluation) and for the studio (training, play, preview), so a
// session and its headless replay simulate the same thing.
#pragma once

#include <memory>

#include "engine/env/task_registry.h"
#include "engine/plan/preview.h"
#include "engine/project/project_file.h"
#include "engine/sim/upright_assist.h"
#include "engine/sim/world.h"

namespace grove::env { class BatchReward; }

namespace grove::project {

// The project's world options ([sim] solver_iterations over the World's defaults) and assist
// gains ([assist] kp / kd over sim/upright_assist.h's defaults; 0 in the file = the default),
// resolved once here: the task and the planner below both take these structs.
sim::WorldOptions world_options(const Project& project);
sim::UprightAssistGains assist_gains(const Project& project);

// The project's task: model, rates, episode length, upright assist, solver iterations and
// the reward (required by the skill task: a ProjectError otherwise).
env::TaskConfig task_config(const Project& project, std::shared_ptr<const model::ModelSpec> spec,
                            std::shared_ptr<env::BatchReward> reward);

// The planner as `grove run` uses it: rates, episode length, [solver.mpc], seed and
// determinism, the upright assist (with the project's gains where set), solver iterations.
plan::PreviewConfig preview_config(const Project& project);

}  // namespace grove::project
