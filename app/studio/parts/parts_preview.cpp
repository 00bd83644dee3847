// Parts: the MPC preview (engine/plan/preview.h) on its own thread, paced to real time.
#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "app/studio/core/commands.h"
#include "app/studio/core/live_inspector.h"
#include "app/studio/parts/parts.h"
#include "engine/model/kinematics.h"
#include "engine/plan/preview.h"
#include "engine/project/session.h"
#include "engine/sim/world.h"

namespace grove::studio {
void Parts::start_preview(StudioState& st) {
  if (!session_) throw std::runtime_error("no model loaded");
  if (!session_->has_program()) throw std::runtime_error("no reward yet: author one (or apply a program) first");
  // The planner as `grove run` configures it (the session's preview_config), paced to the
  // wall clock, with the panel's rollouts and horizon.
  plan::PreviewConfig c = session_->preview_config();
  c.realtime = true;
  c.speed = st.preview.sim_speed * st.preview.realtime_target;
  c.planner.rollouts = st.preview.rollouts;
  c.planner.horizon = st.preview.horizon_s;
  // One rollout thread: the other core belongs to training; the UI needs little.
  c.planner.threads = 1;
  assist_reference_nm_ = spec_->total_mass() * std::abs(spec_->option.gravity[2]) * model::standing_height(*spec_);
  assist_share_sum_ = 0.0;
  assist_share_count_ = 0;
  st.preview.assist_share_mean = st.preview.assist_share_max = 0.0;
  plan::Preview& preview = session_->start_preview(c);
  inspector_ = std::make_unique<LiveInspector>(spec_, session_->project().task.instruction,
                                               1.0 / std::max(1.0, session_->project().sim.control_hz));
  inspector_->reset(st.inspect);
  for (Ring* r : {&st.preview.time, &st.preview.best_cost, &st.preview.mean_cost, &st.preview.nominal_cost}) r->clear();
  st.reward.time.clear();
  if (!st.preview.playing) preview.pause();
  preview_seen_ = 0;
  log_(Level::Info, "preview: " + std::to_string(c.planner.rollouts) + " rollouts, " +
                        std::to_string(c.planner.horizon) + " s horizon");
}

void Parts::stop_preview() {
  if (session_) session_->stop_preview();
}

void Parts::set_preview(bool on, StudioState& st) {
  if (on) start_preview(st);
  else stop_preview();
  preview_on_ = on;
  st.preview.on = on;
  st.preview.status = on ? "" : "preview off";
}

void Parts::preview_settings(StudioState& st) {
  // Rollouts and horizon are fixed per planner: rebuild it (the character restarts).
  if (preview_on_) start_preview(st);
}

void Parts::sim_control(int op, StudioState& st) {
  plan::Preview* preview_ = session_ ? session_->preview() : nullptr;
  if (op == SimControl::Play) st.preview.playing = true;
  if (op == SimControl::Pause) st.preview.playing = false;
  if (!preview_) {
    if (op == SimControl::Step || op == SimControl::Reset || op == SimControl::Play)
      log_(Level::Info, "the simulation runs with the preview: turn the MPC preview on");
    return;
  }
  switch (op) {
    case SimControl::Play: preview_->resume(); break;
    case SimControl::Pause: preview_->pause(); break;
    case SimControl::Reset:
      preview_->reset();
      if (inspector_) inspector_->reset(st.inspect);  // the live check starts again with the character
      break;
    case SimControl::Step:
      // One control step headless (the thread must be stopped for advance()).
      preview_->stop();
      preview_->advance(1);
      st.preview.playing = false;
      break;
    default:  // speed
      preview_->set_realtime(true, st.preview.sim_speed * st.preview.realtime_target);
  }
}

void Parts::poll_preview(StudioState& st) {
  plan::Preview* preview_ = session_ ? session_->preview() : nullptr;
  st.viewport.live = preview_ && st.preview.on && st.preview.playing;
  if (!preview_) return;
  uint64_t v = preview_->version();
  if (v == preview_seen_) return;
  preview_seen_ = v;
  plan::PreviewFrame f = preview_->frame();
  auto& vp = st.viewport;
  if (!f.body_states.empty()) {
    vp.body_states = f.body_states;
    vp.contact_points = f.contact_points;
    ++vp.version;
    vp.source = "preview";
  }
  auto& pv = st.preview;
  pv.sim_time = f.sim_time;
  pv.realtime_measured = f.realtime_factor;
  pv.planner_ms = 1e3 * f.planner.plan_seconds;
  pv.assist_on = preview_->config().assist.enabled;
  if (pv.assist_on && assist_reference_nm_ > 0) {
    const double share = f.assist_magnitude / assist_reference_nm_;
    assist_share_sum_ += share;
    ++assist_share_count_;
    pv.assist_share_mean = assist_share_sum_ / assist_share_count_;
    pv.assist_share_max = std::max(pv.assist_share_max, share);
  }
  pv.fallen = false;
  for (size_t i = 0; i < f.component_names.size() && i < f.components.size(); ++i)
    if (f.component_names[i] == "posture/up") pv.fallen = f.components[i] < 0.5f;
  std::string status = f.error.empty() ? std::string(plan::to_string(f.state)) : "stopped: " + f.error;
  if (!f.error.empty() && status != pv.status) log_(Level::Warning, "preview " + status);
  pv.status = status;
  // Live plots: the executed state's components and the weighted total.
  auto& rv = st.reward;
  for (size_t i = 0; i < f.component_names.size() && i < f.components.size(); ++i)
    for (auto& c : rv.components)
      if (c.name == f.component_names[i]) c.values.push(f.components[i]);
  rv.total.push(f.reward);
  rv.time.push(static_cast<float>(f.sim_time));
  // The planner's internals: costs of this plan, throughput.
  pv.time.push(static_cast<float>(f.sim_time));
  pv.best_cost.push(static_cast<float>(f.planner.best_cost));
  pv.mean_cost.push(static_cast<float>(f.planner.mean_cost));
  pv.nominal_cost.push(static_cast<float>(f.planner.nominal_cost));
  pv.rollouts_per_second = f.planner.rollouts_per_second;
  pv.diverged_rollouts = f.planner.diverged_rollouts;
  pv.best_index = f.planner.best_index;
  if (inspector_ && !f.body_states.empty()) {
    const bool was_up = st.inspect.up;
    inspector_->frame(f.body_states, f.controls, f.reward, st.inspect, &vp.contacts);
    if (was_up && !st.inspect.up)
      log_(Level::Warning, "t = " + std::to_string(f.sim_time).substr(0, 5) + " s: the character is down (no_fall: " +
                               st.inspect.up_detail + ")");
  }
}

}  // namespace grove::studio
