#include "engine/eval/skill_checks.h"

#include <algorithm>
#include <cmath>
#include <cstdarg>
#include <cstdio>

#include "engine/model/body_state.h"
#include "engine/eval/check_util.h"
#include "engine/eval/no_fall.h"

namespace grove::eval {

namespace detail {

Hold hold(const Ctx& c, const std::function<bool(int)>& pred) {
  Hold h;
  int run = 0;
  for (int f = 0; f < c.r.frames(); ++f) {
    if (c.is_up(f) && pred(f)) {
      ++run;
      ++h.total;
      if (h.first < 0) h.first = f;
      h.longest = std::max(h.longest, run);
    } else {
      run = 0;
    }
  }
  return h;
}

std::string fmt(const char* f, ...) {
  char buf[512];
  va_list ap;
  va_start(ap, f);
  std::vsnprintf(buf, sizeof buf, f, ap);
  va_end(ap);
  return buf;
}

std::string up_note(const Ctx& c) {
  return fmt(" (counted while up: %.2f of %.2f s)", c.up_count() * c.r.dt(), c.r.frames() * c.r.dt());
}

SkillCheck held(const Ctx& c, const std::string& name, const std::string& criterion, double need_s,
                const std::function<bool(int)>& pred) {
  SkillCheck k{name};
  Hold h = hold(c, pred);
  const double dt = c.r.dt();
  k.value = h.longest * dt;
  k.passed = k.value + 1e-9 >= need_s;
  k.detail = criterion + fmt(", held >= %.1f s: ", need_s) +
             (h.first < 0 ? std::string("never")
                          : fmt("longest %.2f s, first at t = %.2f s, %.2f s in all", h.longest * dt, h.first * dt,
                                h.total * dt)) +
             up_note(c);
  return k;
}

SkillCheck missing(const std::string& name, const std::string& parts) {
  SkillCheck k{name};
  k.detail = "the model lacks " + parts + ": cannot be checked";
  return k;
}

std::vector<int> sides_of(const std::string& side) {
  if (side == "left") return {0};
  if (side == "right") return {1};
  return {0, 1};
}

std::string side_word(const std::string& side) { return side == "left" || side == "right" ? side : "both"; }

int reversals(const std::vector<double>& x, double a) {
  if (x.empty()) return 0;
  int count = 0, dir = 0;
  double ext = x.front();
  for (double v : x) {
    if (dir == 0) {
      if (v - ext >= a) dir = 1, ext = v;
      else if (ext - v >= a) dir = -1, ext = v;
    } else if (dir == 1) {
      if (v > ext) ext = v;
      else if (ext - v >= a) ++count, dir = -1, ext = v;
    } else {
      if (v < ext) ext = v;
      else if (v - ext >= a) ++count, dir = 1, ext = v;
    }
  }
  return count;
}

bool mean_velocity(const Ctx& c, int b, int from, int to, int hf, double* vx, double* vy, double* secs) {
  double dx = 0, dy = 0;
  int n = 0;
  for (int f = std::max(1, from); f < to; ++f) {
    if (!c.is_up(f) || !c.is_up(f - 1)) continue;
    V3 a = c.r.pos(f - 1, b), p = c.r.pos(f, b);
    dx += p[0] - a[0], dy += p[1] - a[1];
    ++n;
  }
  if (n == 0) return false;
  V3 h = c.r.to_heading(hf, {dx, dy, 0});
  *secs = n * c.r.dt();
  *vx = h[0] / *secs, *vy = h[1] / *secs;
  return true;
}

}  // namespace detail

SkillCheck check_skill(const reward::offline::SkillCall& call, const SkillCheckModel& m, const TrajectoryView& t,
                       const std::vector<char>& up) {
  detail::Ctx c(m, t, up);
  SkillCheck out;
  if (t.frames <= 0) {
    out.name = call.skill;
    out.detail = "empty trajectory";
    return out;
  }
  if (pose_check(call, c, &out) || motion_check(call, c, &out) || part_check(call, c, &out)) return out;
  out.name = call.skill;
  out.detail = "no check for the skill '" + call.skill + "' yet (engine/eval has none): not verified";
  return out;
}

SkillCheck check_forward_speed(const TrajectoryView& t, double min_speed) {
  SkillCheck c{"forward_speed"};
  if (t.frames < 2) {
    c.detail = "trajectory too short";
    return c;
  }
  int a = t.frames / 2, b = t.frames - 1;
  double dx = t.states[static_cast<size_t>(b) * t.bodies * model::kBodyStateWidth] - t.states[static_cast<size_t>(a) * t.bodies * model::kBodyStateWidth];
  double speed = dx / ((b - a) * t.dt);
  c.value = speed;
  c.passed = speed >= min_speed;
  c.detail = detail::fmt("mean forward (+x) speed %.2f m/s over the second half (need %.1f)", speed, min_speed);
  return c;
}

std::vector<SkillCheck> run_skill_checks(const std::string& instruction, const std::string& task,
                                         const SkillCheckModel& m, const TrajectoryView& t) {
  std::vector<SkillCheck> out;
  if (task == "ant_forward") out.push_back(check_forward_speed(t));
  if (task != "skill") return out;
  const reward::PostureMode mode = reward::posture_for_instruction(instruction);
  // Models without a head (the ant) have nothing to fall from: no no-fall check.
  if (reward::keeps_feet(mode) && m.head >= 0) out.push_back(check_no_fall(m, t, mode));
  const std::vector<char> up = up_frames(m, t, mode);
  const auto calls = reward::offline::parse_instruction(instruction).skills;
  // Sequences ("X then Y"): step k is judged in the k-th of `steps` equal time windows,
  // where the offline author's program rewards it.
  int steps = 1;
  for (const auto& call : calls) steps = std::max(steps, call.step + 1);
  for (const auto& call : calls) {
    if (steps == 1) {
      out.push_back(check_skill(call, m, t, up));
      continue;
    }
    const int a = call.step * t.frames / steps, b = (call.step + 1) * t.frames / steps;
    std::vector<char> window(up.size(), 0);
    for (int f = a; f < b && f < static_cast<int>(up.size()); ++f) window[size_t(f)] = up[size_t(f)];
    SkillCheck k = check_skill(call, m, t, window);
    k.name = "step" + std::to_string(call.step + 1) + "_" + k.name;
    k.detail += detail::fmt("; step %d of %d: t = %.2f..%.2f s", call.step + 1, steps, a * t.dt, b * t.dt);
    out.push_back(std::move(k));
  }
  return out;
}

bool all_passed(const std::vector<SkillCheck>& checks) {
  return std::all_of(checks.begin(), checks.end(), [](const SkillCheck& c) { return c.passed; });
}

}  // namespace grove::eval
