#include "engine/project/run_folder.h"

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <ctime>
#include <filesystem>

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

}  // namespace grove::project
