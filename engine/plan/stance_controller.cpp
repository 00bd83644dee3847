#include "engine/plan/stance_controller.h"

#include <algorithm>
#include <array>
#include <cmath>

#include "engine/model/body_state.h"
#include "engine/plan/body_frames.h"

namespace grove::plan {

using namespace frames;

namespace {
constexpr int kLegJoints = BipedJoints::Leg::kPoseJoints;
}  // namespace

StanceParams stance_for(int support) {
  StanceParams p;
  p.support = support == 1 ? 1 : 0;
  p.free_hip = 0.171;
  p.free_knee = 1.337;
  p.free_out = 0.039;
  p.knee = 0.132;
  p.lean = 0.028;
  p.trunk = 0.074;
  p.lift = 0.696;
  p.shift = 1.282;
  p.foot_ahead = 0.042;
  p.ka = 3.399;
  p.kv = 0.639;
  p.ka_lateral = 2.708;
  p.kv_lateral = 1.682;
  p.ankle_limit = 0.101;
  p.ankle_limit_lateral = 0.126;
  p.torso_gain = 1.143;
  return p;
}

StanceParams knee_raise_for(int support) {
  StanceParams p;
  p.support = support == 1 ? 1 : 0;
  p.free_hip = 1.165;
  p.free_knee = 1.785;
  p.free_out = 0.023;
  p.knee = 0.082;
  p.lean = 0.106;
  p.trunk = 0.066;
  p.shift = 1.293;
  p.lift = 0.454;
  p.foot_ahead = -0.038;
  p.ka = 3.082;
  p.kv = 1.487;
  p.ka_lateral = 3.890;
  p.kv_lateral = 2.524;
  p.ankle_limit = 0.170;
  p.ankle_limit_lateral = 0.290;
  p.torso_gain = 0.901;
  return p;
}

StanceParams kick_for(int support) {
  // Every balance parameter its own (stance_controller.h): searched around the knee raise's with
  // the kick in it, so none is inherited from knee_raise_for.
  StanceParams p;
  p.support = support == 1 ? 1 : 0;
  p.knee = 0.064;
  p.lean = 0.089;
  p.trunk = 0.069;
  p.lift = 0.412;
  p.shift = 1.196;
  p.foot_ahead = -0.032;
  p.ka = 2.924;
  p.kv = 1.249;
  p.ka_lateral = 3.442;
  p.kv_lateral = 2.026;
  p.ankle_limit = 0.194;
  p.ankle_limit_lateral = 0.300;
  p.torso_gain = 0.967;
  p.kt = 2.535;
  p.kvt = 0.064;
  p.trunk_limit = 0.346;
  p.free_hip = 1.059;
  p.free_knee = 1.650;
  p.free_out = 0.025;
  p.kick_knee = 0.109;
  p.kick_delay = 0.813;
  p.kick_time = 0.592;
  p.kick_count = 1;
  return p;
}

StanceParams hop_for(int support) {
  StanceParams p = stance_for(support);
  p.knee = 0.035;
  p.lean = 0.016;
  p.trunk = 0.119;
  p.lift = 0.636;
  p.shift = 1.149;
  p.foot_ahead = 0.038;
  p.ka = 1.491;
  p.kv = 0.860;
  p.ka_lateral = 3.238;
  p.kv_lateral = 2.402;
  p.ankle_limit = 0.131;
  p.ankle_limit_lateral = 0.194;
  p.torso_gain = 2.919;
  p.kt = 2.401;
  p.kvt = 0.028;
  p.trunk_limit = 0.499;
  p.free_hip = 0.069;
  p.free_knee = 0.968;
  p.free_out = 0.069;
  p.hop_delay = 0.985;
  p.hop_period = 2.369;
  p.hop_crouch = 0.388;
  p.hop_dip = 0.106;
  p.hop_push = 0.171;
  p.hop_toe = 0.453;
  p.hop_land = 0.362;
  p.hop_settle = 0.646;
  p.hop_air = 0.128;
  p.hop_cd = 2.975;
  p.hop_cv = 0.274;
  p.hop_cd_lat = 1.571;
  p.hop_cv_lat = 1.154;
  p.hop_count = 1;
  return p;
}

StanceParams both_feet_for() {
  StanceParams p;
  p.support = 2;
  return p;
}

StanceParams squat_for() {
  StanceParams p = both_feet_for();
  p.knee = 1.558;
  p.lean = -0.023;
  p.trunk = 0.026;
  p.lift = 3.0;
  p.foot_ahead = -0.018;
  p.ka = 1.605;
  p.kv = 1.428;
  p.ankle_limit = 0.426;
  p.torso_gain = 0.719;
  p.kt = 7.85;
  p.kvt = 0.420;
  p.trunk_limit = 0.437;
  p.yaw_servo = false;
  return p;
}

StanceController::StanceController(const model::ModelSpec& spec, StanceParams params)
    : joints_(spec), owned_(joints_.owned), params_(params) {
  if (!params_.hold_trunk) {
    if (joints_.abdomen_x >= 0) owned_[static_cast<size_t>(joints_.abdomen_x)] = 0;
    if (joints_.abdomen_y >= 0) owned_[static_cast<size_t>(joints_.abdomen_y)] = 0;
  }
}

double StanceController::shift_at(double t) const {
  if (params_.support == 2) return 0.0;
  return params_.shift > 0 ? smooth_ramp((t - params_.start) / params_.shift) : (t >= params_.start ? 1.0 : 0.0);
}

double StanceController::lift_start() const {
  return params_.start + (params_.support == 2 ? 0.0 : params_.shift + params_.dwell);
}

double StanceController::free_knee_at(double t) const {
  const StanceParams& p = params_;
  if (p.kick_knee < 0.0 || p.kick_period <= 0.0) return p.free_knee;
  const double first = lift_start() + p.lift + p.kick_delay;
  if (t < first) return p.free_knee;
  if (p.kick_count > 0 && t - first >= p.kick_count * p.kick_period) return p.free_knee;
  const double phase = std::fmod(t - first, p.kick_period);
  return phase < p.kick_time ? p.kick_knee : p.free_knee;
}

StanceController::Hop StanceController::hop_at(double t) const {
  const StanceParams& p = params_;
  Hop h;
  if (p.hop_count <= 0 || p.support == 2 || p.hop_period <= 0.0) return h;
  const double first = lift_start() + p.lift + p.hop_delay;
  if (t < first || t - first >= p.hop_count * p.hop_period) return h;
  const double s = std::fmod(t - first, p.hop_period);
  const double knee = joints_.home[static_cast<size_t>(joints_.legs[p.support].knee)] + p.knee;
  if (s < p.hop_dip) {
    h.knee = p.hop_crouch * smooth_ramp(s / std::max(1e-6, p.hop_dip));
  } else if (s < p.hop_dip + p.hop_push) {
    h.knee = -knee;  // straight
    h.ankle = p.hop_toe;
  } else if (s < p.hop_dip + p.hop_push + p.hop_air) {
    h.knee = p.hop_land;
    h.air = true;
  } else if (s < p.hop_dip + p.hop_push + p.hop_air + p.hop_settle) {
    const double a = s - p.hop_dip - p.hop_push - p.hop_air;
    h.knee = p.hop_land * (1.0 - smooth_ramp(a / std::max(1e-6, p.hop_settle)));
  }
  return h;
}

double StanceController::ramp_at(double t) const {
  const double t0 = lift_start();
  return params_.lift > 0 ? smooth_ramp((t - t0) / params_.lift) : (t >= t0 ? 1.0 : 0.0);
}

void StanceController::leg_targets(const sim::World& world, std::vector<double>& u) const {
  if (!joints_.supported) return;
  const StanceParams& p = params_;
  const LegStep in = joints_.read_step(world, u, owned_);
  const double t = in.t;
  auto row = [&](int b) { return in.row(b); };
  auto joint = [&](int a) { return joints_.joint(in, a); };
  auto set = [&](int a, double v) { u[static_cast<size_t>(a)] = v; };

  const Mat3 rp = rotation(row(joints_.pelvis));
  const double pelvis_pitch = pitch_of(rp), pelvis_roll = roll_of(rp), pelvis_yaw = yaw_of(rp);
  const double heading = 0.0;  // the defined pose faces +x; a stance does not turn
  const frames::Com com = frames::centre_of_mass(in.bodies->data(), joints_.mass);

  // The balance point: the centre of the soles, moving onto the support foot's.
  const std::array<double, 2> centre[2] = {sole_centre(row(joints_.legs[0].foot), p.foot_ahead),
                                           sole_centre(row(joints_.legs[1].foot), p.foot_ahead)};
  const bool single = p.support == 0 || p.support == 1;
  const int support = single ? p.support : 0;
  const double w = shift_at(t), r = ramp_at(t);
  double target[2];
  for (int k = 0; k < 2; ++k) {
    const double both = 0.5 * (centre[0][k] + centre[1][k]);
    target[k] = single ? (1 - w) * both + w * centre[support][k] : both;
  }
  const double ch = std::cos(pelvis_yaw), sh = std::sin(pelvis_yaw);
  const double dxw = com.pos[0] - target[0], dyw = com.pos[1] - target[1];
  const Planar d = to_heading(ch, sh, dxw, dyw), vh = to_heading(ch, sh, com.vel[0], com.vel[1]);
  const double d_fwd = d.fwd, d_lat = d.lat, v_fwd = vh.fwd, v_lat = vh.lat;

  const double lim = single ? p.ankle_limit_lateral : 2.0 * p.ankle_limit_lateral;
  const double ankle_fwd = std::clamp(p.ka * d_fwd + p.kv * v_fwd, -p.ankle_limit, p.ankle_limit);
  const double ankle_lat = std::clamp(p.ka_lateral * d_lat + p.kv_lateral * v_lat, -lim, lim);
  // Sideways the ankles are position servos on the legs' tilt: with both feet down the legs and
  // the pelvis form a parallelogram, and a tilt of the shins puts the pelvis (and the CoM) where
  // the tilt says, without the overshoot of a torque balance on the 9 cm soles (it carried the
  // weight past the support foot). The tilt that puts the CoM over the balance point: its
  // offset from the feet's centre over the CoM's height above the ankles; the feedback corrects.
  double tilt = 0.0;
  if (single) {
    const double both = -sh * (0.5 * (centre[0][0] + centre[1][0])) + ch * (0.5 * (centre[0][1] + centre[1][1]));
    const double goal = -sh * target[0] + ch * target[1];
    const double h = std::max(0.3, com.pos[2] - row(joints_.legs[support].foot)[model::body_state::kPos + 2]);
    tilt = std::asin(std::clamp((goal - both) / h, -0.5, 0.5));
  }
  const double support_roll = roll_of(rotation(row(joints_.legs[support].thigh)));
  const Hop hop = hop_at(t);

  for (int i = 0; i < 2; ++i) {
    const BipedJoints::Leg& l = joints_.legs[i];
    const Mat3 rf = rotation(row(l.foot));
    // On the floor: the hip holds the pelvis (relative to the measured thigh, as the gait's
    // stance hip), the knee its bend, the ankle pushes the CoM over the balance point.
    const double stand[kLegJoints] = {joint(l.hip_y) + p.torso_gain * (pelvis_pitch - r * p.lean),
                             // Sideways on two feet the hips are position servos at the defined
                             // pose: the legs' splay is free under a torque on the pelvis's roll
                             // (both hips push alike), and the feet slid apart in a squat.
                             single ? joint(l.hip_x) + p.torso_gain * pelvis_roll
                                    : joints_.home[static_cast<size_t>(l.hip_x)],
                             single || p.yaw_servo ? wrap(yaw_of(rotation(row(l.thigh))) - heading)
                                                   : joints_.home[static_cast<size_t>(l.hip_z)],
                             joints_.home[static_cast<size_t>(l.knee)] + r * p.knee,
                             joint(l.ankle_y) - pitch_of(rf) + ankle_fwd,
                             p.lateral_position ? tilt - ankle_lat : joint(l.ankle_x) - roll_of(rf) - ankle_lat};
    const std::array<int, kLegJoints> act = l.pose_joints();
    if (!single || i == support) {
      for (int k = 0; k < kLegJoints; ++k) set(act[k], stand[k]);
      if (single) {  // a hop's crouch, push and landing
        set(l.knee, stand[3] + hop.knee);
        set(l.ankle_y, stand[4] + hop.ankle);
      }
      if (single && hop.air) {
        // Relative to the measured hip, so that the foot keeps moving until it is under the CoM
        // plus hop_cv / hop_cd of its velocity (Raibert's placement), then stays there
        // (hip_y < 0 swings the leg forward, hip_x > 0 to the left).
        set(l.hip_y, joint(l.hip_y) - (p.hop_cd * d_fwd + p.hop_cv * v_fwd));
        set(l.hip_x, joint(l.hip_x) + p.hop_cd_lat * d_lat + p.hop_cv_lat * v_lat);
        set(l.ankle_y, joint(l.ankle_y) - pitch_of(rf));
        set(l.ankle_x, joint(l.ankle_x) - roll_of(rf));
      }
      continue;
    }
    // The free leg blends from standing to the air by r (a leg that still bears weight must
    // not be driven like one in the air): in the air the thigh is at its world angle, the
    // knee bent, the foot level; sideways the thigh stays parallel to the support thigh plus a
    // splay (swung under the body it met the support foot and pushed the weight off it).
    const double out = (i == 0 ? 1.0 : -1.0) * p.free_out;
    const double air[kLegJoints] = {-p.free_hip - pelvis_pitch,
                           support_roll + out - pelvis_roll,
                           wrap(heading - pelvis_yaw),
                           free_knee_at(t),
                           joint(l.ankle_y) - pitch_of(rf),
                           joint(l.ankle_x) - roll_of(rf)};
    for (int k = 0; k < kLegJoints; ++k) set(act[k], (1.0 - r) * stand[k] + r * air[k]);
  }
  if (p.hold_trunk) {
    // torso pitch = pelvis pitch + abdomen_y
    const double hip_strategy = std::clamp(p.kt * d_fwd + p.kvt * v_fwd, -p.trunk_limit, p.trunk_limit);
    if (joints_.abdomen_y >= 0) set(joints_.abdomen_y, -pelvis_pitch + r * (p.trunk - hip_strategy));
    if (joints_.abdomen_x >= 0) set(joints_.abdomen_x, -pelvis_roll);
  }
  joints_.apply_corrections(owned_, *in.offset, u);
}

}  // namespace grove::plan
