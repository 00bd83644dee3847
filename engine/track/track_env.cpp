#include "engine/track/track_env.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <stdexcept>

#include "engine/model/body_state.h"
#include "engine/model/spatial.h"
#include "engine/sim/world_push.h"

namespace grove::track {

namespace {

const char* kKeyBodies[4] = {"left_wrist_yaw_link", "right_wrist_yaw_link", "left_ankle_roll_link",
                             "right_ankle_roll_link"};

double uniform(std::mt19937_64& g, double lo, double hi) {
  return lo + (hi - lo) * std::uniform_real_distribution<double>(0.0, 1.0)(g);
}
double sym(std::mt19937_64& g, double x) { return uniform(g, -x, x); }
double range_or(const std::vector<double>& r, int i, double d) { return (int)r.size() > i ? r[i] : d; }

Quat yaw_only(const Quat& q) {
  const double yaw = std::atan2(2 * (q[0] * q[3] + q[1] * q[2]), 1 - 2 * (q[2] * q[2] + q[3] * q[3]));
  return {std::cos(yaw / 2), 0, 0, std::sin(yaw / 2)};
}

// Which part of the fall rule fired, and whether a turn was a tilt or a heading change.
std::string fall_reason(const robot::RootState& root, const RefFrame& r) {
  if (r.pos[2] - root.pos[2] > 0.25) return "fell: root 0.25 m below the reference";
  const Vec3 z = model::qrotate(root.quat, {0, 0, 1}), zr = model::qrotate(r.quat, {0, 0, 1});
  const double tilt = std::acos(std::max(-1.0, std::min(1.0, z[0] * zr[0] + z[1] * zr[1] + z[2] * zr[2])));
  char b[96];
  std::snprintf(b, sizeof b, "fell: turned > 1 rad from the reference (tilt %.2f rad)", tilt);
  return b;
}

}  // namespace

TrackEnv::TrackEnv(std::shared_ptr<const model::ModelSpec> spec, robot::ResolvedRobot robot, int solver_iterations,
                   std::shared_ptr<const std::vector<Reference>> library, TrackConfig config, int index)
    : base_spec_(std::move(spec)),
      robot_(std::move(robot)),
      solver_iterations_(solver_iterations),
      lib_(std::move(library)),
      cfg_(std::move(config)),
      index_(index),
      rng_(0x9e3779b97f4a7c15ull * (uint64_t)(index + 1)) {
  if (!lib_ || lib_->empty()) throw std::invalid_argument("TrackEnv: empty motion library");
  for (const char* k : kKeyBodies) {
    const int b = base_spec_->body_index(k);
    if (b < 0) throw std::invalid_argument(std::string("TrackEnv: the model lacks the keypoint body '") + k + "'");
    key_bodies_.push_back(b);
  }
  allowed_contact_.assign(base_spec_->bodies.size(), 0);
  for (size_t b = 0; b < base_spec_->bodies.size(); ++b) {
    const std::string& n = base_spec_->bodies[b].name;
    allowed_contact_[b] = n.find("ankle") != std::string::npos || n.find("wrist") != std::string::npos ||
                          n.find("hand") != std::string::npos;
  }
  const double inf = std::numeric_limits<double>::infinity();
  for (const auto& j : robot_.joints) {
    const auto& js = base_spec_->joints[base_spec_->joint_index(j)];
    lo_.push_back(js.limited ? js.range_lo : -inf);
    hi_.push_back(js.limited ? js.range_hi : inf);
  }
  offset_.assign(robot_.joints.size(), 0.0);
  prev_action_.assign(robot_.joints.size(), 0.0f);
  std::mt19937_64 g(rng_());
  rebuild(g);
}

// Table 7's world-level randomisation: one friction coefficient for floor and robot (ODE takes
// the larger of a pair, so both must change), one restitution, the root's centre of mass.
void TrackEnv::rebuild(std::mt19937_64& g) {
  auto spec = std::make_shared<model::ModelSpec>(*base_spec_);
  robot::ResolvedRobot r = robot_;
  if (cfg_.randomize) {
    const double mu = uniform(g, range_or(cfg_.friction, 0, 1.0), range_or(cfg_.friction, 1, 1.0));
    const double e = uniform(g, range_or(cfg_.restitution, 0, 0.0), range_or(cfg_.restitution, 1, 0.0));
    // ODE contacts here are spring-dampers (MuJoCo's solref); a damped spring of ratio zeta
    // rebounds with e = exp(-zeta pi / sqrt(1 - zeta^2)), so restitution e sets zeta.
    const double le = std::log(std::max(1e-6, std::min(0.99, e)));
    const double zeta = e <= 1e-6 ? 1.0 : -le / std::sqrt(M_PI * M_PI + le * le);
    for (auto& geom : spec->geoms) geom.friction[0] = mu, geom.solref_dampratio = zeta;
    // The floor too (the pair's ratio is the mean of the two geoms'): added here, before
    // robot::rig_spec would add a default one.
    bool has_floor = false;
    for (int g2 : spec->world_geoms) has_floor |= spec->geoms[g2].type == model::GeomType::Plane;
    if (!has_floor) {
      model::GeomSpec f;
      f.name = "floor";
      f.type = model::GeomType::Plane;
      f.size = {20, 20, 1};
      f.rgba = {0.8f, 0.8f, 0.8f, 1.0f};
      f.where.element = "floor added by the tracking env";
      f.friction[0] = mu;
      f.solref_dampratio = zeta;
      spec->world_geoms.push_back((int)spec->geoms.size());
      spec->geoms.push_back(f);
    }
    r.config.floor_friction = mu;
    for (int a = 0; a < 3; ++a) spec->bodies[0].com[a] += sym(g, cfg_.com_offset);
  }
  rig_ = std::make_unique<robot::RobotRig>(*spec, r, solver_iterations_);
}

const RefFrame& TrackEnv::ref(int f) const {
  const auto& fr = (*lib_)[clip_].frames;
  return fr[std::max(0, std::min((int)fr.size() - 1, f))];
}

void TrackEnv::place_at_reference() {
  rig_->reset();
  const RefFrame& r = ref(frame_);
  sim::World& w = rig_->world();
  auto pose = [&](const RefFrame& f) {
    std::vector<double> q = w.dof_positions();
    for (size_t i = 0; i < robot_.dof.size(); ++i) q[robot_.dof[i]] = f.q[i];
    w.set_dof_positions(q);
    w.set_root_pose(f.pos, f.quat);
  };
  // The reference's velocities, joints included: every body moves from this frame's pose toward
  // the next one's (a walker clip starts mid-stride; zero joint velocities there trip it).
  pose(ref(frame_ + 1));
  const sim::Snapshot next = w.snapshot();
  pose(r);
  sim::set_velocities_toward(w, next, 1.0 / (*lib_)[clip_].fps);
  rig_->set_targets(cfg_.action_base == "target" ? r.q_target : r.q);
}

std::vector<float> TrackEnv::start_clip(int clip, int frame, uint64_t seed) {
  std::mt19937_64 g(seed);
  if (cfg_.randomize) rebuild(g);
  clip_ = std::max(0, std::min((int)lib_->size() - 1, clip));
  const int n = (int)(*lib_)[clip_].frames.size();
  frame_ = start_frame_ = std::max(0, std::min(n - 2, frame));
  steps_ = 0;
  for (auto& o : offset_) o = cfg_.randomize ? sym(g, cfg_.joint_offset) : 0.0;
  std::fill(prev_action_.begin(), prev_action_.end(), 0.0f);
  next_push_ = cfg_.randomize ? uniform(g, range_or(cfg_.push_interval, 0, 1), range_or(cfg_.push_interval, 1, 3)) : 1e30;
  rng_.seed(g());
  place_at_reference();
  measure();
  return observe();
}

std::vector<float> TrackEnv::reset(uint64_t seed, const env::ResetOptions&, env::Info* info) {
  if (info) *info = env::Info{};
  std::mt19937_64 g(seed ^ (0xa5a5a5a5ull * (uint64_t)(index_ + 1)));
  if (cfg_.randomize && episodes_ % std::max(1, cfg_.rebuild_every) == 0) rebuild(g);
  ++episodes_;
  clip_ = (int)(g() % lib_->size());
  const int n = (int)(*lib_)[clip_].frames.size();
  frame_ = start_frame_ = (int)(g() % (uint64_t)std::max(1, n - 10));
  steps_ = 0;
  for (auto& o : offset_) o = cfg_.randomize ? sym(g, cfg_.joint_offset) : 0.0;
  std::fill(prev_action_.begin(), prev_action_.end(), 0.0f);
  next_push_ = cfg_.randomize ? uniform(g, range_or(cfg_.push_interval, 0, 1), range_or(cfg_.push_interval, 1, 3)) : 1e30;
  rng_.seed(g());
  place_at_reference();
  measure();
  return observe();
}

env::StepResult TrackEnv::step(const std::vector<float>& action) {
  env::StepResult out;
  const size_t n = robot_.joints.size();
  if (action.size() != n)
    throw std::invalid_argument("TrackEnv::step: " + std::to_string(action.size()) + " actions for " + std::to_string(n) + " joints");
  std::vector<float> a(n);
  for (size_t i = 0; i < n; ++i) {
    float x = action[i];
    if (!std::isfinite(x)) x = 0.0f, ++out.info.sanitized_actions;
    a[i] = std::max(-1.0f, std::min(1.0f, x));
  }
  const RefFrame& next = ref(frame_ + 1);
  q_target_.assign(n, 0.0);
  const std::vector<double>& base_q =
      cfg_.action_base == "target" ? next.q_target : cfg_.action_base == "reference" ? next.q : robot_.q_bar;
  for (size_t i = 0; i < n; ++i) {
    const double base = base_q[i];
    q_target_[i] = base + offset_[i] + a[i] * robot_.config.action_scale;
    if (noise_ > 0) q_target_[i] += sym(rng_, noise_);
  }
  rig_->set_targets(q_target_);
  // Table 7 pushes: a random rigid velocity change every U(push_interval) seconds.
  if (rig_->time() >= next_push_) {
    sim::push_world(rig_->world(), {sym(rng_, range_or(cfg_.push_linear, 0, 0)), sym(rng_, range_or(cfg_.push_linear, 1, 0)),
                        sym(rng_, range_or(cfg_.push_linear, 2, 0))},
                       {sym(rng_, range_or(cfg_.push_angular, 0, 0)), sym(rng_, range_or(cfg_.push_angular, 1, 0)),
                        sym(rng_, range_or(cfg_.push_angular, 2, 0))});
    next_push_ += uniform(rng_, range_or(cfg_.push_interval, 0, 1), range_or(cfg_.push_interval, 1, 3));
  }
  const bool ok = rig_->advance_policy_period();
  ++frame_;
  ++steps_;
  measure();

  // Table 8.
  const RefFrame& r = ref(frame_);
  const robot::RootState root = rig_->root();
  const std::vector<double> q = rig_->q(), qd = rig_->qd();
  const std::vector<float> st = rig_->world().body_states();
  double e_rp = 0, e_q = 0, e_qd = 0, e_kp = 0, e_kv = 0, e_ar = 0;
  for (int k = 0; k < 3; ++k) e_rp += std::pow(root.pos[k] - r.pos[k], 2);
  const double e_rr = std::pow(quat_angle(root.quat, r.quat), 2);
  bool out_of_limits = false;
  for (size_t i = 0; i < n; ++i) {
    e_q += std::pow(q[i] - r.q[i], 2);
    e_qd += std::pow(qd[i] - r.qd[i], 2);
    e_ar += std::pow(a[i] - prev_action_[i], 2);
    out_of_limits |= q[i] < lo_[i] || q[i] > hi_[i];
  }
  for (int k = 0; k < 4; ++k) {
    const float* s = st.data() + model::body_index((size_t)key_bodies_[k]);
    const Vec3 p = to_local(root.quat, root.pos, {s[model::body_state::kPos], s[model::body_state::kPos + 1], s[model::body_state::kPos + 2]});
    const Vec3 v = model::qrotate(model::qconj(root.quat), {s[model::body_state::kLinVel], s[model::body_state::kLinVel + 1],
                                                            s[model::body_state::kLinVel + 2]});
    for (int c = 0; c < 3; ++c) e_kp += std::pow(p[c] - r.key_local[k][c], 2), e_kv += std::pow(v[c] - r.keyvel_local[k][c], 2);
  }
  const std::vector<uint8_t> contacts = rig_->world().body_contacts();
  int bad_contacts = 0;
  for (size_t b = 0; b < contacts.size() && b < allowed_contact_.size(); ++b) bad_contacts += contacts[b] && !allowed_contact_[b];
  auto term = [&](const char* name, double v) {
    out.info.terms.emplace_back(name, (float)v);
    out.reward += (float)v;
  };
  term("root_pos", cfg_.w_root_pos * std::exp(-e_rp / cfg_.s_root_pos));
  term("root_rot", cfg_.w_root_rot * std::exp(-e_rr / cfg_.s_root_rot));
  term("dof_pos", cfg_.w_dof_pos * std::exp(-e_q / cfg_.s_dof_pos));
  term("dof_vel", cfg_.w_dof_vel * std::exp(-e_qd / cfg_.s_dof_vel));
  term("keypoint_pos", cfg_.w_key_pos * std::exp(-e_kp / cfg_.s_key_pos));
  term("keypoint_vel", cfg_.w_key_vel * std::exp(-e_kv / cfg_.s_key_vel));
  term("action_rate", -cfg_.w_action_rate * e_ar);
  term("dof_limit", -cfg_.w_dof_limit * (out_of_limits ? 1.0 : 0.0));
  term("undesired_contacts", -cfg_.w_contacts * bad_contacts);
  prev_action_ = a;

  const int last = (int)(*lib_)[clip_].frames.size() - 1;
  out.info.diverged = !ok;
  // Evaluation (no episode limit) follows the success rule: a fall or lost keypoints end it, a
  // root that drifted from the reference's world position (a walk that is turned a little) does not.
  out.terminated = !ok || err_.fell || err_.keypoint_m > cfg_.terminate_keypoint_m ||
                   (limit_episode_ && err_.root_m > cfg_.terminate_root_m);
  out.truncated = !out.terminated &&
                  (frame_ >= last || (limit_episode_ && steps_ >= (int)std::lround(cfg_.episode_seconds * (*lib_)[clip_].fps)));
  if (out.terminated)
    err_.ended = !ok ? "physics diverged" : err_.fell ? fall_reason(root, r) : err_.keypoint_m > cfg_.terminate_keypoint_m ? "keypoint error" : "root error";
  else if (out.truncated)
    err_.ended = frame_ >= last ? "clip end" : "episode limit";
  out.obs = observe();
  return out;
}

void TrackEnv::measure() {
  err_.ended.clear();
  const RefFrame& r = ref(frame_);
  const robot::RootState root = rig_->root();
  const std::vector<float> st = rig_->world().body_states();
  double kp = 0;
  for (int k = 0; k < 4; ++k) {
    const float* s = st.data() + model::body_index((size_t)key_bodies_[k]) + model::body_state::kPos;
    const Vec3 p = to_local(root.quat, root.pos, {s[0], s[1], s[2]});
    kp += model::norm(model::sub(p, r.key_local[k]));
  }
  err_.keypoint_m = kp / 4;
  err_.root_m = model::norm(model::sub(root.pos, r.pos));
  err_.root_rot = quat_angle(root.quat, r.quat);
  const std::vector<double> q = rig_->q();
  double s2 = 0;
  for (size_t i = 0; i < q.size(); ++i) s2 += std::pow(q[i] - r.q[i], 2);
  err_.dof_rms = std::sqrt(s2 / std::max<size_t>(1, q.size()));
  err_.fell = rig_->world().status() != sim::Status::Ok || r.pos[2] - root.pos[2] > 0.25 || err_.root_rot > 1.0;
}

std::vector<float> TrackEnv::observe() const {
  std::vector<float> o;
  o.reserve(kObsDim);
  const robot::RootState root = rig_->root();
  const std::vector<double> q = rig_->q(), qd = rig_->qd();
  const size_t n = q.size();
  for (int k = 0; k < 3; ++k) o.push_back((float)(root.angvel_body[k] * 0.25));
  for (int k = 0; k < 3; ++k) o.push_back((float)root.gravity_body[k]);
  for (size_t i = 0; i < n; ++i) o.push_back((float)(q[i] - robot_.q_bar[i]));
  for (size_t i = 0; i < n; ++i) o.push_back((float)(qd[i] * 0.05));
  for (size_t i = 0; i < n; ++i) o.push_back(prev_action_[i]);
  const RefFrame& r = ref(frame_ + 1);
  const Vec3 dp = model::qrotate(model::qconj(yaw_only(root.quat)), model::sub(r.pos, root.pos));
  for (int k = 0; k < 3; ++k) o.push_back((float)dp[k]);
  o.push_back((float)r.pos[2]);
  Quat dq = model::qmul(model::qconj(root.quat), r.quat);
  if (dq[0] < 0) dq = {-dq[0], -dq[1], -dq[2], -dq[3]};
  for (int k = 0; k < 4; ++k) o.push_back((float)dq[k]);
  const Vec3 g = model::qrotate(model::qconj(r.quat), {0, 0, -1});
  for (int k = 0; k < 3; ++k) o.push_back((float)g[k]);
  for (size_t i = 0; i < n; ++i) o.push_back((float)(r.q[i] - robot_.q_bar[i]));
  for (size_t i = 0; i < n; ++i) o.push_back((float)(r.qd[i] * 0.05));
  const std::vector<float> st = rig_->world().body_states();
  for (int k = 0; k < 4; ++k) {
    const float* s = st.data() + model::body_index((size_t)key_bodies_[k]) + model::body_state::kPos;
    const Vec3 p = to_local(root.quat, root.pos, {s[0], s[1], s[2]});
    for (int c = 0; c < 3; ++c) o.push_back((float)r.key_local[k][c]);
    for (int c = 0; c < 3; ++c) o.push_back((float)(r.key_local[k][c] - p[c]));
  }
  if ((int)o.size() != kObsDim) throw std::logic_error("TrackEnv: observation has " + std::to_string(o.size()) + " values");
  for (float& x : o)
    if (!std::isfinite(x)) x = 0.0f;
  return o;
}

void TrackEnv::fill_batch_row(env::StepBatch& batch, int row) const {
  const sim::World& w = rig_->world();
  const int nb = w.body_count(), nd = w.dof_count();
  if (row < 0 || row >= batch.n || batch.bodies != nb || batch.dofs != nd)
    throw std::invalid_argument("fill_batch_row: batch shape does not match the env");
  w.body_states(batch.body_states.data() + (size_t)row * nb * model::kBodyStateWidth);
  std::vector<double> q = w.dof_positions(), qd = w.dof_velocities();
  for (int d = 0; d < nd; ++d) {
    batch.dof_pos[(size_t)row * nd + d] = (float)q[d];
    batch.dof_vel[(size_t)row * nd + d] = (float)qd[d];
  }
  std::vector<uint8_t> c = w.body_contacts();
  for (int b = 0; b < nb; ++b) batch.contacts[(size_t)row * nb + b] = c[b] ? 1.0f : 0.0f;
  const int nf = (int)(*lib_)[clip_].frames.size();
  batch.progress[row] = nf > 1 ? (float)frame_ / (nf - 1) : 0.0f;
}

}  // namespace grove::track
