#include "engine/project/session.h"

#include <chrono>
#include <filesystem>
#include <stdexcept>

#include "engine/env/weighted_reward.h"
#include "engine/model/model_loader.h"
#include "engine/model/model_spec.h"
#include "engine/project/policy_player.h"
#include "engine/project/run_configs.h"
#include "engine/project/run_folder.h"
#include "engine/project/run_pipeline.h"
#include "engine/project/training.h"
#include "engine/reward/combined_reward.h"
#include "engine/reward/program/program_bodies.h"

namespace grove::project {

namespace fs = std::filesystem;

Session::Session(const Project& project) : project_(project) {
  model::LoadOptions lo;
  lo.strict = project.model.strict;
  const std::string path = project.resolve(project.model.path);
  try {
    spec_ = std::make_shared<const model::ModelSpec>(model::load_model(path, lo));
  } catch (const std::exception& e) {
    throw ProjectError(project.file + ": model.path: " + e.what());
  }
  info_ = reward::reward_model_info(*spec_);
}

Session::~Session() { shutdown(); }

std::string Session::run_dir() const { return RunFolder::studio_dir(project_); }

reward::AuthorResult Session::author() {
  const std::string dir = run_dir();
  if (project_.reward.author == "llm") fs::create_directories(dir);
  return make_author(project_, dir)->author(project_.task.instruction, info_);
}

reward::ValidationResult Session::set_program(const std::string& source, const std::string& author,
                                              const std::string& provenance) {
  reward::ValidationResult v = reward::validate_program(source, info_);
  if (!v.ok) return v;
  source_ = source;
  author_ = author == "offline" ? "offline" : author;
  provenance_ = provenance;
  components_ = v.components;
  // Weights of components this program does not have go (new ones start at 1).
  std::map<std::string, double> kept;
  for (const auto& c : components_) {
    auto it = project_.reward.component_weights.find(c);
    if (it != project_.reward.component_weights.end()) kept[c] = it->second;
  }
  project_.reward.component_weights = kept;
  if (preview_) {
    preview_reward_ = make_reward();
    preview_->set_reward(preview_reward_->combined);
    focus(*preview_);
  }
  if (training_) training_->swap_program(source_, author_);
  return v;
}

void Session::set_weight(const std::string& name, double w) {
  auto& rw = project_.reward;
  if (name == "language") rw.w_language = w;
  else if (name == "vision") rw.w_vision = w;
  else if (name == "task") rw.w_task = w;
  else if (name == "assist") rw.w_assist = w;
  else if (name == "posture") rw.w_posture = w;
  else if (name.rfind("language/", 0) == 0 && name.size() > 9) rw.component_weights[name.substr(9)] = w;
  else throw std::invalid_argument("unknown weight '" + name + "'");
  if (preview_reward_) {
    preview_reward_->combined->set_weights(reward_weights(project_));
    preview_reward_->weighted->set_weights(project_.reward.component_weights);
  }
  if (training_) training_->set_weights(training_weights(project_));
}

double Session::weight(const std::string& name) const {
  const std::map<std::string, double> w = training_weights(project_);
  auto it = w.find(name);
  return it == w.end() ? 1.0 : it->second;
}

std::shared_ptr<RunReward> Session::make_reward(RunObserver* observer) const {
  if (source_.empty()) throw ProjectError("no reward program yet: author one first");
  auto r = std::make_shared<RunReward>();
  r->source = source_;
  r->author = author_;
  r->provenance = provenance_;
  build_reward(project_, *spec_, *r, observer);
  attach_expert_reward(project_, *spec_, *r);
  return r;
}

plan::PreviewConfig Session::preview_config() const { return project::preview_config(project_); }

void Session::focus(plan::Preview& p) const {
  // The planner explores the joints that move the bodies the program reads (as grove run).
  const reward::BodiesRead read = reward::bodies_read(source_, static_cast<int>(spec_->bodies.size()));
  p.set_exploration_focus(read.bodies, read.all);
}

plan::Preview& Session::start_preview(const plan::PreviewConfig& config) {
  stop_preview();
  stop_play();
  preview_reward_ = make_reward();
  preview_ = std::make_unique<plan::Preview>(spec_, config, preview_reward_->combined);
  focus(*preview_);
  preview_->start();
  return *preview_;
}

void Session::stop_preview() {
  if (preview_) preview_->stop();
  preview_.reset();
  preview_reward_.reset();
}

Training& Session::start_training(int64_t iterations) {
  if (project_.task.name == "skill" && source_.empty()) throw ProjectError("no reward yet: author one first");
  if (training_ && training_->running()) throw ProjectError("training is already running");
  stop_play();
  if (project_.solver.name == "mpc")
    throw ProjectError("solver mpc plans, it does not train: choose ppo, sac or dqn");
  training_.reset();
  TrainingOptions o;
  o.run_dir = run_dir();
  o.iterations = iterations > 0 ? iterations : iterations < 0 ? -1 : 0;
  std::shared_ptr<RunReward> reward = project_.task.name == "skill" ? make_reward() : nullptr;
  training_ = std::make_unique<Training>(project_, spec_, reward, o);
  training_->start();
  return *training_;
}

void Session::stop_training(bool checkpoint) {
  if (training_) training_->stop(checkpoint);
}

std::string Session::start_play(const std::string& run_folder) {
  LoadedPolicy policy = load_policy(RunFolder(run_folder).play_candidates());
  if (!policy.algorithm) {
    std::string why = "play: no usable checkpoint in " + RunFolder(run_folder).checkpoints_dir();
    for (const auto& r : policy.rejected) why += "\n  " + r;
    throw ProjectError(why);
  }
  stop_play();
  stop_preview();
  auto player = std::make_shared<PolicyPlayer>(project_, spec_, project_.task.name == "skill" ? make_reward() : nullptr,
                                               policy.algorithm);
  const uint64_t seed = static_cast<uint64_t>(project_.sim.seed);
  const double dt = 1.0 / project_.sim.control_hz;
  play_stop_ = false;
  {
    std::lock_guard<std::mutex> lock(play_mu_);
    play_error_.clear();
  }
  play_ = std::thread([this, player, seed, dt] {
    try {
      player->reset(seed, false);
      auto next = std::chrono::steady_clock::now();
      while (!play_stop_) {
        env::StepResult r = player->step();
        if (r.terminated || r.truncated) player->reset(seed, false);
        {
          std::lock_guard<std::mutex> lock(play_mu_);
          play_states_ = player->body_states();
          ++play_version_;
        }
        next += std::chrono::microseconds(static_cast<int64_t>(dt * 1e6));
        std::this_thread::sleep_until(next);
      }
    } catch (const std::exception& ex) {
      std::lock_guard<std::mutex> lock(play_mu_);
      play_error_ = ex.what();
    }
  });
  return policy.path;
}

void Session::stop_play() {
  play_stop_ = true;
  if (play_.joinable()) play_.join();
}

bool Session::play_snapshot(uint64_t* version, std::vector<float>* states, std::string* error) {
  std::lock_guard<std::mutex> lock(play_mu_);
  if (error) {
    *error = play_error_;
    play_error_.clear();
  }
  if (play_version_ == *version || play_states_.empty()) return false;
  *version = play_version_;
  *states = play_states_;
  return true;
}

void Session::shutdown() {
  stop_play();
  stop_training(true);
  stop_preview();
}

}  // namespace grove::project
