// TrackEnv: the G1 whole-body tracking task of seed 002 (eqs. 8-10, Tables 7-8) as an env::Env.
//
// Observation (186 floats) = proprioception s_t (root angular velocity in the root frame x 0.25,
// projected gravity, q - q_bar, qd x 0.05, previous action) + the target m_ref of the next frame
// (eq. 9: root position error in the root's heading frame, reference root height, the rotation
// from the current to the reference root, reference gravity in the reference root frame,
// q_ref - q_bar, qd_ref x 0.05, reference keypoints in the root frame and their error).
// Action (29 in [-1, 1]): q_target = a alpha + base + offset, base = the next frame's recorded PD
// target ("target"), its angles ("reference") or q_bar (eq. 10, "default"), offset = Table 7's default joint offset;
// PD at the rig's rate (robot.pd_hz) over robot.physics_hz steps, one action per policy period.
// Reward: the six Table 8 task terms exp(-||e||^2 / sigma) and its three penalties, by name in
// Info.terms. Episodes start at a random frame of a random clip at the reference pose and root
// velocity, under Table 7 randomisation, and end at the clip's end (truncated) or when tracking
// is lost (terminated; see TrackConfig).
#pragma once

#include <cstdint>
#include <memory>
#include <random>
#include <string>
#include <vector>

#include "engine/env/env.h"
#include "engine/robot/robot_rig.h"
#include "engine/track/reference.h"
#include "engine/track/track_config.h"

namespace grove::track {

// Errors of one step against its reference frame.
struct TrackErrors {
  double keypoint_m = 0;   // mean |p - p_ref| over the 4 keypoints, root frame
  double root_m = 0;       // |x - x_ref|
  double root_rot = 0;     // rad
  double dof_rms = 0;      // rad
  bool fell = false;       // lost balance: root 0.25 m below the reference or turned > 1 rad from it
  std::string ended;       // why the last episode ended (empty while it runs)
};

class TrackEnv final : public env::Env {
 public:
  static constexpr int kObsDim = 186;
  TrackEnv(std::shared_ptr<const model::ModelSpec> spec, robot::ResolvedRobot robot, int solver_iterations,
           std::shared_ptr<const std::vector<Reference>> library, TrackConfig config, int index);

  int obs_dim() const override { return kObsDim; }
  int act_dim() const override { return (int)robot_.joints.size(); }
  std::vector<float> reset(uint64_t seed, const env::ResetOptions& options, env::Info* info) override;
  env::StepResult step(const std::vector<float>& action) override;
  const sim::World& world() const override { return rig_->world(); }
  sim::World& world() override { return rig_->world(); }
  void fill_batch_row(env::StepBatch& batch, int row) const override;

  // Evaluation and dataset: start clip `clip` at `frame` (new randomisation drawn from `seed`
  // when config.randomize), and run to its end. noise > 0 adds U(-noise, noise) to q_target.
  std::vector<float> start_clip(int clip, int frame, uint64_t seed);
  void set_action_noise(double noise) { noise_ = noise; }
  // Training (on): episodes end after episode_seconds and when the root drifts terminate_root_m
  // from the reference. Evaluation (off): to the clip's end unless it falls or loses the keypoints.
  void set_episode_limit(bool on) { limit_episode_ = on; }
  const TrackErrors& errors() const { return err_; }
  int clip() const { return clip_; }
  const Reference& reference() const { return (*lib_)[clip_]; }
  double q_bar(int i) const { return robot_.q_bar[i]; }
  int frame() const { return frame_; }
  const std::vector<double>& last_q_target() const { return q_target_; }
  const robot::RobotRig& rig() const { return *rig_; }

 private:
  void rebuild(std::mt19937_64& rng);
  void place_at_reference();
  std::vector<float> observe() const;
  void measure();
  const RefFrame& ref(int f) const;

  std::shared_ptr<const model::ModelSpec> base_spec_;
  robot::ResolvedRobot robot_;
  int solver_iterations_;
  std::shared_ptr<const std::vector<Reference>> lib_;
  TrackConfig cfg_;
  int index_;
  std::unique_ptr<robot::RobotRig> rig_;
  std::mt19937_64 rng_;
  std::vector<int> key_bodies_;
  std::vector<uint8_t> allowed_contact_;  // per body: ankles and wrists may touch
  std::vector<double> lo_, hi_;           // joint limits per driven joint (none: +-inf)
  std::vector<double> offset_, q_target_;
  std::vector<float> prev_action_;
  int clip_ = 0, frame_ = 0, start_frame_ = 0, steps_ = 0, episodes_ = 0;
  double next_push_ = 0;
  double noise_ = 0;
  bool limit_episode_ = true;
  TrackErrors err_;
};

}  // namespace grove::track
