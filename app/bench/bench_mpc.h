// grove bench mpc: predictive-sampling MPC throughput on the quickstart task.
#pragma once

#include <nlohmann/json.hpp>
#include <string>

#include "engine/plan/preview.h"

namespace grove::cli {

// Runs the quickstart MPC ("raise both arms above your head", offline author,
// default PlannerConfig) on the model for `seconds` of simulated time, once with
// 1 rollout thread (deterministic mode) and once with 2 (parallel mode). Returns
// per run: rollouts/s, real-time factor, plan and reward milliseconds per control
// step, best/mean cost, the executed state's reward components, and the first
// simulated time both hands were above the head. Throws on a bad model or reward.
//
// "Above the head" is measured strictly: both hand bodies higher than the top of
// the head (the head body's highest geom point above its origin, upright).
nlohmann::json bench_mpc(const std::string& model_path, double seconds);
// The same with another preview / planner configuration (threads and
// deterministic are set per run).
nlohmann::json bench_mpc(const std::string& model_path, double seconds, const plan::PreviewConfig& config);

}  // namespace grove::cli
