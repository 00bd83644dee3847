// Key poses: a still pose that scores best under a reward, found without simulating.
//
// A sampling planner perturbs the PD targets a little around its plan; skills whose goal is a
// pose far from standing (stand on one leg, lift a knee, squat, a bow at 90 degrees, hands on
// the hips) need many coordinated joints to move together and the weight to move over the
// support first, and no small perturbation of standing scores better than standing. A key
// pose gives the planner a destination: the search poses the model kinematically (forward
// kinematics, no physics), lowers it onto the floor, marks the bodies that touch it, and
// scores the still pose with the planner's own reward (balance and head height of the
// posture layer included: the capture point of a still body is its CoM). Cross-entropy
// search over every actuator's target plus the root's roll and pitch, with a small pull
// toward the defined pose so the joints the reward does not read stay at home.
//
// The planner (plan/predictive_sampler.h) adds candidates that move toward the key poses;
// they win only when the simulated rollouts say so.
#pragma once

#include <cstdint>
#include <functional>
#include <utility>
#include <vector>

#include "engine/env/step_batch.h"
#include "engine/env/weighted_reward.h"
#include "engine/model/model_spec.h"

namespace grove::plan {

struct KeyPoseOptions {
  int samples = 128;         // poses per search iteration (one reward call)
  int iterations = 80;
  int elites = 8;
  // Further rounds of `iterations`, each from the best pose so far with the spread reset.
  // Measured on hands on the hips / letter I / play the flute, 3 seeds each (score, of ~1.29
  // at most): without restarts 1.12 / 1.06 / 0.74 (seed 1), with 2 restarts 1.29 for 3 of 3,
  // 2 of 3 and 1 of 3 seeds. (Mirror-copy candidates, one side reflected onto the other, were
  // tried too and did worse: 0.82-0.97 on the hips; the copies crowded the elites.)
  int restarts = 2;
  double restart_spread = 0.2;  // their initial spread, as a share of each target's half-range
  double home_weight = 0.05;  // score lost per unit of mean squared (offset / half-range) from home
  double root_tilt = 0.6;     // rad: bound of the root's roll and pitch
  // Score lost per rad^2 of tilt of a body that stands on the floor in the defined pose (the
  // feet) and touches it in the searched pose: a still pose on a tilted sole is not still,
  // the body rolls onto the sole and its weight moves (open-loop PD fell within 1 s).
  double flat_weight = 20.0;
  uint64_t seed = 1;
};

// Per row of a scored batch: how good the pose is (higher is better).
using KeyObjective = std::function<std::vector<double>(const env::RewardTerms&)>;

struct KeyPose {
  std::vector<double> targets;  // one per actuator (the planner's target order)
  double roll = 0.0, pitch = 0.0;  // of the root, as posed (the planner only uses the targets)
  double score = 0.0;           // objective minus the home pull
  double home_score = 0.0;      // the same for the defined pose
};

// The still-pose batch of the given actuator targets and root roll/pitch, resting on the
// floor (z = 0): body states with zero velocity, dof positions, contacts (a body within
// 1 cm of the floor), progress. Exposed for tests.
void pose_batch(const model::ModelSpec& spec, const std::vector<int>& actuator_dofs,
                const std::vector<std::vector<double>>& targets, const std::vector<std::pair<double, double>>& tilts,
                double progress, env::StepBatch* out);

// ranges: each actuator's target range; home: the defined pose's targets.
KeyPose search_key_pose(const model::ModelSpec& spec, env::BatchReward& reward, const KeyObjective& objective,
                        const std::vector<int>& actuator_dofs, const std::vector<std::pair<double, double>>& ranges,
                        const std::vector<double>& home, double progress, const KeyPoseOptions& options = {});

// The planner's key poses of a reward (its component weights applied): the balance key (the
// posture layer's total while its gate is open, searched from home) and, searched from the
// balance key so that the way there changes what the skill needs and not the stance under
// it, the skill's key at each progress point (sequences reward different poses early and
// late). A key whose score does not beat its start's by 1e-3 has empty targets.
struct SkillKeyPoses {
  KeyPose balance;
  std::vector<std::pair<double, KeyPose>> skill;  // (progress, pose)
};
SkillKeyPoses search_skill_key_poses(const model::ModelSpec& spec, env::BatchReward& reward,
                                     const env::ComponentWeights& weights, const std::vector<int>& actuator_dofs,
                                     const std::vector<std::pair<double, double>>& ranges,
                                     const std::vector<double>& home, const std::vector<double>& progress_points,
                                     const KeyPoseOptions& options = {});

}  // namespace grove::plan
