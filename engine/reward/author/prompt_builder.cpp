#include "engine/reward/author/prompt_builder.h"

#include <sstream>

#include "engine/reward/author/posture_mode.h"

namespace grove::reward {

namespace {
// Tip 6: what the posture layer (reward/posture_reward.h) already adds for this instruction.
std::string posture_guidance(PostureMode m) {
  if (m == PostureMode::Down)
    return "6. This instruction ends on the ground, so no balance terms are added for it: write terms for the "
           "target posture itself (which bodies touch the ground, their heights, the trunk's orientation).";
  std::string which = m == PostureMode::Stand    ? "head height over the feet, capture-point balance, centre-of-mass "
                                                   "velocity, joint velocity, an upright trunk and the stance"
                      : m == PostureMode::Lower  ? "capture-point balance, centre-of-mass velocity, joint velocity and "
                                                   "the stance (the head may go low)"
                      : m == PostureMode::Move   ? "head height over the feet, an upright trunk and joint velocity"
                                                 : "head height and an upright trunk";
  return std::string("6. The system adds posture and balance terms for this instruction (posture mode ") +
         to_string(m) + ": " + which +
         ") and multiplies your reward by a gate that is 0 once the character has fallen, so a skill done while "
         "falling earns nothing. Do not write balance or upright terms yourself; write the skill.";
}
}  // namespace

Prompt build_reward_prompt(const std::string& instruction, const RewardModelInfo& info) {
  Prompt p;
  const size_t B = info.body_names.size();
  const std::string model = info.name.empty() ? std::string("character") : info.name;
  // 1. Role.
  std::string role =
      "You are a reward engineer specialising in robot learning and motion synthesis, trying to write reward "
      "functions to solve reinforcement learning tasks as effectively as possible.";
  // 2. Goal.
  std::string goal =
      "Your goal is to write a reward function for the environment that will help a physics-based " + model +
      " character with " + std::to_string(B) +
      " bodies learn the task described in the text. There are other components in the system that keep the "
      "character upright and moving like a human being, so your job is only to write a minimal but complete "
      "reward function that captures the essence of the described task.";
  // 3. Environment.
  std::string envd = "In the simulator, z is the up axis (gravity points along -z); units are metres, seconds "
                     "and radians.\n\n" + describe_inputs(info);
  // 4. Agent specification: every body by name and index, and how to read it.
  std::ostringstream agent;
  agent << "You can read each body's position, rotation, velocity and angular velocity from the tensors; the "
           "order is the body order above:\n\n```python\n";
  for (size_t i = 0; i < B && i < 3; ++i) {
    const std::string& n = info.body_names[i];
    agent << n << "_pos, " << n << "_rot, " << n << "_vel, " << n << "_ang_vel = body_pos[:, " << i
          << ", :], body_rot[:, " << i << ", :], body_vel[:, " << i << ", :], body_ang_vel[:, " << i << ", :]\n";
  }
  agent << "# ...\n";
  for (size_t i = 0; i < B; ++i) agent << info.body_names[i] << "_pos = body_pos[:, " << i << ", :]\n";
  agent << "```\n";
  // 5. Example template.
  std::string tmpl =
      "The reward function will be compiled with TorchScript (torch.jit), so make sure the code is compatible "
      "with TorchScript (use torch tensors, not numpy arrays; no Python globals). The signature is:\n\n"
      "```python\n"
      "def compute_reward(body_pos: torch.Tensor, body_rot: torch.Tensor, body_vel: torch.Tensor,\n"
      "                   body_ang_vel: torch.Tensor, dof_pos: torch.Tensor, dof_vel: torch.Tensor,\n"
      "                   contacts: torch.Tensor, progress: torch.Tensor) -> Tuple[torch.Tensor, Dict[str, torch.Tensor]]:\n"
      "    head_pos = body_pos[:, " + std::to_string(B > 2 ? 2 : 0) + ", :]\n"
      "    ...\n"
      "    return reward, {\"component_name\": component}\n"
      "```\n\n"
      "Make sure any new tensor or variable you introduce is on the same device as the input tensors. The output "
      "of the reward function should consist of two items:\n"
      "- the total reward, a tensor of shape [N],\n"
      "- a dictionary of each individual reward component, each of shape [N].\n\n"
      "The code output should be formatted as a python code string: ```python ... ```.";
  // 6. Design principles and the tips of B.1.
  std::string principles =
      "Some helpful tips for writing the reward function code:\n"
      "1. You may find it helpful to normalize the reward to a fixed range by applying transformations like "
      "`torch.exp` to the overall reward or its components.\n"
      "2. If you choose to transform a reward component, then you must also introduce a temperature parameter "
      "inside the transformation function; this parameter must be a named variable in the reward function and it "
      "must not be an input variable. Each transformed reward component should have its own temperature "
      "variable.\n"
      "3. Make sure the type of each input variable is correctly specified; a float input variable should not be "
      "specified as `torch.Tensor`.\n"
      "4. Most importantly, the reward code's input variables must contain only the inputs listed above. Under no "
      "circumstance can you introduce new input variables.\n"
      "5. Prefer a few sparse, well-shaped components with temperatures of the scale of the errors they measure "
      "(a term that is ~0 until the motion is almost done gives the optimiser nothing to climb).\n" +
      posture_guidance(posture_for_instruction(instruction));
  // 7. The instruction, verbatim.
  std::string task = "Write a reward function for the following task: " + instruction;

  p.system = role;
  p.parts = {{"role", role},           {"goal", goal},           {"environment", envd},
             {"agent", agent.str()},   {"template", tmpl},       {"principles", principles},
             {"instruction", task}};
  std::ostringstream u;
  for (size_t i = 1; i < p.parts.size(); ++i) u << p.parts[i].second << "\n\n";
  p.user = u.str();
  return p;
}

std::string build_feedback(const std::vector<std::string>& reports) {
  std::ostringstream o;
  o << "The reward function" << (reports.size() > 1 ? "s" : "")
    << " you wrote could not be used. Here is what happened, verbatim:\n\n";
  for (size_t i = 0; i < reports.size(); ++i) o << "Sample " << i + 1 << ":\n" << reports[i] << "\n";
  o << "Please fix the problems and write the complete reward function again, in one ```python``` block, with "
       "the same signature.";
  return o.str();
}

}  // namespace grove::reward
