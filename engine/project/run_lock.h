// One writer per run folder (issue #21): two `grove train --resume RUN` at once raced on the
// checkpoints ("cannot rename checkpoints/latest.ckpt ..."). RunFolderLock holds an exclusive
// flock() on RUN/run.lock for its lifetime; the file names the holder's pid and command, so a
// second writer is refused with a message naming the process that holds it. The kernel drops
// the lock when the holder exits, crashed or not: no stale lock survives its process.
#pragma once

#include <string>
#include <vector>

#include "engine/project/project_error.h"

namespace grove::project {

// Another process holds the run folder (the CLI maps it to exit code 4, resource unavailable).
struct RunFolderBusy : ProjectError {
  using ProjectError::ProjectError;
};

class RunFolderLock {
 public:
  // Throws RunFolderBusy "RUN: the run folder is in use by process PID (what)..." when another
  // holder exists, ProjectError when the lock file cannot be made.
  RunFolderLock(const std::string& run_dir, const std::string& what);
  ~RunFolderLock();
  RunFolderLock(const RunFolderLock&) = delete;
  RunFolderLock& operator=(const RunFolderLock&) = delete;

 private:
  int fd_ = -1;
};

// This process's command line as the holder record names it ("grove train P.toml --resume R",
// the program by its file name), read from /proc/self/cmdline; `fallback` when unreadable.
std::string this_process_command(const std::string& fallback);

// Starting fresh in a folder that holds an earlier run's metrics: metrics.jsonl / metrics.csv
// are renamed to metrics.before-fresh-start-N.* (never overwritten). Returns the new names.
std::vector<std::string> keep_earlier_metrics(const std::string& run_dir);

}  // namespace grove::project
