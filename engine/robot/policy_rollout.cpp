#include "engine/robot/policy_rollout.h"

#include <chrono>
#include <cmath>

namespace grove::robot {

namespace {
constexpr double kPi = 3.141592653589793;
double wrap(double a) {
  while (a > kPi) a -= 2 * kPi;
  while (a < -kPi) a += 2 * kPi;
  return a;
}
}  // namespace

RolloutResult run_rollout(RobotRig& rig, PolicyAdapter* adapter, TorchPolicy* policy, const RolloutOptions& o,
                          const std::function<void(double)>& progress) {
  RolloutResult res;
  RolloutMetrics& m = res.metrics;
  const auto t0 = std::chrono::steady_clock::now();
  rig.reset();
  if (adapter) adapter->reset();
  if (policy) policy->reset();
  const ResolvedRobot& r = rig.robot();
  const double period = r.policy_every / r.physics_hz;
  const int64_t periods = (int64_t)std::llround(o.seconds / period);
  const int record_every = o.record_hz > 0 ? std::max(1, (int)std::lround(1.0 / (o.record_hz * period))) : 0;
  RootState start = rig.root();
  m.start_root_height = m.min_root_height = start.pos[2];
  double yaw_unwrapped = 0.0, prev_yaw = start.yaw;
  double prev_x = start.pos[0], prev_y = start.pos[1];
  const double c0 = std::cos(start.yaw), s0 = std::sin(start.yaw);
  if (record_every) {
    res.frames.push_back(rig.world().body_states());
    res.times.push_back(0.0);
  }
  int64_t after_fall = -1;
  for (int64_t k = 0; k < periods; ++k) {
    if (!rig.advance_policy_period()) {
      m.diverged = true;
      m.fell = true;
      if (m.fall_time < 0) m.fall_time = rig.time(), m.fall_reason = "physics diverged: " + rig.world().last_warning();
      break;
    }
    if (adapter && policy) {
      std::vector<float> obs = adapter->observe(rig, o.command);
      rig.set_targets(adapter->targets(rig, policy->act(obs)));
    }
    ++m.policy_steps;
    const RootState now = rig.root();
    m.path_m += std::hypot(now.pos[0] - prev_x, now.pos[1] - prev_y);
    prev_x = now.pos[0], prev_y = now.pos[1];
    yaw_unwrapped += wrap(now.yaw - prev_yaw);
    prev_yaw = now.yaw;
    m.min_root_height = std::min(m.min_root_height, now.pos[2]);
    const double tilt = std::acos(std::max(-1.0, std::min(1.0, -now.gravity_body[2]))) * 180.0 / kPi;
    m.max_tilt_deg = std::max(m.max_tilt_deg, tilt);
    if (rig.time() > 1.0) {
      std::vector<double> q = rig.q();
      for (size_t i = 0; i < q.size(); ++i)
        m.max_joint_error = std::max(m.max_joint_error, std::fabs(q[i] - rig.targets()[i]));
    }
    if (!m.fell && (now.pos[2] < r.config.fall_height || tilt > 60.0)) {
      m.fell = true;
      m.fall_time = rig.time();
      char b[128];
      std::snprintf(b, sizeof b, now.pos[2] < r.config.fall_height ? "root height %.2f m below %.2f m" : "root tilted %.0f deg",
                    now.pos[2] < r.config.fall_height ? now.pos[2] : tilt, r.config.fall_height);
      m.fall_reason = b;
      after_fall = k;
    }
    if (record_every && (k + 1) % record_every == 0) {
      res.frames.push_back(rig.world().body_states());
      res.times.push_back(rig.time());
    }
    if (progress && k % 50 == 0) progress(rig.time());
    // A fall ends the rollout one second later (the video shows it; the rest means nothing).
    if (after_fall >= 0 && (k - after_fall) * period > 1.0) break;
  }
  const RootState end = rig.root();
  m.seconds = rig.time();
  const double dx = end.pos[0] - start.pos[0], dy = end.pos[1] - start.pos[1];
  m.distance_m = std::hypot(dx, dy);
  m.forward_m = c0 * dx + s0 * dy;
  m.lateral_m = -s0 * dx + c0 * dy;
  if (m.seconds > 0) {
    m.mean_forward_speed = m.forward_m / m.seconds;
    m.mean_path_speed = m.path_m / m.seconds;
    m.mean_lateral_speed = m.lateral_m / m.seconds;
    m.mean_yaw_rate = yaw_unwrapped / m.seconds;
  }
  m.heading_drift_deg = (yaw_unwrapped - o.command[2] * m.seconds) * 180.0 / kPi;
  m.max_abs_torque = rig.max_abs_torque();
  m.wall_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return res;
}

}  // namespace grove::robot
