// The reward interface: what a reward program sees, documented once.
//
// A reward program is one TorchScript function called once per step for all N envs:
//
//   def compute_reward(body_pos: Tensor,      # [N, B, 3]  world position of each body (m), z up
//                      body_rot: Tensor,      # [N, B, 4]  world orientation quaternion, x y z w
//                      body_vel: Tensor,      # [N, B, 3]  world linear velocity (m/s)
//                      body_ang_vel: Tensor,  # [N, B, 3]  world angular velocity (rad/s)
//                      dof_pos: Tensor,       # [N, D]     1-DoF joint values (rad / m), model joint order
//                      dof_vel: Tensor,       # [N, D]     their velocities
//                      contacts: Tensor,      # [N, B]     1.0 where the body touched something last step
//                      progress: Tensor       # [N]        episode progress in [0, 1]
//                      ) -> Tuple[Tensor, Dict[str, Tensor]]:   # total [N], {name: [N]}
//
// B bodies are in model body order (for humanoid15 the SMPL bone order: pelvis, torso,
// head, ...), D dofs follow sim/world.h (hinge/slide joints, ball joints as 3). The
// program may declare any subset of these parameters, in any order; they are bound by
// name. Everything is float32 on the CPU. The arrays come from env::StepBatch
// (body_states [N, B, kBodyStateWidth] split into pos/rot/vel/ang_vel). describe_inputs() renders
// this same contract for the LLM prompt from a loaded model.
#pragma once

#include <array>
#include <string>
#include <vector>
#include "engine/model/body_state.h"

namespace grove::model { struct ModelSpec; }

namespace grove::reward {

// The canonical input names, in the order the program is called with.
inline constexpr std::array<const char*, 8> kRewardInputs{
    "body_pos", "body_rot", "body_vel", "body_ang_vel", "dof_pos", "dof_vel", "contacts", "progress"};

// What reward code needs to know about a model: names, structure and a rest pose.
struct RewardModelInfo {
  std::string name;
  std::vector<std::string> body_names;          // model body order
  std::vector<int> body_parents;                // -1 = world
  std::vector<std::array<double, 3>> rest_pos;  // world position of each body in the defined pose
  std::vector<std::string> dof_names;           // sim/world.h dof order
  std::vector<std::array<double, 2>> dof_range; // limits (rad or m); {0,0} when unlimited
  int body_index(const std::string& n) const;   // -1 when absent
};

// From a loaded model (defined pose composed from the body frames; root at its defined place).
RewardModelInfo reward_model_info(const model::ModelSpec& spec);
// The built-in humanoid15 description (SMPL bone order, z up), used when no model file is
// given; matches models/humanoid15.xml's body names.
RewardModelInfo humanoid15_info();

// The input contract as text for the prompt, with every body and dof by index and name.
std::string describe_inputs(const RewardModelInfo& info);
// The canonical signature line `def NAME(body_pos: Tensor, ...) -> Tuple[...]:`.
std::string canonical_signature(const std::string& name);

}  // namespace grove::reward
