#include "engine/eval/no_fall.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>

namespace grove::eval {

namespace {

bool allowed(const NoFallRule& r, int b) { return std::find(r.allowed.begin(), r.allowed.end(), b) != r.allowed.end(); }

}  // namespace

NoFallRule no_fall_rule(const SkillCheckModel& m, reward::PostureMode mode) {
  NoFallRule r;
  using reward::PostureMode;
  r.min_head_ratio = mode == PostureMode::Lower ? 0.3 : mode == PostureMode::Airborne ? 0.65
                     : mode == PostureMode::Down ? 0.0 : 0.9;
  for (int s = 0; s < 2; ++s)
    if (m.foot[s] >= 0) r.allowed.push_back(m.foot[s]);
  if (mode == PostureMode::Lower)
    for (int s = 0; s < 2; ++s)
      if (m.hand[s] >= 0) r.allowed.push_back(m.hand[s]);
  return r;
}

std::vector<char> up_frames(const SkillCheckModel& m, const TrajectoryView& t, const NoFallRule& rule) {
  std::vector<char> up(size_t(std::max(0, t.frames)), 1);
  if (m.head < 0) return up;  // nothing to judge by: every frame counts
  FrameReader r(m, t);
  for (int f = 0; f < t.frames; ++f) {
    bool ok = r.pos(f, m.head)[2] >= rule.min_head_ratio * m.standing_head_z;
    for (int b = 0; ok && b < t.bodies; ++b)
      if (!allowed(rule, b) && r.touches_floor(f, b)) ok = false;
    up[size_t(f)] = ok ? 1 : 0;
  }
  return up;
}

std::vector<char> up_frames(const SkillCheckModel& m, const TrajectoryView& t, reward::PostureMode mode) {
  if (!reward::keeps_feet(mode)) return std::vector<char>(size_t(std::max(0, t.frames)), 1);
  return up_frames(m, t, no_fall_rule(m, mode));
}

SkillCheck check_no_fall(const SkillCheckModel& m, const TrajectoryView& t, reward::PostureMode mode) {
  SkillCheck c{"no_fall"};
  if (m.head < 0) {
    c.detail = "the model has no head body: no-fall cannot be judged";
    return c;
  }
  if (t.frames <= 0) {
    c.detail = "empty trajectory";
    return c;
  }
  NoFallRule rule = no_fall_rule(m, mode);
  FrameReader r(m, t);
  double min_z = std::numeric_limits<double>::infinity();
  int min_f = 0, low_frames = 0, first_low = -1;
  std::vector<int> touch(size_t(t.bodies), 0), first(size_t(t.bodies), -1);
  const double need = rule.min_head_ratio * m.standing_head_z;
  for (int f = 0; f < t.frames; ++f) {
    double z = r.pos(f, m.head)[2];
    if (z < min_z) min_z = z, min_f = f;
    if (z < need) {
      ++low_frames;
      if (first_low < 0) first_low = f;
    }
    for (int b = 0; b < t.bodies; ++b)
      if (!allowed(rule, b) && r.touches_floor(f, b)) {
        ++touch[size_t(b)];
        if (first[size_t(b)] < 0) first[size_t(b)] = f;
      }
  }
  const double ratio = m.standing_head_z > 0 ? min_z / m.standing_head_z : 0.0;
  bool contacts_ok = true;
  std::string bodies;
  for (int b = 0; b < t.bodies; ++b) {
    if (touch[size_t(b)] == 0) continue;
    double secs = touch[size_t(b)] * t.dt;
    if (secs > rule.max_contact_s) contacts_ok = false;
    char buf[160];
    std::snprintf(buf, sizeof buf, "%s%s %.2f s from t = %.2f s", bodies.empty() ? "" : ", ",
                  m.info.body_names[size_t(b)].c_str(), secs, first[size_t(b)] * t.dt);
    bodies += buf;
  }
  c.passed = low_frames == 0 && contacts_ok;
  c.value = ratio;
  char buf[400];
  std::snprintf(buf, sizeof buf,
                "%s mode: head >= %.0f%% of standing (%.2f m) throughout: lowest %.2f m (%.0f%%) at t = %.2f s",
                reward::to_string(mode), rule.min_head_ratio * 100, m.standing_head_z, min_z, ratio * 100, min_f * t.dt);
  c.detail = buf;
  if (low_frames > 0) {
    std::snprintf(buf, sizeof buf, ", below for %.2f s from t = %.2f s", low_frames * t.dt, first_low * t.dt);
    c.detail += buf;
  }
  std::snprintf(buf, sizeof buf, "; floor contact by bodies other than the %s (limit %.2f s each): ",
                mode == reward::PostureMode::Lower ? "feet and hands" : "feet", rule.max_contact_s);
  c.detail += buf;
  c.detail += bodies.empty() ? "none" : bodies;
  return c;
}

}  // namespace grove::eval
