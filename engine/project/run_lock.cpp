#include "engine/project/run_lock.h"

#include <fcntl.h>
#include <sys/file.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <filesystem>

#include "engine/model/input_file.h"

namespace grove::project {

namespace fs = std::filesystem;

RunFolderLock::RunFolderLock(const std::string& run_dir, const std::string& what) {
  std::error_code ec;
  fs::create_directories(run_dir, ec);
  const std::string path = (fs::path(run_dir) / "run.lock").string();
  fd_ = ::open(path.c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0644);
  if (fd_ < 0) throw ProjectError(path + ": cannot open the run folder lock: " + std::strerror(errno));
  if (::flock(fd_, LOCK_EX | LOCK_NB) != 0) {
    const int err = errno;
    std::string holder;
    char buf[512];
    ssize_t n = ::pread(fd_, buf, sizeof buf - 1, 0);
    if (n > 0) holder = model::quote_for_message(std::string(buf, (size_t)n), 200);
    ::close(fd_);
    fd_ = -1;
    if (err == EWOULDBLOCK)
      throw RunFolderBusy(run_dir + ": the run folder is in use by " + (holder.empty() ? "another process" : holder) +
                         "; wait for it to finish or stop it (one writer per run folder)");
    throw ProjectError(path + ": cannot lock the run folder: " + std::strerror(err));
  }
  // Holder record: "process 1234 (grove train --resume)".
  const std::string me = "process " + std::to_string(::getpid()) + " (" + what + ")";
  if (::ftruncate(fd_, 0) == 0) {
    ssize_t w = ::pwrite(fd_, me.data(), me.size(), 0);
    (void)w;
  }
}

RunFolderLock::~RunFolderLock() {
  if (fd_ >= 0) ::close(fd_);  // releases the flock
}

std::string this_process_command(const std::string& fallback) {
  std::string args;
  try {
    args = model::read_input_file("/proc/self/cmdline", 64 * 1024, "command line");
  } catch (const std::exception&) {
    return fallback;
  }
  // NUL-separated arguments; the program by its file name.
  std::string out;
  size_t start = 0;
  for (int i = 0; start < args.size(); ++i) {
    size_t end = args.find('\0', start);
    if (end == std::string::npos) end = args.size();
    std::string a = args.substr(start, end - start);
    if (i == 0) a = fs::path(a).filename().string();
    if (!out.empty()) out += ' ';
    out += a;
    start = end + 1;
  }
  return out.empty() ? fallback : out;
}

std::vector<std::string> keep_earlier_metrics(const std::string& run_dir) {
  std::vector<std::string> kept;
  for (const char* name : {"metrics.jsonl", "metrics.csv"}) {
    const fs::path f = fs::path(run_dir) / name;
    std::error_code ec;
    if (!fs::exists(f, ec)) continue;
    fs::path to;
    for (int k = 1;; ++k) {
      to = f.parent_path() / (f.stem().string() + ".before-fresh-start-" + std::to_string(k) + f.extension().string());
      if (!fs::exists(to, ec)) break;
    }
    fs::rename(f, to, ec);
    if (ec) throw ProjectError(f.string() + ": cannot keep the earlier metrics (" + ec.message() + ")");
    kept.push_back(to.string());
  }
  return kept;
}

}  // namespace grove::project
