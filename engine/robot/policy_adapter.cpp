#include "engine/robot/policy_adapter.h"

#include <algorithm>
#include <cmath>

namespace grove::robot {

namespace {

constexpr double kTwoPi = 6.283185307179586;

class LeggedGymWalk : public PolicyAdapter {
 public:
  explicit LeggedGymWalk(const ResolvedRobot& r) : r_(r), last_(r.policy_slots.size(), 0.0f) {}
  std::string name() const override { return "legged_gym_walk"; }
  int obs_dim() const override { return 9 + 3 * act_dim() + 2; }
  int act_dim() const override { return (int)r_.policy_slots.size(); }
  void reset() override { std::fill(last_.begin(), last_.end(), 0.0f); }

  std::vector<float> observe(const RobotRig& rig, const std::vector<double>& cmd) override {
    const RobotConfig& c = r_.config;
    const RootState root = rig.root();
    const std::vector<double> q = rig.q(), qd = rig.qd();
    const int n = act_dim();
    std::vector<float> o(obs_dim(), 0.0f);
    for (int k = 0; k < 3; ++k) {
      o[k] = float(root.angvel_body[k] * c.ang_vel_scale);
      o[3 + k] = float(root.gravity_body[k]);
      o[6 + k] = float(cmd[k] * c.cmd_scale[k]);
    }
    for (int i = 0; i < n; ++i) {
      int s = r_.policy_slots[i];
      o[9 + i] = float((q[s] - r_.q_bar[s]) * c.dof_pos_scale);
      o[9 + n + i] = float(qd[s] * c.dof_vel_scale);
      o[9 + 2 * n + i] = last_[i];
    }
    // deploy_mujoco.py: count = counter * dt with counter the physics steps taken so far.
    const double t = rig.physics_steps() / r_.physics_hz;
    const double phase = std::fmod(t, c.gait_period) / c.gait_period;
    o[9 + 3 * n] = float(std::sin(kTwoPi * phase));
    o[9 + 3 * n + 1] = float(std::cos(kTwoPi * phase));
    return o;
  }

  std::vector<double> targets(const RobotRig& rig, const std::vector<float>& a) override {
    (void)rig;
    std::vector<double> t = r_.q_bar;
    for (int i = 0; i < act_dim(); ++i) {
      float x = i < (int)a.size() && std::isfinite(a[i]) ? a[i] : 0.0f;
      last_[i] = x;
      int s = r_.policy_slots[i];
      t[s] = x * r_.config.action_scale + r_.q_bar[s];
    }
    return t;
  }

 private:
  ResolvedRobot r_;
  std::vector<float> last_;
};

}  // namespace

std::vector<std::string> adapter_names() { return {"legged_gym_walk"}; }

std::unique_ptr<PolicyAdapter> make_adapter(const std::string& name, const ResolvedRobot& robot) {
  if (name == "legged_gym_walk") return std::make_unique<LeggedGymWalk>(robot);
  std::string known;
  for (const auto& n : adapter_names()) known += (known.empty() ? "" : ", ") + n;
  throw RobotError("unknown robot.adapter '" + name + "' (known: none, " + known + ")");
}

}  // namespace grove::robot
