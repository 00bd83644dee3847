// KeyframeController: timed poses (joint targets by name, eased from one to the next) for the
// legs, the abdomen and any named joint, under the sampling planner, for a way down that none
// of the balance controllers makes: kneeling and sitting on the floor. From standing the sampler fell on its face or its
// back ("kneel down", gallery of 2026-12-25: held 0.3 s), and the stance controller's knee bend
// stops at the ankle's 30 deg dorsiflexion. A kneel is a controlled drop: the trunk and arms go
// forward as the knees bend, the knees fall to the floor in front of the feet, the toes point,
// and the thighs come upright over the knees, where the shins and feet are a wide base.
//
// Open loop: the targets are a function of the time alone, so rollouts and the world agree.
// The joints it owns are the biped's legs and abdomen (plan/biped_joints.h) and the `hold`
// joints, at the defined pose unless a keyframe names them, and every joint a keyframe names;
// the planner plans the rest (for the kneel: the neck). A knee feedback on the centre of mass
// (the knees as the pivot, as the ankles standing) was tried and changed nothing.
#pragma once

#include <string>
#include <utility>
#include <vector>

#include "engine/model/model_spec.h"
#include "engine/plan/biped_joints.h"
#include "engine/plan/leg_controller.h"
#include "engine/sim/world.h"

namespace grove::plan {

struct Keyframe {
  double t = 0.0;  // s after the start
  // (joint name, target in rad): "knee" sets left_knee and right_knee alike; later keyframes
  // keep the earlier ones' targets of joints they do not name.
  std::vector<std::pair<std::string, double>> targets;
};

struct KeyframeParams {
  double start = 0.0;  // s: world time of the first keyframe's ramp (the defined pose before)
  std::vector<Keyframe> frames;
  // Joints held at the defined pose (owned, so that the planner does not move them) unless a
  // keyframe names them: for the kneel the arms' other axes and the elbows (the planner's arms
  // reached for the floor during the drop and pulled the kneel forward onto the hands, seed 1,
  // 2026-12-25).
  std::vector<std::string> hold;
};

// Kneeling on both knees, upright, arms forward: found by a random search of the keyframes
// alone (2026-12-25: 1000 samples of 17 parameters, then local searches scoring each candidate
// on copies with its parameters changed by 3% of their range and on runs with random arm and
// neck motions, as the planner's): knees on the floor from 1.4 s, the pelvis at 0.47 m, the
// head 0.5 m above it, the hands off the floor, held to 10 s. The arms' other axes and the
// elbows are held too (under the planner's arms the kneel tipped forward onto the hands at seed
// 1; held, seeds 1-4 kneel 8.6 s). Sensitive: of 60 copies with every parameter changed by 3%,
// 20 held the kneel 4.5 s or more.
KeyframeParams kneel_keyframes();

// Sitting on the floor, legs out in front, trunk upright, arms forward: the knees bend and the
// trunk leans back a little, the hips flex as the pelvis drops behind the feet onto the floor,
// then the knees straighten. Found as the kneel (2026-12-25: 3000 samples, 3 sat without the head
// going below 0.45 m; then local searches scoring each candidate on copies with its parameters
// changed by 3%): the pelvis on the floor from 2.1 s, the thighs level, the head 0.47 m above the
// pelvis; of 60 copies changed by 3%, 41 sat 4.5 s or more.
KeyframeParams sit_keyframes();

class KeyframeController : public LegController {
 public:
  KeyframeController(const model::ModelSpec& spec, KeyframeParams params);

  bool supported() const override { return supported_; }
  void leg_targets(const sim::World& world, std::vector<double>& targets) const override;
  const std::vector<char>& leg_actuators() const override { return owned_; }
  double correction_noise() const override { return 0.0; }
  // The owned joints' targets at world time t (one per actuator; others are the defined pose).
  std::vector<double> targets_at(double t) const;

 private:
  bool supported_ = false;
  double start_ = 0.0;
  std::vector<char> owned_;
  std::vector<double> times_;               // world time of each keyframe
  std::vector<std::vector<double>> poses_;  // per keyframe: the target of every actuator
  std::vector<double> home_;
};

}  // namespace grove::plan
