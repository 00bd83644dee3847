// The GROVE reward prompt (seed 000 B.1, E.1), generated from the loaded model.
//
// Seven parts, in order: role, goal, environment description, agent specification
// (every body and dof by name and index), example template, design principles (with
// the four tips of B.1), and the verbatim task instruction. build_feedback() is the
// follow-up message of the Eureka loop: the errors of the previous round verbatim.
#pragma once

#include <string>
#include <vector>

#include "engine/reward/program/reward_inputs.h"

namespace grove::reward {

struct Prompt {
  std::string system;  // role
  std::string user;    // goal .. instruction
  std::vector<std::pair<std::string, std::string>> parts;  // (part name, text) for display and tests
};

Prompt build_reward_prompt(const std::string& instruction, const RewardModelInfo& info);

// One failed sample's feedback: what went wrong (stage, verbatim error), for the next round.
std::string build_feedback(const std::vector<std::string>& sample_reports);

}  // namespace grove::reward
