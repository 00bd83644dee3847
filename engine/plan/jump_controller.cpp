#include "engine/plan/jump_controller.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <memory>

#include "engine/model/body_state.h"
#include "engine/plan/body_frames.h"
#include "engine/plan/stance_controller.h"

namespace grove::plan {

using namespace frames;

namespace {
constexpr int kLegJoints = BipedJoints::Leg::kPoseJoints;
// After the last jump the body stands with the stance controller's standing ankle gains (the
// jump's own come from the search of its landings).
const StanceParams kStanding;
}  // namespace

JumpParams rope_skips() {
  // A random search of the controller alone (2026-12-25, 3000 samples of thirteen parameters, five
  // jumps 0.8-1.8 s apart, 10 s, arms at the defined pose: 437 stood with >= 3 jumps), each
  // survivor scored on 24 runs with every parameter changed by up to 5% and the arms at random
  // poses. This one: 24 of 24 stood with >= 3 jumps and <= 0.4 m drift; 21 of 24 made >= 5 of 6
  // jumps with the pelvis >= 0.05 m up and drifted <= 0.3 m. Under MPC (the gallery's project,
  // arms bounded to 1 rad/s, plan_hints.cpp) seeds 1-6 made 6 skips of 0.05-0.09 m and drifted
  // 0.11-0.31 m; unbounded, the arms' motion threw the skips off (6 of 32 runs of seven
  // candidates passed, seeds 1-3); a locally refined candidate that scored 24 of 24 alone passed
  // 5 of 6 seeds under MPC.
  JumpParams p;
  p.jumps = 6;
  p.period = 0.874;
  p.crouch = 0.117;
  p.push = 0.149;
  p.crouch_knee = 0.382;
  p.crouch_lean = 0.073;
  p.push_ankle = 0.283;
  p.ahead = -0.025;
  p.drift_gain = 0.332;
  p.air_knee = 0.100;
  p.air_cv = -0.181;
  p.land_knee = 0.368;
  p.ka = 2.731;
  p.kv = 0.223;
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

bool JumpController::feet_off(const float* states) const {
  for (int i = 0; i < 2; ++i)
    if (states[model::body_index(static_cast<size_t>(joints_.legs[i].foot), model::body_state::kPos + 2)] <
        foot_rest_z_[i] + params_.air_height)
      return false;
  return true;
}

bool JumpController::airborne(const sim::World& world) const { return feet_off(world.body_states().data()); }

void JumpController::leg_targets(const sim::World& world, std::vector<double>& u) const {
  if (!joints_.supported) return;
  const JumpParams& p = params_;
  const LegStep in = joints_.read_step(world, u, joints_.owned);
  const double t = in.t;
  auto row = [&](int b) { return in.row(b); };
  auto joint = [&](int a) { return joints_.joint(in, a); };
  auto set = [&](int a, double v) { u[static_cast<size_t>(a)] = v; };

  const Phase phase = phase_at(t, feet_off(in.bodies->data()));
  const double tau = t < p.start ? 0.0 : std::fmod(t - p.start, p.period);
  const bool last_done = p.jumps > 0 && t >= p.start + p.jumps * p.period;
  const bool last_jump = p.jumps > 0 && t >= p.start + (p.jumps - 1) * p.period;
  const bool last_flight = last_jump && phase == Phase::Flight;

  const Mat3 rp = rotation(row(joints_.pelvis));
  const double pelvis_pitch = pitch_of(rp), pelvis_roll = roll_of(rp), pelvis_yaw = yaw_of(rp);
  const frames::Com com = frames::centre_of_mass(in.bodies->data(), joints_.mass);

  // Knee bend and pelvis lean of this phase (the hips and ankles follow from them).
  double knee = 0.0, lean = 0.0, ahead = 0.0;
  double toe = 0.0;  // plantarflexion push added to the ankles
  bool balance = true;
  switch (phase) {
    case Phase::Stand: break;
    case Phase::Crouch: {
      const double r = smooth_ramp(tau / p.crouch);
      knee = r * p.crouch_knee;
      lean = r * p.crouch_lean;
      ahead = r * p.ahead;
      break;
    }
    case Phase::Push:
      knee = p.push_knee;
      toe = p.push_ankle * smooth_ramp(2.0 * ((tau - p.crouch) / p.push));
      balance = false;  // the toe push instead
      break;
    case Phase::Flight:
      knee = p.air_knee;
      balance = false;
      break;
    case Phase::Landing: {
      const double since = last_done ? p.period : tau - p.crouch - p.push;
      const double rest = std::max(1e-3, p.period - p.crouch - p.push);
      knee = p.land_knee * (1.0 - smooth_ramp(since / rest));
      lean = p.crouch_lean * (1.0 - smooth_ramp(since / rest));
      break;
    }
  }

  // The balance point: the centre of the soles (plus `ahead`), in the heading frame.
  double cx = 0.0, cy = 0.0;
  for (int i = 0; i < 2; ++i) {
    const std::array<double, 2> c = sole_centre(row(joints_.legs[i].foot), p.foot_ahead);
    cx += 0.5 * c[0];
    cy += 0.5 * c[1];
  }
  const double ch = std::cos(pelvis_yaw), sh = std::sin(pelvis_yaw);
  // A jump in place steers back toward where it started: the balance point of the crouch
  // moves toward the start by drift_gain x the drift (world frame; the defined pose faces +x).
  const Planar d = to_heading(ch, sh, com.pos[0] - cx, com.pos[1] - cy);
  const Planar back = to_heading(ch, sh, p.drift_gain * (rest_centre_[0] - cx), p.drift_gain * (rest_centre_[1] - cy));
  const Planar vh = to_heading(ch, sh, com.vel[0], com.vel[1]);
  const double crouching = phase == Phase::Crouch ? smooth_ramp(tau / p.crouch) : 0.0;
  const double d_fwd = d.fwd - ahead - crouching * back.fwd, d_lat = d.lat - crouching * back.lat;
  const double ka = last_done ? kStanding.ka : p.ka, kv = last_done ? kStanding.kv : p.kv;
  const double ankle_fwd = balance ? std::clamp(ka * d_fwd + kv * vh.fwd, -p.ankle_limit, p.ankle_limit) : 0.0;
  const double ankle_lat =
      balance ? std::clamp(p.ka_lateral * d_lat + p.kv_lateral * vh.lat, -p.ankle_limit, p.ankle_limit) : 0.0;

  for (int i = 0; i < 2; ++i) {
    const BipedJoints::Leg& l = joints_.legs[i];
    const Mat3 rf = rotation(row(l.foot));
    const std::array<int, kLegJoints> act = l.pose_joints();
    double v[kLegJoints];
    // (+x rotation moves the left foot out, the right foot in.)
    const double splay = (last_flight || last_done || (phase == Phase::Landing && last_jump)) ? p.land_splay : 0.0;
    v[1] = joints_.home[static_cast<size_t>(l.hip_x)] + (i == 0 ? splay : -splay);
    if (phase == Phase::Flight) {
      // In the air: the thighs forward by half the knee's bend (the foot under the hip) plus the
      // foot placement, the feet level for a flat landing.
      v[0] = -(0.5 * p.air_knee + p.air_cv * vh.fwd) - pelvis_pitch;
      v[1] -= pelvis_roll;
      v[4] = joint(l.ankle_y) - pitch_of(rf);
    } else if (phase == Phase::Push) {
      // The push: the thighs vertical in the world, the knees straight, the toes pointed, every
      // servo saturating, so the extension goes up along the leg.
      v[0] = -pelvis_pitch;
      v[4] = joints_.home[static_cast<size_t>(l.ankle_y)] + toe;
    } else {
      // On the floor: the hips hold the pelvis at the lean relative to the measured thigh (the
      // stance controller's torso control), the ankles the balance.
      v[0] = joint(l.hip_y) + p.torso_gain * (pelvis_pitch - lean);
      v[4] = joint(l.ankle_y) - pitch_of(rf) + ankle_fwd;
    }
    v[2] = wrap(yaw_of(rotation(row(l.thigh))));
    v[3] = joints_.home[static_cast<size_t>(l.knee)] + knee;
    v[5] = joint(l.ankle_x) - roll_of(rf) - ankle_lat;
    for (int k = 0; k < kLegJoints; ++k) set(act[k], v[k]);
  }
  // The trunk upright in the world (torso pitch = pelvis pitch + abdomen_y).
  if (joints_.abdomen_y >= 0) set(joints_.abdomen_y, -pelvis_pitch);
  if (joints_.abdomen_x >= 0) set(joints_.abdomen_x, -pelvis_roll);
  joints_.apply_corrections(joints_.owned, *in.offset, u);
}

}  // namespace grove::plan
