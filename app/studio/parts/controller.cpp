#include "app/studio/parts/controller.h"

#include <sys/resource.h>
#include <sys/syscall.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <chrono>
#include <cstdio>
#include <cmath>
#include <exception>
#include <filesystem>
#include <functional>
#include <type_traits>

#include "app/studio/parts/engine_parts.h"
#include "engine/project/project_file.h"

namespace grove::studio {

// How much lower than the UI the controller's thread and everything it starts run (nice steps).
constexpr int kBackgroundNice = 10;

using Clock = std::chrono::steady_clock;

struct Controller::Impl {
  ControllerOptions opt;
  Clock::time_point t0 = Clock::now();

  // Commands from the UI thread.
  std::mutex q_mu;
  std::condition_variable q_cv;
  std::deque<Queued> queue;
  bool stop = false;

  // The published state (copied by the UI) and the worker's own copy it edits.
  mutable std::mutex s_mu;
  StudioState published;
  StudioState staged;  // the next published state, filled outside the lock
  StudioState st;  // worker thread only
  std::vector<LogLine> pending_ui_logs;  // from log() on the UI thread, under s_mu

  // Owned by the worker thread.
  project::Project project;
  bool have_project = false;
  std::string described_instruction;  // the instruction project.description was written for
  std::unique_ptr<EngineParts> parts;

  std::thread worker;

  double now() const { return std::chrono::duration<double>(Clock::now() - t0).count(); }

  void echo(const LogLine& l) const {
    if (!opt.echo_log) return;
    static const char* const names[] = {"info", "warning", "error", "llm"};
    std::printf("[%8.2f s] %s: %s\n", l.time, names[static_cast<int>(l.level)], l.text.c_str());
    std::fflush(stdout);
  }

  void add_log(Level level, const std::string& text) {
    st.log.push_back({level, now(), text});
    echo(st.log.back());
    if (st.log.size() > 2000) st.log.erase(st.log.begin(), st.log.begin() + 500);
    ++st.log_version;
  }

  void publish() {
    std::vector<LogLine> ui_logs;
    {
      std::lock_guard<std::mutex> lock(s_mu);
      ui_logs.swap(pending_ui_logs);
    }
    for (auto& l : ui_logs) {
      echo(l);  // the UI thread's lines (screenshots, script notes) go to stdout too
      st.log.push_back(l);
      ++st.log_version;
    }
    // Copied outside the lock and swapped in under it: the UI never waits for this thread
    // (which runs below the UI's priority) to finish a copy.
    grove::studio::copy_state(st, staged);
    std::lock_guard<std::mutex> lock(s_mu);
    std::swap(published, staged);
  }

  void run() {
    // Background work runs below the UI: every thread started from here (the preview and its
    // planner, training, exports) inherits this thread's nice value, so on a loaded machine the
    // UI and the viewport's renderer keep their frame rate and the planner takes what is left.
    // A failure (a sandbox forbidding it) only costs that.
    const pid_t tid = static_cast<pid_t>(::syscall(SYS_gettid));
    errno = 0;
    const int nice_now = ::getpriority(PRIO_PROCESS, static_cast<id_t>(tid));
    if (errno == 0) ::setpriority(PRIO_PROCESS, static_cast<id_t>(tid), std::min(19, nice_now + kBackgroundNice));
    parts = make_engine_parts([this](Level l, const std::string& t) { add_log(l, t); });
    parts->describe(st);
    st.instruction.author = opt.settings.author;
    st.instruction.base_url = opt.settings.llm_base_url;
    st.instruction.model = opt.settings.llm_model;
    st.instruction.key_env = opt.settings.llm_key_env;
    st.project.recent = opt.settings.recent;
    add_log(Level::Info, "Grove Studio ready");
    publish();
    while (true) {
      std::deque<Queued> batch;
      {
        std::unique_lock<std::mutex> lock(q_mu);
        q_cv.wait_for(lock, std::chrono::milliseconds(30), [&] { return stop || !queue.empty(); });
        if (stop && queue.empty()) break;
        batch.swap(queue);
      }
      for (auto& q : batch) {
        st.busy = true;
        publish();  // the UI sees "busy" while a slow command (authoring) runs
        try {
          apply(q.command);
        } catch (const std::exception& e) {
          st.failed_seq = q.seq;
          st.failed_reason = e.what();
          add_log(Level::Error, command_name(q.command) + ": " + e.what());
        }
        st.done_seq = q.seq;
        st.busy = false;
      }
      parts->poll(st);  // copy the preview / trainer snapshots into the state
      publish();
    }
    parts->shutdown(st);
    publish();
  }

  void save_settings_now() {
    if (opt.settings_path.empty()) return;
    std::string err = save_settings(opt.settings, opt.settings_path);
    if (!err.empty()) add_log(Level::Warning, "settings not saved: " + err);
  }

  void show_project() {
    auto& p = st.project;
    p.loaded = have_project;
    p.file = project.file;
    p.name = project.name;
    p.description = project.description;
    p.model_path = project.model.path;
    p.recent = opt.settings.recent;
    st.instruction.instruction = project.task.instruction;
  }

  void apply(const Command& c) {
    std::visit([this](const auto& x) { on(x); }, c);
  }

  // ---- project ----
  void on(const NewProject&) {
    parts->close_project(st);
    project = project::Project{};
    project.file.clear();
    have_project = true;
    described_instruction = project.task.instruction;
    st.project.dirty = true;
    show_project();
    parts->open_project(project, st);
    add_log(Level::Info, "new project (defaults; save it to choose where it lives)");
  }
  void on(const OpenProject& c) {
    project::Project p;
    try {
      p = project::load_project(c.path);
    } catch (const std::exception& e) {
      st.project.error = e.what();
      throw;
    }
    auto problems = project::check_project(p);
    for (auto& pr : problems) add_log(Level::Warning, c.path + ": " + pr);
    parts->close_project(st);
    project = std::move(p);
    have_project = true;
    described_instruction = project.task.instruction;
    st.project.error.clear();
    st.project.dirty = false;
    opt.settings.add_recent(project.file.empty() ? c.path : project.file);
    save_settings_now();
    show_project();
    add_log(Level::Info, "opened " + c.path);
    parts->open_project(project, st);
  }
  void on(const SaveProject& c) {
    if (!have_project) throw std::runtime_error("no project to save (open or create one first)");
    std::string path = c.path.empty() ? project.file : c.path;
    if (path.empty()) throw std::runtime_error("this project has never been saved: give a path");
    parts->store_into(project);  // weights, program, solver settings
    project.task.instruction = st.instruction.instruction;
    // The description was written for the instruction the file had: a new instruction gets
    // a description of what the session now holds, not the old one's.
    if (project.task.instruction != described_instruction) {
      project.description = "\"" + project.task.instruction + "\" (" + project.reward.author + " author, " +
                            project.solver.name + ")";
      described_instruction = project.task.instruction;
    }
    // Relative paths inside the project are relative to its file: rebase them on save-as.
    rebase_paths(path);
    std::filesystem::path parent = std::filesystem::path(path).parent_path();
    if (!parent.empty()) std::filesystem::create_directories(parent);
    project::save_project(project, path);
    project.file = path;
    st.project.dirty = false;
    opt.settings.add_recent(path);
    save_settings_now();
    show_project();
    add_log(Level::Info, "saved " + path);
  }
  void rebase_paths(const std::string& new_file) {
    namespace fs = std::filesystem;
    if (project.file.empty()) return;
    fs::path from = fs::absolute(project.file).parent_path();
    fs::path to = fs::absolute(new_file).parent_path();
    if (from == to) return;
    auto rebase = [&](std::string& rel) {
      if (rel.empty() || fs::path(rel).is_absolute()) return;
      rel = fs::relative(fs::weakly_canonical(from / rel), fs::weakly_canonical(to)).string();
    };
    rebase(project.model.path);
    rebase(project.output.dir);
    rebase(project.task.target_pose);
  }
  // ---- instruction / authoring ----
  void on(const SetInstruction& c) {
    st.instruction.instruction = c.text;
    if (have_project) project.task.instruction = c.text;
    st.project.dirty = true;
  }
  void on(const SetAuthor& c) {
    if (c.kind != "offline" && c.kind != "llm")
      throw std::runtime_error("author must be offline or llm, got '" + c.kind + "'");
    st.instruction.author = c.kind;
    opt.settings.author = c.kind;
    if (!c.kind_only) {
      st.instruction.base_url = c.base_url;
      st.instruction.model = c.model;
      st.instruction.key_env = c.key_env;
      opt.settings.llm_base_url = c.base_url;
      opt.settings.llm_model = c.model;
      opt.settings.llm_key_env = c.key_env;
    }
    save_settings_now();
  }
  void on(const TestConnection&) { parts->test_connection(st); }
  void on(const Author&) {
    require_project();
    st.instruction.authoring = true;
    publish();
    try {
      parts->author(project, st);
    } catch (...) {
      st.instruction.authoring = false;
      throw;
    }
    st.instruction.authoring = false;
    st.project.dirty = true;
  }
  // ---- reward ----
  void on(const SetProgram& c) {
    require_project();
    parts->set_program(c.source, "edited in the studio", st);
    st.project.dirty = true;
  }
  void on(const SetWeight& c) {
    if (!std::isfinite(c.weight)) throw std::runtime_error("weight must be finite");
    // "#N" names the N-th component (scripts written before the author chose the names).
    std::string name = c.component;
    if (name.size() > 1 && name[0] == '#') {
      size_t i = std::stoul(name.substr(1));
      if (i >= st.reward.components.size())
        throw std::runtime_error("no reward component " + name + " (there are " +
                                 std::to_string(st.reward.components.size()) + ")");
      name = st.reward.components[i].name;
    }
    bool found = false;
    for (auto& comp : st.reward.components)
      if (comp.name == name) {
        comp.weight = c.weight;
        found = true;
      }
    if (!found) {
      std::string names;
      for (auto& comp : st.reward.components) names += (names.empty() ? "" : ", ") + comp.name;
      throw std::runtime_error("no reward component '" + name + "' (components: " +
                               (names.empty() ? "none yet: author a reward first" : names) + ")");
    }
    parts->set_weight(name, c.weight, st);
    add_log(Level::Info, "weight " + name + " = " + std::to_string(c.weight));
    st.project.dirty = true;
  }
  // ---- preview ----
  void on(const SetPreview& c) {
    require_project();
    parts->set_preview(c.on, st);
  }
  void on(const PreviewSettings& c) {
    auto& p = st.preview;
    if (c.rollouts >= 0) p.rollouts = std::max(1, c.rollouts);
    if (c.horizon_s >= 0) p.horizon_s = std::max(0.05, c.horizon_s);
    if (c.realtime >= 0) p.realtime_target = std::max(0.05, c.realtime);
    parts->preview_settings(st);
  }
  void on(const SimControl& c) { parts->sim_control(c.op, st); }
  void on(const SimSpeed& c) {
    st.preview.sim_speed = std::clamp(c.speed, 0.05, 8.0);
    parts->sim_control(-1, st);
  }
  // ---- training ----
  void on(const TrainSettings& c) {
    require_project();
    parts->train_settings(c, st);
    st.project.dirty = true;
  }
  void on(const TrainStart& c) {
    require_project();
    parts->train_start(project, c.iterations, st);
  }
  void on(const TrainControl& c) { parts->train_control(c.op, c.checkpoint, st); }
  void on(const PlayBest&) { parts->play_best(st); }
  // ---- scoring / export ----
  void on(const CompareStyles&) { parts->compare_styles(st); }
  void on(const RecordVideo& c) { parts->record_video(c.path, c.seconds, st); }
  void on(const ContactSheet& c) { parts->contact_sheet(c.path, st); }
  void on(const RenderBatch&) {
    require_project();
    parts->render_batch(project, st);
  }
  void on(const LogMessage& c) { add_log(Level::Info, c.text); }
  // Window-side commands never reach the controller; ignore them if they do.
  void on(const Screenshot&) {}
  void on(const ViewStyle&) {}
  void on(const ViewOverlay&) {}
  void on(const ViewCamera&) {}
  void on(const Quit&) {}
  void on(const MeasureFrames&) {}
  void on(const LayoutCheck&) {}
  void on(const ShowPanel&) {}

  void require_project() const {
    if (!have_project) throw std::runtime_error("no project open (open one or create a new one)");
  }
};

Controller::Controller(ControllerOptions options) : impl_(std::make_unique<Impl>()) {
  impl_->opt = std::move(options);
  impl_->worker = std::thread([this] { impl_->run(); });
}

Controller::~Controller() { shutdown(); }

void Controller::submit(Queued q) {
  {
    std::lock_guard<std::mutex> lock(impl_->q_mu);
    impl_->queue.push_back(std::move(q));
  }
  impl_->q_cv.notify_one();
}

void Controller::copy_state(StudioState& out) const {
  std::lock_guard<std::mutex> lock(impl_->s_mu);
  grove::studio::copy_state(impl_->published, out);
}

void Controller::log(Level level, const std::string& text) {
  std::lock_guard<std::mutex> lock(impl_->s_mu);
  impl_->pending_ui_logs.push_back({level, impl_->now(), text});
}

void Controller::shutdown() {
  if (!impl_ || !impl_->worker.joinable()) return;
  {
    std::lock_guard<std::mutex> lock(impl_->q_mu);
    impl_->stop = true;
  }
  impl_->q_cv.notify_one();
  impl_->worker.join();
}

}  // namespace grove::studio
