#include "app/studio/core/script.h"

#include <algorithm>
#include <cerrno>
#include <cstdlib>
#include <fstream>
#include <sstream>

namespace grove::studio {
namespace {

std::string trim(const std::string& s) {
  size_t a = s.find_first_not_of(" \t\r\n");
  if (a == std::string::npos) return "";
  size_t b = s.find_last_not_of(" \t\r\n");
  return s.substr(a, b - a + 1);
}

std::vector<std::string> words(const std::string& s) {
  std::istringstream in(s);
  std::vector<std::string> out;
  for (std::string w; in >> w;) out.push_back(w);
  return out;
}

double to_number(const std::string& w, const std::string& what) {
  char* end = nullptr;
  errno = 0;
  double v = std::strtod(w.c_str(), &end);
  if (w.empty() || *end != '\0' || errno == ERANGE || !(v == v))
    throw std::invalid_argument(what + " must be a number, got '" + w + "'");
  return v;
}

int to_int(const std::string& w, const std::string& what) {
  double v = to_number(w, what);
  if (v != static_cast<double>(static_cast<long long>(v)) || v < 0 || v > 1e9)
    throw std::invalid_argument(what + " must be a non-negative whole number, got '" + w + "'");
  return static_cast<int>(v);
}

bool on_off(const std::string& w) {
  if (w == "on" || w == "true" || w == "1") return true;
  if (w == "off" || w == "false" || w == "0") return false;
  throw std::invalid_argument("expected on or off, got '" + w + "'");
}

const char* kKnown =
    "open, new, save, instruction, author, program, test-connection, preview, rollouts, horizon, "
    "realtime, sim, speed, weight, train, train-start, wait, style, overlay, camera, screenshot, "
    "video, sheet, compare-styles, render-batch, play-best, measure, solver, layout-check, panel, expect-fail, "
    "on-error, "
    "log, quit";

// One line (without comment) -> a step. Throws std::invalid_argument with the reason.
ScriptStep parse_line(const std::string& text) {
  ScriptStep st;
  st.text = text;
  auto w = words(text);
  const std::string& verb = w[0];
  // The rest of the line after the verb, spaces kept (instructions, log text, paths).
  std::string rest = trim(text.substr(verb.size()));
  auto want = [&](size_t lo, size_t hi, const char* usage) {
    if (w.size() - 1 < lo || w.size() - 1 > hi)
      throw std::invalid_argument(std::string("usage: ") + usage);
  };
  if (verb == "open") {
    if (rest.empty()) throw std::invalid_argument("usage: open PROJECT.toml");
    st.command = OpenProject{rest};
  } else if (verb == "new") {
    want(0, 0, "new");
    st.command = NewProject{};
  } else if (verb == "save") {
    st.command = SaveProject{rest};
  } else if (verb == "instruction") {
    if (rest.empty()) throw std::invalid_argument("usage: instruction TEXT");
    st.command = SetInstruction{rest};
  } else if (verb == "author") {
    want(0, 1, "author [offline|llm]");
    if (w.size() == 2) {
      if (w[1] != "offline" && w[1] != "llm")
        throw std::invalid_argument("author must be offline or llm, got '" + w[1] + "'");
      // Kind only: the LLM endpoint settings stay as the studio has them.
      SetAuthor a;
      a.kind = w[1];
      a.kind_only = true;
      st.command = a;
      // A second step authors; parse_script splits it (see below).
    } else {
      st.command = Author{};
    }
  } else if (verb == "program") {
    if (rest.empty()) throw std::invalid_argument("usage: program FILE");
    std::ifstream in(rest);
    if (!in) throw std::invalid_argument("cannot read program file '" + rest + "'");
    std::stringstream ss;
    ss << in.rdbuf();
    st.command = SetProgram{ss.str()};
  } else if (verb == "test-connection") {
    want(0, 0, "test-connection");
    st.command = TestConnection{};
  } else if (verb == "preview") {
    want(1, 1, "preview on|off");
    st.command = SetPreview{on_off(w[1])};
  } else if (verb == "rollouts" || verb == "horizon" || verb == "realtime") {
    want(1, 1, "rollouts N | horizon SECONDS | realtime FACTOR");
    PreviewSettings p;
    p.rollouts = -1;
    p.horizon_s = -1;
    p.realtime = -1;  // -1: keep the current value
    if (verb == "rollouts") p.rollouts = to_int(w[1], "rollouts");
    if (verb == "horizon") p.horizon_s = to_number(w[1], "horizon");
    if (verb == "realtime") p.realtime = to_number(w[1], "realtime");
    st.command = p;
  } else if (verb == "sim") {
    want(1, 1, "sim play|pause|step|reset");
    SimControl c;
    if (w[1] == "play") c.op = SimControl::Play;
    else if (w[1] == "pause") c.op = SimControl::Pause;
    else if (w[1] == "step") c.op = SimControl::Step;
    else if (w[1] == "reset") c.op = SimControl::Reset;
    else throw std::invalid_argument("sim takes play, pause, step or reset, got '" + w[1] + "'");
    st.command = c;
  } else if (verb == "speed") {
    want(1, 1, "speed FACTOR");
    st.command = SimSpeed{to_number(w[1], "speed")};
  } else if (verb == "weight") {
    want(2, 2, "weight COMPONENT VALUE");
    st.command = SetWeight{w[1], to_number(w[2], "weight")};
  } else if (verb == "train") {
    want(1, 1, "train N | train pause|resume|stop");
    if (w[1] == "pause") st.command = TrainControl{TrainControl::Pause};
    else if (w[1] == "resume") st.command = TrainControl{TrainControl::Resume};
    else if (w[1] == "stop") st.command = TrainControl{TrainControl::Stop};
    else {
      int n = to_int(w[1], "train iterations");
      if (n < 1) throw std::invalid_argument("train needs at least 1 iteration");
      st.command = TrainStart{n};
      st.train_iterations = n;
    }
  } else if (verb == "train-start") {
    want(0, 1, "train-start [N]");
    st.command = TrainStart{w.size() == 2 ? to_int(w[1], "train iterations") : 0};
  } else if (verb == "wait") {
    want(1, 1, "wait SECONDS");
    st.wait_s = to_number(w[1], "wait");
    if (st.wait_s < 0) throw std::invalid_argument("wait must be >= 0");
  } else if (verb == "style") {
    want(1, 1, "style sim|studio");
    if (w[1] != "sim" && w[1] != "studio")
      throw std::invalid_argument("style must be sim or studio, got '" + w[1] + "'");
    st.command = ViewStyle{w[1]};
  } else if (verb == "overlay") {
    want(2, 2, "overlay skeleton|contacts|forces|com|support|info|timings on|off");
    static const std::vector<std::string> names{"skeleton", "contacts", "forces", "com", "support", "info", "timings"};
    if (std::find(names.begin(), names.end(), w[1]) == names.end())
      throw std::invalid_argument("overlay must be skeleton, contacts, forces, com, support, info or timings, got '" +
                                  w[1] + "'");
    st.command = ViewOverlay{w[1], on_off(w[2])};
  } else if (verb == "camera") {
    want(1, 1, "camera free|track|NAME");
    st.command = ViewCamera{w[1]};
  } else if (verb == "screenshot") {
    if (rest.empty()) throw std::invalid_argument("usage: screenshot PATH.png");
    st.command = Screenshot{rest};
  } else if (verb == "video") {
    want(1, 2, "video PATH [SECONDS]");
    const double seconds = w.size() == 3 ? to_number(w[2], "seconds") : 4.0;
    if (!(seconds > 0) || seconds > 600) throw std::invalid_argument("video SECONDS must be in (0, 600]");
    st.command = RecordVideo{w[1], seconds};
    st.wait_export = true;
  } else if (verb == "solver") {
    want(1, 1, "solver mpc|ppo|sac|dqn");
    if (w[1] != "mpc" && w[1] != "ppo" && w[1] != "sac" && w[1] != "dqn")
      throw std::invalid_argument("solver must be mpc, ppo, sac or dqn, got '" + w[1] + "'");
    TrainSettings t;
    t.solver = w[1];
    st.command = t;
  } else if (verb == "layout-check") {
    if (rest.empty()) throw std::invalid_argument("usage: layout-check PATH.json");
    st.command = LayoutCheck{rest};
  } else if (verb == "panel") {
    want(1, 1, "panel training|joints|scoring|export|project");
    static const char* names[] = {"training", "joints", "scoring", "export", "project"};
    bool ok = false;
    for (const char* n : names) ok |= w[1] == n;
    if (!ok) throw std::invalid_argument("panel takes training, joints, scoring, export or project, got '" + w[1] + "'");
    st.command = ShowPanel{w[1]};
  } else if (verb == "on-error") {
    want(1, 1, "on-error continue|stop");
    if (w[1] != "continue" && w[1] != "stop")
      throw std::invalid_argument("on-error takes continue or stop, got '" + w[1] + "'");
    st.on_error = w[1] == "continue" ? 1 : 2;
  } else if (verb == "sheet") {
    want(1, 1, "sheet PATH");
    st.command = ContactSheet{w[1]};
  } else if (verb == "compare-styles") {
    st.command = CompareStyles{};
  } else if (verb == "render-batch") {
    st.command = RenderBatch{};
  } else if (verb == "log") {
    st.command = LogMessage{rest};
  } else if (verb == "play-best") {
    want(0, 0, "play-best");
    st.command = PlayBest{};
  } else if (verb == "measure") {
    want(0, 0, "measure");
    st.command = MeasureFrames{};
  } else if (verb == "quit") {
    want(0, 0, "quit");
    st.command = Quit{};
  } else {
    throw std::invalid_argument("unknown command '" + verb + "' (known: " + kKnown + ")");
  }
  return st;
}

}  // namespace

std::vector<ScriptStep> parse_script(const std::string& text, const std::string& file) {
  std::vector<ScriptStep> steps;
  std::istringstream in(text);
  std::string raw;
  int line = 0;
  while (std::getline(in, raw)) {
    ++line;
    std::string t = trim(raw);
    if (t.empty() || t[0] == '#') continue;
    try {
      // `expect-fail LINE`: LINE parsed as usual, marked.
      bool expect_fail = false;
      if (t.rfind("expect-fail", 0) == 0 && (t.size() == 11 || t[11] == ' ' || t[11] == '\t')) {
        t = trim(t.substr(11));
        if (t.empty()) throw std::invalid_argument("usage: expect-fail COMMAND ...");
        if (t.rfind("expect-fail", 0) == 0 || t.rfind("wait", 0) == 0 || t.rfind("on-error", 0) == 0 ||
            t.rfind("quit", 0) == 0)
          throw std::invalid_argument("expect-fail takes a command that can fail, got '" + t + "'");
        expect_fail = true;
      }
      ScriptStep st = parse_line(t);
      st.expect_fail = expect_fail;
      st.line = line;
      // `author offline|llm` = choose the author, then author.
      bool choose_then_author = st.command && std::holds_alternative<SetAuthor>(*st.command);
      steps.push_back(st);
      if (choose_then_author) {
        steps.back().expect_fail = false;  // choosing the author cannot fail; authoring can
        ScriptStep a;
        a.line = line;
        a.text = t;
        a.command = Author{};
        a.expect_fail = expect_fail;
        steps.push_back(a);
      }
    } catch (const std::invalid_argument& e) {
      throw ScriptError(file + ":" + std::to_string(line) + ": " + e.what());
    }
  }
  return steps;
}

std::vector<ScriptStep> load_script(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw ScriptError(path + ": cannot read the script");
  std::stringstream ss;
  ss << in.rdbuf();
  return parse_script(ss.str(), path);
}

ScriptRunner::ScriptRunner(std::vector<ScriptStep> steps, std::string file, double step_timeout_s)
    : steps_(std::move(steps)), file_(std::move(file)), timeout_s_(step_timeout_s) {}

bool ScriptRunner::fail(const ScriptStep& s, const std::string& why) {
  const std::string msg = file_ + ":" + std::to_string(s.line) + ": " + s.text + ": " + why;
  if (keep_going_) {
    failures_.push_back(msg);
    return true;
  }
  error_ = msg;
  return false;
}

ScriptRunner::Status ScriptRunner::step(const StudioState& state, const Acks& acks, Commands& queue,
                                        double now) {
  if (!error_.empty()) return Status::Failed;
  while (true) {
    if (waiting_) {
      const ScriptStep& s = steps_[next_ - 1];
      bool failed = false;
      std::string why;
      if (now - started_ > std::max(timeout_s_, s.wait_s + 5.0)) {
        // A hung step is never the failure an `expect-fail` asks for.
        waiting_ = false;
        if (!fail(s, "timed out after " + std::to_string(static_cast<int>(now - started_)) + " s"))
          return Status::Failed;
        continue;
      }
      if (s.command && !acked_) {
        if (acks.failed_seq == seq_) {
          failed = true;
          why = acks.failed_reason;
        } else {
          uint64_t done = window_cmd_ ? acks.window_done : acks.controller_done;
          if (done < seq_) return Status::Running;
          acked_ = true;
        }
      }
      if (!failed) {
        if (s.wait_s > 0 && now - started_ < s.wait_s) return Status::Running;
        if (s.train_iterations > 0) {
          using P = TrainingView::Phase;
          const auto& t = state.training;
          if (t.phase == P::Failed) {
            failed = true;
            why = "training failed: " + t.status;
          } else if (t.phase == P::Running || t.phase == P::Stopping || t.phase == P::Paused || t.phase == P::Idle) {
            // The run has N as its limit: wait until it has ended by itself (its last
            // checkpoint written), so the next line sees a finished run.
            return Status::Running;
          } else if (t.iteration < s.train_iterations) {
            failed = true;
            why = "training ended after " + std::to_string(t.iteration) + " iterations: " + t.status;
          }
        }
        if (!failed && s.wait_export && state.exports.recording) return Status::Running;
      }
      waiting_ = false;
      if (s.expect_fail) {
        if (failed) {
          notes_.push_back(file_ + ":" + std::to_string(s.line) + ": failed as expected: " + why);
          failed = false;
        } else {
          failed = true;
          why = "expected this line to fail, but it succeeded";
        }
      }
      if (failed && !fail(s, why)) return Status::Failed;
    }
    if (next_ >= steps_.size()) return Status::Done;
    const ScriptStep& s = steps_[next_++];
    if (s.on_error) {
      keep_going_ = s.on_error == 1;
      continue;
    }
    waiting_ = true;
    acked_ = false;
    started_ = now;
    if (s.command) {
      window_cmd_ = is_window_command(*s.command);
      seq_ = queue.push(*s.command);
      // A quit ends the script: nothing after it runs.
      if (std::holds_alternative<Quit>(*s.command)) {
        waiting_ = false;
        next_ = steps_.size();
        return Status::Done;
      }
      return Status::Running;
    }
  }
}

std::vector<std::string> ScriptRunner::take_notes() {
  std::vector<std::string> out;
  out.swap(notes_);
  return out;
}

}  // namespace grove::studio
