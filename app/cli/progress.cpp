#include "app/cli/progress.h"

#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace grove::cli {

ProgressBar::ProgressBar(bool enabled) : enabled_(enabled), tty_(::isatty(STDERR_FILENO) != 0) {}

ProgressBar::~ProgressBar() { finish(); }

void ProgressBar::update(const std::string& stage, long done, long total, const std::string& detail) {
  update(stage, total > 0 ? double(done) / double(total) : 1.0,
         detail.empty() ? std::to_string(done) + "/" + std::to_string(total) : detail);
}

void ProgressBar::update(const std::string& stage, double fraction, const std::string& detail) {
  if (!enabled_) return;
  fraction = std::clamp(std::isfinite(fraction) ? fraction : 0.0, 0.0, 1.0);
  int percent = static_cast<int>(fraction * 100.0);
  auto now = std::chrono::steady_clock::now();
  bool new_stage = stage != last_stage_;
  if (new_stage && open_) finish();
  if (tty_) {
    // Redraw at most ~20 times a second, always at the end of a stage.
    if (!new_stage && percent != 100 && now - last_draw_ < std::chrono::milliseconds(50)) return;
    const int width = 28;
    int filled = static_cast<int>(fraction * width);
    std::fprintf(stderr, "\r%-8s [%s%s] %3d%% %s\033[K", stage.c_str(), std::string(filled, '#').c_str(),
                 std::string(width - filled, '.').c_str(), percent, detail.c_str());
    open_ = true;
  } else {
    // Not a terminal: a line per 10% step, so logs show progress without flooding.
    if (!new_stage && percent / 10 == last_percent_ / 10 && percent != 100) return;
    if (!new_stage && percent == last_percent_) return;
    std::fprintf(stderr, "%s %3d%% %s\n", stage.c_str(), percent, detail.c_str());
  }
  std::fflush(stderr);
  last_stage_ = stage;
  last_percent_ = percent;
  last_draw_ = now;
}

void ProgressBar::finish() {
  if (open_) std::fprintf(stderr, "\n");
  open_ = false;
}

}  // namespace grove::cli
