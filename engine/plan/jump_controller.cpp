#include "engine/plan/jump_controller.h"

#include <algorithm>
#include <cmath>
#include <memory>

#include "engine/model/body_state.h"
#include "engine/plan/body_frames.h"
#include "engine/plan/stance_controller.h"

namespace grove::plan {

using namespace frames;

namespace {
constexpr int kLegJoints = 6;  // hip y, x, z, knee, ankle y, x
double smooth(double x) {
  x = std::clamp(x, 0.0, 1.0);
  return x * x * (3.0 - 2.0 * x);
}
}  // namespace

JumpParams jump_for(JumpKind kind) {
  JumpParams p;
  // A jump in place: one jump, then standing. From a random search of the controller alone
  // (2026-12-25, 120 samples of 11 parameters, two jumps 2 s apart, 10 s, arms at the defined
  // pose): 5 stood 10 s; this one has the balance point 0.1 m behind the soles' centre (at the
  // centre the take-off pitched the body forward and it fell on landing). Under MPC two jumps
  // fell on seed 1 at 5.8 s, one jump stood on seeds 1-4 (rise 0.09-0.10 m, drift 0.25-0.31 m).
  p.jumps = 1;
  p.period = 2.0;
  p.ahead = -0.1;
  p.crouch_lean = 0.131;
  p.crouch_knee = 0.572;
  p.land_knee = 0.671;
  p.air_cv = -0.127;
  p.push_ankle = 0.34;
  p.push_balance = false;
  p.air_knee = 0.168;
  p.ka = 2.11;
  p.kv = 0.349;
  p.drift_gain = 0.196;
  // Not used yet (plan_hints.cpp): with these the jump forward pitched over and the rope skips
  // fell by the second landing, the controller alone.
  if (kind == JumpKind::Forward) {
    p.push_lean = 0.5;
    p.air_thigh = 0.5;
    p.ahead = 0.05;
  } else if (kind == JumpKind::Rope) {
    p.period = 0.7;
    p.crouch = 0.25;
    p.push = 0.12;
    p.crouch_knee = 0.45;
    p.crouch_lean = 0.15;
    p.land_knee = 0.35;
  }
  return p;
}

JumpController::JumpController(const model::ModelSpec& spec, JumpParams params) : joints_(spec), params_(params) {
  if (!joints_.supported) return;
  // The feet's height at the defined pose: the reference of the flight test.
  const sim::World rest(std::make_shared<model::ModelSpec>(spec));
  const std::vector<float> s = rest.body_states();
  for (int i = 0; i < 2; ++i) {
    const size_t f = static_cast<size_t>(joints_.legs[i].foot);
    foot_rest_z_[i] = s[model::body_index(f, model::body_state::kPos + 2)];
    rest_centre_[0] += 0.5 * (s[model::body_index(f, model::body_state::kPos)] + params_.foot_ahead);
    rest_centre_[1] += 0.5 * s[model::body_index(f, model::body_state::kPos + 1)];
  }
}

JumpController::Phase JumpController::phase_at(double t, bool in_air) const {
  const JumpParams& p = params_;
  if (t < p.start) return Phase::Stand;
  const double n = std::floor((t - p.start) / p.period);
  if (p.jumps > 0 && n >= p.jumps) return in_air ? Phase::Flight : Phase::Landing;
  const double tau = t - p.start - n * p.period;
  if (tau < p.crouch) return Phase::Crouch;
  if (tau < p.crouch + p.push) return Phase::Push;
  return in_air ? Phase::Flight : Phase::Landing;
}

bool JumpController::airborne(const sim::World& world) const {
  const std::vector<float> s = world.body_states();
  for (int i = 0; i < 2; ++i)
    if (s[model::body_index(static_cast<size_t>(joints_.legs[i].foot), model::body_state::kPos + 2)] <
        foot_rest_z_[i] + params_.air_height)
      return false;
  return true;
}

void JumpController::leg_targets(const sim::World& world, std::vector<double>& u) const {
  if (!joints_.supported) return;
  const JumpParams& p = params_;
  thread_local std::vector<double> offset;
  thread_local std::vector<float> bs;
  joints_.corrections(u, joints_.owned, offset);
  const double t = world.time();
  bs.resize(joints_.mass.size() * model::kBodyStateWidth);
  world.body_states(bs.data());
  const std::vector<double> q = world.dof_positions();
  auto row = [&](int b) { return bs.data() + model::body_index(static_cast<size_t>(b)); };
  auto joint = [&](int a) { return q[static_cast<size_t>(joints_.dof[static_cast<size_t>(a)])]; };
  auto set = [&](int a, double v) { u[static_cast<size_t>(a)] = v; };

  bool in_air = true;
  for (int i = 0; i < 2; ++i)
    in_air = in_air && row(joints_.legs[i].foot)[model::body_state::kPos + 2] >= foot_rest_z_[i] + p.air_height;
  const Phase phase = phase_at(t, in_air);
  const double tau = t < p.start ? 0.0 : std::fmod(t - p.start, p.period);
  const bool last_done = p.jumps > 0 && t >= p.start + p.jumps * p.period;

  const Mat3 rp = rotation(row(joints_.pelvis));
  const double pelvis_pitch = pitch_of(rp), pelvis_roll = roll_of(rp), pelvis_yaw = yaw_of(rp);
  const frames::Com com = frames::centre_of_mass(bs.data(), joints_.mass);

  // Knee bend and pelvis lean of this phase (the hips and ankles follow from them).
  double knee = 0.0, lean = 0.0, ahead = 0.0;
  double toe = 0.0;  // plantarflexion push added to the ankles
  bool balance = true;
  switch (phase) {
    case Phase::Stand: break;
    case Phase::Crouch: {
      const double r = smooth(tau / p.crouch);
      knee = r * p.crouch_knee;
      lean = r * p.crouch_lean;
      ahead = r * p.ahead;
      break;
    }
    case Phase::Push: {
      const double s = (tau - p.crouch) / p.push;
      knee = p.push_knee;
      lean = p.push_lean;
      toe = p.push_ankle * smooth(2.0 * s);
      balance = p.push_balance;
      break;
    }
    case Phase::Flight:
      knee = p.air_knee;
      balance = false;
      break;
    case Phase::Landing: {
      const double since = last_done ? p.period : tau - p.crouch - p.push;
      const double rest = std::max(1e-3, p.period - p.crouch - p.push);
      knee = p.land_knee * (1.0 - smooth(since / rest));
      lean = p.crouch_lean * (1.0 - smooth(since / rest));
      break;
    }
  }

  // The balance point: the centre of the soles (plus `ahead`), in the heading frame.
  double cx = 0.0, cy = 0.0;
  for (int i = 0; i < 2; ++i) {
    const float* f = row(joints_.legs[i].foot);
    const Mat3 rf = rotation(f);
    cx += 0.5 * (f[model::body_state::kPos] + rf[0][0] * p.foot_ahead);
    cy += 0.5 * (f[model::body_state::kPos + 1] + rf[1][0] * p.foot_ahead);
  }
  const double ch = std::cos(pelvis_yaw), sh = std::sin(pelvis_yaw);
  const double dxw = com.pos[0] - cx, dyw = com.pos[1] - cy;
  // A jump in place steers back toward where it started: the balance point of the crouch
  // moves toward the start by drift_gain x the drift (world frame; the defined pose faces +x).
  const double back_x = p.drift_gain * (rest_centre_[0] - cx), back_y = p.drift_gain * (rest_centre_[1] - cy);
  const double crouching = phase == Phase::Crouch ? smooth(tau / p.crouch) : 0.0;
  const double d_fwd = ch * dxw + sh * dyw - ahead - crouching * (ch * back_x + sh * back_y);
  const double d_lat = -sh * dxw + ch * dyw - crouching * (-sh * back_x + ch * back_y);
  const double v_fwd = ch * com.vel[0] + sh * com.vel[1], v_lat = -sh * com.vel[0] + ch * com.vel[1];
  // After the last jump the body stands: the stance controller's standing gains (the jump's
  // own, tuned for landings, let it tip over backward 2 s after the last one under MPC).
  const StanceParams standing;
  const double ka = last_done ? standing.ka : p.ka, kv = last_done ? standing.kv : p.kv;
  const double ankle_fwd = balance ? std::clamp(ka * d_fwd + kv * v_fwd, -p.ankle_limit, p.ankle_limit) : 0.0;
  const double ankle_lat =
      balance ? std::clamp(p.ka_lateral * d_lat + p.kv_lateral * v_lat, -p.ankle_limit, p.ankle_limit) : 0.0;

  for (int i = 0; i < 2; ++i) {
    const BipedJoints::Leg& l = joints_.legs[i];
    const Mat3 rf = rotation(row(l.foot));
    const int act[kLegJoints] = {l.hip_y, l.hip_x, l.hip_z, l.knee, l.ankle_y, l.ankle_x};
    double v[kLegJoints];
    if (phase == Phase::Flight) {
      // In the air: the thighs at their world angle, the feet level for a flat landing.
      // (Half the knee's bend forward puts the foot under the hip.)
      v[0] = -(0.5 * p.air_knee + p.air_thigh + p.air_cv * v_fwd) - pelvis_pitch;
      v[4] = joint(l.ankle_y) - pitch_of(rf);
    } else if (phase == Phase::Push && p.push_absolute) {
      // The push: every joint toward the straight leg at once (saturating servos), so the
      // extension goes up along the leg instead of pivoting the body over the ankles.
      v[0] = p.push_lean - pelvis_pitch;  // the thigh's world pitch (+ = the foot behind: forward)
      v[4] = joints_.home[static_cast<size_t>(l.ankle_y)] + toe + ankle_fwd;
    } else {
      // On the floor: the hips hold the pelvis at the lean relative to the measured thigh (the
      // stance controller's torso control), the ankles the balance (or the toe push).
      v[0] = joint(l.hip_y) + p.torso_gain * (pelvis_pitch - lean);
      v[4] = joint(l.ankle_y) - pitch_of(rf) + ankle_fwd + toe;
    }
    v[1] = phase == Phase::Flight ? joints_.home[static_cast<size_t>(l.hip_x)] + p.air_cv_lateral * v_lat - pelvis_roll
                                  : joints_.home[static_cast<size_t>(l.hip_x)];
    v[2] = wrap(yaw_of(rotation(row(l.thigh))) - 0.0);
    v[3] = joints_.home[static_cast<size_t>(l.knee)] + knee;
    v[5] = joint(l.ankle_x) - roll_of(rf) - ankle_lat;
    for (int k = 0; k < kLegJoints; ++k) set(act[k], v[k]);
  }
  // The trunk upright in the world (torso pitch = pelvis pitch + abdomen_y).
  if (joints_.abdomen_y >= 0) set(joints_.abdomen_y, -pelvis_pitch);
  if (joints_.abdomen_x >= 0) set(joints_.abdomen_x, -pelvis_roll);
  joints_.apply_corrections(joints_.owned, offset, u);
}

}  // namespace grove::plan
