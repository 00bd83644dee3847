// Checks of the body-part family ("hands on the hips", "touch your toes", "knee to the
// chest": reward/author/body_targets.h), bent knees and elbows, and standing still.
#include <algorithm>
#include <cmath>

#include "engine/eval/check_util.h"
#include "engine/reward/author/body_targets.h"
#include "engine/reward/author/offline_vocabulary.h"

namespace grove::eval {

namespace {

using detail::Ctx;
using detail::fmt;
using detail::held;
using detail::missing;
using reward::offline::SkillCall;

const char* kSide[2] = {"left", "right"};

// The point of a target body a part goes to, in the target's heading-frame offsets (the
// top of the head, the front of the chest, the outside of the hip, the front of the knee,
// the toes), as the offline author's body-part terms define it.
V3 target_point(const Ctx& c, int f, int target, const std::string& name, const std::string& part, const std::string& rel) {
  std::string base = name;
  if (base.rfind("left_", 0) == 0) base = base.substr(5);
  else if (base.rfind("right_", 0) == 0) base = base.substr(6);
  const double out_y = name.rfind("left_", 0) == 0 ? 1.0 : -1.0;
  double ox = 0, oy = 0, oz = 0;
  if (base == "head") oz = rel == "on" ? 0.12 : 0.0;
  else if (base == "upper_arm") oz = 0.05;
  else if (base == "torso" && part.find("shin") != std::string::npos) ox = 0.25, oz = -0.15;
  else if (base == "torso") ox = rel == "behind" ? -0.15 : 0.12, oz = 0.1;
  else if (base == "pelvis") ox = 0.12, oz = 0.05;
  else if (base == "thigh") oy = 0.08 * out_y, oz = 0.1;
  else if (base == "shin") ox = 0.06;
  else if (base == "foot") ox = 0.1;
  if (rel == "in_front" || rel == "behind") ox = 0;
  const double h = c.r.heading(f), ch = std::cos(h), sh = std::sin(h);
  V3 p = c.r.pos(f, target);
  return {p[0] + ch * ox - sh * oy, p[1] + sh * ox + ch * oy, p[2] + oz};
}

// Where a part touches things: the centre of its largest probe sphere (the palm of a hand,
// the head ball), else its origin.
V3 contact_point(const Ctx& c, int f, int b) {
  const GroundProbe* best = nullptr;
  for (const GroundProbe& p : c.m.probes[size_t(b)])
    if (p.radius > 0 && (!best || p.radius > best->radius)) best = &p;
  return best ? c.r.point(f, b, best->local) : c.r.pos(f, b);
}

std::string words(std::string s) {
  std::replace(s.begin(), s.end(), '_', ' ');
  return s;
}

SkillCheck part_target(const SkillCall& call, const Ctx& c) {
  const auto pairs = reward::offline::target_pairs(call);
  const std::string rel = call.spatial.empty() ? "on" : call.spatial;
  std::string name = call.part.empty() ? "part_target" : call.part + "_" + rel + "_" + call.target;
  if (pairs.empty()) {
    SkillCheck k{name};
    k.detail = "the call names no (part, target) pair";
    return k;
  }
  struct Pair {
    int part, target;
    std::string pname, tname;
  };
  std::vector<Pair> ps;
  for (const auto& [p, t] : pairs) {
    int pi = reward::offline::resolve_part(c.m.info, p);
    int ti = t == "ground" ? -2 : reward::offline::resolve_part(c.m.info, t);
    if (pi < 0 || ti == -1) return missing(name, p + " or " + t);
    ps.push_back({pi, ti, p, t});
  }
  const bool small = call.part == "hand";
  const double tol = small ? 0.12 : 0.18;
  std::string crit;
  for (const auto& p : ps) {
    if (!crit.empty()) crit += " and ";
    if (p.target == -2) crit += "the " + words(p.pname) + fmt(" touching the floor (within %.2f m)", c.m.contact_tolerance + 0.03);
    else if (rel == "on") crit += "the " + words(p.pname) + fmt(" within %.2f m of the ", tol) + words(p.tname);
    else if (rel == "above") crit += "the " + words(p.pname) + " >= 0.05 m above the " + words(p.tname) + ", within 0.25 m sideways";
    else if (rel == "below") crit += "the " + words(p.pname) + " >= 0.05 m below the " + words(p.tname) + ", within 0.3 m sideways";
    else if (rel == "in_front") crit += "the " + words(p.pname) + " >= 0.15 m in front of the " + words(p.tname) + ", within 0.2 m of its height";
    else crit += "the " + words(p.pname) + " >= 0.05 m behind the " + words(p.tname);
  }
  double closest = 1e9;
  SkillCheck k = held(c, name, crit, call.duration > 0 ? call.duration : 1.0, [&](int f) {
    double worst = 0;
    bool ok = true;
    for (const auto& p : ps) {
      V3 a = contact_point(c, f, p.part);
      if (p.target == -2) {
        double lo = c.r.lowest(f, p.part);
        worst = std::max(worst, lo);
        ok = ok && lo <= c.m.contact_tolerance + 0.03;
        continue;
      }
      V3 t = target_point(c, f, p.target, p.tname, p.pname, rel);
      V3 d = c.r.to_heading(f, {a[0] - t[0], a[1] - t[1], a[2] - t[2]});
      double horiz = std::hypot(d[0], d[1]);
      if (rel == "on") {
        double dist = detail::dist(a, t);
        worst = std::max(worst, dist);
        ok = ok && dist <= tol;
      } else if (rel == "above") ok = ok && d[2] >= 0.05 && horiz <= 0.25;
      else if (rel == "below") ok = ok && d[2] <= -0.05 && horiz <= 0.3;
      else if (rel == "in_front") ok = ok && d[0] >= 0.15 && std::abs(d[2]) <= 0.2;
      else ok = ok && d[0] <= -0.05;
    }
    if (rel == "on" || ps.front().target == -2) closest = std::min(closest, worst);
    return ok;
  });
  if (closest < 1e9) k.detail += fmt("; closest %.2f m", closest);
  return k;
}

// Angle (degrees) between the segments a -> b and b -> d: 0 when straight.
double bend_angle(const Ctx& c, int f, int a, int b, int d) {
  V3 pa = c.r.pos(f, a), pb = c.r.pos(f, b), pd = c.r.pos(f, d);
  V3 u{pb[0] - pa[0], pb[1] - pa[1], pb[2] - pa[2]}, v{pd[0] - pb[0], pd[1] - pb[1], pd[2] - pb[2]};
  double nu = std::sqrt(u[0] * u[0] + u[1] * u[1] + u[2] * u[2]), nv = std::sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]);
  if (nu < 1e-9 || nv < 1e-9) return 0.0;
  double cs = (u[0] * v[0] + u[1] * v[1] + u[2] * v[2]) / (nu * nv);
  return std::acos(std::clamp(cs, -1.0, 1.0)) * 180.0 / detail::kPi;
}

SkillCheck bend_joint(const SkillCall& call, const Ctx& c, bool knee) {
  const auto s = detail::sides_of(call.side);
  const std::string joint = knee ? "knee" : "elbow";
  const std::string name = "bend_" + (s.size() == 2 ? std::string("both_") : std::string(kSide[s[0]]) + "_") + joint;
  for (int i : s) {
    int a = knee ? c.m.thigh[i] : c.m.upper_arm[i], b = knee ? c.m.shin[i] : c.m.lower_arm[i];
    int d = knee ? c.m.foot[i] : c.m.hand[i];
    if (a < 0 || b < 0 || d < 0) return missing(name, knee ? "thigh, shin or foot" : "upper arm, lower arm or hand");
  }
  return held(c, name, (s.size() == 2 ? "both " + joint + "s" : std::string("the ") + kSide[s[0]] + " " + joint) +
                           " bent >= 45 deg",
              call.duration > 0 ? call.duration : 1.0, [&](int f) {
                for (int i : s) {
                  int a = knee ? c.m.thigh[i] : c.m.upper_arm[i], b = knee ? c.m.shin[i] : c.m.lower_arm[i];
                  int d = knee ? c.m.foot[i] : c.m.hand[i];
                  if (bend_angle(c, f, a, b, d) < 45.0) return false;
                }
                return true;
              });
}

SkillCheck stand_still(const SkillCall& call, const Ctx& c) {
  if (c.m.pelvis < 0) return missing("stand_still", "pelvis");
  // Mean speed of every body origin over consecutive up frames.
  double sum = 0;
  long n = 0;
  for (int f = 1; f < c.r.frames(); ++f) {
    if (!c.is_up(f) || !c.is_up(f - 1)) continue;
    for (int b = 0; b < c.r.view().bodies; ++b) {
      sum += detail::dist(c.r.pos(f, b), c.r.pos(f - 1, b)) / c.r.dt();
      ++n;
    }
  }
  SkillCheck k{"stand_still"};
  double up_s = c.up_count() * c.r.dt();
  double need = call.duration > 0 ? call.duration : 1.0;
  k.value = n ? sum / n : 0.0;
  k.passed = n > 0 && k.value <= 0.1 && up_s + 1e-9 >= need;
  k.detail = fmt("mean speed of the body parts <= 0.10 m/s: %.2f m/s, up for >= %.1f s", k.value, need) + detail::up_note(c);
  return k;
}

}  // namespace

bool part_check(const SkillCall& call, const Ctx& c, SkillCheck* out) {
  const std::string& s = call.skill;
  if (s == "part_target" || s == "part_target_low") *out = part_target(call, c);
  else if (s == "bend_knee") *out = bend_joint(call, c, true);
  else if (s == "bend_elbow") *out = bend_joint(call, c, false);
  else if (s == "stand_still") *out = stand_still(call, c);
  else return false;
  return true;
}

}  // namespace grove::eval
