// RunObserver: how a run reports progress without knowing who listens (the CLI
// draws a progress bar, the studio a panel, tests record).
#pragma once

#include <string>

namespace grove::project {

class RunObserver {
 public:
  virtual ~RunObserver() = default;
  // stage: "author", "mpc", "train", "eval", "media"; fraction in [0, 1].
  virtual void progress(const std::string& stage, double fraction, const std::string& detail) {}
  virtual void message(const std::string& text) {}
};

}  // namespace grove::project
