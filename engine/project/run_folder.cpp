#include "engine/project/run_folder.h"

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <ctime>
#include <filesystem>
#include <regex>

namespace grove::project {

namespace fs = std::filesystem;

std::string slug(const std::string& name) {
  std::string out;
  for (char c : name) {
    if (std::isalnum(static_cast<unsigned char>(c))) out += static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    else if (!out.empty() && out.back() != '-') out += '-';
  }
  while (!out.empty() && out.back() == '-') out.pop_back();
  return out.empty() ? "run" : out;
}

void write_file_atomic(const std::string& path, const std::string& text) {
  std::string tmp = path + ".tmp";
  int fd = ::open(tmp.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  if (fd < 0) throw ProjectError(path + ": cannot write (" + std::strerror(errno) + ")");
  size_t off = 0;
  while (off < text.size()) {
    ssize_t n = ::write(fd, text.data() + off, text.size() - off);
    if (n <= 0) {
      ::close(fd);
      ::unlink(tmp.c_str());
      throw ProjectError(path + ": write failed (" + std::strerror(errno) + ")");
    }
    off += static_cast<size_t>(n);
  }
  ::fsync(fd);
  ::close(fd);
  if (std::rename(tmp.c_str(), path.c_str()) != 0) {
    ::unlink(tmp.c_str());
    throw ProjectError(path + ": cannot replace the file (" + std::strerror(errno) + ")");
  }
}

std::string create_run_folder(const Project& project, const std::string& root) {
  fs::path base = root.empty() ? fs::path(project.resolve(project.output.dir)) : fs::path(root);
  std::error_code ec;
  fs::create_directories(base, ec);
  if (ec) throw ProjectError(base.string() + ": cannot create the runs folder (" + ec.message() + ")");
  std::time_t now = std::time(nullptr);
  std::tm tm{};
  gmtime_r(&now, &tm);
  char stamp[32];
  std::strftime(stamp, sizeof stamp, "%Y%m%d-%H%M%S", &tm);
  std::string stem = slug(project.name) + "-" + stamp;
  for (int n = 0; n < 1000; ++n) {
    fs::path dir = base / (n == 0 ? stem : stem + "-" + std::to_string(n));
    // create_directory is atomic: false when it exists, so two runs never share a folder.
    if (fs::create_directory(dir, ec)) {
      write_file_atomic((dir / "project.toml").string(), to_toml(project));
      return dir.string();
    }
    if (ec) throw ProjectError(dir.string() + ": cannot create the run folder (" + ec.message() + ")");
  }
  throw ProjectError(base.string() + ": too many runs with the same name this second");
}

std::string RunFolder::studio_dir(const Project& p) {
  return (fs::path(p.resolve(p.output.dir)) / ("studio-" + p.name)).string();
}

std::string RunFolder::project_file() const { return (fs::path(dir_) / "project.toml").string(); }
std::string RunFolder::reward_dir() const { return (fs::path(dir_) / "reward").string(); }
std::string RunFolder::reward_program(int version) const {
  return (fs::path(reward_dir()) / ("program_v" + std::to_string(version) + ".py")).string();
}
std::string RunFolder::checkpoints_dir() const { return (fs::path(dir_) / "checkpoints").string(); }
std::string RunFolder::best_checkpoint() const { return (fs::path(checkpoints_dir()) / "best.ckpt").string(); }
std::string RunFolder::latest_checkpoint() const { return (fs::path(checkpoints_dir()) / "latest.ckpt").string(); }
std::string RunFolder::previous_checkpoint() const {
  return (fs::path(checkpoints_dir()) / "latest.prev.ckpt").string();
}
std::vector<std::string> RunFolder::play_candidates() const {
  return {best_checkpoint(), latest_checkpoint(), previous_checkpoint()};
}
std::string RunFolder::metrics_csv() const { return (fs::path(dir_) / "metrics.csv").string(); }
std::string RunFolder::metrics_jsonl() const { return (fs::path(dir_) / "metrics.jsonl").string(); }
std::string RunFolder::result_states() const { return (fs::path(dir_) / "result" / "states.csv").string(); }
std::string RunFolder::renders_dir() const { return (fs::path(dir_) / "renders").string(); }

std::string RunFolder::latest_reward_program() const {
  std::error_code ec;
  fs::path dir = reward_dir();
  if (!fs::is_directory(dir, ec)) return "";
  static const std::regex re("program_v([0-9]+)\\.py");
  long best = -1;
  std::string path;
  for (const auto& e : fs::directory_iterator(dir, ec)) {
    std::smatch m;
    std::string name = e.path().filename().string();
    if (!std::regex_match(name, m, re) || m[1].length() > 9) continue;
    long v = std::stol(m[1]);
    if (v > best) best = v, path = e.path().string();
  }
  return path;
}

}  // namespace grove::project
