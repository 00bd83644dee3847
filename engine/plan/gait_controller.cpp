#include "engine/plan/gait_controller.h"

#include <algorithm>
#include <array>
#include <cmath>

#include "engine/model/body_state.h"
#include "engine/plan/body_frames.h"

namespace grove::plan {

using namespace frames;

namespace {
constexpr double kPi = 3.14159265358979323846;
}  // namespace

GaitController::GaitController(const model::ModelSpec& spec, GaitParams params) : joints_(spec), params_(params) {}

int GaitController::stance_at(double t) const {
  const double n = std::floor((t - params_.start) / params_.period);
  return static_cast<int>(std::fmod(std::fmod(n, 2.0) + 2.0, 2.0));
}

double GaitController::heading_at(double t) const {
  const double turned = params_.heading_rate * std::max(0.0, t - params_.start);
  if (params_.turn == 0.0) return params_.heading + turned;
  return params_.heading + std::copysign(std::min(std::abs(turned), std::abs(params_.turn)), params_.turn);
}

GaitParams gait_for(double forward, double lateral, double turn, bool narrow) {
  GaitParams p;  // the forward walk (~0.9 m/s)
  if (lateral != 0.0 && forward == 0.0) {
    // Walking sideways: a random search of the gait alone toward 0.7 m/s to the left (2026-12-25,
    // 40000 samples of fourteen parameters and the swing compensation, 20 s walks, assist off:
    // two moved >= 0.45 m/s sideways within 15 deg), then a local search scoring each candidate
    // on 16 walks with every parameter changed by up to 5%. This one: thirteen to fifteen of 16
    // walked left at 0.55 m/s; mirrored (to the right) 8 of 16. Under MPC the planner's
    // corrections of the legs (0.25 of its noise) and its unbounded arms threw it over (2 of 4
    // runs stood); without corrections and with the arms bounded to 1 rad/s (plan_hints.cpp)
    // seeds 1-6 walked left and right at 0.53-0.60 m/s, upright, at most 15 deg off sideways.
    const double side = lateral > 0.0 ? 1.0 : -1.0;
    p.period = 0.341;
    p.swing_hip = 0.376;
    p.swing_knee = 0.624;
    p.stance_knee = 0.171;
    p.lean = 0.209;
    p.torso_gain = 0.505;
    p.swing_compensation = true;
    p.cd = 0.420;
    p.cv = 0.148;
    p.speed = 0.0;
    p.lateral_speed = side * 0.700;
    p.cd_lateral = 0.346;
    p.cv_lateral = 0.188;
    p.step_width = 0.098;
    p.lateral_lean = side * 0.082;
    p.correction_noise = 0.0;
    return p;
  }
  if (forward < 0.0) {
    // Walking backward: a random search of the gait alone toward -0.5 m/s (2026-12-25, 2000
    // samples of thirteen parameters, 20 s walks, assist off: 72 walked). This one walks at
    // -0.47 m/s; 32 of 32 walks with every parameter changed by up to 5% stayed up
    // (-0.36..-0.58 m/s). Asked for -0.75 m/s, 8 of 16 fell: the speed is bounded.
    p.period = 0.251;
    p.swing_hip = 0.261;
    p.swing_knee = 0.495;
    p.stance_knee = 0.186;
    p.lean = -0.151;
    p.torso_gain = 0.886;
    p.cd = 0.412;
    p.cv = 0.219;
    p.cd_lateral = 0.172;
    p.cv_lateral = 0.277;
    p.step_width = 0.123;
    p.speed = std::max(forward, -kGaitMaxBackwardSpeed);
  }
  p.turn = turn;
  p.heading_rate = turn != 0.0 ? std::copysign(1.0, turn) : 0.0;
  // The catwalk (2026-12-25): the swing foot goes around the stance foot (circumduction, out at
  // mid-swing) and is aimed across the line (step_width < 0; it lands beside the stance foot),
  // with short quick steps. A straight swing narrower than 0.03 rad fell within 3.3 s (the swing
  // foot meets the stance foot); this one, from a local search that scored each candidate on 8-10
  // walks with every parameter changed by up to 5% and the arms swinging, walked 10 s at 0.5-0.85
  // m/s with the feet 0.10 m apart on average in 7 of 8 such walks, and under the planner (grove
  // run, seeds 1-3) at 0.83-0.91 m/s, 0.10-0.11 m apart. Without the circumduction it falls within
  // 1.6 s. Closer is humanoid15's shins (0.05 m radius) and soles (0.09 m wide) side by side: the
  // feet would have to cross in front of each other, which no search found.
  if (narrow && lateral == 0.0 && forward >= 0.0) {
    p.period = 0.200;
    p.swing_hip = 0.305;
    p.swing_knee = 0.459;
    p.stance_knee = 0.229;
    p.lean = 0.074;
    p.torso_gain = 1.223;
    p.cd = 0.367;
    p.cv = 0.126;
    p.speed = 0.0;
    p.cd_lateral = 0.485;
    p.cv_lateral = 0.500;
    p.step_width = -0.118;
    p.circumduction = 0.109;
    p.circumduction_end = 1.182;
  } else if (narrow) {
    p.step_width = 0.03;
  }
  return p;
}

void GaitController::leg_targets(const sim::World& world, std::vector<double>& u) const {
  if (!joints_.supported) return;
  const std::vector<char>& leg_ = joints_.owned;
  const std::vector<double>& kp_ = joints_.kp;
  const std::vector<double>& mass_ = joints_.mass;
  const int pelvis_ = joints_.pelvis;
  const int abdomen_x_ = joints_.abdomen_x, abdomen_y_ = joints_.abdomen_y;
  // The caller's values of the gait's joints are offsets from the defined pose (a planner's
  // corrections of the gait); the defined pose itself = the gait as it is.
  const LegStep in = joints_.read_step(world, u, leg_);
  const double t = in.t;
  auto row = [&](int b) { return in.row(b); };
  auto joint = [&](int a) { return joints_.joint(in, a); };

  const Mat3 rp = rotation(row(pelvis_));
  const double pelvis_pitch = pitch_of(rp), pelvis_roll = roll_of(rp), pelvis_yaw = yaw_of(rp);
  const frames::Com com = frames::centre_of_mass(in.bodies->data(), mass_);
  const double* c = com.pos;
  const double* v = com.vel;

  const double phase = (t - params_.start) / params_.period;
  const double s = phase - std::floor(phase);  // 0..1 through this step
  const int stance = stance_at(t);
  const BipedJoints::Leg& st = joints_.legs[stance];
  const BipedJoints::Leg& sw = joints_.legs[1 - stance];
  const double side = stance == 0 ? -1.0 : 1.0;  // the swing foot's side: right (-y) when the left stands

  // CoM relative to the stance ankle, in the heading frame.
  const float* ankle = row(st.foot);
  const double ch = std::cos(pelvis_yaw), sh = std::sin(pelvis_yaw);
  const double dxw = c[0] - ankle[0], dyw = c[1] - ankle[1];
  const Planar dh = to_heading(ch, sh, dxw, dyw), vh = to_heading(ch, sh, v[0], v[1]);
  const double d_fwd = dh.fwd, d_lat = dh.lat, v_fwd = vh.fwd, v_lat = vh.lat;
  const double heading = heading_at(t);

  // Swing hip: the thigh's world angle with balance feedback (SIMBICON).
  const double swing_fwd = params_.swing_hip + params_.cd * d_fwd + params_.cv * (v_fwd - params_.speed);
  const double around = params_.circumduction * std::sin(kPi * std::min(1.0, s / params_.circumduction_end));
  const double swing_lat = side * (params_.step_width + around) + params_.lateral_lean + params_.cd_lateral * d_lat +
                           params_.cv_lateral * (v_lat - params_.lateral_speed);
  u[static_cast<size_t>(sw.hip_y)] = -swing_fwd - pelvis_pitch;
  u[static_cast<size_t>(sw.hip_x)] = swing_lat - pelvis_roll;
  u[static_cast<size_t>(sw.hip_z)] = wrap(heading - pelvis_yaw);
  u[static_cast<size_t>(sw.knee)] = params_.stance_knee + params_.swing_knee * std::sin(kPi * s);

  // Stance hip: the pelvis at the lean and heading, relative to the measured stance thigh.
  // Target = measured + gain x (pelvis error): at gain 1 exactly "the thigh where it is, the
  // pelvis at the lean" (pelvis pitch = thigh pitch - hip angle).
  const double k = params_.torso_gain;
  double sy = joint(st.hip_y) + k * (pelvis_pitch - params_.lean);
  double sx = joint(st.hip_x) + k * (pelvis_roll - 0.0);
  if (params_.swing_compensation) {
    // The swing hip's servo torque reacts on the pelvis; the stance hip takes it (tau_stance =
    // -tau_torso - tau_swing), as a target offset of that torque over the stance servo's gain.
    auto a = [](int i) { return static_cast<size_t>(i); };
    sy -= kp_[a(sw.hip_y)] * (u[a(sw.hip_y)] - joint(sw.hip_y)) / kp_[a(st.hip_y)];
    sx -= kp_[a(sw.hip_x)] * (u[a(sw.hip_x)] - joint(sw.hip_x)) / kp_[a(st.hip_x)];
  }
  const Mat3 rt = rotation(row(st.thigh));
  u[static_cast<size_t>(st.hip_y)] = sy;
  u[static_cast<size_t>(st.hip_x)] = sx;
  u[static_cast<size_t>(st.hip_z)] = wrap(yaw_of(rt) - heading);
  u[static_cast<size_t>(st.knee)] = params_.stance_knee;

  // The trunk upright in the world (torso pitch = pelvis pitch + abdomen_y).
  if (abdomen_y_ >= 0) u[static_cast<size_t>(abdomen_y_)] = -pelvis_pitch;
  if (abdomen_x_ >= 0) u[static_cast<size_t>(abdomen_x_)] = -pelvis_roll;

  // Both feet level in the world.
  for (const BipedJoints::Leg* l : {&st, &sw}) {
    const Mat3 rf = rotation(row(l->foot));
    u[static_cast<size_t>(l->ankle_y)] = joint(l->ankle_y) - pitch_of(rf);
    u[static_cast<size_t>(l->ankle_x)] = joint(l->ankle_x) - roll_of(rf);
  }
  joints_.apply_corrections(leg_, *in.offset, u);
}

}  // namespace grove::plan
