#include "engine/eval/skill_checks.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdio>

#include "engine/env/step_batch.h"
#include "engine/reward/expert_rewards.h"

namespace grove::eval {

namespace {

std::string lower(std::string s) {
  for (auto& c : s) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return s;
}
bool has(const std::string& s, const char* w) { return s.find(w) != std::string::npos; }

std::string fmt(const char* f, double a, double b = 0, double c = 0) {
  char buf[160];
  std::snprintf(buf, sizeof buf, f, a, b, c);
  return buf;
}

float z_of(const TrajectoryView& t, int frame, int body) {
  return t.states[(static_cast<size_t>(frame) * t.bodies + body) * 13 + 2];
}

}  // namespace

std::vector<std::string> applicable_checks(const std::string& instruction, const std::string& task) {
  std::string s = lower(instruction);
  std::vector<std::string> out;
  bool arms = has(s, "arm") || has(s, "hand");
  if ((arms && (has(s, "above") || has(s, "over")) && has(s, "head")) || has(s, "hurrah"))
    out.push_back("hands_above_head");
  if (has(s, "bow")) out.push_back("right_angle_bow");
  if (task == "ant_forward") out.push_back("forward_speed");
  return out;
}

// World z of a point `up` metres along a body's local z axis (quaternion xyzw).
static double z_along_local_z(const TrajectoryView& t, int frame, int body, double up) {
  const float* s = t.states + (static_cast<size_t>(frame) * t.bodies + body) * 13;
  double x = s[3], y = s[4];
  double zz = 1.0 - 2.0 * (x * x + y * y);  // z component of the rotated local z axis
  return s[2] + up * zz;
}

SkillCheck check_hands_above_head(const SkillCheckModel& m, const TrajectoryView& t, double within_s) {
  const reward::RewardModelInfo& info = m.info;
  SkillCheck c{"hands_above_head"};
  int head = info.body_index("head"), lh = info.body_index("left_hand"), rh = info.body_index("right_hand");
  if (head < 0 || lh < 0 || rh < 0) {
    c.detail = "model has no head/left_hand/right_hand bodies";
    return c;
  }
  int first = -1, above = 0;
  int limit = std::min(t.frames, static_cast<int>(std::floor(within_s / t.dt)) + 1);
  for (int f = 0; f < t.frames; ++f) {
    double crown = z_along_local_z(t, f, head, m.head_top_offset);
    bool up = z_of(t, f, lh) > crown && z_of(t, f, rh) > crown;
    if (!up) continue;
    ++above;
    if (first < 0) first = f;
  }
  c.passed = first >= 0 && first < limit;
  c.value = first >= 0 ? first * t.dt : -1.0;
  c.detail = first >= 0 ? fmt("both hands above the top of the head first at t = %.2f s (limit %.1f s); above for %.2f s in all",
                              first * t.dt, within_s, above * t.dt)
                        : fmt("both hands never above the top of the head in %.2f s", t.frames * t.dt);
  return c;
}

SkillCheck check_right_angle_bow(const reward::RewardModelInfo& info, const TrajectoryView& t, double tol, double hold_s) {
  SkillCheck c{"right_angle_bow"};
  env::StepBatch b;
  b.resize(1, t.bodies, 0);
  int run = 0, best = 0;
  double closest = 1e9;
  try {
    for (int f = 0; f < t.frames; ++f) {
      std::copy_n(t.states + static_cast<size_t>(f) * t.bodies * 13, t.bodies * 13, b.body_states.begin());
      double a = reward::torso_thigh_angle_deg(info, b, 0);
      closest = std::min(closest, std::abs(a - 90.0));
      run = std::abs(a - 90.0) <= tol ? run + 1 : 0;
      best = std::max(best, run);
    }
  } catch (const std::exception& e) {
    c.detail = e.what();
    return c;
  }
  c.value = best * t.dt;
  c.passed = c.value >= hold_s;
  c.detail = fmt("torso-thigh angle within 90 +/- %.0f deg for %.2f s at most (need %.1f s)", tol, c.value, hold_s) +
             fmt("; closest %.1f deg from 90", closest);
  return c;
}

SkillCheck check_forward_speed(const TrajectoryView& t, double min_speed) {
  SkillCheck c{"forward_speed"};
  if (t.frames < 2) {
    c.detail = "trajectory too short";
    return c;
  }
  int a = t.frames / 2, b = t.frames - 1;
  double dx = t.states[static_cast<size_t>(b) * t.bodies * 13] - t.states[static_cast<size_t>(a) * t.bodies * 13];
  double speed = dx / ((b - a) * t.dt);
  c.value = speed;
  c.passed = speed >= min_speed;
  c.detail = fmt("mean forward (+x) speed %.2f m/s over the second half (need %.1f)", speed, min_speed);
  return c;
}

std::vector<SkillCheck> run_skill_checks(const std::string& instruction, const std::string& task,
                                         const SkillCheckModel& m, const TrajectoryView& t) {
  std::vector<SkillCheck> out;
  for (const auto& name : applicable_checks(instruction, task)) {
    if (name == "hands_above_head") out.push_back(check_hands_above_head(m, t));
    else if (name == "right_angle_bow") out.push_back(check_right_angle_bow(m.info, t));
    else if (name == "forward_speed") out.push_back(check_forward_speed(t));
  }
  return out;
}

}  // namespace grove::eval
