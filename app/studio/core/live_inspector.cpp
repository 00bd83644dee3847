#include "app/studio/core/live_inspector.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "engine/eval/joint_angles.h"
#include "engine/model/body_state.h"
#include "engine/reward/author/posture_mode.h"

namespace grove::studio {
namespace {

// The limb a joint belongs to, from its name (humanoid15, walker16 and G1 names).
std::string limb_of(const std::string& n) {
  auto has = [&](const char* s) { return n.find(s) != std::string::npos; };
  const bool left = n.rfind("left", 0) == 0 || n.rfind("l_", 0) == 0;
  const bool right = n.rfind("right", 0) == 0 || n.rfind("r_", 0) == 0;
  const bool arm = has("shoulder") || has("elbow") || has("wrist") || has("hand");
  const bool leg = has("hip") || has("knee") || has("ankle") || has("foot") || has("toe");
  if (arm) return left ? "left arm" : right ? "right arm" : "arms";
  if (leg) return left ? "left leg" : right ? "right leg" : "legs";
  if (has("neck") || has("head")) return "head";
  if (has("abdomen") || has("waist") || has("spine") || has("torso") || has("chest")) return "spine";
  return "other";
}

constexpr int kMaxHistoryFrames = 30 * 60;  // a minute at 30 Hz

}  // namespace

LiveInspector::LiveInspector(std::shared_ptr<const model::ModelSpec> spec, const std::string& instruction,
                             double control_dt)
    : spec_(std::move(spec)),
      m_(eval::make_check_model(*spec_)),
      mode_(reward::posture_for_instruction(instruction)),
      keeps_feet_(reward::keeps_feet(mode_) && m_.head >= 0),
      rule_(eval::no_fall_rule(m_, mode_)),
      dt_(control_dt) {}

void LiveInspector::reset(InspectView& out) {
  history_.clear();
  frames_ = 0;
  out = InspectView{};
  // The dofs joint_angles() reads back, in its order, to find each actuator's angle.
  std::vector<std::string> dof_names;
  for (const auto& bj : m_.joints)
    for (const auto& d : bj.dofs) dof_names.push_back(d.name);
  dof_of_actuator_.clear();
  for (const auto& a : spec_->actuators) {
    JointRow r;
    const model::JointSpec* j = a.joint >= 0 && a.joint < int(spec_->joints.size()) ? &spec_->joints[a.joint] : nullptr;
    r.name = j ? j->name : a.name;
    r.group = limb_of(r.name);
    r.limited = j && j->limited;
    if (j) r.lo = j->range_lo, r.hi = j->range_hi;
    out.joints.push_back(std::move(r));
    auto it = std::find(dof_names.begin(), dof_names.end(), out.joints.back().name);
    dof_of_actuator_.push_back(it == dof_names.end() ? -1 : int(it - dof_names.begin()));
  }
}

void LiveInspector::frame(const std::vector<float>& states, const std::vector<double>& controls, float reward,
                          InspectView& out, std::vector<uint8_t>* contacts) {
  const int bodies = static_cast<int>(spec_->bodies.size());
  if (states.size() != static_cast<size_t>(bodies) * model::kBodyStateWidth) return;
  if (out.joints.size() != spec_->actuators.size()) reset(out);
  eval::TrajectoryView one{states.data(), 1, bodies, dt_};
  // ---- joints: angles read back like the naturalness figures do, the executed targets ----
  const eval::DofTrack track = eval::joint_angles(m_, one);
  for (size_t i = 0; i < out.joints.size(); ++i) {
    JointRow& r = out.joints[i];
    const int d = dof_of_actuator_[i];
    if (d >= 0 && d < int(track.values.size())) r.angle = track.values[d];
    r.has_target = i < controls.size();
    if (r.has_target) {
      r.target = controls[i];
      r.targets.push(static_cast<float>(controls[i]));
    }
  }
  // ---- floor contacts per body (the check's ground probes: what no_fall counts) ----
  eval::FrameReader reader(m_, one);
  if (contacts) {
    contacts->assign(bodies, 0);
    for (int b = 0; b < bodies; ++b) (*contacts)[b] = reader.touches_floor(0, b) ? 1 : 0;
  }
  // ---- the no-fall rule on this frame, and the check over the preview so far ----
  out.reward = reward;
  if (!keeps_feet_) {
    out.up = true;
    out.up_detail = "the instruction goes down: no no-fall check";
    out.no_fall_checked = false;
    out.down_but_rewarded = false;
    return;
  }
  out.up = eval::up_frames(m_, one, rule_).at(0) != 0;
  if (!out.up) {
    const eval::SkillCheck c = eval::check_no_fall(m_, one, mode_);
    out.up_detail = c.detail;
  } else {
    out.up_detail.clear();
  }
  if (frames_ >= kMaxHistoryFrames) {
    history_.erase(history_.begin(), history_.begin() + static_cast<long>(states.size()));
    --frames_;
  }
  history_.insert(history_.end(), states.begin(), states.end());
  ++frames_;
  // The check itself every 10 frames (it walks the whole history).
  if (frames_ % 10 == 1 || !out.up) {
    const eval::SkillCheck c = eval::check_no_fall(m_, eval::TrajectoryView{history_.data(), frames_, bodies, dt_}, mode_);
    out.no_fall_checked = true;
    out.no_fall_pass = c.passed;
    out.no_fall_detail = c.detail;
  }
  // Down while the reward pays at least half of its scale: the reward is being gamed.
  out.down_but_rewarded = !out.up && reward >= 0.5f;
}

}  // namespace grove::studio
