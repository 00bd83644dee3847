#include "engine/project/policy_player.h"

#include <filesystem>

#include "engine/learn/algorithm.h"
#include "engine/learn/trainer.h"
#include "engine/project/run_configs.h"
#include "engine/reward/combined_reward.h"
#include "engine/sim/world.h"

namespace grove::project {

LoadedPolicy load_policy(const std::vector<std::string>& candidates) {
  LoadedPolicy out;
  std::error_code ec;
  for (const auto& c : candidates) {
    if (!std::filesystem::exists(c, ec)) continue;
    try {
      out.algorithm = std::shared_ptr<learn::Algorithm>(learn::load_algorithm_from_checkpoint(c, &out.meta).release());
      out.path = c;
      break;
    } catch (const std::exception& e) {
      out.rejected.push_back(std::string("rejected checkpoint: ") + e.what());
    }
  }
  return out;
}

PolicyPlayer::PolicyPlayer(const Project& p, std::shared_ptr<const model::ModelSpec> spec,
                           std::shared_ptr<RunReward> reward, std::shared_ptr<learn::Algorithm> algorithm)
    : reward_(std::move(reward)), algorithm_(std::move(algorithm)) {
  task_ = task_config(p, std::move(spec), reward_ ? std::shared_ptr<env::BatchReward>(reward_->combined) : nullptr);
  env_ = env::make_task(task_);
}

void PolicyPlayer::reset(uint64_t seed, bool randomize) {
  env::Info info;
  obs_ = env_->reset(seed, env::ResetOptions{randomize}, &info);
}

env::StepResult PolicyPlayer::step() {
  env::StepResult r = env_->step(algorithm_->act(obs_, 1, true));
  obs_ = r.obs;
  return r;
}

std::vector<float> PolicyPlayer::body_states() const { return env_->world().body_states(); }

}  // namespace grove::project
