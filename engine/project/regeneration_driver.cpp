#include "engine/project/regeneration_driver.h"

#include <cmath>

#include "engine/reward/combined_reward.h"
#include "engine/reward/program/reward_program.h"

namespace grove::project {

RegenerationDriver::RegenerationDriver(const Project& project, const model::ModelSpec& spec, std::string run_dir,
                                       RunReward* reward, reward::RegenerationRule rule)
    : project_(project), spec_(spec), run_dir_(std::move(run_dir)), reward_(reward), monitor_(rule) {}

std::string RegenerationDriver::after_iteration() {
  if (!reward_ || !reward_->combined) return "";
  double mean = reward_->combined->take_vision_mean();
  if (!std::isfinite(mean)) return "";  // no vision score this iteration
  if (!monitor_.observe(mean)) return "";
  std::lock_guard<std::mutex> l(mu_);
  try {
    pending_ = regenerate_reward(project_, spec_, run_dir_, *reward_);
    has_pending_ = true;
    messages_.push_back("reward regenerated as version " + std::to_string(pending_.version) +
                        " (mean vision score " + std::to_string(mean) + "): " + pending_.provenance);
    monitor_.reset();
    return pending_.source;
  } catch (const std::exception& e) {
    messages_.push_back(std::string("reward regeneration failed, the current program stays: ") + e.what());
    monitor_.reset();
    return "";
  }
}

std::string RegenerationDriver::install(const std::string& source) {
  std::lock_guard<std::mutex> l(mu_);
  if (!has_pending_ || pending_.source != source) {
    // A swap not prepared here (e.g. from the studio's editor): untrusted, into a sandbox.
    try {
      RunReward r = *reward_;
      r.source = source;
      r.version = reward_->version + 1;
      r.provenance = "swapped in during training";
      r.program = std::shared_ptr<reward::RewardProgram>(
          reward::RewardProgram::create_sandboxed(source, reward::reward_model_info(spec_)));
      pending_ = r;
      if (!run_dir_.empty()) save_reward_version(pending_, run_dir_);
    } catch (const std::exception& e) {
      return e.what();
    }
  }
  // The live reward objects stay; only the program inside them changes.
  std::shared_ptr<reward::CombinedReward> combined = reward_->combined;
  std::shared_ptr<env::WeightedReward> weighted = reward_->weighted;
  *reward_ = pending_;
  reward_->combined = combined;
  reward_->weighted = weighted;
  install_language_program(*reward_);
  has_pending_ = false;
  ++regenerations_;
  return "";
}

int RegenerationDriver::regenerations() const {
  std::lock_guard<std::mutex> l(mu_);
  return regenerations_;
}

std::vector<std::string> RegenerationDriver::messages() const {
  std::lock_guard<std::mutex> l(mu_);
  return messages_;
}

}  // namespace grove::project
