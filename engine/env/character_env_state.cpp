// CharacterEnv::save_state / load_state (exact resume).
#include <cmath>
#include <cstring>
#include <sstream>
#include <typeinfo>

#include "engine/env/character_env.h"
#include "engine/model/model_spec.h"

namespace grove::env {

namespace {

constexpr const char* kTag = "grove.CharacterEnv";
constexpr uint32_t kVersion = 1;

// What must match between the saving and the loading env (besides the World's own check).
struct Identity {
  std::string kind;      // the task's C++ type
  std::string model;
  uint64_t bodies = 0, dofs = 0, actuators = 0, obs_dim = 0;
  uint64_t substeps = 0, max_steps = 0, action_mode = 0;
  double timestep = 0.0;

  void write(StateWriter& w) const {
    w.str(kind);
    w.str(model);
    for (uint64_t v : {bodies, dofs, actuators, obs_dim, substeps, max_steps, action_mode}) w.u64(v);
    w.f64(timestep);
  }
  static Identity read(StateReader& r) {
    Identity id;
    id.kind = r.str();
    id.model = r.str();
    for (uint64_t* v : {&id.bodies, &id.dofs, &id.actuators, &id.obs_dim, &id.substeps, &id.max_steps,
                        &id.action_mode})
      *v = r.u64();
    id.timestep = r.f64();
    return id;
  }
  // Empty when equal, else what differs.
  std::string diff(const Identity& o) const {
    auto num = [](const char* name, uint64_t a, uint64_t b) {
      return std::string(name) + " " + std::to_string(a) + " vs " + std::to_string(b);
    };
    if (kind != o.kind) return "task type " + kind + " vs " + o.kind;
    if (model != o.model) return "model '" + model + "' vs '" + o.model + "'";
    if (bodies != o.bodies) return num("bodies", bodies, o.bodies);
    if (dofs != o.dofs) return num("dofs", dofs, o.dofs);
    if (actuators != o.actuators) return num("actuators", actuators, o.actuators);
    if (obs_dim != o.obs_dim) return num("obs_dim", obs_dim, o.obs_dim);
    if (substeps != o.substeps) return num("substeps", substeps, o.substeps);
    if (max_steps != o.max_steps) return num("max_steps", max_steps, o.max_steps);
    if (action_mode != o.action_mode) return num("action mode", action_mode, o.action_mode);
    if (std::memcmp(&timestep, &o.timestep, sizeof timestep) != 0)
      return "physics timestep " + std::to_string(timestep) + " vs " + std::to_string(o.timestep);
    return {};
  }
};

Identity identity_of(const CharacterEnv& e) {
  Identity id;
  id.kind = typeid(e).name();
  id.model = e.world().spec().name;
  id.bodies = (uint64_t)e.world().body_count();
  id.dofs = (uint64_t)e.world().dof_count();
  id.actuators = (uint64_t)e.world().actuator_count();
  id.obs_dim = (uint64_t)e.obs_dim();
  id.substeps = (uint64_t)e.substeps();
  id.max_steps = (uint64_t)e.config().max_steps;
  id.action_mode = e.config().action_mode == ActionMode::PdTargets ? 0 : 1;
  id.timestep = e.world().spec().option.timestep;
  return id;
}

}  // namespace

std::string CharacterEnv::save_state() const {
  StateWriter w(kTag, kVersion);
  identity_of(*this).write(w);
  const sim::Snapshot snap = world_->snapshot();
  w.f64s(snap.data);
  w.f64(snap.time);
  w.i64(snap.steps);
  std::ostringstream rng;
  rng << rng_;
  w.str(rng.str());
  w.i64(steps_);
  w.f32(start_height_);
  StateWriter task("grove.task", 1);
  task_save_state(task);
  w.str(task.bytes());
  return w.bytes();
}

void CharacterEnv::load_state(const std::string& state) {
  StateReader r(state, kTag, kVersion, "CharacterEnv::load_state");
  const Identity saved = Identity::read(r);
  const std::string d = saved.diff(identity_of(*this));
  if (!d.empty()) r.fail("the state is from a different env (" + d + ")");
  sim::Snapshot snap;
  snap.data = r.f64s();
  snap.time = r.f64();
  snap.steps = r.i64();
  std::mt19937_64 rng;
  {
    std::istringstream in(r.str());
    in >> rng;
    if (in.fail()) r.fail("malformed RNG state");
  }
  const int64_t steps = r.i64();
  const float start_height = r.f32();
  const std::string task = r.str();
  r.finish();
  for (double v : snap.data)
    if (!std::isfinite(v)) r.fail("the World snapshot holds non-finite values");
  if (!std::isfinite(snap.time) || !std::isfinite(start_height)) r.fail("non-finite time or start height");
  if (steps < 0 || steps > (int64_t)1 << 40) r.fail("invalid episode step count " + std::to_string(steps));

  // Everything parsed: apply (the World checks its snapshot before changing anything).
  sim::Snapshot before = world_->snapshot();
  try {
    world_->restore(snap);
  } catch (const std::exception& e) {
    r.fail(std::string("the World snapshot does not restore: ") + e.what());
  }
  try {
    StateReader tr(task, "grove.task", 1, "CharacterEnv::load_state (task state)");
    task_load_state(tr);
    tr.finish();
  } catch (...) {
    world_->restore(before);
    throw;
  }
  rng_ = rng;
  steps_ = (int)steps;
  start_height_ = start_height;
}

}  // namespace grove::env
