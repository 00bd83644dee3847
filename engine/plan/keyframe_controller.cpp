#include "engine/plan/keyframe_controller.h"

#include <algorithm>

#include "engine/plan/body_frames.h"

namespace grove::plan {

KeyframeParams kneel_keyframes() {
  KeyframeParams p;
  p.frames = {
      {0.388, {{"knee", 0.551}, {"hip_y", -0.363}, {"abdomen_y", 0.044}, {"ankle_y", -0.359}, {"shoulder_y", -1.187}}},
      {0.767, {{"knee", 0.649}, {"hip_y", -0.313}, {"abdomen_y", 0.598}, {"ankle_y", 0.898}}},
      {1.572, {{"knee", 2.123}, {"hip_y", 0.026}, {"abdomen_y", 0.471}, {"ankle_y", 0.568}, {"shoulder_y", -1.449}}},
  };
  p.hold = {"shoulder_x", "shoulder_z", "elbow"};
  return p;
}

KeyframeParams sit_keyframes() {
  KeyframeParams p;
  p.frames = {
      {1.059, {{"knee", 0.801}, {"hip_y", 0.000}, {"abdomen_y", -0.015}, {"ankle_y", -0.473}, {"shoulder_y", 0.225}}},
      {1.607, {{"knee", 0.765}, {"hip_y", -1.640}, {"abdomen_y", 0.268}, {"ankle_y", 0.172}}},
      {2.383, {{"knee", 0.172}, {"hip_y", -0.813}, {"abdomen_y", 0.694}, {"ankle_y", -0.193}, {"shoulder_y", -1.385}}},
  };
  p.hold = {"shoulder_x", "shoulder_z", "elbow"};
  return p;
}

KeyframeController::KeyframeController(const model::ModelSpec& spec, KeyframeParams params) : start_(params.start) {
  const BipedJoints joints(spec);
  supported_ = joints.supported && !params.frames.empty();
  home_ = joints.home;
  owned_.assign(home_.size(), 0);
  for (size_t a = 0; a < owned_.size(); ++a) owned_[a] = joints.owned[a] ? 1 : 0;
  // Calls fn(a) for every actuator whose joint is `name`, left_<name> or right_<name>; a name
  // that matches none makes the controller unsupported (a model without the joint).
  auto each = [&](const std::string& name, auto&& fn) {
    bool found = false;
    for (size_t a = 0; a < home_.size(); ++a) {
      const int j = spec.actuators[a].joint;
      if (j < 0 || j >= static_cast<int>(spec.joints.size())) continue;
      const std::string& n = spec.joints[static_cast<size_t>(j)].name;
      if (n == name || n == "left_" + name || n == "right_" + name) fn(a), found = true;
    }
    if (!found) supported_ = false;
  };
  for (const std::string& name : params.hold) each(name, [&](size_t a) { owned_[a] = 1; });
  std::vector<double> pose = home_;
  for (const Keyframe& f : params.frames) {
    for (const auto& [name, value] : f.targets) each(name, [&](size_t a) { pose[a] = value, owned_[a] = 1; });
    times_.push_back(params.start + f.t);
    poses_.push_back(pose);
  }
}

std::vector<double> KeyframeController::targets_at(double t) const {
  if (poses_.empty()) return home_;
  // Before the first keyframe: from the defined pose at `start`; after the last: its pose.
  size_t i = 0;
  while (i < times_.size() && times_[i] <= t) ++i;
  if (i == times_.size()) return poses_.back();
  const std::vector<double>& to = poses_[i];
  const std::vector<double>& from = i == 0 ? home_ : poses_[i - 1];
  const double t0 = i == 0 ? start_ : times_[i - 1];
  const double span = times_[i] - t0;
  const double w = span > 0.0 ? frames::smooth_ramp((t - t0) / span) : 1.0;
  std::vector<double> out(to.size());
  for (size_t a = 0; a < to.size(); ++a) out[a] = from[a] + w * (to[a] - from[a]);
  return out;
}

void KeyframeController::leg_targets(const sim::World& world, std::vector<double>& u) const {
  if (!supported_) return;
  const std::vector<double> x = targets_at(world.time());
  for (size_t a = 0; a < u.size() && a < x.size(); ++a)
    if (owned_[a]) u[a] = x[a];
}

}  // namespace grove::plan
