// A terminal progress bar on stderr for long CLI work: one line redrawn in place
// on a terminal, occasional plain lines otherwise (logs, CI), never on stdout so
// JSON and summaries stay clean.
#pragma once

#include <chrono>
#include <string>

namespace grove::cli {

class ProgressBar {
 public:
  explicit ProgressBar(bool enabled = true);
  ~ProgressBar();
  // fraction in [0, 1]; stage and detail are shown next to the bar.
  void update(const std::string& stage, double fraction, const std::string& detail = "");
  void update(const std::string& stage, long done, long total, const std::string& detail = "");
  // Ends the current line (if one is open).
  void finish();

 private:
  bool enabled_;
  bool tty_;
  bool open_ = false;
  std::string last_stage_;
  int last_percent_ = -1;
  std::chrono::steady_clock::time_point last_draw_{};
};

}  // namespace grove::cli
