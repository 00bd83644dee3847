#include "engine/plan/preview.h"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <condition_variable>
#include <mutex>
#include <sstream>
#include <stdexcept>
#include <thread>

#include "engine/plan/exploration_focus.h"
#include "engine/plan/rollout_pool.h"
#include "engine/sim/ode_runtime.h"

namespace grove::plan {

namespace {

using Clock = std::chrono::steady_clock;

std::string num(double x) {
  std::ostringstream s;
  s << x;
  return s.str();
}

// Wall time the pacer may fall behind before it stops trying to catch up.
constexpr double kMaxPacingLag = 0.25;

}  // namespace

void validate(const PreviewConfig& c) {
  auto rate = [](const char* name, double hz) {
    if (!std::isfinite(hz) || hz <= 0.0 || hz > 100000.0)
      throw std::invalid_argument(std::string("preview.") + name + " = " + num(hz) +
                                  ": must be a rate in Hz in (0, 100000]");
  };
  rate("control_hz", c.control_hz);
  rate("physics_hz", c.physics_hz);
  if (c.physics_hz + 1e-9 < c.control_hz)
    throw std::invalid_argument("preview.physics_hz = " + num(c.physics_hz) +
                                ": must be >= control_hz (" + num(c.control_hz) + ")");
  if (!std::isfinite(c.speed) || c.speed <= 0.0)
    throw std::invalid_argument("preview.speed = " + num(c.speed) + ": must be a finite number > 0");
  if (const std::string why = sim::check_world_options(c.world); !why.empty())
    throw std::invalid_argument("preview." + why);
  if (!std::isfinite(c.episode_seconds) || c.episode_seconds < 0.0)
    throw std::invalid_argument("preview.episode_seconds = " + num(c.episode_seconds) +
                                ": must be a finite number >= 0");
  if (const std::string why = sim::check_assist_gains(c.assist.gains); !why.empty())
    throw std::invalid_argument("preview.assist." + why);
  if (c.assist.body < 0)
    throw std::invalid_argument("preview.assist.body = " + std::to_string(c.assist.body) + ": must be >= 0");
  validate(c.planner);
}

const char* to_string(PreviewState s) {
  switch (s) {
    case PreviewState::Stopped: return "stopped";
    case PreviewState::Running: return "running";
    case PreviewState::Paused: return "paused";
    case PreviewState::Failed: return "failed";
  }
  return "?";
}

struct Preview::Impl {
  // --- stepping state: only touched by whoever holds step_mu ---
  std::mutex step_mu;
  std::unique_ptr<sim::World> world;
  std::unique_ptr<PredictiveSampler> planner;
  std::shared_ptr<env::BatchReward> reward;
  ComponentWeights weights;
  PhysicsHook hook;
  UprightAssistConfig assist;
  double assist_magnitude = 0.0;
  env::StepBatch exec;  // n = 1: the executed state
  std::vector<double> controls;
  int64_t control_steps = 0;
  double sim_elapsed = 0.0, wall_elapsed = 0.0;
  double step_rtf = 0.0;
  bool realtime = false;
  double speed = 1.0;
  // Written under step_mu by the stepping thread, read under mu by the thread's wait: atomic.
  // state() does not read it: it reports the failure of the published frame (shown_failed).
  std::atomic<bool> failed{false};
  bool diverged = false;
  std::string error;
  float reward_total = 0.0f;
  std::vector<std::string> names;
  std::vector<float> components;

  // --- commands and thread control: under mu ---
  mutable std::mutex mu;
  std::condition_variable cv;
  std::vector<std::function<void()>> pending;
  std::thread thread;
  bool thread_alive = false;
  bool quit = false;
  bool paused = false;

  // --- published frame: under frame_mu ---
  mutable std::mutex frame_mu;
  PreviewFrame frame;
  std::atomic<uint64_t> version{0};
  // Whether the published frame is a failed one; stored with the frame under frame_mu, so
  // state() == Failed is never seen before the frame carrying the error.
  std::atomic<bool> shown_failed{false};

  double control_dt = 0.0;

  // What every rollout physics step runs: the assist, then the user's hook.
  PhysicsHook rollout_hook() const {
    if (!assist.enabled) return hook;
    return [a = assist, h = hook](sim::World& w) {
      apply_upright_assist(w, a);
      if (h) h(w);
    };
  }

  // Runs queued commands (caller holds step_mu).
  void apply_commands() {
    std::vector<std::function<void()>> todo;
    {
      std::lock_guard<std::mutex> lock(mu);
      todo.swap(pending);
    }
    for (auto& f : todo) f();
  }

  // The thread state with the given failure flag (thread_alive and paused are read under mu).
  PreviewState state_with(bool is_failed) const {
    std::lock_guard<std::mutex> lock(mu);
    if (!thread_alive) return is_failed ? PreviewState::Failed : PreviewState::Stopped;
    if (is_failed) return PreviewState::Failed;
    return paused ? PreviewState::Paused : PreviewState::Running;
  }
  PreviewState current_state() const { return state_with(shown_failed.load()); }

  void fill_exec() {
    const int bodies = world->body_count(), dofs = world->dof_count();
    if (exec.n != 1 || exec.bodies != bodies || exec.dofs != dofs) {
      exec.n = 1;
      exec.bodies = bodies;
      exec.dofs = dofs;
      exec.body_states.assign(static_cast<size_t>(bodies) * sim::kBodyStateWidth, 0.0f);
      exec.dof_pos.assign(static_cast<size_t>(dofs), 0.0f);
      exec.dof_vel.assign(static_cast<size_t>(dofs), 0.0f);
      exec.contacts.assign(static_cast<size_t>(bodies), 0.0f);
      exec.progress.assign(1, 0.0f);
    }
    world->body_states(exec.body_states.data());
    const auto q = world->dof_positions();
    const auto qd = world->dof_velocities();
    for (int d = 0; d < dofs; ++d) {
      exec.dof_pos[d] = static_cast<float>(q[d]);
      exec.dof_vel[d] = static_cast<float>(qd[d]);
    }
    const auto c = world->body_contacts();
    for (int b = 0; b < bodies; ++b) exec.contacts[b] = c[b] ? 1.0f : 0.0f;
    const double ep = planner_episode_seconds;
    exec.progress[0] = ep > 0.0 ? static_cast<float>(std::clamp(world->time() / ep, 0.0, 1.0)) : 0.0f;
  }
  double planner_episode_seconds = 0.0;

  // Scores the executed state into reward_total / names / components.
  void score_executed() {
    if (!reward) return;
    fill_exec();
    const env::RewardTerms t = reward->evaluate(exec);
    const std::vector<float> total = weighted_total(t, weights);
    reward_total = total.empty() ? 0.0f : total[0];
    names = t.names;
    components.assign(t.values.size(), 0.0f);
    for (size_t c = 0; c < t.values.size(); ++c)
      components[c] = t.values[c].empty() ? 0.0f : t.values[c][0];
  }

  void publish() {
    PreviewFrame f;
    const bool is_failed = failed;
    f.state = state_with(is_failed);
    f.sim_time = world->time();
    f.control_steps = control_steps;
    f.bodies = world->body_count();
    f.body_states = world->body_states();
    f.contact_points = world->contact_points();
    f.controls = controls;
    f.reward = reward_total;
    f.component_names = names;
    f.components = components;
    f.planner = planner->stats();
    f.realtime_factor = wall_elapsed > 0.0 ? sim_elapsed / wall_elapsed : 0.0;
    f.step_realtime_factor = step_rtf;
    f.assist_magnitude = assist_magnitude;
    f.diverged = diverged;
    f.error = error;
    std::lock_guard<std::mutex> lock(frame_mu);
    f.version = version.load() + 1;
    frame = std::move(f);
    shown_failed.store(is_failed);
    version.store(frame.version);
  }

  void do_reset() {
    world->reset();
    planner->reset(*world);
    controls = planner->controls(*world);
    control_steps = 0;
    sim_elapsed = wall_elapsed = 0.0;
    step_rtf = 0.0;
    assist_magnitude = 0.0;
    failed = diverged = false;
    error.clear();
    reward_total = 0.0f;
    components.assign(names.size(), 0.0f);
    try {
      score_executed();
    } catch (const std::exception& e) {
      failed = true;
      error = std::string("reward: ") + e.what();
    }
  }

  // One control step (caller holds step_mu). Returns false when stepping stopped
  // (divergence); reward errors throw.
  bool step_once() {
    if (failed) return false;
    if (!reward) throw std::runtime_error("preview: no reward program set");
    const auto t0 = Clock::now();
    const double sim0 = world->time();
    for (int i = 0; i < planner->config().iterations; ++i) planner->plan(*world, *reward);
    controls = planner->controls(*world);
    world->set_controls(controls, sim::ControlMode::Position);
    double assist_sum = 0.0;
    int steps = 0;
    for (int s = 0; s < planner->substeps(); ++s) {
      // A leg controller's targets follow the state at every physics step, as in the rollouts.
      if (s > 0 && planner->has_leg_controller()) world->set_controls(planner->controls(*world), sim::ControlMode::Position);
      assist_sum += apply_upright_assist(*world, assist);
      ++steps;
      if (hook) hook(*world);
      if (RolloutPool::step(*world) != sim::Status::Ok) {
        diverged = true;
        failed = true;
        std::ostringstream m;
        m << "world diverged at t = " << world->time() << " s: " << world->last_warning();
        error = m.str();
        break;
      }
    }
    assist_magnitude = steps > 0 ? assist_sum / steps : 0.0;
    ++control_steps;
    score_executed();
    const double wall = std::chrono::duration<double>(Clock::now() - t0).count();
    const double dsim = world->time() - sim0;
    sim_elapsed += dsim;
    wall_elapsed += wall;
    step_rtf = wall > 0.0 ? dsim / wall : 0.0;
    return !failed;
  }

  void thread_main() {
    sim::OdeThreadScope ode;
    Clock::time_point anchor_wall = Clock::now();
    double anchor_sim = -1.0;
    for (;;) {
      {
        std::unique_lock<std::mutex> lock(mu);
        cv.wait(lock, [&] { return quit || !pending.empty() || (!paused && !failed); });
        if (quit) return;
      }
      bool stepped = false;
      double rt_speed = 1.0;
      bool rt = false;
      {
        std::lock_guard<std::mutex> step_lock(step_mu);
        apply_commands();
        bool go;
        {
          std::lock_guard<std::mutex> lock(mu);
          go = !paused && !failed && !quit;
        }
        if (go) {
          try {
            step_once();
          } catch (const std::exception& e) {
            failed = true;
            error = std::string("reward: ") + e.what();
          }
          stepped = true;
          rt = realtime;
          rt_speed = speed;
        }
        publish();
      }
      if (!stepped) {
        anchor_sim = -1.0;
        continue;
      }
      if (!rt) {
        anchor_sim = -1.0;
        continue;
      }
      // Pace: sim time since the anchor / speed = wall time since the anchor.
      double sim_now;
      {
        std::lock_guard<std::mutex> step_lock(step_mu);
        sim_now = world->time();
      }
      const auto now = Clock::now();
      if (anchor_sim < 0.0 || sim_now < anchor_sim) {
        anchor_sim = sim_now;
        anchor_wall = now;
        continue;
      }
      const auto target =
          anchor_wall + std::chrono::duration_cast<Clock::duration>(
                            std::chrono::duration<double>((sim_now - anchor_sim) / rt_speed));
      if (now > target + std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(kMaxPacingLag))) {
        anchor_sim = sim_now;  // too far behind: stop trying to catch up
        anchor_wall = now;
        continue;
      }
      std::unique_lock<std::mutex> lock(mu);
      cv.wait_until(lock, target, [&] { return quit || !pending.empty() || paused; });
      // Pacing sleep counts as wall time for the real-time factor.
      const double slept = std::chrono::duration<double>(Clock::now() - now).count();
      lock.unlock();
      std::lock_guard<std::mutex> step_lock(step_mu);
      wall_elapsed += slept;
    }
  }

  // Queues f; when no thread runs, applies it at once on the caller's thread.
  void command(std::function<void()> f) {
    bool alive;
    {
      std::lock_guard<std::mutex> lock(mu);
      pending.push_back(std::move(f));
      alive = thread_alive;
    }
    if (alive) {
      cv.notify_all();
      return;
    }
    std::lock_guard<std::mutex> step_lock(step_mu);
    apply_commands();
    publish();
  }
};

Preview::Preview(std::shared_ptr<const model::ModelSpec> spec, PreviewConfig config,
                 std::shared_ptr<env::BatchReward> reward)
    : impl_(std::make_unique<Impl>()), config_(std::move(config)) {
  if (!spec) throw std::invalid_argument("preview: no model");
  validate(config_);
  auto copy = std::make_shared<model::ModelSpec>(*spec);
  copy->option.timestep = 1.0 / config_.physics_hz;
  spec_ = copy;
  Impl& m = *impl_;
  m.control_dt = 1.0 / config_.control_hz;
  m.world = std::make_unique<sim::World>(spec_, config_.world);
  m.planner = std::make_unique<PredictiveSampler>(spec_, config_.planner, m.control_dt, config_.world);
  m.planner->set_episode_seconds(config_.episode_seconds);
  // A model without humanoid15's leg joints plans its legs like every other joint.
  std::shared_ptr<const LegController> legs;
  if (config_.gait) legs = std::make_shared<GaitController>(*spec_, *config_.gait);
  else if (config_.stance) legs = std::make_shared<StanceController>(*spec_, *config_.stance);
  else if (config_.jump) legs = std::make_shared<JumpController>(*spec_, *config_.jump);
  else if (config_.keyframes) legs = std::make_shared<KeyframeController>(*spec_, *config_.keyframes);
  if (legs && legs->supported()) m.planner->set_legs(std::move(legs));
  m.planner_episode_seconds = config_.episode_seconds;
  m.reward = std::move(reward);
  m.realtime = config_.realtime;
  m.speed = config_.speed;
  m.assist = config_.assist;
  m.planner->set_hook(m.rollout_hook());
  std::lock_guard<std::mutex> step_lock(m.step_mu);
  m.do_reset();
  m.publish();
}

Preview::~Preview() { stop(); }

void Preview::start() {
  Impl& m = *impl_;
  {
    std::lock_guard<std::mutex> lock(m.mu);
    m.paused = false;
    if (m.thread_alive) {
      m.cv.notify_all();
      return;
    }
    m.quit = false;
    m.thread_alive = true;
  }
  m.thread = std::thread([&m] { m.thread_main(); });
}

void Preview::pause() {
  {
    std::lock_guard<std::mutex> lock(impl_->mu);
    impl_->paused = true;
    impl_->cv.notify_all();
  }
  // Returns once a control step in flight has finished: after pause() the frame holds still.
  std::lock_guard<std::mutex> step_lock(impl_->step_mu);
}

void Preview::resume() {
  std::lock_guard<std::mutex> lock(impl_->mu);
  impl_->paused = false;
  impl_->cv.notify_all();
}

void Preview::stop() {
  Impl& m = *impl_;
  {
    std::lock_guard<std::mutex> lock(m.mu);
    if (!m.thread_alive) return;
    m.quit = true;
  }
  m.cv.notify_all();
  if (m.thread.joinable()) m.thread.join();
  {
    std::lock_guard<std::mutex> lock(m.mu);
    m.thread_alive = false;
    m.quit = false;
  }
  std::lock_guard<std::mutex> step_lock(m.step_mu);
  m.apply_commands();
  m.publish();
}

PreviewState Preview::state() const { return impl_->current_state(); }

void Preview::set_reward(std::shared_ptr<env::BatchReward> reward) {
  Impl* m = impl_.get();
  impl_->command([m, reward = std::move(reward)]() mutable {
    m->reward = std::move(reward);
    m->failed = m->diverged && m->failed;  // a divergence still needs reset()
    if (!m->diverged) m->error.clear();
    try {
      m->score_executed();
    } catch (const std::exception& e) {
      m->failed = true;
      m->error = std::string("reward: ") + e.what();
    }
  });
}

void Preview::set_weights(ComponentWeights weights) {
  Impl* m = impl_.get();
  impl_->command([m, weights = std::move(weights)]() mutable {
    m->weights = weights;
    m->planner->set_weights(std::move(weights));
  });
}

void Preview::set_realtime(bool realtime, double speed) {
  if (!std::isfinite(speed) || speed <= 0.0)
    throw std::invalid_argument("preview speed must be a finite number > 0, got " + num(speed));
  Impl* m = impl_.get();
  impl_->command([m, realtime, speed] {
    m->realtime = realtime;
    m->speed = speed;
  });
}

bool Preview::has_leg_controller() const { return impl_->planner->has_leg_controller(); }

void Preview::set_exploration_focus(std::vector<int> bodies, bool all) {
  Impl* m = impl_.get();
  // With a leg controller the legs carry the root: a reward that reads the pelvis (a walk's
  // velocity, a squat's depth) makes the upper body no focus of its own, so the arms stay calm
  // instead of exploring at full noise (they flailed through a whole walk).
  if (m->planner->has_leg_controller()) bodies.erase(std::remove(bodies.begin(), bodies.end(), 0), bodies.end());
  std::vector<double> scale = exploration_focus(*spec_, bodies, all, config_.planner.background_noise);
  impl_->command([m, scale = std::move(scale)] { m->planner->set_noise_scale(scale); });
}

void Preview::reset() {
  Impl* m = impl_.get();
  impl_->command([m] { m->do_reset(); });
}

void Preview::set_hook(PhysicsHook hook) {
  Impl& m = *impl_;
  {
    std::lock_guard<std::mutex> lock(m.mu);
    if (m.thread_alive) throw std::logic_error("Preview::set_hook: only before start()");
  }
  std::lock_guard<std::mutex> step_lock(m.step_mu);
  m.hook = std::move(hook);
  m.planner->set_hook(m.rollout_hook());
}

bool Preview::advance(int control_steps) {
  Impl& m = *impl_;
  {
    std::lock_guard<std::mutex> lock(m.mu);
    if (m.thread_alive) throw std::logic_error("Preview::advance: the preview thread is running");
  }
  // World::step makes sure this thread has ODE data (sim::ensure_ode_thread).
  std::lock_guard<std::mutex> step_lock(m.step_mu);
  m.apply_commands();
  bool ok = true;
  for (int i = 0; i < control_steps && ok; ++i) {
    try {
      ok = m.step_once();
    } catch (...) {
      m.publish();
      throw;
    }
  }
  m.publish();
  return ok;
}

bool Preview::run_for(double seconds, const std::function<bool(const PreviewFrame&)>& on_step) {
  const double end = frame().sim_time + seconds - 0.5 / config_.control_hz;
  while (frame().sim_time < end) {
    if (!advance(1)) return false;
    if (on_step && !on_step(frame())) return true;
  }
  return true;
}

const sim::World& Preview::world() const { return *impl_->world; }

PreviewFrame Preview::frame() const {
  std::lock_guard<std::mutex> lock(impl_->frame_mu);
  return impl_->frame;
}

uint64_t Preview::version() const { return impl_->version.load(); }

}  // namespace grove::plan
