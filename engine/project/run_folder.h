// Run folders: every `grove run` writes into its own folder
//   <output.dir>/<project name>-<YYYYmmdd-HHMMSS>[-N]/
// holding a copy of the project (project.toml), the reward program versions, logs,
// checkpoints, the result trajectory, videos and the report.
#pragma once

#include <string>
#include <vector>

#include "engine/project/project_file.h"

namespace grove::project {

// The layout of one run folder, in one place: every writer and reader (grove run / train /
// play, the studio, reports) asks it for paths instead of spelling them.
//   project.toml                      the project as run
//   reward/program_vN.{py,json}       reward program versions and their provenance
//   checkpoints/{best,latest,latest.prev}.ckpt   (written by learn::Trainer under these names)
//   metrics.csv, metrics.jsonl, tensorboard/
//   result/states.csv                 the result trajectory
//   renders/                          the studio's render batches
// The studio's runs live in <output.dir>/studio-<project name>/ (studio_dir).
class RunFolder {
 public:
  explicit RunFolder(std::string dir) : dir_(std::move(dir)) {}
  const std::string& dir() const { return dir_; }
  static std::string studio_dir(const Project& project);

  std::string project_file() const;
  std::string reward_dir() const;
  std::string reward_program(int version) const;  // reward/program_vN.py
  std::string latest_reward_program() const;      // the largest N on disk, "" when none
  std::string checkpoints_dir() const;
  std::string best_checkpoint() const;
  std::string latest_checkpoint() const;
  std::string previous_checkpoint() const;        // latest.prev.ckpt
  // The checkpoints to play, in order of preference: best, latest, previous.
  std::vector<std::string> play_candidates() const;
  std::string metrics_csv() const;
  std::string metrics_jsonl() const;
  std::string result_states() const;              // result/states.csv
  std::string renders_dir() const;

 private:
  std::string dir_;
};

// Creates a new, empty run folder (never reuses one). `root` overrides
// output.dir when non-empty. Writes project.toml into it.
std::string create_run_folder(const Project& project, const std::string& root = "");
// Writes text to path atomically (temp + fsync + rename). Throws ProjectError.
void write_file_atomic(const std::string& path, const std::string& text);
// A safe folder name from a project name ("My bow!" -> "my-bow").
std::string slug(const std::string& name);

}  // namespace grove::project
