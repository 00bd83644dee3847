#include "engine/env/walk_checks.h"

#include <cmath>
#include <cstdio>

namespace grove::env {

namespace {

constexpr double kDeg = 180.0 / 3.14159265358979323846;

bool all_finite(const std::vector<float>& v) {
  for (float x : v)
    if (!std::isfinite(x)) return false;
  return true;
}

std::string fmt(const char* f, double a, double b = 0, double c = 0, double d = 0) {
  char buf[256];
  std::snprintf(buf, sizeof buf, f, a, b, c, d);
  return buf;
}

}  // namespace

std::string walk_mapping_report(const WalkEnv& env) {
  std::string out = "joint map (pose index -> model joint), action bounds and PD:\n";
  for (const WalkJoint& w : env.joints()) {
    char buf[256];
    std::snprintf(buf, sizeof buf, "  t=%2d  %-22s  [%7.1f, %7.1f] deg%s  dmax %.2f rad  kp %g kd %g  |tau| <= %g N m\n",
                  w.t, w.name.c_str(), w.lo * kDeg, w.hi * kDeg, w.limited ? "" : " (no limits: default)", w.dmax, w.kp,
                  w.kd, w.max_torque);
    out += buf;
  }
  std::string feet;
  for (int b : env.foot_bodies()) feet += (feet.empty() ? "" : ", ") + env.world().spec().bodies[b].name;
  out += "  foot links (contact info): " + (feet.empty() ? std::string("none") : feet) + "\n";
  out += "  obs dim " + std::to_string(env.obs_dim()) + " (2n + 9), act dim " + std::to_string(env.act_dim()) +
         ", substeps " + std::to_string(env.config().substeps) + ", max steps " +
         std::to_string(env.config().max_steps) + "\n";
  return out;
}

std::string walk_reset_report(const WalkEnv& env, const WalkReset& r) {
  std::string out = r.pose_index < 0 ? std::string("start: neutral pose (all mapped joints 0)\n")
                                     : "start: library pose " + std::to_string(r.pose_index) + " (" + r.source + ")\n";
  if (r.pose_index >= 0)
    for (size_t t = 0; t < r.raw.size(); ++t) {
      char buf[200];
      std::snprintf(buf, sizeof buf, "  %-22s raw %7.1f deg -> applied %7.1f deg%s\n", env.joints()[t].name.c_str(),
                    r.raw[t] * kDeg, r.applied[t] * kDeg, r.clamped[t] ? "  (clamped to the limits)" : "");
      out += buf;
    }
  out += fmt("  root placed at %.3f m (lowest point %.0f mm above the floor)\n", r.root_height,
             env.config().ground_clearance * 1000);
  return out;
}

WalkStartReport run_walk_checks(WalkEnv& env, int pose_index, const WalkCheckOptions& o) {
  WalkStartReport rep;
  rep.pose_index = pose_index;
  const std::vector<float> zero(env.act_dim(), 0.0f);

  // 1. One zero-action step.
  {
    std::vector<float> obs = env.reset_to_pose(pose_index, 1);
    rep.reset = env.last_reset();
    StepResult r = env.step(zero);
    WalkCheck c{"zero_step", false, ""};
    const bool finite = all_finite(obs) && all_finite(r.obs) && std::isfinite(r.reward);
    const int count = env.last_info().step_count;
    c.pass = finite && count == 1 && (int)r.obs.size() == env.obs_dim();
    c.detail = std::string(finite ? "obs and reward finite" : "NON-FINITE obs or reward") + fmt(", reward %.3f", r.reward) +
               ", step_count " + std::to_string(count) + ", obs dim " + std::to_string(r.obs.size());
    rep.checks.push_back(c);
  }
  // 2. Hold the pose with zero actions.
  {
    env.reset_to_pose(pose_index, 1);
    const int nb = env.world().body_count();
    rep.hold_states = env.world().body_states();
    rep.hold_frames = 1;
    WalkCheck c{"hold", true, ""};
    double min_h = 1e9;
    int k = 0;
    for (; k < o.hold_steps; ++k) {
      StepResult r = env.step(zero);
      std::vector<float> s = env.world().body_states();
      rep.hold_states.insert(rep.hold_states.end(), s.begin(), s.begin() + (size_t)nb * model::kBodyStateWidth);
      ++rep.hold_frames;
      min_h = std::min(min_h, (double)env.last_info().base_height);
      if (r.terminated) {
        c.pass = false;
        c.detail = "terminated at step " + std::to_string(k + 1) + " (" + env.last_info().termination + fmt(", base %.2f m)", env.last_info().base_height);
        break;
      }
    }
    if (c.pass)
      c.detail = "stable for " + std::to_string(o.hold_steps) + " steps" +
                 fmt(" (base height min %.3f m, final roll %.1f pitch %.1f deg)", min_h, env.last_info().roll * kDeg,
                     env.last_info().pitch * kDeg);
    rep.checks.push_back(c);
  }
  // 3. Single-joint actuation.
  if (o.joints)
    for (int t = 0; t < env.act_dim(); ++t) {
      env.reset_to_pose(pose_index, 1);
      const WalkJoint& w = env.joints()[t];
      const int dof = w.dof;
      const double q0 = env.world().dof_positions()[dof];
      std::vector<float> a(env.act_dim(), 0.0f);
      a[t] = 1.0f;
      const double target = env.targets(a)[t];
      bool fell = false;
      std::string why;
      for (int k = 0; k < o.actuation_steps; ++k) {
        StepResult r = env.step(a);
        if (r.terminated) {
          fell = true;
          why = env.last_info().termination + " at step " + std::to_string(k + 1);
          break;
        }
      }
      const double q1 = env.world().dof_positions()[dof];
      const double want = target - q0;
      WalkCheck c{"joint " + w.name, false, ""};
      if (std::fabs(want) < 1e-3) {
        c.pass = true;  // at its upper limit already: +1 cannot move it
        c.detail = "at its upper limit (no offset to command)";
      } else {
        const double moved = (q1 - q0) / want;  // share of the commanded offset, signed
        c.pass = moved >= 0.25;
        c.detail = fmt("+1 for %.0f steps: %+.1f -> %+.1f deg (target %+.1f", o.actuation_steps, q0 * kDeg, q1 * kDeg,
                       target * kDeg) +
                   fmt(", %.0f%% of the offset)", 100 * moved);
      }
      c.detail += fell ? "; the character FELL (" + why + ")" : "; stays up";
      rep.checks.push_back(c);
    }
  return rep;
}

}  // namespace grove::env
