#include "engine/reward/posture_reward.h"

#include <algorithm>
#include <cmath>

#include "engine/model/body_state.h"
#include "engine/model/model_spec.h"
#include "engine/model/spatial.h"
#include "engine/reward/author/offline_vocabulary.h"
#include "engine/reward/program/reward_inputs.h"

namespace grove::reward {

namespace {

constexpr double kFallTime = 0.2;  // capture-point look-ahead (MJPC Humanoid Stand)
// A capture point this far from the feet's centre is still over the feet (humanoid-sized
// feet: ~12 cm from the centre to the toe, ~13 cm to the outer edge).  // lint: not a body state
constexpr double kSupportRadius = 0.08;
constexpr double kLeanAllowance = 0.26;  // rad
constexpr double kStanceAllowance = 0.08;  // m of stance error (feet ~8 cm wider, narrower or staggered)

// Rotates v by the orientation of the body-state row s.
std::array<double, 3> rotate_xyzw(const float* s, const std::array<double, 3>& v) {
  return model::qrotate(model::row_quat_wxyz(s), v);
}

double cauchy(double x) { return 1.0 / (1.0 + x * x); }

}  // namespace

PostureModelResult posture_model(const model::ModelSpec& spec) {
  PostureModelResult r;
  const RewardModelInfo info = reward_model_info(spec);
  PostureModel& m = r.model;
  m.head = offline::resolve_part(info, "head");
  m.left_foot = offline::resolve_part(info, "left_foot");
  m.right_foot = offline::resolve_part(info, "right_foot");
  if (m.head < 0 || m.left_foot < 0 || m.right_foot < 0 || m.left_foot == m.right_foot) {
    r.why = "model " + spec.name + " has no head and two feet";
    return r;
  }
  for (const char* part : {"pelvis", "torso", "head"}) {
    const int i = offline::resolve_part(info, part);
    if (i >= 0 && std::find(m.trunk.begin(), m.trunk.end(), i) == m.trunk.end()) m.trunk.push_back(i);
  }
  for (const auto& b : spec.bodies) {
    m.mass.push_back(b.mass);
    m.com.push_back(b.com);
    m.total_mass += b.mass;
  }
  auto sole = [&](int body) {
    const auto& g = spec.bodies[static_cast<size_t>(body)].geoms;
    return g.empty() ? std::array<double, 3>{0, 0, 0} : spec.geoms[static_cast<size_t>(g.front())].pos;
  };
  m.left_sole = sole(m.left_foot);
  m.right_sole = sole(m.right_foot);
  const double feet_z = 0.5 * (info.rest_pos[m.left_foot][2] + info.rest_pos[m.right_foot][2]);
  m.standing_head_height = info.rest_pos[m.head][2] - feet_z;
  m.pelvis = std::max(0, offline::resolve_part(info, "pelvis"));
  m.torso = offline::resolve_part(info, "torso");
  {
    const auto& l = info.rest_pos[m.left_foot];
    const auto& rr = info.rest_pos[m.right_foot];
    m.rest_stance_width = std::hypot(l[0] + m.left_sole[0] - rr[0] - m.right_sole[0], l[1] + m.left_sole[1] - rr[1] - m.right_sole[1]);
    m.target_stance_width = m.rest_stance_width;
  }
  if (!(m.standing_head_height > 0.1) || !(m.total_mass > 0)) {
    r.why = "model " + spec.name + ": the head is not above the feet in the defined pose";
    return r;
  }
  r.ok = true;
  return r;
}

PostureFigures posture_figures(const PostureModel& m, const env::StepBatch& b, int env, int support_foot) {
  PostureFigures f;
  const model::BodyStateView view(b.body_states.data() + model::frame_offset(static_cast<size_t>(env), b.bodies),
                                  b.bodies);
  const float* lf = view.body(m.left_foot);
  const float* rf = view.body(m.right_foot);
  f.head_height = view.pos(m.head, 2) - 0.5 * (lf[2] + rf[2]);
  f.head_fraction = f.head_height / m.standing_head_height;
  double cx = 0, cy = 0, vx = 0, vy = 0;
  const int n = std::min<int>(b.bodies, static_cast<int>(m.mass.size()));
  for (int i = 0; i < n; ++i) {
    const float* bi = view.body(i);
    const auto off = rotate_xyzw(bi, m.com[static_cast<size_t>(i)]);
    cx += m.mass[i] * (bi[0] + off[0]);
    cy += m.mass[i] * (bi[1] + off[1]);
    vx += m.mass[i] * bi[model::body_state::kLinVel];
    vy += m.mass[i] * bi[model::body_state::kLinVel + 1];
  }
  cx /= m.total_mass, cy /= m.total_mass, vx /= m.total_mass, vy /= m.total_mass;
  const auto ls = rotate_xyzw(lf, m.left_sole), rs = rotate_xyzw(rf, m.right_sole);
  // The support: the feet on the ground (both when neither is, e.g. in a jump's flight),
  // so standing on one leg balances over that foot.
  bool l_down = true, r_down = true;
  if (!b.contacts.empty()) {
    l_down = b.contacts[static_cast<size_t>(env) * b.bodies + m.left_foot] > 0.5f;
    r_down = b.contacts[static_cast<size_t>(env) * b.bodies + m.right_foot] > 0.5f;
    if (!l_down && !r_down) l_down = r_down = true;
  }
  const double wl = l_down ? 1.0 : 0.0, wr = r_down ? 1.0 : 0.0;
  // Balance target: the stance foot alone for single support, else the centre of both feet.
  // Not the feet that happen to touch: a foot that skims off for a frame would jump the
  // target by half a stance and the planner would chase it (T-pose fell that way).
  const double tl = support_foot < 0 ? 1.0 : support_foot == m.left_foot ? 1.0 : 0.0;
  const double tr = support_foot < 0 ? 1.0 : 1.0 - tl;
  const double fx = (tl * (lf[0] + ls[0]) + tr * (rf[0] + rs[0])) / (tl + tr);
  const double fy = (tl * (lf[1] + ls[1]) + tr * (rf[1] + rs[1])) / (tl + tr);
  f.capture_distance = std::hypot(cx + kFallTime * vx - fx, cy + kFallTime * vy - fy);
  f.stance_width = std::hypot(lf[0] + ls[0] - rf[0] - rs[0], lf[1] + ls[1] - rf[1] - rs[1]);
  // z of a body's local z axis in the world, from its xyzw quaternion.
  auto up_z = [](const float* row) {
    const float* q = row + model::body_state::kQuat;  // x y z w
    return 1.0 - 2.0 * (q[0] * q[0] + q[1] * q[1]);
  };
  f.pelvis_tilt = std::acos(std::clamp(up_z(view.body(m.pelvis)), -1.0, 1.0));
  f.trunk_tilt = m.torso >= 0 ? std::max(f.pelvis_tilt, std::acos(std::clamp(up_z(view.body(m.torso)), -1.0, 1.0)))
                              : f.pelvis_tilt;
  // Width counts while both feet are down; flatness for each foot that is down.
  f.stance_error = (l_down && r_down ? std::abs(f.stance_width - m.target_stance_width) : 0.0) +
                   0.2 * (wl * (1.0 - up_z(lf)) + wr * (1.0 - up_z(rf)));
  // Skills on both feet keep both down: a foot raised above the other (a leg swung back to
  // counter a bow, a step out) counts twice its height, so lifting a foot cannot dodge the
  // width term. Single-support skills lift one on purpose.
  if (support_foot < 0) f.stance_error += 2.0 * std::max(0.0, std::abs(double(lf[2]) - double(rf[2])) - 0.02);
  f.com_speed = std::hypot(vx, vy);
  double q2 = 0.0;
  for (int d = 0; d < b.dofs; ++d) {
    const double v = b.dof_vel[static_cast<size_t>(env) * b.dofs + d];
    q2 += v * v;
  }
  f.joint_speed_sq = b.dofs > 0 ? q2 / b.dofs : 0.0;
  if (!b.contacts.empty())
    for (int t : m.trunk)
      if (b.contacts[static_cast<size_t>(env) * b.bodies + t] > 0.5f) f.trunk_contact = true;
  return f;
}

PostureReward::PostureReward(PostureModel model, PostureMode mode, const std::string& support_side,
                             double stance_width)
    : model_(std::move(model)), mode_(mode) {
  if (stance_width > 0) model_.target_stance_width = stance_width;
  if (support_side == "left") support_foot_ = model_.left_foot;
  if (support_side == "right") support_foot_ = model_.right_foot;
  auto add = [&](const char* name, double w) {
    names_.push_back(name);
    weights_.push_back(w);
  };
  switch (mode_) {
    case PostureMode::Stand:
      add("head_height", 100), add("balance", 50), add("com_velocity", 10), add("joint_velocity", 1);
      add("upright", 30), add("stance", 20);
      break;
    case PostureMode::Lower:
      add("balance", 50), add("com_velocity", 10), add("joint_velocity", 1), add("stance", 20);
      break;
    case PostureMode::Move:
      add("head_height", 100), add("joint_velocity", 1), add("upright", 30);
      break;
    case PostureMode::Airborne:
      add("head_height", 100), add("upright", 30);
      break;
    case PostureMode::Down:
      break;
  }
  names_.push_back("up");
}

std::vector<std::string> PostureReward::component_names() const { return names_; }

env::RewardTerms PostureReward::evaluate(const env::StepBatch& b) {
  env::RewardTerms out;
  const size_t n = static_cast<size_t>(b.n);
  out.names = names_;
  out.values.assign(names_.size(), std::vector<float>(n, 0.0f));
  out.total.assign(n, 0.0f);
  double wsum = 0.0;
  for (double w : weights_) wsum += w;
  for (size_t e = 0; e < n; ++e) {
    const PostureFigures f = posture_figures(model_, b, static_cast<int>(e), support_foot_);
    const double head = f.head_fraction >= 0.95 ? 1.0 : cauchy((0.95 - f.head_fraction) / 0.05);
    double total = 0.0;
    for (size_t t = 0; t + 1 < names_.size(); ++t) {
      const std::string& name = names_[t];
      double v = 0.0;
      if (name == "head_height") v = head;
      else if (name == "balance") v = cauchy(f.capture_distance / 0.06);
      else if (name == "com_velocity") v = cauchy(f.com_speed / 0.15);
      else if (name == "joint_velocity") v = 1.0 / (1.0 + f.joint_speed_sq / 4.0);
      else if (name == "upright") v = cauchy(f.trunk_tilt / 0.15);
      else if (name == "stance") v = cauchy(f.stance_error / 0.05);
      out.values[t][e] = static_cast<float>(v);
      total += weights_[t] * v;
    }
    // The gate: heads that should stay up use the head term; Lower uses trunk contact. In
    // place (Stand, Lower) a capture point beyond the feet is a fall under way.
    double up = mode_ == PostureMode::Lower ? (f.trunk_contact ? 0.0 : 1.0) : head;
    if (mode_ == PostureMode::Stand || mode_ == PostureMode::Lower) {
      up *= cauchy(std::max(0.0, f.capture_distance - kSupportRadius) / 0.03);
      // A split stance or a lunge holds the body up on a wide base: not the skill asked for.
      up *= cauchy(std::max(0.0, f.stance_error - kStanceAllowance) / 0.05);
    }
    // Standing skills need no trunk lean beyond ~15 degrees (leaning back lowers the
    // head under raised hands: a hack, and the start of a fall).
    if (mode_ == PostureMode::Stand) up *= cauchy(std::max(0.0, f.trunk_tilt - kLeanAllowance) / 0.1);
    if (f.trunk_contact && mode_ != PostureMode::Lower) up *= 0.1;
    out.values.back()[e] = static_cast<float>(up);
    out.total[e] = static_cast<float>(wsum > 0 ? total / wsum : up);
  }
  return out;
}

std::shared_ptr<PostureReward> make_posture_reward(const model::ModelSpec& spec, const std::string& instruction,
                                                   std::string* why) {
  const PostureMode mode = posture_for_instruction(instruction);
  if (mode == PostureMode::Down) {
    if (why) *why = "the instruction goes down to the ground (posture mode down): no posture terms";
    return nullptr;
  }
  PostureModelResult pm = posture_model(spec);
  if (!pm.ok) {
    if (why) *why = pm.why + ": no posture terms";
    return nullptr;
  }
  return std::make_shared<PostureReward>(std::move(pm.model), mode, support_side_for_instruction(instruction),
                                         stance_width_for_instruction(instruction));
}

}  // namespace grove::reward
