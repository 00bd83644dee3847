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

#include "app/studio/core/commands.h"
#include "app/studio/parts/engine_parts.h"
#include "engine/model/model_spec.h"
#include "engine/project/project_file.h"

namespace grove::project { class Session; }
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

  void train_settings(const TrainSettings& c, StudioState& st) override;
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
  void show_training_settings(StudioState& st);  // the session project's solver -> panel
  // parts_export.cpp
  void make_scorer(StudioState& st);
  void poll_scoring(StudioState& st);
  render::GlFrameSource& frames();  // created on first use (headless GL on this thread)
  // parts_reward.cpp: the Reward panel's rows from the session's program and weights.
  void show_components(StudioState& st);
  double assist_reference_nm_ = 0.0;  // m g h of the previewed model
  double assist_share_sum_ = 0.0;
  int64_t assist_share_count_ = 0;
  const project::Project& project() const;

  LogFn log_;
  // The engine session: project, model, reward, preview, training and play
  // (engine/project/session.h); everything here is presentation around it.
  std::unique_ptr<project::Session> session_;
  std::shared_ptr<const model::ModelSpec> spec_;  // the session's model (viewport, exports)
  size_t transcript_seen_ = 0;  // bytes of llm_transcript.jsonl already in the log

  uint64_t preview_seen_ = 0;
  std::unique_ptr<class LiveInspector> inspector_;  // joints, contacts, live no-fall (live_inspector.h)
  bool preview_on_ = false;

  int64_t trainer_seen_ = -1;
  size_t trainer_messages_ = 0;  // trainer messages already logged
  uint64_t play_seen_ = 0;

  // Scoring and off-screen frames.
  std::unique_ptr<render::GlFrameSource> frames_;
  std::unique_ptr<reward::score::Scorer> scorer_;
  std::string scorer_error_;
  double last_score_time_ = -1.0;
  std::vector<std::string> outputs_;
  std::thread batch_;  // a render::run_batch job on its own thread
  std::atomic<bool> batch_running_{false};
  std::atomic<int> batch_rc_{0};
  std::string batch_message_;  // written by the batch thread before batch_running_ = false
  // A video being recorded from the preview's frames (parts_export.cpp).
  struct Recording;
  std::unique_ptr<Recording> recording_;
  void poll_recording(StudioState& st);
  void finish_recording(StudioState& st);  // closes the file with the frames so far
};

}  // namespace grove::studio
