// TrackConfig: the whole-body tracking policy of seed 002 (Tables 6-8) and the language-action
// dataset made with it, the [track] section of a project file (projects/g1_track.toml).
//
// Defaults are the seed's wherever the seed has a number; the places this machine cannot follow
// (4096 parallel envs on a GPU) are scaled and say so. Header-only like RobotConfig: Project
// embeds it without linking engine/track.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "engine/learn/hyperparams.h"

namespace grove::track {

// PPO of seed 002 Table 6 except the env count (see TrackConfig::num_envs) and the expert
// count (TrackConfig::experts).
inline learn::PpoConfig table6_ppo() {
  learn::PpoConfig c;
  c.net.hidden = {512, 256, 128};
  c.rollout_steps = 24;
  c.epochs = 5;
  c.minibatches = 4;
  c.gamma = 0.99;
  c.gae_lambda = 0.95;
  c.clip = 0.2;
  c.value_coef = 1.0;
  c.entropy_coef = 0.005;
  c.learning_rate = 1e-3;
  c.adaptive_lr = true;
  c.lr_min = 1e-5;
  c.lr_max = 1e-2;
  c.kl_threshold = 0.01;
  c.max_grad_norm = 1.0;
  // Not in Table 6: exp(-2) = 0.135 of the action scale as the initial exploration noise, so a
  // fresh policy perturbs the PD targets by ~0.03 rad instead of 0.25 and the robot stays up.
  c.init_log_std = -2.0;
  return c;
}

struct TrackConfig {
  // Motion library: a folder of *.clip.json files (engine/robot/motion_clip.h), searched
  // recursively, relative to the project file.
  std::string library = "../runs/motion_library";
  // What the action is added to: "default" is eq. 10 (q_target = a alpha + q_bar); "target"
  // adds a alpha to the clip's recorded PD target of the next frame (version 2 clips: the target
  // that got the robot there, so a zero action replays the clip open-loop under PD); "reference"
  // adds it to the next frame's reached angles (what version 1 clips allowed: PD toward reached
  // angles gives up the steady-state error that carried the weight, and the robot sags and falls).
  std::string action_base = "target";
  // Table 6 runs 4096 envs on a GPU; 2 CPU cores step one ODE world each at ~3x real time, so
  // the rollout is 16 envs x 24 steps (384 transitions per PPO iteration), stepped on one worker
  // (Debian's ODE keeps one global trimesh cache: no mesh collision from two threads).
  int num_envs = 16;
  int workers = 1;
  learn::PpoConfig ppo = table6_ppo();
  int experts = 12;              // Table 6: the policy is a mixture of 12 experts (0 = one MLP)
  // When Table 6's adaptive rule runs (ppo.cpp): "epoch" (the epoch's mean KL) or "minibatch"
  // (after every minibatch, rsl_rl's; with this narrow, wide policy it ends every update at
  // ppo.lr_min, the collapse the first runs logged).
  std::string kl_schedule = "epoch";
  double budget_minutes = 35.0;  // training wall-time budget (the machine's 40-minute limit)
  int64_t max_iterations = 0;    // 0 = until the budget
  int64_t seed = 1;

  // Episodes start at a random frame of a random clip (reference state initialisation) and end
  // at the clip's end, after episode_seconds, or early when tracking is lost.
  double episode_seconds = 6.0;
  double terminate_keypoint_m = 0.25;  // mean local wrist/ankle error that ends an episode
  double terminate_root_m = 0.6;       // root position error that ends a training episode (not an evaluation)

  // Table 7 domain randomisation (resampled every `rebuild_every` episodes of an env: friction,
  // restitution and centre of mass need a new ODE world; joint offsets and pushes per episode).
  bool randomize = true;
  std::vector<double> friction{0.3, 1.2};         // ODE has one Coulomb mu: Table 7's dynamic range
  std::vector<double> restitution{0.0, 0.5};
  double joint_offset = 0.01;                      // rad, U(-x, x) added to q_bar per joint
  double com_offset = 0.05;                        // m, U(-x, x) per axis on the root body's CoM
  std::vector<double> push_interval{1.0, 3.0};     // s
  std::vector<double> push_linear{0.5, 0.5, 0.2};  // m/s, U(-x, x) per axis
  std::vector<double> push_angular{0.52, 0.52, 0.78};  // rad/s, roll pitch yaw
  int rebuild_every = 8;

  // Table 8 reward: weights and the denominators sigma of exp(-||e||^2 / sigma).
  double w_root_pos = 0.5, s_root_pos = 0.09;
  double w_root_rot = 0.5, s_root_rot = 0.16;
  double w_dof_pos = 1.0, s_dof_pos = 0.16;
  double w_dof_vel = 1.0, s_dof_vel = 1.0;
  double w_key_pos = 1.0, s_key_pos = 0.09;
  double w_key_vel = 1.0, s_key_vel = 1.0;
  double w_action_rate = 0.1, w_dof_limit = 10.0, w_contacts = 0.1;

  // Success of a clip (evaluation and dataset): no fall and a mean wrist/ankle keypoint error
  // in the root frame below success_keypoint_m over the whole clip.
  double success_keypoint_m = 0.10;
  // Dataset (issue 16 item 5): rollouts per clip (seed: 20) under Table 7 plus action noise.
  int dataset_rollouts = 20;
  double action_noise = 0.02;  // rad, U(-x, x) added to q_target (seed 002 A.3)

  template <class V> void visit(V& v) {
    v.field("library", library, "folder of *.clip.json motion clips, relative to the project file");
    v.field("action_base", action_base,
            "target (a alpha + the clip's recorded PD target of the next frame), reference (+ its reached angles) or default (eq. 10: + q_bar)");
    v.field("num_envs", num_envs, "parallel envs (seed Table 6: 4096 on a GPU; scaled to 2 CPU cores)");
    v.field("workers", workers, "threads stepping envs (1: Debian ODE's trimesh cache is global)");
    v.section("ppo", ppo);
    v.field("experts", experts, "experts of the mixture-of-experts policy (Table 6: 12; 0 = one MLP)");
    v.field("kl_schedule", kl_schedule, "when the adaptive learning rate's KL rule runs: epoch (the epoch's mean KL) or minibatch (rsl_rl)");
    v.field("budget_minutes", budget_minutes, "training wall-time budget, minutes");
    v.field("max_iterations", max_iterations, "PPO iterations (0 = until the budget)");
    v.field("seed", seed, "seed of training, evaluation and dataset rollouts");
    v.field("episode_seconds", episode_seconds, "longest training episode, s");
    v.field("terminate_keypoint_m", terminate_keypoint_m, "mean local keypoint error that ends an episode, m");
    v.field("terminate_root_m", terminate_root_m, "root position error that ends an episode, m");
    v.field("randomize", randomize, "Table 7 domain randomisation on/off");
    v.field("friction", friction, "[lo, hi] Coulomb friction of floor and robot (Table 7 dynamic friction)");
    v.field("restitution", restitution, "[lo, hi] contact restitution (Table 7)");
    v.field("joint_offset", joint_offset, "default joint position offset U(-x, x), rad (Table 7)");
    v.field("com_offset", com_offset, "root centre-of-mass offset U(-x, x) per axis, m (Table 7)");
    v.field("push_interval", push_interval, "[lo, hi] seconds between pushes (Table 7)");
    v.field("push_linear", push_linear, "push linear velocity U(-x, x) per axis, m/s (Table 7)");
    v.field("push_angular", push_angular, "push angular velocity U(-x, x) roll pitch yaw, rad/s (Table 7)");
    v.field("rebuild_every", rebuild_every, "episodes between resampling friction/restitution/CoM (new ODE world)");
    v.field("w_root_pos", w_root_pos, "Table 8 weight: root position");
    v.field("s_root_pos", s_root_pos, "Table 8 sigma: root position");
    v.field("w_root_rot", w_root_rot, "Table 8 weight: root rotation");
    v.field("s_root_rot", s_root_rot, "Table 8 sigma: root rotation");
    v.field("w_dof_pos", w_dof_pos, "Table 8 weight: DoF position");
    v.field("s_dof_pos", s_dof_pos, "Table 8 sigma: DoF position");
    v.field("w_dof_vel", w_dof_vel, "Table 8 weight: DoF velocity");
    v.field("s_dof_vel", s_dof_vel, "Table 8 sigma: DoF velocity");
    v.field("w_key_pos", w_key_pos, "Table 8 weight: keypoint position");
    v.field("s_key_pos", s_key_pos, "Table 8 sigma: keypoint position");
    v.field("w_key_vel", w_key_vel, "Table 8 weight: keypoint linear velocity");
    v.field("s_key_vel", s_key_vel, "Table 8 sigma: keypoint linear velocity");
    v.field("w_action_rate", w_action_rate, "Table 8 penalty weight: action rate");
    v.field("w_dof_limit", w_dof_limit, "Table 8 penalty weight: DoF limit");
    v.field("w_contacts", w_contacts, "Table 8 penalty weight: undesired contacts");
    v.field("success_keypoint_m", success_keypoint_m, "success: mean local wrist/ankle error below this, m");
    v.field("dataset_rollouts", dataset_rollouts, "dataset rollouts per clip (seed: 20)");
    v.field("action_noise", action_noise, "dataset action noise U(-x, x) on q_target, rad (seed: 0.02)");
  }
};

}  // namespace grove::track
