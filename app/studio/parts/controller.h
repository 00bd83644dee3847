// Controller: applies Commands. Owns the Project, the model, the preview runner, the trainer
// and the authoring/export jobs; runs them on its own worker thread (and theirs), never on
// the UI thread. The UI thread calls submit() and copy_state(), neither of which waits for
// work: submit() queues, copy_state() copies the last published StudioState under a short lock.
#pragma once

#include <condition_variable>
#include <deque>
#include <memory>
#include <mutex>
#include <string>
#include <thread>

#include "app/studio/core/commands.h"
#include "app/studio/core/settings.h"
#include "app/studio/core/studio_state.h"

namespace grove::studio {

struct ControllerOptions {
  Settings settings;
  std::string settings_path;  // where recent projects / LLM settings are saved ("" = never)
  bool echo_log = false;      // also print log lines to stdout (scripted runs: the log is the record)
};

class Controller {
 public:
  explicit Controller(ControllerOptions options);
  ~Controller();  // shutdown()
  Controller(const Controller&) = delete;
  Controller& operator=(const Controller&) = delete;

  // Queues a command for the worker thread (never blocks on work).
  void submit(Queued q);
  // The last published state (a copy; the log only when it changed).
  void copy_state(StudioState& out) const;
  // Log from the UI thread (window-side commands, GL messages).
  void log(Level level, const std::string& text);

  // Stops preview and training (training writes a checkpoint first), then the worker.
  // Blocks: call it after the last frame.
  void shutdown();

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace grove::studio
