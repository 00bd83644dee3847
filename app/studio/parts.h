// Private to app/studio: the EngineParts implementation, split by responsibility over
// engine_parts.cpp (project, model, polling), parts_reward.cpp (authoring, programs, weights),
// parts_preview.cpp (the MPC preview), parts_training.cpp (the background trainer) and
// parts_export.cpp (scoring, compare styles, video, contact sheet, render batch).
// Every method runs on the Controller's worker thread.
#pragma once

#include <atomic>
#include <map>
#include <memory>
#include <mutex>
#include <string>
#include <thread>
#include <utility>
#include <vector>

#include "app/studio/engine_parts.h"
#include "engine/model/model_spec.h"
#include "engine/project/project_file.h"
#include "engine/reward/reward_inputs.h"

namespace grove::env { class BatchReward; class WeightedReward; }
namespace grove::reward { class CombinedReward; }
namespace grove::plan { class Preview; }
namespace grove::learn { class Trainer; }
namespace grove::render { class GlFrameSource; }
namespace grove::reward::score { class Scorer; }

namespace grove::studio {

class Parts : public EngineParts {
 public:
  explicit Parts(LogFn log);
  ~Parts() override;

  void describe(StudioState& st) override;
  void open_project(const project::Project& p, StudioState& st) override;
  void close_project(StudioState& st) override;
  void store_into(project::Project& p) override;

  void test_connection(StudioState& st) override;
  void author(const project::Project& p, StudioState& st) override;
  void set_program(const std::string& source, const std::string& provenance, StudioState& st) override;
  void set_weight(const std::string& component, double weight, StudioState& st) override;

  void set_preview(bool on, StudioState& st) override;
  void preview_settings(StudioState& st) override;
  void sim_control(int op, StudioState& st) override;

  void train_start(const project::Project& p, int iterations, StudioState& st) override;
  void train_control(int op, bool checkpoint, StudioState& st) override;
  void play_best(StudioState& st) override;

  void compare_styles(StudioState& st) override;
  void record_video(const std::string& path, double seconds, StudioState& st) override;
  void contact_sheet(const std::string& path, StudioState& st) override;
  void render_batch(const project::Project& p, StudioState& st) override;

  void poll(StudioState& st) override;
  void shutdown(StudioState& st) override;

 private:
  // parts_preview.cpp
  void start_preview(StudioState& st);
  void stop_preview();
  void poll_preview(StudioState& st);
  // parts_training.cpp
  void poll_training(StudioState& st);
  void stop_training(bool checkpoint);
  // parts_export.cpp
  void make_scorer(StudioState& st);
  void poll_scoring(StudioState& st);
  render::GlFrameSource& frames();  // created on first use (headless GL on this thread)
  // parts_reward.cpp. What the preview and every training env evaluate: the program with the
  // studio's per-component weights, inside the combined reward r = w_L R_L + w_V R_V + ...
  // (reward/combined_reward.h) whose weights are the project's [reward] w_* keys.
  struct RewardStack {
    std::shared_ptr<env::WeightedReward> weighted;
    std::shared_ptr<reward::CombinedReward> combined;
  };
  RewardStack make_reward() const;  // a fresh program instance
  void focus_preview();             // the preview planner's exploration focus from source_
  double assist_reference_nm_ = 0.0;  // m g h of the previewed model
  double assist_share_sum_ = 0.0;
  int64_t assist_share_count_ = 0;
  void apply_weights();             // to every live stack

  LogFn log_;
  project::Project project_;
  std::shared_ptr<const model::ModelSpec> spec_;
  reward::RewardModelInfo info_;

  // The reward: validated source, its components and the user's weights.
  std::string source_;
  std::string source_author_ = "untrusted";  // "offline" only for the built-in author's programs
  mutable std::shared_ptr<env::BatchReward> sandboxed_program_;  // make_reward()'s child for source_
  mutable std::string sandboxed_source_;
  std::vector<std::string> components_;
  std::map<std::string, double> weight_of_;
  size_t transcript_seen_ = 0;  // bytes of llm_transcript.jsonl already in the log

  // Preview.
  std::unique_ptr<plan::Preview> preview_;
  uint64_t preview_seen_ = 0;
  bool preview_on_ = false;

  RewardStack preview_reward_;
  // Training: one stack per env (shared with the trainer's hooks).
  std::vector<RewardStack> train_rewards_;
  std::unique_ptr<learn::Trainer> trainer_;
  int64_t trainer_seen_ = -1;
  int train_target_ = 0;
  size_t trainer_messages_ = 0;  // trainer messages already logged

  // Play best: the best checkpoint's policy acting in one env of the task, on its own
  // thread, paced to real time; the viewport shows it (parts_training.cpp).
  std::thread play_;
  std::atomic<bool> play_stop_{false};
  std::mutex play_mu_;
  std::vector<float> play_states_;
  uint64_t play_version_ = 0, play_seen_ = 0;
  std::string play_error_;
  void stop_play();

  // Scoring and off-screen frames.
  std::unique_ptr<render::GlFrameSource> frames_;
  std::unique_ptr<reward::score::Scorer> scorer_;
  std::string scorer_error_;
  double last_score_time_ = -1.0;
  std::vector<std::string> outputs_;
  std::thread batch_;  // a launched `grove render --batch`
  std::atomic<bool> batch_running_{false};
  std::atomic<int> batch_rc_{0};
  // A video being recorded from the preview's frames (parts_export.cpp).
  struct Recording;
  std::unique_ptr<Recording> recording_;
  void poll_recording(StudioState& st);
};

}  // namespace grove::studio
