// EngineParts: the Controller's bridge to the engine — model loading, reward authoring and
// programs, the preview runner, the trainer, scorers and export jobs. Called only from the
// Controller's worker thread; each part that is missing or fails to start says so in the
// state (`unavailable`) instead of failing the studio.
#pragma once

#include <functional>
#include <memory>
#include <string>

#include "app/studio/core/studio_state.h"

namespace grove::project { struct Project; }

namespace grove::studio {

using LogFn = std::function<void(Level, const std::string&)>;

class EngineParts {
 public:
  virtual ~EngineParts() = default;
  // Fills the `unavailable` fields of parts this build cannot run.
  virtual void describe(StudioState& st) = 0;

  virtual void open_project(const project::Project& p, StudioState& st) = 0;  // loads the model
  virtual void close_project(StudioState& st) = 0;       // stops preview and training
  virtual void store_into(project::Project& p) = 0;      // weights, program, solver into the file

  virtual void test_connection(StudioState& st) = 0;
  virtual void author(const project::Project& p, StudioState& st) = 0;  // blocks the worker only
  virtual void set_program(const std::string& source, const std::string& provenance,
                           StudioState& st) = 0;
  virtual void set_weight(const std::string& component, double weight, StudioState& st) = 0;

  virtual void set_preview(bool on, StudioState& st) = 0;
  virtual void preview_settings(StudioState& st) = 0;
  virtual void sim_control(int op, StudioState& st) = 0;  // SimControl::Op, or -1 for speed

  // Solver, envs, learning rate, steps, iterations into the session project (TrainSettings).
  virtual void train_settings(const struct TrainSettings& c, StudioState& st) = 0;
  virtual void train_start(const project::Project& p, int iterations, StudioState& st) = 0;
  virtual void train_control(int op, bool checkpoint, StudioState& st) = 0;  // TrainControl::Op
  virtual void play_best(StudioState& st) = 0;

  virtual void compare_styles(StudioState& st) = 0;
  virtual void record_video(const std::string& path, double seconds, StudioState& st) = 0;
  virtual void contact_sheet(const std::string& path, StudioState& st) = 0;
  virtual void render_batch(const project::Project& p, StudioState& st) = 0;

  // Copies live snapshots (preview, trainer, jobs) into the state; cheap, called ~30 times/s.
  virtual void poll(StudioState& st) = 0;
  // Stops everything; training writes a checkpoint first.
  virtual void shutdown(StudioState& st) = 0;
};

std::unique_ptr<EngineParts> make_engine_parts(LogFn log);

}  // namespace grove::studio
