// Checks of motions: jumps and hops, locomotion, turning, waving, clapping, kicks,
// boxing, conducting, the model walk, hurdles, jump rope, swimming and throwing. Speeds
// are finite differences of body origins over consecutive up frames.
#include <algorithm>
#include <cmath>

#include "engine/eval/check_util.h"

namespace grove::eval {

namespace {

using detail::Ctx;
using detail::fmt;
using detail::missing;
using reward::offline::SkillCall;

const char* kSide[2] = {"left", "right"};

bool has_all(std::initializer_list<int> parts) {
  return std::all_of(parts.begin(), parts.end(), [](int p) { return p >= 0; });
}

// Both feet off the floor by more than 1 cm beyond the contact tolerance.
bool flight(const Ctx& c, int f) {
  for (int i = 0; i < 2; ++i)
    if (c.r.lowest(f, c.m.foot[i]) <= c.m.contact_tolerance + 0.01) return false;
  return true;
}

// Flight phases (runs of up flight frames) whose pelvis rises >= min_rise over standing.
struct Flights {
  int count = 0;
  double max_rise = -1e9;
};
Flights flights(const Ctx& c, double min_rise) {
  Flights out;
  bool in = false;
  double rise = -1e9;
  for (int f = 0; f <= c.r.frames(); ++f) {
    bool fl = f < c.r.frames() && c.is_up(f) && flight(c, f);
    if (fl) {
      rise = std::max(rise, c.r.pos(f, c.m.pelvis)[2] - c.m.standing_pelvis_z);
      in = true;
    } else if (in) {
      if (rise >= min_rise) ++out.count;
      out.max_rise = std::max(out.max_rise, rise);
      in = false, rise = -1e9;
    }
  }
  return out;
}

// Horizontal distance of the pelvis between its first and last up frames.
double drift(const Ctx& c) {
  int a = -1, b = -1;
  for (int f = 0; f < c.r.frames(); ++f)
    if (c.is_up(f)) {
      if (a < 0) a = f;
      b = f;
    }
  if (a < 0) return 0.0;
  V3 p = c.r.pos(a, c.m.pelvis), q = c.r.pos(b, c.m.pelvis);
  return std::hypot(q[0] - p[0], q[1] - p[1]);
}

SkillCheck jump(const SkillCall& call, const Ctx& c) {
  const std::string dir = call.direction == "forward" || call.direction == "backward" ? call.direction : "in_place";
  const std::string name = "jump_" + dir;
  if (!has_all({c.m.pelvis, c.m.foot[0], c.m.foot[1]})) return missing(name, "pelvis or feet");
  Flights fl = flights(c, 0.08);
  SkillCheck k{name};
  k.value = fl.max_rise > -1e8 ? fl.max_rise : 0.0;
  const int need = detail::need_count(call, 1);
  k.passed = fl.count >= need;
  k.detail = fmt(">= %d flight(s) with both feet off the floor and the pelvis >= 0.08 m above standing (%.2f m): %d",
                 need, c.m.standing_pelvis_z, fl.count) +
             (fl.max_rise > -1e8 ? fmt(", highest rise in flight %.2f m", fl.max_rise)
                                 : std::string(", the feet never both left the floor"));
  double vx = 0, vy = 0, secs = 0;
  bool moved = detail::mean_velocity(c, c.m.pelvis, 1, c.r.frames(), 0, &vx, &vy, &secs);
  double along = moved ? vx * secs : 0.0;  // metres along the start heading
  if (dir == "in_place") {
    double d = drift(c);
    k.passed = k.passed && d <= 0.5;
    k.detail += fmt("; in place: drift %.2f m (limit 0.5)", d);
  } else {
    double need = dir == "forward" ? 0.3 : -0.3;
    k.passed = k.passed && (dir == "forward" ? along >= need : along <= need);
    k.detail += fmt("; %s: %.2f m along the start heading (need %s0.3)", dir.c_str(), along, dir == "forward" ? ">= " : "<= -");
  }
  k.detail += detail::up_note(c);
  return k;
}

SkillCheck hop(const SkillCall& call, const Ctx& c) {
  const int sup = call.side == "right" ? 1 : 0, lift = 1 - sup;
  const std::string name = std::string("hop_on_") + kSide[sup] + "_leg";
  if (!has_all({c.m.pelvis, c.m.foot[0], c.m.foot[1]})) return missing(name, "pelvis or feet");
  detail::Hold lifted = detail::hold(c, [&](int f) { return c.r.lowest(f, c.m.foot[lift]) >= 0.05; });
  Flights fl = flights(c, 0.04);
  int up = std::max(1, c.up_count());
  double share = double(lifted.total) / up;
  SkillCheck k{name};
  k.value = share;
  k.passed = share >= 0.6 && fl.count >= 1;
  k.detail = fmt("the %s foot >= 0.05 m up in >= 60%% of the time: %.0f%%; flights with the pelvis >= 0.04 m above standing: %d",
                 kSide[lift], share * 100, fl.count) +
             detail::up_note(c);
  return k;
}

// Target direction of a call in the start heading frame.
void direction_vec(const std::string& dir, double* x, double* y) {
  *x = dir == "backward" ? -1 : dir == "left" || dir == "right" ? 0 : 1;
  *y = dir == "left" ? 1 : dir == "right" ? -1 : 0;
}

// Mean velocity over the second half along a direction; fills the detail.
SkillCheck speed_check(const Ctx& c, const std::string& name, const std::string& dir, double target, double lo_frac,
                       double hi_frac) {
  SkillCheck k{name};
  double dx, dy;
  direction_vec(dir, &dx, &dy);
  double vx = 0, vy = 0, secs = 0;
  if (!detail::mean_velocity(c, c.m.pelvis, c.r.frames() / 2, c.r.frames(), 0, &vx, &vy, &secs)) {
    k.detail = "never up in the second half: no speed to measure" + detail::up_note(c);
    return k;
  }
  double along = vx * dx + vy * dy, speed = std::hypot(vx, vy);
  double angle = speed > 1e-6 ? std::acos(std::clamp(along / speed, -1.0, 1.0)) * 180 / detail::kPi : 180.0;
  k.value = along;
  k.passed = along >= lo_frac * target && along <= hi_frac * target && angle <= 30.0;
  k.detail = fmt("mean pelvis velocity %s over the second half in %.0f%%..%.0f%% of %.2f m/s, within 30 deg of the direction: ",
                 dir.c_str(), lo_frac * 100, hi_frac * 100, target) +
             (speed < 0.05 ? fmt("%.2f m/s, not moving", speed) : fmt("%.2f m/s along it, %.0f deg off", along, angle)) +
             fmt(" (over %.2f s)", secs) + detail::up_note(c);
  return k;
}

SkillCheck locomotion(const SkillCall& call, const Ctx& c) {
  const std::string dir = call.direction.empty() ? "forward" : call.direction;
  if (c.m.pelvis < 0) return missing("locomotion_" + dir, "pelvis");
  return speed_check(c, "locomotion_" + dir, dir, call.speed > 0 ? call.speed : 1.0, 0.5, 1.5);
}

SkillCheck turn(const SkillCall& call, const Ctx& c) {
  const bool right = call.direction == "right";
  const double target = reward::offline::turn_target_degrees(call);
  const std::string name = std::string("turn_") + (right ? "right" : "left");
  double yaw = 0.0;
  for (int f = 1; f < c.r.frames(); ++f) {
    if (!c.is_up(f) || !c.is_up(f - 1)) continue;
    double d = c.r.heading(f) - c.r.heading(f - 1);
    while (d > detail::kPi) d -= 2 * detail::kPi;
    while (d < -detail::kPi) d += 2 * detail::kPi;
    yaw += d;
  }
  double deg = yaw * 180 / detail::kPi * (right ? -1 : 1);
  SkillCheck k{name};
  k.value = deg;
  k.passed = deg >= target - 20.0;
  k.detail = fmt("pelvis heading turned %s by >= %.0f deg (target %.0f - 20): %.0f deg", right ? "right" : "left",
                 target - 20.0, target, deg) +
             detail::up_note(c);
  return k;
}

SkillCheck wave_one(const SkillCall& call, const Ctx& c, int h) {
  const std::string name = std::string("wave_") + kSide[h];
  if (!has_all({c.m.hand[h], c.m.upper_arm[h], c.m.torso})) return missing(name, "hand, shoulder or torso");
  std::vector<double> lateral;
  int raised = 0;
  for (int f = 0; f < c.r.frames(); ++f) {
    if (!c.is_up(f) || c.r.pos(f, c.m.hand[h])[2] <= c.r.pos(f, c.m.upper_arm[h])[2] + 0.05) continue;
    ++raised;
    lateral.push_back(c.r.rel(f, c.m.hand[h], c.m.torso)[1]);
  }
  int rev = detail::reversals(lateral, 0.1);
  SkillCheck k{name};
  k.value = rev;
  const int need = 2 * detail::need_count(call, 1);
  k.passed = raised * c.r.dt() >= 1.0 && rev >= need;
  k.detail = fmt("the %s hand above the shoulder >= 1.0 s (%.2f s) while swinging side to side by >= 0.1 m, >= %d "
                 "reversals: %d",
                 kSide[h], raised * c.r.dt(), need, rev);
  return k;
}

// One hand (default right) or both ("waving both hands": each must wave).
SkillCheck wave(const SkillCall& call, const Ctx& c) {
  if (call.side != "both") {
    SkillCheck k = wave_one(call, c, call.side == "left" ? 0 : 1);
    k.detail += detail::up_note(c);
    return k;
  }
  SkillCheck l = wave_one(call, c, 0), r = wave_one(call, c, 1);
  SkillCheck k{"wave_both"};
  k.passed = l.passed && r.passed;
  k.value = std::min(l.value, r.value);
  k.detail = l.detail + "; " + r.detail + detail::up_note(c);
  return k;
}

SkillCheck clap(const SkillCall& call, const Ctx& c) {
  if (!has_all({c.m.hand[0], c.m.hand[1], c.m.torso})) return missing("clap", "hands or torso");
  int closings = 0;
  bool apart = true;
  double closest = 1e9;
  for (int f = 0; f < c.r.frames(); ++f) {
    if (!c.is_up(f)) continue;
    double d = detail::dist(c.r.pos(f, c.m.hand[0]), c.r.pos(f, c.m.hand[1]));
    bool front = c.r.rel(f, c.m.hand[0], c.m.torso)[0] >= 0.15 && c.r.rel(f, c.m.hand[1], c.m.torso)[0] >= 0.15;
    if (front) closest = std::min(closest, d);
    if (apart && front && d <= 0.12) ++closings, apart = false;
    else if (!apart && d >= 0.2) apart = true;
  }
  SkillCheck k{"clap"};
  k.value = closings;
  const int need = detail::need_count(call, 2);
  k.passed = closings >= need;
  k.detail = fmt("hands meet (<= 0.12 m apart) >= 0.15 m in front of the torso, parting >= 0.2 m between, >= %d times: %d",
                 need, closings) +
             (closest < 1e9 ? fmt("; closest %.2f m", closest) : std::string("; hands never in front")) + detail::up_note(c);
  return k;
}

SkillCheck kick(const SkillCall& call, const Ctx& c) {
  const int s = call.side == "left" ? 0 : 1;
  const std::string name = std::string("kick_") + kSide[s];
  if (!has_all({c.m.foot[s], c.m.pelvis})) return missing(name, "foot or pelvis");
  double best = 0.0;
  for (int f = 0; f < c.r.frames(); ++f)
    if (c.is_up(f) && c.r.rel(f, c.m.foot[s], c.m.pelvis)[0] >= 0.3) best = std::max(best, c.r.pos(f, c.m.foot[s])[2]);
  SkillCheck k{name};
  k.value = best;
  k.passed = best >= 0.3;
  k.detail = fmt("the %s foot >= 0.3 m in front of the pelvis and >= 0.3 m high at some time: highest %.2f m while in front",
                 kSide[s], best) +
             detail::up_note(c);
  return k;
}

// Largest forward speed of a hand relative to the torso (heading frame), over up frames
// where the hand is extended (>= 0.35 m in front of the torso): a punch, not a flail.
double punch_speed(const Ctx& c, int hand) {
  double best = 0.0;
  for (int f = 0; f < c.r.frames(); ++f) {
    if (!c.is_up(f) || !c.is_up(std::max(0, f - 1)) || !c.is_up(std::min(c.r.frames() - 1, f + 1))) continue;
    if (c.r.rel(f, hand, c.m.torso)[0] < 0.35) continue;
    V3 vh = c.r.velocity(f, hand), vt = c.r.velocity(f, c.m.torso);
    best = std::max(best, c.r.to_heading(f, {vh[0] - vt[0], vh[1] - vt[1], 0})[0]);
  }
  return best;
}

double share_in_front(const Ctx& c, double reach, double dz) {
  detail::Hold h = detail::hold(c, [&](int f) {
    for (int i = 0; i < 2; ++i) {
      if (c.r.rel(f, c.m.hand[i], c.m.torso)[0] < reach) return false;
      if (dz > 0 && std::abs(c.r.pos(f, c.m.hand[i])[2] - c.r.pos(f, c.m.upper_arm[i])[2]) > dz) return false;
    }
    return true;
  });
  return double(h.total) / std::max(1, c.up_count());
}

SkillCheck box(const Ctx& c) {
  if (!has_all({c.m.hand[0], c.m.hand[1], c.m.upper_arm[0], c.m.upper_arm[1], c.m.torso}))
    return missing("box", "hands, shoulders or torso");
  double guard = share_in_front(c, 0.15, 0.2);
  double punch = std::max(punch_speed(c, c.m.hand[0]), punch_speed(c, c.m.hand[1]));
  SkillCheck k{"box"};
  k.value = punch;
  k.passed = guard >= 0.5 && punch >= 1.0;
  k.detail = fmt("guard (both hands >= 0.15 m in front of the torso, within 0.2 m of shoulder height) >= 50%% of the time: "
                 "%.0f%%; a punch (hand moving forward relative to the torso, >= 0.35 m in front of it) >= 1.0 m/s: %.2f m/s",
                 guard * 100, punch) +
             detail::up_note(c);
  return k;
}

// Mean speed of a hand relative to the torso over up frames.
double mean_hand_speed(const Ctx& c, int hand) {
  double sum = 0;
  int n = 0;
  for (int f = 0; f < c.r.frames(); ++f) {
    if (!c.is_up(f)) continue;
    V3 vh = c.r.velocity(f, hand), vt = c.r.velocity(f, c.m.torso);
    sum += detail::dist(vh, vt);
    ++n;
  }
  return n ? sum / n : 0.0;
}

SkillCheck conduct(const Ctx& c) {
  if (!has_all({c.m.hand[0], c.m.hand[1], c.m.upper_arm[0], c.m.upper_arm[1], c.m.torso}))
    return missing("conduct", "hands, shoulders or torso");
  double front = share_in_front(c, 0.15, 0.0);
  double beat = mean_hand_speed(c, c.m.hand[1]);
  SkillCheck k{"conduct"};
  k.value = beat;
  k.passed = front >= 0.5 && beat >= 0.4;
  k.detail = fmt("both hands >= 0.15 m in front of the torso >= 50%% of the time: %.0f%%; the right hand beating time, mean "
                 "speed relative to the torso >= 0.4 m/s: %.2f m/s",
                 front * 100, beat) +
             detail::up_note(c);
  return k;
}

SkillCheck model_walk(const Ctx& c) {
  if (!has_all({c.m.pelvis, c.m.foot[0], c.m.foot[1]})) return missing("model_walk", "pelvis or feet");
  SkillCheck k = speed_check(c, "model_walk", "forward", 1.0, 0.5, 1.5);
  double sep = 0;
  int n = 0;
  for (int f = 0; f < c.r.frames(); ++f)
    if (c.is_up(f)) sep += c.r.rel(f, c.m.foot[0], c.m.foot[1])[1], ++n;
  sep = n ? sep / n : 0.0;
  bool cross = n > 0 && sep <= 0.5 * c.m.hip_width;
  k.passed = k.passed && cross;
  k.detail += fmt("; feet on the centre line: mean left-minus-right foot offset %.2f m (need <= %.2f, half the hip width)", sep,
                  0.5 * c.m.hip_width);
  return k;
}

SkillCheck hurdle(const Ctx& c) {
  if (!has_all({c.m.pelvis, c.m.foot[0], c.m.foot[1]})) return missing("hurdle", "pelvis or feet");
  SkillCheck k = speed_check(c, "hurdle", "forward", 3.0, 0.5, 1.5);
  double high = 0;
  for (int f = 0; f < c.r.frames(); ++f)
    if (c.is_up(f)) high = std::max({high, c.r.lowest(f, c.m.foot[0]), c.r.lowest(f, c.m.foot[1])});
  k.passed = k.passed && high >= 0.3;
  k.detail += fmt("; a foot cleared >= 0.3 m (the hurdle): highest %.2f m", high);
  return k;
}

SkillCheck jump_rope(const Ctx& c) {
  if (!has_all({c.m.pelvis, c.m.foot[0], c.m.foot[1], c.m.hand[0], c.m.hand[1]}))
    return missing("jump_rope", "pelvis, feet or hands");
  Flights fl = flights(c, 0.03);
  double d = drift(c);
  detail::Hold hands = detail::hold(c, [&](int f) {
    double p = c.r.pos(f, c.m.pelvis)[2];
    return std::abs(c.r.pos(f, c.m.hand[0])[2] - p) <= 0.2 && std::abs(c.r.pos(f, c.m.hand[1])[2] - p) <= 0.2;
  });
  double share = double(hands.total) / std::max(1, c.up_count());
  SkillCheck k{"jump_rope"};
  k.value = fl.count;
  k.passed = fl.count >= 3 && d <= 0.5 && share >= 0.5;
  k.detail = fmt(">= 3 small jumps (both feet off, pelvis >= 0.03 m above standing): %d; drift <= 0.5 m: %.2f m; hands "
                 "within 0.2 m of hip height >= 50%% of the time: %.0f%%",
                 fl.count, d, share * 100) +
             detail::up_note(c);
  return k;
}

SkillCheck swim(const Ctx& c) {
  if (!has_all({c.m.hand[0], c.m.hand[1], c.m.torso, c.m.head})) return missing("swim", "hands, torso or head");
  double speed = 0.5 * (mean_hand_speed(c, c.m.hand[0]) + mean_hand_speed(c, c.m.hand[1]));
  bool over[2] = {false, false};
  for (int f = 0; f < c.r.frames(); ++f)
    if (c.is_up(f))
      for (int i = 0; i < 2; ++i) over[i] = over[i] || c.r.pos(f, c.m.hand[i])[2] > c.r.crown(f)[2];
  SkillCheck k{"swim"};
  k.value = speed;
  k.passed = speed >= 0.6 && over[0] && over[1];
  k.detail = fmt("mean hand speed relative to the torso >= 0.6 m/s: %.2f m/s; each hand reaches above the head: left %s, "
                 "right %s",
                 speed, over[0] ? "yes" : "no", over[1] ? "yes" : "no") +
             detail::up_note(c);
  return k;
}

SkillCheck throw_check(const Ctx& c) {
  if (!has_all({c.m.hand[1], c.m.upper_arm[1]})) return missing("throw", "right hand or shoulder");
  double best = 0;
  for (int f = 0; f < c.r.frames(); ++f) {
    if (!c.is_up(f) || c.r.pos(f, c.m.hand[1])[2] < c.r.pos(f, c.m.upper_arm[1])[2] - 0.1) continue;
    best = std::max(best, c.r.to_heading(f, c.r.velocity(f, c.m.hand[1]))[0]);
  }
  SkillCheck k{"throw"};
  k.value = best;
  k.passed = best >= 1.5;
  k.detail = fmt("the right hand moving forward >= 1.5 m/s at or above shoulder height - 0.1 m (the release): %.2f m/s", best) +
             detail::up_note(c);
  return k;
}

}  // namespace

bool motion_check(const SkillCall& call, const Ctx& c, SkillCheck* out) {
  const std::string& s = call.skill;
  if (s == "jump") *out = jump(call, c);
  else if (s == "hop") *out = hop(call, c);
  else if (s == "locomotion") *out = locomotion(call, c);
  else if (s == "turn") *out = turn(call, c);
  else if (s == "wave") *out = wave(call, c);
  else if (s == "clap") *out = clap(call, c);
  else if (s == "kick") *out = kick(call, c);
  else if (s == "box") *out = box(c);
  else if (s == "conduct") *out = conduct(c);
  else if (s == "model_walk") *out = model_walk(c);
  else if (s == "hurdle") *out = hurdle(c);
  else if (s == "jump_rope") *out = jump_rope(c);
  else if (s == "swim") *out = swim(c);
  else if (s == "throw") *out = throw_check(c);
  else return false;
  return true;
}

}  // namespace grove::eval
