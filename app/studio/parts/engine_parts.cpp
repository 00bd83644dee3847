// Parts: project, model and polling. See parts.h for the split over files.
#include <fstream>
#include <sstream>
#include <stdexcept>

#include "app/studio/core/commands.h"
#include "app/studio/parts/parts.h"
#include "engine/project/session.h"
#include "render/frame_source_gl.h"
#include "render/scene.h"
#include "engine/reward/score/scorer.h"

namespace grove::studio {



void Parts::describe(StudioState& st) {
  st.training.unavailable = "training unavailable: open a project and author a reward first";
  st.preview.unavailable = "";
  st.scoring.unavailable = "";
}

// Loads the project's model; the viewport shows its defined pose until something moves it.
void Parts::open_project(const project::Project& p, StudioState& st) {
  auto& vp = st.viewport;
  vp.spec.reset();
  vp.body_states.clear();
  vp.contacts.clear();
  vp.contact_points.clear();
  vp.model_error.clear();
  try {
    session_ = std::make_unique<project::Session>(p);
  } catch (const std::exception& e) {
    vp.model_error = std::string("model: ") + e.what();
    throw;
  }
  spec_ = session_->spec();
  for (const auto& w : spec_->warnings) log_(Level::Warning, w);
  vp.spec = spec_;
  vp.body_states = render::defined_pose_states(*spec_);
  vp.contacts.assign(spec_->bodies.size(), 0);
  vp.source = "pose";
  ++vp.version;
  // The preview plans with the project's MPC settings (the tuned ones `grove run` uses); the
  // panel's rollouts and horizon start from them.
  st.preview.rollouts = p.solver.mpc.rollouts;
  st.preview.horizon_s = p.solver.mpc.horizon;
  // The project's author, endpoint and solver become the panels' settings.
  st.instruction.author = p.reward.author;
  st.instruction.base_url = p.llm.config.base_url;
  st.instruction.model = p.llm.config.model;
  st.instruction.key_env = p.llm.config.api_key_env;
  show_training_settings(st);
  log_(Level::Info, "model " + spec_->name + ": " + std::to_string(spec_->bodies.size()) + " bodies, " +
                        std::to_string(spec_->actuators.size()) + " actuators");
  make_scorer(st);
  // The project's component weights are the sliders' starting values (the session keeps the
  // ones the compiled program has). A fixed program named by the project ([reward] program) is loaded at once.
  if (!p.reward.program.empty()) {
    std::ifstream in(p.resolve(p.reward.program));
    if (!in) throw std::runtime_error("cannot read reward program " + p.resolve(p.reward.program));
    std::stringstream ss;
    ss << in.rdbuf();
    set_program(ss.str(), "file " + p.reward.program, st);
  }
}

void Parts::close_project(StudioState& st) {
  if (session_) session_->shutdown();
  poll_training(st);
  st.preview.on = false;
  preview_on_ = false;
  session_.reset();
  spec_.reset();
  st.reward = RewardView{};
  st.scoring.score.clear();
}

const project::Project& Parts::project() const {
  static const project::Project none;
  return session_ ? session_->project() : none;
}

// What the session changed goes back into the file: the author and LLM endpoint, the
// combined reward weights, the program's component weights (those not 1), the solver with
// its settings and the number of envs — everything `grove run` of the file trains with.
void Parts::store_into(project::Project& p) {
  if (!session_) return;
  const project::Project& s = session_->project();
  p.reward.component_weights.clear();
  for (const auto& [name, w] : s.reward.component_weights)
    if (w != 1.0) p.reward.component_weights[name] = w;
  p.reward.author = s.reward.author;
  p.reward.w_language = s.reward.w_language;
  p.reward.w_vision = s.reward.w_vision;
  p.reward.w_task = s.reward.w_task;
  p.reward.w_assist = s.reward.w_assist;
  p.reward.w_posture = s.reward.w_posture;
  p.llm = s.llm;
  p.solver = s.solver;
  p.sim.num_envs = s.sim.num_envs;
}

void Parts::poll(StudioState& st) {
  poll_preview(st);
  poll_training(st);
  poll_scoring(st);
  if (batch_.joinable() && !batch_running_) {
    batch_.join();
    st.exports.status = batch_rc_ == 0 ? "render batch finished: " + batch_message_
                                       : "render batch failed: " + batch_message_;
    log_(batch_rc_ == 0 ? Level::Info : Level::Error, st.exports.status);
  }
  st.exports.busy = batch_running_;
  st.exports.outputs = outputs_;
}

void Parts::shutdown(StudioState& st) {
  finish_recording(st);  // a video cut short is still a playable file
  if (session_) session_->shutdown();
  poll_training(st);
  if (batch_.joinable()) batch_.join();
}

}  // namespace grove::studio
