// Commands: everything the user (a widget) or a script asks the studio to do. Every widget
// action and every script line becomes one Command pushed onto one thread-safe queue; the
// UI thread drains it once a frame, handles the few window-side commands itself (screenshot,
// viewport look, quit) and hands the rest to the Controller, which never blocks the UI.
#pragma once

#include <cstdint>
#include <deque>
#include <mutex>
#include <string>
#include <variant>
#include <vector>

namespace grove::studio {

// ---- project ----
struct NewProject {};
struct OpenProject { std::string path; };
struct SaveProject { std::string path; };  // empty: the file it came from
// ---- instruction / authoring ----
struct SetInstruction { std::string text; };
struct SetAuthor {
  std::string kind = "offline";  // offline | llm
  std::string base_url;          // OpenAI-compatible endpoint (llm)
  std::string model;
  std::string key_env;           // the NAME of the environment variable holding the key
  bool kind_only = false;        // change the kind, keep the endpoint settings
};
struct TestConnection {};
struct Author {};                                   // author a reward for the instruction
// ---- reward ----
struct SetProgram { std::string source; };          // edited program: compile + validate + apply
struct SetWeight { std::string component; double weight = 1.0; };
// ---- preview (sampling MPC) and the simulation it drives ----
struct SetPreview { bool on = true; };
struct PreviewSettings { int rollouts = 16; double horizon_s = 0.5; double realtime = 1.0; };
struct SimControl { enum Op { Play, Pause, Step, Reset } op = Play; };
struct SimSpeed { double speed = 1.0; };
// ---- training ----
// Training settings into the session's project (so "save" writes them). Each field left at
// its "keep" value stays as the project has it; a new solver shows that solver's own
// learning rate and steps from the project unless they are given too.
struct TrainSettings {
  std::string solver;            // "" keep; mpc | ppo | sac | dqn
  int num_envs = -1;             // <= 0 keep
  double learning_rate = -1.0;   // < 0 keep (the selected solver's learning rate)
  int steps_per_iteration = -1;  // <= 0 keep (env steps per env each iteration)
  int64_t iterations = -1;       // <= 0 keep ([solver] iterations)
};
struct TrainStart { int iterations = 0; };          // 0: until stopped
struct TrainControl { enum Op { Pause, Resume, Stop } op = Pause; bool checkpoint = true; };
struct PlayBest {};
// ---- scoring / export (export jobs run off the UI thread) ----
struct CompareStyles {};
struct RecordVideo { std::string path; double seconds = 4.0; };
struct ContactSheet { std::string path; };
struct RenderBatch {};                              // launch a headless `grove render --batch`
// ---- window-side (handled by the UI thread) ----
struct Screenshot { std::string path; };
struct ViewStyle { std::string style = "sim"; };    // sim | studio
struct ViewOverlay { std::string name; bool on = true; };  // skeleton | contacts | forces | com | support | info | timings
struct ViewCamera { std::string name = "free"; };   // free | track | a model camera
struct Quit {};
struct MeasureFrames {};                            // restart the --report frame statistics here
// Writes, as JSON, every window whose content is wider than the window (text cut at its
// right edge) and every text item that leaves its window: the layout test reads it.
struct LayoutCheck { std::string path; };
// Brings a tabbed panel to the front: training | joints | scoring | export | project.
struct ShowPanel { std::string name; };
struct LogMessage { std::string text; };

using Command =
    std::variant<NewProject, OpenProject, SaveProject, SetInstruction, SetAuthor, TestConnection,
                 Author, SetProgram, SetWeight, SetPreview, PreviewSettings, SimControl, SimSpeed,
                 TrainSettings, TrainStart, TrainControl, PlayBest, CompareStyles, RecordVideo,
                 ContactSheet, RenderBatch, Screenshot, ViewStyle, ViewOverlay, ViewCamera, Quit,
                 MeasureFrames, LogMessage, LayoutCheck, ShowPanel>;

// A short human-readable name ("open", "weight", ...), for logs and errors.
std::string command_name(const Command& c);
// True for the commands the UI thread handles itself (needs the window's GL context).
bool is_window_command(const Command& c);

struct Queued {
  uint64_t seq = 0;  // increasing from 1; the Controller reports the last one it finished
  Command command;
};

// The thread-safe queue every widget and the script runner push onto.
class Commands {
 public:
  // Returns the sequence number of the command.
  uint64_t push(Command c);
  // Everything queued so far, oldest first.
  std::vector<Queued> drain();
  uint64_t last_seq() const;

 private:
  mutable std::mutex mu_;
  std::deque<Queued> queue_;
  uint64_t next_ = 1;
};

}  // namespace grove::studio
