// The posture and balance terms every skill that keeps its feet gets, outside the skill's
// own program (LLM, offline author or file alike), after MuJoCo MPC's Humanoid Stand
// residuals (head height over the feet, capture-point balance, CoM velocity, joint
// velocity; its control term needs the actions, which a StepBatch does not carry):
//
//   head_height    head above the mean foot height, against standing: 1 at >= 95% of it,
//                  falling off as 1 / (1 + (shortfall / 5%)^2)                 (weight 100)
//   balance        capture point = CoM + 0.2 s x CoM velocity (xy) against the centre of
//                  the feet on the ground (one foot when the other is lifted; the stance
//                  foot throughout for single-support skills, posture_mode.h):
//                  1 / (1 + (d / 6 cm)^2)                                         (weight 50)
//   com_velocity   horizontal CoM speed: 1 / (1 + (v / 0.15 m/s)^2)              (weight 10)
//   joint_velocity mean squared joint speed: 1 / (1 + mean(qd^2) / 4)             (weight 1)
//   upright        pelvis and torso tilt from vertical (the larger):
//                  1 / (1 + (tilt / 0.15 rad)^2)                                  (weight 30)
//   stance         feet apart as in the defined pose (while both are down) and flat on the
//                  ground (each foot that is down):
//                  1 / (1 + (e / 5 cm)^2), e = |width - rest width| + 0.2 m x sum(1 - foot up.z)
//                  + 2 x (height of one foot over the other - 2 cm) unless single support
//                                                                                  (weight 20)
//   up             the gate: 1 while the character is up (head height term for modes
//                  that keep the head up, no trunk contact for Lower), else ~0. The
//                  combined reward multiplies the skill's own reward by it, so that a
//                  skill done while falling earns nothing (GROVE's early termination,
//                  in reward form). In place (Stand, Lower) it also falls off once the
//                  capture point leaves the feet (8 cm from their centre): a fall under
//                  way, seen before the head drops.
//
// The last two are not MJPC's: its humanoid is torque-driven, ours holds PD targets, and a
// sampling planner over PD targets lets the legs wander (a step out, a lean back that
// brings the hands above a lower head) unless the stance and the trunk are asked for.
// Which terms apply depends on the skill's PostureMode (reward/author/posture_mode.h): Stand all;
// Lower balance, com_velocity, joint_velocity, stance (head low on purpose); Move
// head_height, upright, joint_velocity (the skill moves the CoM and the feet); Airborne
// head_height and upright; Down none (no
// PostureReward is made). The total is the weighted mean of the terms that apply, in [0, 1].
#pragma once

#include <array>
#include <memory>
#include <string>
#include <vector>

#include "engine/env/step_batch.h"
#include "engine/reward/author/posture_mode.h"

namespace grove::model { struct ModelSpec; }

namespace grove::reward {

// What the terms need to know about a model, read once from its ModelSpec.
struct PostureModel {
  int head = -1;
  int left_foot = -1, right_foot = -1;
  std::vector<int> trunk;                       // pelvis, torso, head: must not touch the ground
  std::vector<double> mass;                     // per body (kg)
  std::vector<std::array<double, 3>> com;       // centre of mass in the body frame
  std::array<double, 3> left_sole{}, right_sole{};  // foot centre in the foot frame (first geom)
  double total_mass = 0.0;
  double standing_head_height = 0.0;            // head z minus mean foot z, defined pose (m)
  int pelvis = 0;                               // the root
  int torso = -1;
  double rest_stance_width = 0.0;               // foot centres apart in the defined pose (m)
  double target_stance_width = 0.0;             // the stance term's width (m): the rest width unless a skill asks for wider
};

// Empty optional-style result: ok false with the reason when the model has no head or feet
// (the ant, the cart-pole): such models get no posture terms.
struct PostureModelResult {
  bool ok = false;
  PostureModel model;
  std::string why;
};
PostureModelResult posture_model(const model::ModelSpec& spec);

// Per-env figures the terms are made of, also used by checks and reports.
struct PostureFigures {
  double head_height = 0.0;      // head z - mean foot z (m)
  double head_fraction = 0.0;    // of standing
  double capture_distance = 0.0; // m
  double com_speed = 0.0;        // horizontal, m/s
  double joint_speed_sq = 0.0;   // mean qd^2
  double pelvis_tilt = 0.0;      // rad from vertical
  double trunk_tilt = 0.0;       // the larger of the pelvis's and the torso's tilt
  double stance_error = 0.0;     // m (see stance above)
  double stance_width = 0.0;     // horizontal distance between the foot centres (m)
  bool trunk_contact = false;
};
// support_foot: a body index (left_foot or right_foot) to balance over that foot alone
// (single-support skills, posture_mode.h); -1 = over the feet on the ground.
PostureFigures posture_figures(const PostureModel& m, const env::StepBatch& b, int env, int support_foot = -1);

class PostureReward : public env::BatchReward {
 public:
  // support_side: "left" | "right" balances over that foot (single support), "" over both.
  // stance_width: the foot distance the stance term holds (m); 0 = the defined pose's.
  PostureReward(PostureModel model, PostureMode mode, const std::string& support_side = "",
                double stance_width = 0.0);
  env::RewardTerms evaluate(const env::StepBatch& batch) override;
  std::vector<std::string> component_names() const override;
  PostureMode mode() const { return mode_; }
  // The foot body balanced over alone, -1 for both feet.
  int support_foot() const { return support_foot_; }
  const PostureModel& model() const { return model_; }

 private:
  PostureModel model_;
  PostureMode mode_;
  int support_foot_ = -1;
  std::vector<std::string> names_;   // the terms that apply, then "up"
  std::vector<double> weights_;      // per term (not "up")
};

// The posture layer for a model and an instruction: null when the mode is Down or the model
// has no head and feet. `why` (optional) receives the reason for a null.
std::shared_ptr<PostureReward> make_posture_reward(const model::ModelSpec& spec, const std::string& instruction,
                                                   std::string* why = nullptr);

}  // namespace grove::reward
