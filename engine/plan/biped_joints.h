// BipedJoints: the leg and trunk joints of a humanoid15-style biped, found by name, as the
// leg controllers (plan/gait_controller.h, plan/stance_controller.h) need them:
// {left,right}_{hip_x,hip_y,hip_z,knee,ankle_x,ankle_y,ankle_z}, abdomen_{x,y}, and the thigh
// and foot bodies. A model without one of them is not supported.
#pragma once

#include <array>
#include <string>
#include <vector>

#include "engine/model/body_state.h"
#include "engine/model/model_spec.h"
#include "engine/sim/world.h"

namespace grove::plan {

// What a leg controller reads at one physics step. Controllers run at every physics step of every
// rollout, so the vectors are per-thread buffers (no allocation per call), valid until the same
// thread's next BipedJoints::read_step.
struct LegStep {
  double t = 0.0;                             // world time
  const std::vector<float>* bodies = nullptr;  // World::body_states layout
  const std::vector<double>* q = nullptr;      // dof positions
  const std::vector<double>* offset = nullptr; // the planner's corrections of the owned joints
  const float* row(int b) const { return bodies->data() + model::body_index(static_cast<size_t>(b)); }
};

struct BipedJoints {
  struct Leg {
    int hip_x = -1, hip_y = -1, hip_z = -1, knee = -1, ankle_x = -1, ankle_y = -1, ankle_z = -1;  // actuators
    int thigh = -1, foot = -1;                                                                   // bodies
    // The joints a pose sets, in this order: hip y, x, z, knee, ankle y, x (ankle z is held).
    static constexpr int kPoseJoints = 6;
    std::array<int, kPoseJoints> pose_joints() const { return {hip_y, hip_x, hip_z, knee, ankle_y, ankle_x}; }
  };
  explicit BipedJoints(const model::ModelSpec& spec);

  bool supported = false;
  Leg legs[2];                         // 0 left, 1 right
  int abdomen_x = -1, abdomen_y = -1;  // actuators
  int pelvis = 0;                      // body
  // Per actuator: 1 = a leg or abdomen joint the controllers set, 2 = ankle_z (held at the
  // defined pose), 0 = not a leg joint.
  std::vector<char> owned;
  std::vector<double> home;  // per actuator: the defined pose's target
  std::vector<double> kp;    // per actuator: servo gain
  std::vector<int> dof;      // actuator -> dof index
  std::vector<double> mass;  // per body

  // The planner's corrections: the caller's values of the `owned` joints as offsets from the
  // defined pose (the defined pose = no correction), into `offset` (resized to u's size).
  void corrections(const std::vector<double>& u, const std::vector<char>& owned, std::vector<double>& offset) const;
  // The state at this step and the corrections in u of the `owned` joints (as corrections()).
  LegStep read_step(const sim::World& world, const std::vector<double>& u, const std::vector<char>& owned) const;
  // The position of actuator a's joint in a step.
  double joint(const LegStep& s, int a) const { return (*s.q)[static_cast<size_t>(dof[static_cast<size_t>(a)])]; }
  // For each owned joint: its target in u (the defined pose for ankle_z, mark 2) plus its correction.
  void apply_corrections(const std::vector<char>& owned, const std::vector<double>& offset, std::vector<double>& u) const;
};

}  // namespace grove::plan
