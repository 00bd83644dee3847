#include "engine/project/run_configs.h"

#include <algorithm>
#include <cmath>

#include "engine/reward/author/plan_hints.h"
#include "engine/reward/author/posture_mode.h"

namespace grove::project {

sim::WorldOptions world_options(const Project& p) {
  sim::WorldOptions w;
  w.solver_iterations = p.sim.solver_iterations;  // check_project: in [1, 1000]
  return w;
}

sim::UprightAssistGains assist_gains(const Project& p) {
  sim::UprightAssistGains g;
  if (p.assist.kp > 0) g.kp = p.assist.kp;
  if (p.assist.kd > 0) g.kd = p.assist.kd;
  return g;
}

env::TaskConfig task_config(const Project& p, std::shared_ptr<const model::ModelSpec> spec,
                            std::shared_ptr<env::BatchReward> reward) {
  env::TaskConfig tc;
  tc.task = p.task.name;
  tc.spec = std::move(spec);
  tc.control_hz = p.sim.control_hz;
  tc.physics_hz = p.sim.physics_hz;
  tc.max_steps = std::max(1, static_cast<int>(std::lround(p.task.episode_seconds * p.sim.control_hz)));
  tc.world = world_options(p);
  tc.upright_assist = p.assist.upright;
  tc.assist = assist_gains(p);
  if (p.task.name == "walk" && !p.task.pose_library.empty()) tc.pose_library = p.resolve(p.task.pose_library);
  if (p.task.name == "skill") {
    if (!reward) throw ProjectError(p.file + ": task 'skill' needs a reward program");
    tc.reward = std::move(reward);
  }
  return tc;
}

plan::PreviewConfig preview_config(const Project& p) {
  plan::PreviewConfig cfg;
  cfg.control_hz = p.sim.control_hz;
  cfg.physics_hz = p.sim.physics_hz;
  cfg.world = world_options(p);
  cfg.episode_seconds = p.task.episode_seconds;
  cfg.planner = p.solver.mpc;
  if (p.task.name == "skill") {
    const reward::PlanHints h = reward::plan_hints_for_instruction(p.task.instruction, cfg.planner.held_pose_target_speed);
    const bool lower = reward::posture_for_instruction(p.task.instruction) == reward::PostureMode::Lower;
    if (h.key_poses && (!lower || cfg.planner.key_poses_when_lowering)) cfg.planner.key_poses = true;
    if (h.max_target_speed > 0.0 && cfg.planner.max_target_speed == 0.0) cfg.planner.max_target_speed = h.max_target_speed;
    if (h.gait && cfg.planner.gait)
      cfg.gait = plan::gait_for(h.gait_forward, h.gait_lateral, h.gait_turn, h.gait_narrow);
    else if (h.stance_support >= 0 && cfg.planner.stance) {
      cfg.stance = h.stance_hop          ? plan::hop_for(h.stance_support)
                   : h.stance_kick       ? plan::kick_for(h.stance_support)
                   : h.stance_knee_raise ? plan::knee_raise_for(h.stance_support)
                                         : plan::stance_for(h.stance_support);
      // The legs are the controller's: no key-pose candidates or relaxation for them.
      cfg.planner.key_poses = false;
    } else if (h.squat && cfg.planner.stance) {
      cfg.stance = plan::squat_for();
      cfg.stance->start = h.squat_start_share * cfg.episode_seconds;
      cfg.planner.key_poses = false;
    } else if (h.stance_both && cfg.planner.stance) {
      cfg.stance = plan::both_feet_for();  // the key poses keep to the arms
    } else if (h.jump_rope && cfg.planner.jump) {
      cfg.jump = plan::rope_skips();
      cfg.planner.key_poses = false;
    } else if (h.jump_in_place && cfg.planner.jump) {
      cfg.jump = plan::JumpParams{};  // its defaults are the jump in place
      cfg.jump->land_splay = h.jump_splay;
      cfg.planner.key_poses = false;
    } else if (!h.keyframes.empty() && cfg.planner.keyframes) {
      cfg.keyframes = h.keyframes == "sit" ? plan::sit_keyframes() : plan::kneel_keyframes();
      cfg.planner.key_poses = false;
    }
  }
  if (p.sim.deterministic) cfg.planner.deterministic = true;
  cfg.planner.seed = p.sim.seed;
  cfg.assist.enabled = p.assist.upright;
  cfg.assist.gains = assist_gains(p);
  return cfg;
}

}  // namespace grove::project
