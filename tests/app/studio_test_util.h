// Helpers for tests that drive the real grove-studio under Xvfb with a script.
#pragma once

#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include <sys/wait.h>
#include <unistd.h>

#include "tests/sanitizer_slowdown.h"

namespace grove::studio_test {

namespace fs = std::filesystem;

inline bool have_xvfb() { return std::system("command -v xvfb-run >/dev/null 2>&1") == 0; }

inline std::string read(const fs::path& p) {
  std::ifstream in(p);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

struct Session {
  fs::path dir;
  int rc = -1;
  std::string output;
};

inline fs::path fresh_dir(const std::string& name) {
  fs::path d = fs::temp_directory_path() / ("grove_studio_" + name + "_" + std::to_string(::getpid()));
  fs::remove_all(d);
  fs::create_directories(d);
  return d;
}

// Runs `script` in `dir` (session.txt) in a window of width x height; the studio's own
// exit code is kept (xvfb-run's can differ).
inline Session run_studio_script(const fs::path& dir, const std::string& script, int width = 1280, int height = 720,
                                 int timeout_s = 120, const std::string& extra_args = "") {
  Session s;
  s.dir = dir;
  std::ofstream(dir / "session.txt") << script;
  const std::string size = std::to_string(width) + "x" + std::to_string(height);
  // The kill bound is for Release; the sanitizer build gets it scaled (tests/sanitizer_slowdown.h).
  std::string cmd = "cd '" + dir.string() + "' && rm -f rc.txt && timeout " +
                    std::to_string(grove::test::scaled_seconds(timeout_s)) +
                    " xvfb-run -a -s '-screen 0 " + size + "x24' sh -c '\"$0\" \"$@\"; echo $? > rc.txt' '" GROVE_STUDIO
                    "' --script session.txt --width " + std::to_string(width) + " --height " + std::to_string(height) +
                    " --settings '" + (dir / "studio.toml").string() + "' " + extra_args + " > out.txt 2>&1";
  int status = std::system(cmd.c_str());
  s.rc = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  if (fs::exists(dir / "rc.txt")) s.rc = std::stoi("0" + read(dir / "rc.txt"));
  s.output = read(dir / "out.txt");
  return s;
}

}  // namespace grove::studio_test
