// RegenerationDriver: the reward-regeneration rule of seed 000 C.1 wired to a
// training run. After every iteration it reads the mean vision score R_V of that
// iteration (CombinedReward::take_vision_mean), feeds the RegenerationMonitor and,
// when the rule fires, asks the author for a new program (regenerate_reward). The
// Trainer then swaps it in between iterations through its reward-swap hook, which
// calls install().
#pragma once

#include <mutex>
#include <string>
#include <vector>

#include "engine/project/project_file.h"
#include "engine/project/reward_setup.h"
#include "engine/reward/regeneration.h"

namespace grove::project {

class RegenerationDriver {
 public:
  // reward must outlive the driver; spec too.
  RegenerationDriver(const Project& project, const model::ModelSpec& spec, std::string run_dir, RunReward* reward,
                     reward::RegenerationRule rule = {});
  // Trainer thread, after an iteration. Returns the new program's source when the
  // rule fired (then hand it to Trainer::swap_reward_program), else "".
  std::string after_iteration();
  // Trainer thread, from the reward-swap hook: puts the prepared program into the
  // combined reward. Returns "" or the error (the old program stays).
  std::string install(const std::string& source);
  int regenerations() const;
  std::vector<std::string> messages() const;

 private:
  Project project_;
  const model::ModelSpec& spec_;
  std::string run_dir_;
  RunReward* reward_;
  reward::RegenerationMonitor monitor_;
  RunReward pending_;
  bool has_pending_ = false;
  int regenerations_ = 0;
  mutable std::mutex mu_;
  std::vector<std::string> messages_;
};

}  // namespace grove::project
