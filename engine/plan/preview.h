// Preview: the "real" World driven by the predictive sampler, for the studio's
// instant preview and for `grove run`'s MPC solver.
//
// Each control step: plan from the real world (PredictiveSampler::plan), set the
// nominal's PD targets for now, step the real world control_dt (physics substeps,
// hook before each), score the executed state with the reward (n = 1 batch),
// publish a PreviewFrame.
//
// Two ways to drive it:
//   - headless, on the caller's thread: advance(n) / run_for(seconds), as fast as
//     possible (grove run, benchmarks, tests). Not while the thread is running.
//   - background thread: start(), then pause()/resume()/stop(); paced to real time
//     (config.realtime, the studio) or as fast as possible. The UI thread copies
//     frame() once per frame; it never touches the World.
// Commands (set_reward, set_weights, reset, set_realtime) are thread-safe and are
// applied between control steps, never during one.
//
// A reward exception or a World divergence stops the stepping: the thread pauses
// with PreviewFrame::error set (advance() rethrows / returns false); reset() or
// set_reward() clears it.
#pragma once

#include <cstdint>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "engine/model/body_state.h"
#include "engine/env/step_batch.h"
#include "engine/plan/gait_controller.h"
#include "engine/plan/planner_config.h"
#include "engine/plan/predictive_sampler.h"
#include "engine/plan/jump_controller.h"
#include "engine/plan/keyframe_controller.h"
#include "engine/plan/stance_controller.h"
#include "engine/plan/upright_assist.h"
#include "engine/sim/world.h"

namespace grove::plan {

struct PreviewConfig {
  double control_hz = 30.0;     // planner / PD-target rate
  double physics_hz = 120.0;    // physics rate; the model's timestep is set to 1 / physics_hz
  bool realtime = false;        // background thread paced to the wall clock
  double speed = 1.0;           // pacing multiplier in realtime mode (2 = twice real time)
  double episode_seconds = 10.0;  // for StepBatch::progress; 0 = progress stays 0
  sim::WorldOptions world;      // whole (sim/world.h): the real world and every rollout
  PlannerConfig planner;
  UprightAssistConfig assist;   // off by default; applied to the real world and every rollout
  // The legs follow this gait (plan/gait_controller.h) when set and the model has the leg
  // joints it needs; the project sets it for moving skills (project/run_configs.h). Not a
  // project-file field: it is derived from the instruction.
  std::optional<GaitParams> gait;
  // Or this stance (plan/stance_controller.h) for poses on one or both feet; a gait wins
  // when both are set. Derived from the instruction like the gait.
  std::optional<StanceParams> stance;
  // Or this jump (plan/jump_controller.h) for jumps on both feet; derived from the instruction.
  std::optional<JumpParams> jump;
  // Or these timed poses (plan/keyframe_controller.h): kneeling; derived from the instruction.
  std::optional<KeyframeParams> keyframes;

  template <class V> void visit(V& v) {
    v.field("control_hz", control_hz, "control (re-planning) rate in Hz");
    v.field("physics_hz", physics_hz, "physics rate in Hz (substeps = physics_hz / control_hz)");
    v.field("realtime", realtime, "pace the preview thread to the wall clock");
    v.field("speed", speed, "wall-clock pacing multiplier in realtime mode");
    v.field("episode_seconds", episode_seconds, "episode length for the reward's progress input (0 = none)");
    v.field("solver_iterations", world.solver_iterations, "ODE QuickStep iterations per physics step");
    v.section("planner", planner);
    v.section("assist", assist);
  }
};

// Throws std::invalid_argument naming the bad field (includes validate(planner)).
void validate(const PreviewConfig& c);

enum class PreviewState { Stopped, Running, Paused, Failed };
const char* to_string(PreviewState s);

// One published state: plain values, copied whole by the UI.
struct PreviewFrame {
  uint64_t version = 0;            // increases with every publish
  PreviewState state = PreviewState::Stopped;
  double sim_time = 0.0;           // seconds since reset
  int64_t control_steps = 0;       // since reset
  int bodies = 0;
  std::vector<float> body_states;  // [bodies x kBodyStateWidth], World::body_states layout
  std::vector<double> controls;    // PD targets executed this step, per actuator
  std::vector<sim::ContactPoint> contact_points;  // of the executed step, with their forces
  float reward = 0.0f;             // weighted total of the executed state
  std::vector<std::string> component_names;
  std::vector<float> components;   // per component, executed state
  PlanStats planner;
  double realtime_factor = 0.0;    // sim seconds / wall seconds since start or reset (excl. pauses)
  double step_realtime_factor = 0.0;  // control_dt / wall time of the last step
  double assist_magnitude = 0.0;   // mean |upright assist torque| (N m) over the last step
  bool diverged = false;
  std::string error;               // why stepping stopped (reward error, divergence)
};

class Preview {
 public:
  // spec is copied with option.timestep = 1 / physics_hz. The reward may be null
  // (set one before stepping). Throws std::invalid_argument on a bad config.
  Preview(std::shared_ptr<const model::ModelSpec> spec, PreviewConfig config,
          std::shared_ptr<env::BatchReward> reward = nullptr);
  ~Preview();  // stops the thread
  Preview(const Preview&) = delete;
  Preview& operator=(const Preview&) = delete;

  const PreviewConfig& config() const { return config_; }
  // The model as simulated (with the physics_hz timestep).
  std::shared_ptr<const model::ModelSpec> spec() const { return spec_; }

  // --- background thread ---
  void start();   // starts (or resumes) stepping on the preview thread
  void pause();   // returns after the control step in flight (if any) has finished
  void resume();
  void stop();    // joins the thread; state() becomes Stopped
  PreviewState state() const;

  // --- commands, thread-safe, applied between control steps ---
  void set_reward(std::shared_ptr<env::BatchReward> reward);  // also clears a failure
  void set_weights(ComponentWeights weights);
  void set_realtime(bool realtime, double speed = 1.0);
  // The bodies the skill's reward reads (reward/program/program_bodies.h): the planner explores
  // the joints that move them at full noise, the others at planner.background_noise
  // (plan/exploration_focus.h). all = every joint at full noise (the default).
  void set_exploration_focus(std::vector<int> bodies, bool all);
  void reset();   // world to the model's defined pose, planner nominal = hold, stats cleared

  // Before start() / advance() only: called before each physics step of the real
  // world and of every rollout, after the upright assist (must only touch the World
  // it is given; runs on the rollout threads concurrently).
  void set_hook(PhysicsHook hook);

  // --- headless, on the caller's thread (not while the thread runs) ---
  // Steps n control steps; false when stepping stopped early (divergence; the
  // frame says why). Reward exceptions propagate.
  bool advance(int control_steps = 1);
  // Steps until sim_time has advanced by `seconds`; on_step (optional) sees every
  // frame and may return false to stop early.
  bool run_for(double seconds, const std::function<bool(const PreviewFrame&)>& on_step = {});
  // The World; only while the thread is not running.
  const sim::World& world() const;

  // --- for the UI ---
  PreviewFrame frame() const;  // a copy of the latest published frame
  // Whether the legs follow config.gait or config.stance (set and supported by the model);
  // fixed at construction.
  bool has_leg_controller() const;
  uint64_t version() const;    // cheap check whether frame() changed

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
  PreviewConfig config_;
  std::shared_ptr<const model::ModelSpec> spec_;
};

}  // namespace grove::plan
