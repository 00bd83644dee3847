// StudioState: what the UI shows, as plain copies. The Controller owns the live objects
// (project, preview, trainer, jobs) and publishes a StudioState; the UI thread copies it
// once a frame and hands each panel its view. Nothing here is shared by reference with a
// worker thread, except the immutable ModelSpec.
#pragma once

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "engine/model/body_state.h"
#include "engine/model/model_spec.h"
#include "engine/sim/world.h"

namespace grove::studio {

// Fixed-capacity history of floats for ImGui::PlotLines (which takes a values_offset, so the
// ring is plotted in place, oldest first).
class Ring {
 public:
  Ring() : Ring(600) {}
  explicit Ring(size_t capacity) : data_(capacity, 0.0f) {}
  void push(float v);
  void clear() { head_ = size_ = 0; }
  size_t size() const { return size_; }
  bool empty() const { return size_ == 0; }
  // Contiguous storage and offset of the oldest element, ImGui::PlotLines-style.
  const float* data() const { return data_.data(); }
  int offset() const { return size_ < data_.size() ? 0 : static_cast<int>(head_); }
  float last() const;
  float min() const;
  float max() const;
  std::vector<float> values() const;  // oldest first

 private:
  std::vector<float> data_;
  size_t head_ = 0;  // next write position
  size_t size_ = 0;
};

enum class Level { Info, Warning, Error, Llm };
struct LogLine {
  Level level = Level::Info;
  double time = 0.0;  // seconds since the studio started
  std::string text;
};

struct ProjectView {
  bool loaded = false;
  std::string file;   // empty: never saved
  std::string name;
  std::string description;
  std::string model_path;
  bool dirty = false;
  std::vector<std::string> recent;
  std::string error;  // last open/save error
};

struct HistoryEntry {
  std::string instruction;
  std::string author;      // offline | llm:<model>
  std::string source;      // the program it produced ("" on failure)
  std::string outcome;     // "ok" or the error
};

struct InstructionView {
  std::string instruction;
  std::string author = "offline";
  std::string base_url = "http://localhost:11434/v1";
  std::string model = "llama3";
  std::string key_env = "OPENAI_API_KEY";  // only the variable's name is ever kept
  bool authoring = false;
  std::string status;             // last authoring outcome
  std::vector<std::string> suggestions;  // supported phrasings offered by the last refusal (clickable)
  std::string connection;         // last "test connection" outcome
  std::vector<HistoryEntry> history;
  std::string unavailable;        // why authoring cannot run, or ""
};

struct ProgramError {
  int line = 0;  // 1-based, 0 = whole program
  std::string message;
};

struct ComponentView {
  std::string name;
  double weight = 1.0;
  Ring values;
};

struct RewardView {
  std::string source;
  uint64_t source_version = 0;  // bumps when the source changes from outside the editor
  std::string provenance;       // author, model, time
  bool compiled = false;
  std::vector<ProgramError> errors;
  std::vector<ComponentView> components;
  Ring total;
  Ring time;  // sim seconds of each sample (the plots' x axis), pushed with total
  std::string unavailable;
};

struct PreviewView {
  std::string unavailable;  // "" when the preview runner is available
  bool on = false;
  bool playing = true;
  int rollouts = 16;
  double horizon_s = 0.5;
  double realtime_target = 1.0;
  double realtime_measured = 0.0;
  double sim_speed = 1.0;
  double sim_time = 0.0;
  double planner_ms = 0.0;
  std::string status;
  // The crutch and the fall, made visible: the upright assist's torque as a share of body
  // weight x standing height (mean since the preview started, and max), and whether the
  // posture layer's gate says the character is down (its skill reward is then gated off).
  bool assist_on = false;
  double assist_share_mean = 0.0, assist_share_max = 0.0;
  bool fallen = false;
  // The planner's internals per plan (x: time), for the Planner plot and the overlay.
  Ring time, best_cost, mean_cost, nominal_cost;
  double rollouts_per_second = 0.0;
  int diverged_rollouts = 0;
  int best_index = 0;
};

// One actuated joint: its angle read back from the body states (engine/eval/joint_angles.h),
// the PD target the preview executed, and its limits (radians).
struct JointRow {
  std::string name;
  std::string group;          // limb: spine, head, left arm, right arm, left leg, right leg, other
  bool limited = false;
  double lo = 0.0, hi = 0.0;
  double angle = 0.0;
  bool has_target = false;
  double target = 0.0;
  Ring targets{300};          // the executed targets over time (the action traces)
};

// Inspection of the executed state: joints, and the no-fall rule of the report
// (engine/eval/no_fall.h) applied live, so the studio and `grove run` agree on "fallen".
struct InspectView {
  std::vector<JointRow> joints;
  bool up = true;                 // this frame passes the no-fall rule (head height, floor contacts)
  std::string up_detail;          // why not, e.g. "head 0.31 m (21% of standing)"
  bool no_fall_checked = false;   // the check over the preview so far
  bool no_fall_pass = true;
  std::string no_fall_detail;
  bool down_but_rewarded = false;  // on the floor while the reward reads high: the reward pays for it
  double reward = 0.0;
};

struct CheckpointView {
  std::string path;
  int64_t iteration = 0;
  double score = 0.0;
  bool best = false;
};

struct TrainingView {
  std::string unavailable;
  // The session project's solver settings, as `grove run` of the saved file uses them;
  // settings_version bumps whenever they change so the panel's fields follow.
  std::vector<std::string> solvers{"mpc", "ppo", "sac", "dqn"};
  std::string solver = "mpc";
  int num_envs = 1;
  double learning_rate = 3e-4;   // the selected solver's (0 for mpc)
  int steps_per_iteration = 32;  // env steps per env each iteration (PPO rollout_steps)
  int64_t iterations = 200;      // [solver] iterations
  uint64_t settings_version = 0;
  enum class Phase { Idle, Running, Paused, Stopping, Done, Failed } phase = Phase::Idle;
  int64_t iteration = 0;
  int64_t target_iterations = 0;  // 0: until stopped
  int64_t env_steps = 0;
  double progress = 0.0;          // 0..1, when there is a target
  double eta_s = -1.0;
  double elapsed_s = 0.0;
  Ring returns;
  std::vector<ComponentView> components;  // per-component mean over the last iteration
  std::vector<CheckpointView> checkpoints;
  std::string run_dir;
  std::string status;
  bool running() const { return phase == Phase::Running || phase == Phase::Paused || phase == Phase::Stopping; }
};

struct StyleFrame {
  std::string style;
  int width = 0, height = 0;
  std::vector<uint8_t> rgb;
  double score = 0.0;
  bool scored = false;
};

struct ScoringView {
  std::string scorer = "none";
  std::string unavailable;  // e.g. "clip: model weights missing (grove models install clip-vit-b32)"
  Ring score;
  uint64_t compare_version = 0;
  std::vector<StyleFrame> compare;
};

struct ExportView {
  bool busy = false;
  bool recording = false;  // a video is being recorded (a script's `video` waits for it)
  std::string status;
  std::vector<std::string> outputs;  // files written, newest last
};

struct ViewportView {
  std::shared_ptr<const model::ModelSpec> spec;  // immutable; null when no model
  std::string model_error;
  std::vector<float> body_states;                // [bodies x kBodyStateWidth]
  std::vector<uint8_t> contacts;                 // per body: on the floor by the no-fall rule's probes
  std::vector<sim::ContactPoint> contact_points; // the simulator's contacts and forces (preview only)
  std::string source = "none";                   // preview | policy | pose
  bool live = false;                             // states keep arriving (a running preview)
  uint64_t version = 0;
};

struct StudioState {
  ProjectView project;
  InstructionView instruction;
  RewardView reward;
  PreviewView preview;
  InspectView inspect;
  TrainingView training;
  ScoringView scoring;
  ExportView exports;
  ViewportView viewport;
  std::vector<LogLine> log;
  uint64_t log_version = 0;
  uint64_t done_seq = 0;       // the last command the Controller finished
  uint64_t failed_seq = 0;     // the last command that failed, and why
  std::string failed_reason;
  bool busy = false;           // a job (open, author, export) is running
};

// Copies `from` into `to`, skipping the log when its version did not change (it is the
// only part that grows).
void copy_state(const StudioState& from, StudioState& to);

}  // namespace grove::studio
