#include "engine/robot/keyframe_clip.h"

#include <algorithm>
#include <cmath>

#include "engine/model/body_state.h"

namespace grove::robot {

const char* const kKeypointBodies[4] = {"left_wrist_yaw_link", "right_wrist_yaw_link", "left_ankle_roll_link",
                                        "right_ankle_roll_link"};
const char* const kKeypointNames[4] = {"left_wrist", "right_wrist", "left_ankle", "right_ankle"};

std::vector<std::array<double, 3>> rig_keypoints(const RobotRig& rig) {
  const std::vector<float> st = rig.world().body_states();
  std::vector<std::array<double, 3>> pts;
  for (const char* n : kKeypointBodies) {
    const int b = rig.spec().body_index(n);
    if (b < 0) throw RobotError(std::string("the motion library needs the G1 link '") + n + "'");
    const float* p = st.data() + model::body_index((size_t)b) + model::body_state::kPos;
    pts.push_back({p[0], p[1], p[2]});
  }
  return pts;
}

void set_recorded_gains(MotionClip& c, const ResolvedRobot& r) {
  c.pd_kp = r.kp, c.pd_kd = r.kd;
  c.pd_hz = r.physics_hz / r.pd_every;
  c.physics_hz = r.physics_hz;
}

std::vector<std::vector<double>> ramp_hold_return(const std::vector<double>& q_bar, const std::vector<double>& pose,
                                                  double ramp, double hold, double rate_hz, bool back) {
  std::vector<std::vector<double>> out;
  auto lerp = [&](double s) {
    s = s * s * (3 - 2 * s);  // smoothstep: zero velocity at both key frames
    std::vector<double> q(q_bar.size());
    for (size_t i = 0; i < q.size(); ++i) q[i] = q_bar[i] + s * (pose[i] - q_bar[i]);
    return q;
  };
  const int nr = std::max(1, (int)std::lround(ramp * rate_hz)), nh = (int)std::lround(hold * rate_hz);
  out.push_back(lerp(0));
  for (int k = 1; k <= nr; ++k) out.push_back(lerp((double)k / nr));
  for (int k = 0; k < nh; ++k) out.push_back(pose);
  if (back)
    for (int k = nr - 1; k >= 0; --k) out.push_back(lerp((double)k / nr));
  return out;
}

KeyframeResult record_keyframe_clip(RobotRig& rig, const std::vector<std::vector<double>>& targets,
                                    const std::string& source, double settle) {
  KeyframeResult res;
  const ResolvedRobot& r = rig.robot();
  MotionClip& c = res.clip;
  c.robot = rig.spec().name;
  c.source = source;
  c.fps = r.physics_hz / r.policy_every;
  c.joint_names = r.joints;
  c.keypoint_names.assign(kKeypointNames, kKeypointNames + 4);
  set_recorded_gains(c, r);
  rig.reset();
  if (targets.empty()) {
    res.fell = true, res.why = "no key frames";
    return res;
  }
  const int ns = (int)std::lround(settle * c.fps);
  auto fallen = [&](std::string* why) {
    const RootState root = rig.root();
    if (root.pos[2] < r.config.fall_height) return *why = "root below robot.fall_height", true;
    if (-root.gravity_body[2] < 0.5) return *why = "root tilted more than 60 deg", true;
    return false;
  };
  for (int k = 0; k < ns; ++k) {
    const double s = (double)(k + 1) / ns, w = s * s * (3 - 2 * s);
    std::vector<double> q(r.q_bar.size());
    for (size_t i = 0; i < q.size(); ++i) q[i] = r.q_bar[i] + w * (targets[0][i] - r.q_bar[i]);
    rig.set_targets(q);
    if (!rig.advance_policy_period() || fallen(&res.why)) {
      res.fell = true;
      if (res.why.empty()) res.why = "physics diverged";
      return res;
    }
  }
  for (const auto& t : targets) {
    rig.set_targets(t);
    if (!rig.advance_policy_period() || fallen(&res.why)) {
      res.fell = true;
      if (res.why.empty()) res.why = "physics diverged";
      return res;
    }
    const RootState root = rig.root();
    c.root_pos.push_back({root.pos[0], root.pos[1], root.pos[2]});
    c.root_quat.push_back({root.quat[0], root.quat[1], root.quat[2], root.quat[3]});
    c.q.push_back(rig.q());
    c.qd.push_back(rig.qd());
    c.keypoints.push_back(rig_keypoints(rig));
    c.q_target.push_back(rig.targets());  // the target PD held while the robot got to c.q.back()
    for (size_t i = 0; i < t.size(); ++i) res.max_target_error = std::max(res.max_target_error, std::fabs(c.q.back()[i] - t[i]));
  }
  return res;
}

}  // namespace grove::robot
