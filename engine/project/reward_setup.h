// Reward setup for a run: author (or read) the reward program, validate it in the
// sandbox, compile it, and wrap it in the combined reward r = w_L R_L + w_V R_V + ...
// Each program version is saved in the run folder (reward/program_vN.py with its
// provenance and normalisation record) so a run can always show what it optimised.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "engine/env/step_batch.h"
#include "engine/project/project_file.h"
#include "engine/project/run_observer.h"

namespace grove::model { struct ModelSpec; }
namespace grove::reward { class CombinedReward; class RewardProgram; }

namespace grove::project {

struct RunReward {
  std::string source;        // the program as authored (before normalisation)
  std::string author;        // offline | llm | file
  std::string provenance;
  std::vector<std::string> rewrites;  // normalisation record, one line each
  std::vector<std::string> components;
  std::shared_ptr<reward::RewardProgram> program;
  std::shared_ptr<reward::CombinedReward> combined;  // what envs and planners call
  int version = 1;
};

// Throws ProjectError when the author refuses or fails (the message carries the
// author's words and, for the offline author, the nearest supported phrasings).
// run_dir may be empty (nothing saved).
RunReward setup_reward(const Project& project, const model::ModelSpec& spec,
                       const std::string& run_dir, RunObserver* observer);

// Writes run_dir/reward/program_vN.py and program_vN.json for reward.version.
void save_reward_version(const RunReward& reward, const std::string& run_dir);

}  // namespace grove::project
