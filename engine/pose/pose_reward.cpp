#include "engine/pose/pose_reward.h"

#include <cstdio>
#include <sstream>
#include <stdexcept>
#include <vector>

namespace grove::pose {

namespace {

bool is_leg(const std::string& logical) {
  return logical.find("knee") != std::string::npos || logical.find("hip") != std::string::npos ||
         logical.find("ankle") != std::string::npos;
}

std::string num(double v) {
  char b[32];
  std::snprintf(b, sizeof b, "%.4f", v);
  return b;
}

std::string safe(const std::string& s) {
  std::string o;
  for (char c : s) o += (c == '"' || c == '\\' || c == '\n' || c == '\r') ? ' ' : c;
  return o;
}

}  // namespace

std::string pose_hold_instruction(const std::string& source) { return "hold the pose in " + safe(source); }

std::string pose_hold_program(const Retarget& rt, const reward::RewardModelInfo& info, const std::string& source) {
  struct Term {
    int dof;
    double target;
    std::string joint, logical;
  };
  std::vector<Term> arms, legs;
  for (const RetargetEntry& e : rt.entries) {
    if (!e.present || e.model_joint.empty()) continue;
    int dof = -1;
    for (size_t d = 0; d < info.dof_names.size(); ++d)
      if (info.dof_names[d] == e.model_joint) dof = (int)d;
    if (dof < 0) continue;
    (is_leg(e.logical) ? legs : arms).push_back({dof, e.model_value, e.model_joint, e.logical});
  }
  if (arms.empty() && legs.empty())
    throw std::invalid_argument(source + ": no angle of the photo maps onto a joint of model '" + info.name + "'");
  std::ostringstream o;
  o << reward::canonical_signature("compute_reward") << "\n";
  o << "    \"\"\"Hold the pose of the photo " << safe(source) << " (pose author, model " << info.name
    << "): the joints the photo shows, at their retargeted angles.\"\"\"\n";
  std::vector<std::string> comps;
  auto group = [&](const std::vector<Term>& g, const std::string& name) {
    if (g.empty()) return;
    // Per joint a wide and a narrow exp-normalised closeness, averaged: the wide one (2 rad^2)
    // still has a slope 2 rad away, where the sampling planner starts (one exp over the mean
    // squared error of the group was flat there, and the planner never bent the elbows); the
    // narrow one (0.2 rad^2) pays for precision at the end.
    o << "\n    # " << name << ": per joint (exp(-e^2 / wide) + exp(-e^2 / narrow)) / 2, e = q - q_photo (rad)\n";
    o << "    " << name << "_wide = 2.0\n";
    o << "    " << name << "_narrow = 0.2\n";
    for (size_t i = 0; i < g.size(); ++i)
      o << "    " << name << "_e" << i << " = (dof_pos[:, " << g[i].dof << "] - " << num(g[i].target) << ") ** 2  # "
        << g[i].joint << "\n";
    o << "    " << name << " = (";
    for (size_t i = 0; i < g.size(); ++i) {
      const std::string e = name + "_e" + std::to_string(i);
      o << (i ? "\n        + " : "") << "torch.exp(-" << e << " / " << name << "_wide) + torch.exp(-" << e << " / " << name
        << "_narrow)";
    }
    o << ") / " << 2 * g.size() << ".0\n";
    o << "    # joints: ";
    for (size_t i = 0; i < g.size(); ++i) o << (i ? ", " : "") << g[i].joint << " (" << g[i].logical << ")";
    o << "\n";
    comps.push_back(name);
  };
  group(arms, "arms_pose");
  group(legs, "legs_pose");
  o << "\n    # Total: the mean of the groups, in [0, 1]\n";
  o << "    total_reward = (";
  for (size_t i = 0; i < comps.size(); ++i) o << (i ? " + " : "") << comps[i];
  o << ") / " << comps.size() << ".0\n";
  o << "    reward_components = {\n";
  for (size_t i = 0; i < comps.size(); ++i)
    o << "        \"" << comps[i] << "\": " << comps[i] << (i + 1 < comps.size() ? "," : "") << "\n";
  o << "    }\n";
  o << "    return total_reward, reward_components\n";
  return o.str();
}

}  // namespace grove::pose
