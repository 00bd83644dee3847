// grove gallery: every instruction of a list (default: the offline vocabulary,
// projects/gallery_instructions.txt) run as its own project through `grove run`, J at a
// time in separate processes (deterministic runs step on one thread each, and ODE's
// QuickStep is only reproducible one World per process), then one page over all of them
// (app/cli/gallery_page.h). Resumable: instructions whose run is complete with the same
// project and options are skipped.
#include <CLI/CLI.hpp>

#include <spawn.h>
#include <sys/wait.h>
#include <fcntl.h>
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <map>
#include <memory>
#include <sstream>

#include "app/cli/commands.h"
#include "app/cli/gallery_page.h"
#include "app/cli/run_common.h"
#include "engine/project/project_file.h"

extern char** environ;

namespace grove::cli {

namespace {

namespace fs = std::filesystem;

struct GalleryArgs {
  std::string instructions = "projects/gallery_instructions.txt";
  std::string project = "projects/gallery.toml";
  std::string solver;
  std::string out = "runs/gallery";
  double seconds = 0.0;
  int64_t iterations = 0;
  int jobs = 2;
};

std::string tail_of(const fs::path& log, size_t max_chars = 600) {
  std::ifstream in(log, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  std::string t = s.str();
  while (!t.empty() && (t.back() == '\n' || t.back() == ' ')) t.pop_back();
  if (t.size() > max_chars) t = "..." + t.substr(t.size() - max_chars);
  return t;
}

// The base project with this entry's instruction and name; every path made absolute.
project::Project entry_project(const project::Project& base, const GalleryEntry& e) {
  project::Project p = base;
  p.name = fs::path(e.dir).filename().string();
  p.description = "grove gallery entry " + std::to_string(e.index);
  p.task.instruction = e.instruction;
  p.model.path = fs::absolute(base.resolve(base.model.path)).string();
  p.output.dir = (fs::path(e.dir) / "run").string();
  return p;
}

// What a complete run must have been made with: the entry's project and the run options.
std::string entry_settings(const project::Project& p, const GalleryArgs& a) {
  return gallery_digest(project::to_toml(p) + "\nsolver=" + a.solver + " seconds=" + std::to_string(a.seconds) +
                        " iterations=" + std::to_string(a.iterations));
}

// Starts `grove run` for an entry with its output in log.txt; returns the pid.
pid_t start_run(const std::string& exe, const GalleryArgs& a, const GalleryEntry& e) {
  std::vector<std::string> args = {exe, "run", (fs::path(e.dir) / "project.toml").string(), "--out",
                                   (fs::path(e.dir) / "run").string(), "-q"};
  if (!a.solver.empty()) args.insert(args.end(), {"--solver", a.solver});
  if (a.seconds > 0) args.insert(args.end(), {"--seconds", std::to_string(a.seconds)});
  if (a.iterations > 0) args.insert(args.end(), {"--iterations", std::to_string(a.iterations)});
  std::vector<char*> argv;
  for (auto& s : args) argv.push_back(s.data());
  argv.push_back(nullptr);
  posix_spawn_file_actions_t fa;
  posix_spawn_file_actions_init(&fa);
  const std::string log = (fs::path(e.dir) / "log.txt").string();
  posix_spawn_file_actions_addopen(&fa, 1, log.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  posix_spawn_file_actions_adddup2(&fa, 1, 2);
  posix_spawn_file_actions_addopen(&fa, 0, "/dev/null", O_RDONLY, 0);
  pid_t pid = -1;
  int rc = posix_spawn(&pid, exe.c_str(), &fa, nullptr, argv.data(), environ);
  posix_spawn_file_actions_destroy(&fa);
  if (rc != 0) throw CliError(kUnavailable, "cannot start " + exe + ": " + std::strerror(rc));
  return pid;
}

const char* meaning(int code) {
  switch (code) {
    case 0: return "all checks pass";
    case 1: return "a check failed";
    case 3: return "refused / invalid project";
    default: return "did not finish";
  }
}

int run_gallery(const GalleryArgs& a) {
  std::vector<std::string> list;
  try {
    list = read_instruction_list(a.instructions);
  } catch (const std::runtime_error& e) {
    throw CliError(kBadInput, e.what());
  }
  project::Project base = load_project_or_fail(a.project);
  if (base.task.name != "skill") throw CliError(kBadInput, a.project + ": task.name must be \"skill\" for a gallery");
  const std::string solver = a.solver.empty() ? base.solver.name : a.solver;
  if (solver != "mpc" && solver != "ppo") throw CliError(kUsage, "--solver must be mpc or ppo (got " + solver + ")");
  const fs::path out = fs::absolute(a.out);
  std::error_code ec;
  fs::create_directories(out / "runs", ec);
  if (ec) throw CliError(kBadInput, out.string() + ": cannot create (" + ec.message() + ")");
  const std::string exe = fs::read_symlink("/proc/self/exe", ec).string();
  if (ec || exe.empty()) throw CliError(kUnavailable, "cannot find the grove executable (/proc/self/exe)");

  std::vector<GalleryEntry> entries;
  std::vector<std::string> settings;
  std::vector<size_t> pending;
  for (size_t i = 0; i < list.size(); ++i) {
    GalleryEntry e{static_cast<int>(i + 1), list[i], (out / "runs" / gallery_slug(int(i + 1), list[i])).string()};
    entries.push_back(e);
    settings.push_back(entry_settings(entry_project(base, e), a));
    if (!gallery_entry_complete(e, settings.back())) pending.push_back(i);
  }
  std::printf("gallery: %zu instruction(s), %zu complete, %zu to run (%s, %d at a time) in %s\n", entries.size(),
              entries.size() - pending.size(), pending.size(), solver.c_str(), a.jobs, out.string().c_str());
  std::fflush(stdout);

  // Run the missing ones, `jobs` processes at a time.
  std::map<pid_t, std::pair<size_t, std::chrono::steady_clock::time_point>> running;
  size_t next = 0, done = 0;
  while (next < pending.size() || !running.empty()) {
    while (next < pending.size() && static_cast<int>(running.size()) < a.jobs) {
      const GalleryEntry& e = entries[pending[next++]];
      fs::remove_all(fs::path(e.dir) / "run", ec);  // a partial run of an interrupted gallery
      fs::remove(fs::path(e.dir) / "outcome.json", ec);
      fs::create_directories(e.dir, ec);
      project::save_project(entry_project(base, e), (fs::path(e.dir) / "project.toml").string());
      running[start_run(exe, a, e)] = {size_t(e.index - 1), std::chrono::steady_clock::now()};
    }
    int status = 0;
    pid_t pid = waitpid(-1, &status, 0);
    if (pid < 0) break;
    auto it = running.find(pid);
    if (it == running.end()) continue;
    const GalleryEntry& e = entries[it->second.first];
    double secs = std::chrono::duration<double>(std::chrono::steady_clock::now() - it->second.second).count();
    running.erase(it);
    int code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
    // Only a run that ended by itself gets an outcome; a killed one is run again next time.
    if (WIFEXITED(status))
      write_gallery_outcome(e, code, tail_of(fs::path(e.dir) / "log.txt"), settings[size_t(e.index - 1)]);
    ++done;
    std::printf("  [%zu/%zu] %02d %-40s %6.1f s  exit %d: %s\n", done, pending.size(), e.index, e.instruction.c_str(), secs,
                code, meaning(code));
    std::fflush(stdout);
  }

  GallerySummary s = write_gallery_page(out.string(), entries, solver);
  std::printf("gallery: %d/%d pass (skill checks and no-fall), %d ran\n  page:  %s\n  json:  %s\n", s.passed, s.total,
              s.ran, s.markdown_path.c_str(), s.json_path.c_str());
  if (!s.png_path.empty()) std::printf("  image: %s\n", s.png_path.c_str());
  else std::printf("  image: not written (%s)\n", s.png_error.c_str());
  return kOk;
}

}  // namespace

void add_gallery_command(CLI::App& app) {
  auto a = std::make_shared<GalleryArgs>();
  auto* cmd = app.add_subcommand("gallery", "Run every instruction of a list (default: the offline vocabulary) and write one page");
  cmd->add_option("--instructions", a->instructions, "instruction list, one per line, '#' comments")
      ->capture_default_str();
  cmd->add_option("--project", a->project, "base project (model, rates, author, budgets); each run replaces its instruction")
      ->capture_default_str();
  cmd->add_option("--solver", a->solver, "mpc | ppo (default: the base project's solver.name)")
      ->check(CLI::IsMember({"mpc", "ppo"}));
  cmd->add_option("--out", a->out, "gallery folder")->capture_default_str();
  cmd->add_option("--seconds", a->seconds, "mpc: simulated seconds per instruction (default: the project's)")
      ->check(CLI::PositiveNumber);
  cmd->add_option("--iterations", a->iterations, "ppo: training iterations per instruction (default: the project's)")
      ->check(CLI::PositiveNumber);
  cmd->add_option("--jobs", a->jobs, "runs at once, each a separate `grove run` process")
      ->capture_default_str()
      ->check(CLI::Range(1, 64));
  cmd->footer(
      "Each instruction runs as `grove run` of the base project with that instruction, in OUT/runs/NN-slug/\n"
      "(project.toml, run/<name>-<date>/ with report.md and contact sheets, log.txt, outcome.json).\n"
      "Resumable: an instruction whose run finished (report written, or refused) with the same project\n"
      "and options is not run again; delete its folder to re-run it. Then writes OUT/gallery.md\n"
      "(instruction, skill checks, no-fall, naturalness figures, the reason of every failure),\n"
      "OUT/gallery.json and OUT/gallery.png (the contact sheet of each instruction with its verdict).\n"
      "Exit code 0 when the page was written (failures are listed in it), 3 for a bad list or project.");
  cmd->callback([a] { run_gallery(*a); });
}

}  // namespace grove::cli
