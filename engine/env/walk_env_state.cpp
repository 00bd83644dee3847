// WalkEnv::save_state / load_state (exact resume of training runs on the walk task).
#include <cmath>
#include <sstream>

#include "engine/env/state_blob.h"
#include "engine/env/walk_env.h"
#include "engine/model/model_spec.h"

namespace grove::env {

namespace {
constexpr const char* kTag = "grove.WalkEnv";
constexpr uint32_t kVersion = 1;

// What must agree between the saving and the loading env.
std::string identity(const WalkEnv& e) {
  std::ostringstream s;
  s << e.world().spec().name << " joints";
  for (const std::string& n : e.config().joint_map) s << " " << n;
  s << " substeps " << e.config().substeps << " max_steps " << e.config().max_steps << " poses "
    << e.config().poses.size() << " dt " << e.world().spec().option.timestep;
  return s.str();
}
}  // namespace

std::string WalkEnv::save_state() const {
  StateWriter w(kTag, kVersion);
  w.str(identity(*this));
  const sim::Snapshot snap = world_->snapshot();
  w.f64s(snap.data);
  w.f64(snap.time);
  w.i64(snap.steps);
  std::ostringstream rng;
  rng << rng_;
  w.str(rng.str());
  w.i64(steps_);
  w.f64s(ref_);
  w.i64(reset_.pose_index);
  return w.bytes();
}

void WalkEnv::load_state(const std::string& state) {
  StateReader r(state, kTag, kVersion, "WalkEnv::load_state");
  const std::string id = r.str();
  if (id != identity(*this)) r.fail("the state is from a different walk env (" + id + " vs " + identity(*this) + ")");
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
  const std::vector<double> ref = r.f64s();
  const int64_t pose = r.i64();
  r.finish();
  if ((int)ref.size() != n_) r.fail("reference angles of another joint count");
  for (double v : ref)
    if (!std::isfinite(v)) r.fail("non-finite reference angle");
  if (steps < 0 || steps > config_.max_steps) r.fail("invalid episode step count " + std::to_string(steps));
  if (pose < -1 || pose >= (int64_t)config_.poses.size()) r.fail("invalid pose index " + std::to_string(pose));
  try {
    world_->restore(snap);
  } catch (const std::exception& e) {
    r.fail(std::string("the World snapshot does not restore: ") + e.what());
  }
  rng_ = rng;
  steps_ = (int)steps;
  ref_ = ref;
  reset_.pose_index = (int)pose;
}

}  // namespace grove::env
