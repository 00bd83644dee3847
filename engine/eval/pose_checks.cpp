// Checks of held poses: arms, bends, squat/kneel/sit/lie, standing on one leg, letters,
// hands at the mouth. Each holds a pose over up frames for a stated time.
#include <algorithm>
#include <cmath>

#include "engine/eval/check_util.h"

namespace grove::eval {

namespace {

using detail::Ctx;
using detail::fmt;
using detail::held;
using detail::missing;
using detail::sides_of;
using reward::offline::SkillCall;

const char* kSide[2] = {"left", "right"};

bool has_all(std::initializer_list<int> parts) {
  return std::all_of(parts.begin(), parts.end(), [](int p) { return p >= 0; });
}

std::string hands_label(const std::string& side) {
  return side == "left" || side == "right" ? side + " hand" : std::string("both hands");
}

// Tilt of the spine (torso origin -> head origin) from vertical, degrees, and its
// horizontal lean along the heading frame (x forward, y left) as a fraction of its length.
void spine(const Ctx& c, int f, double* tilt_deg, double* fwd, double* left) {
  V3 s = c.r.rel(f, c.m.head, c.m.torso);
  double len = std::sqrt(s[0] * s[0] + s[1] * s[1] + s[2] * s[2]) + 1e-9;
  *tilt_deg = std::acos(std::clamp(s[2] / len, -1.0, 1.0)) * 180.0 / detail::kPi;
  *fwd = s[0] / len, *left = s[1] / len;
}

SkillCheck raise_arms(const SkillCall& call, const Ctx& c) {
  const bool shoulders = call.relation == "shoulders";
  std::string name = (call.side == "left" || call.side == "right" ? call.side + "_hand" : std::string("hands")) +
                     (shoulders ? "_above_shoulders" : "_above_head");
  const auto s = sides_of(call.side);
  for (int i : s)
    if (!has_all({c.m.hand[i], shoulders ? c.m.upper_arm[i] : c.m.head})) return missing(name, "the hands / head or shoulders");
  if (shoulders)
    return held(c, name, hands_label(call.side) + " above the shoulder joints + 0.05 m", detail::need_s(call, 0.5), [&](int f) {
      for (int i : s)
        if (c.r.pos(f, c.m.hand[i])[2] <= c.r.pos(f, c.m.upper_arm[i])[2] + 0.05) return false;
      return true;
    });
  return held(c, name, hands_label(call.side) + fmt(" above the top of the head (crown %.2f m standing)",
                                                      c.m.standing_head_z + c.m.head_top_offset),
              detail::need_s(call, 0.5), [&](int f) {
                double crown = c.r.crown(f)[2];
                for (int i : s)
                  if (c.r.pos(f, c.m.hand[i])[2] <= crown) return false;
                return true;
              });
}

SkillCheck lower_arms(const SkillCall& call, const Ctx& c) {
  const auto s = sides_of(call.side);
  for (int i : s)
    if (!has_all({c.m.hand[i], c.m.pelvis})) return missing("lower_arms", "hands or pelvis");
  return held(c, "lower_arms", hands_label(call.side) + " below the pelvis origin + 0.05 m", detail::need_s(call, 1.0), [&](int f) {
    for (int i : s)
      if (c.r.pos(f, c.m.hand[i])[2] >= c.r.pos(f, c.m.pelvis)[2] + 0.05) return false;
    return true;
  });
}

// Hands in front of the torso by `reach` at shoulder height (+/- 0.15 m).
bool hands_forward_at(const Ctx& c, const std::vector<int>& s, int f, double reach, double dz) {
  for (int i : s) {
    if (c.r.rel(f, c.m.hand[i], c.m.torso)[0] < reach) return false;
    if (std::abs(c.r.pos(f, c.m.hand[i])[2] - c.r.pos(f, c.m.upper_arm[i])[2]) > dz) return false;
  }
  return true;
}

SkillCheck arms_forward(const SkillCall& call, const Ctx& c) {
  const auto s = sides_of(call.side);
  for (int i : s)
    if (!has_all({c.m.hand[i], c.m.upper_arm[i], c.m.torso})) return missing("arms_forward", "hands, shoulders or torso");
  return held(c, "arms_forward", hands_label(call.side) + " >= 0.35 m in front of the torso, within 0.15 m of shoulder height",
              detail::need_s(call, 0.5), [&](int f) { return hands_forward_at(c, s, f, 0.35, 0.15); });
}

// Each hand out to its own side of the torso by `width`, optionally at shoulder height.
bool hands_wide_at(const Ctx& c, int f, double width, bool at_shoulder) {
  for (int i = 0; i < 2; ++i) {
    double y = c.r.rel(f, c.m.hand[i], c.m.torso)[1];
    if ((i == 0 ? y : -y) < width) return false;
    if (at_shoulder && std::abs(c.r.pos(f, c.m.hand[i])[2] - c.r.pos(f, c.m.upper_arm[i])[2]) > 0.15) return false;
  }
  return true;
}

bool arms_parts(const Ctx& c) {
  return has_all({c.m.hand[0], c.m.hand[1], c.m.upper_arm[0], c.m.upper_arm[1], c.m.torso, c.m.head});
}

SkillCheck t_pose(const Ctx& c, const std::string& name) {
  if (!arms_parts(c)) return missing(name, "hands, shoulders, torso or head");
  return held(c, name, "each hand >= 0.5 m out to its side of the torso, within 0.15 m of shoulder height", 0.5,
              [&](int f) { return hands_wide_at(c, f, 0.5, true); });
}

SkillCheck bend(const SkillCall& call, const Ctx& c) {
  const std::string dir = call.direction.empty() ? "forward" : call.direction;
  const double target = call.degrees > 0 ? call.degrees : 60.0, tol = 15.0;
  const std::string name = "bend_" + dir;
  if (!has_all({c.m.torso, c.m.head})) return missing(name, "torso or head");
  double closest = 1e9, max_tilt = 0.0;
  SkillCheck k = held(c, name,
                      fmt("spine (torso -> head) tilted %s by %.0f +/- %.0f deg from vertical, both feet on the floor",
                          dir.c_str(), target, tol),
                      detail::need_s(call, 1.0), [&](int f) {
                        // A bow is made standing: a leg swung back to balance it is not one.
                        for (int foot : {c.m.foot[0], c.m.foot[1]})
                          if (foot >= 0 && !c.r.touches_floor(f, foot)) return false;
                        double tilt, fwd, left;
                        spine(c, f, &tilt, &fwd, &left);
                        double along = dir == "backward" ? -fwd : dir == "left" ? left : dir == "right" ? -left : fwd;
                        if (along < 0.2) return false;  // not leaning that way
                        closest = std::min(closest, std::abs(tilt - target));
                        max_tilt = std::max(max_tilt, tilt);
                        return std::abs(tilt - target) <= tol;
                      });
  k.detail += closest < 1e9 ? fmt("; closest %.1f deg from %.0f, most %.0f deg", closest, target, max_tilt)
                            : std::string("; never leaning ") + dir;
  return k;
}

SkillCheck squat(const Ctx& c) {
  if (!has_all({c.m.pelvis, c.m.head, c.m.foot[0], c.m.foot[1]})) return missing("squat", "pelvis, head or feet");
  const double need = 0.7 * c.m.standing_pelvis_z;
  return held(c, "squat", fmt("pelvis <= %.2f m (70%% of standing), both feet on the floor, head >= 0.3 m above the pelvis", need),
              0.5, [&](int f) {
                double p = c.r.pos(f, c.m.pelvis)[2];
                return p <= need && c.r.touches_floor(f, c.m.foot[0]) && c.r.touches_floor(f, c.m.foot[1]) &&
                       c.r.pos(f, c.m.head)[2] - p >= 0.3;
              });
}

SkillCheck kneel(const Ctx& c) {
  if (!has_all({c.m.pelvis, c.m.head, c.m.shin[0], c.m.shin[1]})) return missing("kneel", "pelvis, head or shins");
  const double lo = 0.3 * c.m.standing_pelvis_z, hi = 0.8 * c.m.standing_pelvis_z;
  return held(c, "kneel", fmt("a knee (shin) on the floor, pelvis %.2f..%.2f m, head >= 0.3 m above the pelvis", lo, hi), 1.0,
              [&](int f) {
                double p = c.r.pos(f, c.m.pelvis)[2];
                return (c.r.touches_floor(f, c.m.shin[0]) || c.r.touches_floor(f, c.m.shin[1])) && p >= lo && p <= hi &&
                       c.r.pos(f, c.m.head)[2] - p >= 0.3;
              });
}

SkillCheck sit(const Ctx& c) {
  if (!has_all({c.m.pelvis, c.m.head, c.m.thigh[0], c.m.thigh[1], c.m.shin[0], c.m.shin[1]}))
    return missing("sit", "pelvis, head, thighs or shins");
  const double need = 0.6 * c.m.standing_pelvis_z;
  return held(c, "sit",
              fmt("pelvis <= %.2f m (60%% of standing), thighs within 30 deg of horizontal, head >= 0.3 m above the pelvis", need),
              1.0, [&](int f) {
                double p = c.r.pos(f, c.m.pelvis)[2];
                if (p > need || c.r.pos(f, c.m.head)[2] - p < 0.3) return false;
                for (int i = 0; i < 2; ++i) {
                  V3 d = c.r.rel(f, c.m.shin[i], c.m.thigh[i]);
                  double len = std::sqrt(d[0] * d[0] + d[1] * d[1] + d[2] * d[2]) + 1e-9;
                  if (std::abs(d[2]) / len > 0.5) return false;
                }
                return true;
              });
}

SkillCheck lie(const SkillCall& call, const Ctx& c) {
  const bool back = call.direction == "back", front = call.direction == "front";
  const std::string name = back ? "lie_on_back" : front ? "lie_on_front" : "lie";
  if (!has_all({c.m.pelvis, c.m.head, c.m.torso})) return missing(name, "pelvis, torso or head");
  std::string crit = "pelvis origin <= 0.25 m and head origin <= 0.3 m above the floor";
  if (back || front) crit += std::string(", the chest (torso +x) facing ") + (back ? "up" : "down") + " (within 60 deg)";
  return held(c, name, crit, detail::need_s(call, 1.0), [&](int f) {
    if (c.r.pos(f, c.m.pelvis)[2] > 0.25 || c.r.pos(f, c.m.head)[2] > 0.3) return false;
    if (!back && !front) return true;
    double up = c.r.point(f, c.m.torso, {1, 0, 0})[2] - c.r.pos(f, c.m.torso)[2];
    return back ? up >= 0.5 : up <= -0.5;
  });
}

SkillCheck one_leg(const SkillCall& call, const Ctx& c) {
  const int sup = call.side == "right" ? 1 : 0, lift = 1 - sup;
  const std::string name = std::string("stand_on_") + kSide[sup] + "_leg";
  if (!has_all({c.m.foot[0], c.m.foot[1]})) return missing(name, "feet");
  return held(c, name, std::string("the ") + kSide[sup] + " foot on the floor, the " + kSide[lift] + " foot >= 0.1 m above it",
              detail::need_s(call, 2.0), [&](int f) { return c.r.touches_floor(f, c.m.foot[sup]) && c.r.lowest(f, c.m.foot[lift]) >= 0.1; });
}

SkillCheck lift_leg(const SkillCall& call, const Ctx& c) {
  const int k = call.side == "left" ? 0 : 1;
  const std::string name = std::string("lift_") + kSide[k] + "_knee";
  if (!has_all({c.m.shin[k], c.m.pelvis})) return missing(name, "shin or pelvis");
  const double rest = c.m.info.rest_pos[size_t(c.m.pelvis)][2] - c.m.info.rest_pos[size_t(c.m.shin[k])][2];
  return held(c, name, std::string("the ") + kSide[k] + fmt(" knee (shin origin) within 0.3 m below the pelvis (%.2f m standing)", rest),
              0.5, [&](int f) { return c.r.pos(f, c.m.shin[k])[2] >= c.r.pos(f, c.m.pelvis)[2] - 0.3; });
}

SkillCheck letter(const SkillCall& call, const Ctx& c) {
  const std::string name = std::string("letter_") + (call.letter ? call.letter : '?');
  if (!arms_parts(c)) return missing(name, "hands, shoulders, torso or head");
  switch (call.letter) {
    case 'C':
      return held(c, name, "spine tilted forward >= 40 deg, both hands >= 0.1 m ahead of the head and below it", 0.5,
                  [&](int f) {
                    double tilt, fwd, left;
                    spine(c, f, &tilt, &fwd, &left);
                    if (tilt < 40 || fwd < 0.2) return false;
                    for (int i = 0; i < 2; ++i) {
                      V3 h = c.r.rel(f, c.m.hand[i], c.m.head);
                      if (h[0] < 0.1 || h[2] > 0) return false;
                    }
                    return true;
                  });
    case 'I':
      return held(c, name, "both hands above the top of the head, within 0.25 m of each other sideways", 0.5, [&](int f) {
        double crown = c.r.crown(f)[2];
        V3 d = c.r.rel(f, c.m.hand[0], c.m.hand[1]);
        return c.r.pos(f, c.m.hand[0])[2] > crown && c.r.pos(f, c.m.hand[1])[2] > crown && std::abs(d[1]) <= 0.25;
      });
    case 'T':
      return t_pose(c, name);
    case 'Y':
    case 'X': {
      if (call.letter == 'X' && !has_all({c.m.foot[0], c.m.foot[1]})) return missing(name, "feet");
      std::string crit = "both hands above the top of the head - 0.1 m, each >= 0.3 m out to its side of the torso";
      if (call.letter == 'X') crit += ", feet >= 0.4 m apart sideways";
      return held(c, name, crit, 0.5, [&](int f) {
        double crown = c.r.crown(f)[2] - 0.1;
        if (c.r.pos(f, c.m.hand[0])[2] <= crown || c.r.pos(f, c.m.hand[1])[2] <= crown) return false;
        if (!hands_wide_at(c, f, 0.3, false)) return false;
        return call.letter == 'Y' || std::abs(c.r.rel(f, c.m.foot[0], c.m.foot[1])[1]) >= 0.4;
      });
    }
    default: {
      SkillCheck k{name};
      k.detail = std::string("no check for the letter '") + call.letter + "' (C, I, T, X, Y are checked)";
      return k;
    }
  }
}

SkillCheck at_mouth(const Ctx& c, const std::string& name, const std::vector<int>& s, double radius) {
  for (int i : s)
    if (!has_all({c.m.hand[i], c.m.head})) return missing(name, "hands or head");
  std::string who = s.size() == 2 ? "both hands" : std::string("the ") + kSide[s[0]] + " hand";
  double closest = 1e9;
  SkillCheck k = held(c, name, who + fmt(" within %.2f m of the mouth (front of the head)", radius), 1.0, [&](int f) {
    V3 mouth = c.r.mouth(f);
    double worst = 0;
    for (int i : s) worst = std::max(worst, detail::dist(c.r.pos(f, c.m.hand[i]), mouth));
    closest = std::min(closest, worst);
    return worst <= radius;
  });
  if (closest < 1e9) k.detail += fmt("; closest %.2f m", closest);
  return k;
}

}  // namespace

bool pose_check(const SkillCall& call, const Ctx& c, SkillCheck* out) {
  const std::string& s = call.skill;
  if (s == "raise_arms") *out = raise_arms(call, c);
  else if (s == "lower_arms") *out = lower_arms(call, c);
  else if (s == "arms_forward") *out = arms_forward(call, c);
  else if (s == "t_pose") *out = t_pose(c, "t_pose");
  else if (s == "bend") *out = bend(call, c);
  else if (s == "squat") *out = squat(c);
  else if (s == "kneel") *out = kneel(c);
  else if (s == "sit") *out = sit(c);
  else if (s == "lie") *out = lie(call, c);
  else if (s == "one_leg") *out = one_leg(call, c);
  else if (s == "lift_leg") *out = lift_leg(call, c);
  else if (s == "letter") *out = letter(call, c);
  else if (s == "instrument") *out = at_mouth(c, "instrument_at_mouth", {0, 1}, 0.2);
  else if (s == "sip") *out = at_mouth(c, "sip", {1}, 0.15);
  else return false;
  return true;
}

}  // namespace grove::eval
