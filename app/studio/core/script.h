// Scripts (`grove-studio --script FILE`): one command per line, pushed through the same
// Commands queue the widgets use, so a test drives the real studio under Xvfb.
//
//   # comment                      blank lines and comments are skipped
//   open projects/quickstart.toml  new | save [PATH]
//   instruction raise both arms    author [offline|llm]   program FILE   test-connection
//   preview on|off                 rollouts N   horizon SECONDS   realtime FACTOR
//   sim play|pause|step|reset      speed FACTOR
//   weight NAME VALUE
//   train N                        start training for N iterations and wait for them
//   train-start N                  start without waiting    train pause|resume|stop
//   play-best                      the best checkpoint's policy in the viewport
//   wait SECONDS                   let the studio run (frames keep drawing)
//   style sim|studio   overlay skeleton|contacts|forces|com|support|info|timings on|off   camera free|track|NAME
//   screenshot PATH    video PATH [SECONDS]   sheet PATH   compare-styles   render-batch
//   measure            restart the --report frame statistics (benchmarks: after set-up)
//   solver mpc|ppo|sac|dqn   the Training panel's solver (saved with the project)
//   layout-check PATH  write every window's text that does not fit its window (JSON)
//   panel training|joints|scoring|export|project   bring that tab to the front
//   log TEXT           quit
//
//   expect-fail LINE   run LINE and require it to fail (a refused instruction, a bad path):
//                      the failure is logged and the script goes on; if LINE succeeds the
//                      script fails there
//   on-error continue|stop   after `continue`, a failed line is logged and the script goes
//                      on; the session still exits 1 at the end, naming every failed line
//
// Every line waits until its command is finished (or failed) before the next one starts;
// `video` also waits until the file is written. Parse errors and run-time failures name the
// script file and line.
#pragma once

#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "app/studio/core/commands.h"
#include "app/studio/core/studio_state.h"

namespace grove::studio {

struct ScriptError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

struct ScriptStep {
  int line = 0;
  std::string text;                 // the line as written, trimmed
  std::optional<Command> command;   // pushed, then waited for
  double wait_s = 0.0;              // `wait`: seconds to let run
  int train_iterations = 0;         // `train N`: wait until N more iterations are done
  bool wait_export = false;         // `video`: wait until the recording is written
  bool expect_fail = false;         // `expect-fail LINE`: the step must fail
  int on_error = 0;                 // `on-error`: 1 continue, 2 stop (0: not this verb)
};

// Parses a whole script; throws ScriptError "FILE:LINE: message" on the first bad line.
// Relative paths stay as written (resolved against the working directory when run).
std::vector<ScriptStep> parse_script(const std::string& text, const std::string& file);
std::vector<ScriptStep> load_script(const std::string& path);

// Which command kind finished: the Controller and the window acknowledge separately.
struct Acks {
  uint64_t controller_done = 0;
  uint64_t window_done = 0;
  uint64_t failed_seq = 0;
  std::string failed_reason;
};

// Runs steps one at a time from the UI loop: call step() once a frame.
class ScriptRunner {
 public:
  ScriptRunner(std::vector<ScriptStep> steps, std::string file, double step_timeout_s = 180.0);
  enum class Status { Running, Done, Failed };
  Status step(const StudioState& state, const Acks& acks, Commands& queue, double now_s);
  const std::string& error() const { return error_; }
  // Lines that failed while `on-error continue` was in force (the session exits 1).
  const std::vector<std::string>& failures() const { return failures_; }
  // Messages for the log since the last call (expected failures, with their reasons).
  std::vector<std::string> take_notes();
  bool finished() const { return next_ >= steps_.size() && !waiting_; }

 private:
  // A failed step: ends the script, or (on-error continue) is recorded; returns true when
  // the script goes on.
  bool fail(const ScriptStep& s, const std::string& why);
  std::vector<ScriptStep> steps_;
  std::string file_;
  double timeout_s_;
  size_t next_ = 0;
  bool waiting_ = false;
  uint64_t seq_ = 0;
  bool window_cmd_ = false;
  bool acked_ = false;
  double started_ = 0.0;
  int64_t train_base_ = 0;
  bool keep_going_ = false;
  std::string error_;
  std::vector<std::string> failures_;
  std::vector<std::string> notes_;
};

}  // namespace grove::studio
