// Small models and torch-free rewards for the planner tests.
#pragma once

#include <cmath>
#include <fstream>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#include "engine/env/step_batch.h"
#include "engine/model/model_loader.h"
#include "engine/plan/leg_controller.h"
#include "engine/sim/world.h"
#include "engine/model/body_state.h"

namespace grove::plan::testing {

// A two-link arm on a fixed base at 1 m, hanging down at rest; the hand body is
// welded to the forearm. Hand height: 0.4 m hanging, up to 1.6 m pointing up.
inline const char* kArmXml = R"(
<mujoco model="arm">
  <compiler angle="radian"/>
  <option timestep="0.0083333333333333"/>
  <worldbody>
    <geom name="floor" type="plane" size="0 0 0.05"/>
    <body name="base" pos="0 0 1">
      <geom name="base" type="sphere" size="0.05" mass="2" contype="0" conaffinity="0"/>
      <body name="upper" pos="0 0 0">
        <joint name="shoulder" type="hinge" axis="0 1 0" limited="true" range="-3.0 3.0" damping="0.5" armature="0.02"/>
        <geom name="upper" type="capsule" fromto="0 0 0 0 0 -0.3" size="0.03" mass="1" contype="0" conaffinity="0"/>
        <body name="fore" pos="0 0 -0.3">
          <joint name="elbow" type="hinge" axis="0 1 0" limited="true" range="-2.5 2.5" damping="0.3" armature="0.02"/>
          <geom name="fore" type="capsule" fromto="0 0 0 0 0 -0.25" size="0.025" mass="0.6" contype="0" conaffinity="0"/>
          <body name="hand" pos="0 0 -0.3">
            <geom name="hand" type="sphere" size="0.04" mass="0.2" contype="0" conaffinity="0"/>
          </body>
        </body>
      </body>
    </body>
  </worldbody>
  <actuator>
    <position name="shoulder" joint="shoulder" kp="60" kv="2" forcerange="-40 40"/>
    <position name="elbow" joint="elbow" kp="30" kv="1" forcerange="-20 20"/>
  </actuator>
</mujoco>
)";

inline std::shared_ptr<const model::ModelSpec> arm_model() {
  return std::make_shared<model::ModelSpec>(model::load_model_from_string(kArmXml, "arm.xml"));
}

inline std::string humanoid15_path() { return std::string(GROVE_SOURCE_DIR) + "/models/humanoid15.xml"; }
inline bool have_humanoid15() { return std::ifstream(humanoid15_path()).good(); }
inline std::shared_ptr<const model::ModelSpec> humanoid15() {
  return std::make_shared<model::ModelSpec>(model::load_model(humanoid15_path()));
}

// Reward = mean height of the named bodies minus `minus` body's height (if >= 0),
// plus a small upright term on body `upright` (z of its local z axis). Components:
// "height" and "upright". Counts its calls.
class HeightReward : public env::BatchReward {
 public:
  HeightReward(std::vector<int> bodies, int minus = -1, int upright = -1)
      : bodies_(std::move(bodies)), minus_(minus), upright_(upright) {}
  env::RewardTerms evaluate(const env::StepBatch& b) override {
    ++calls;
    last_n = b.n;
    if (throw_next) throw std::runtime_error("test reward failure");
    env::RewardTerms t;
    t.names = {"height", "upright"};
    t.values.assign(2, std::vector<float>(static_cast<size_t>(b.n), 0.0f));
    t.total.assign(static_cast<size_t>(b.n), 0.0f);
    for (int i = 0; i < b.n; ++i) {
      const float* s = b.body_states.data() + static_cast<size_t>(i) * b.bodies * model::kBodyStateWidth;
      float h = 0;
      for (int body : bodies_) h += s[model::body_index(body, model::body_state::kPos + 2)];
      h /= static_cast<float>(bodies_.size());
      if (minus_ >= 0) h -= s[model::body_index(minus_, model::body_state::kPos + 2)];
      float up = 0;
      if (upright_ >= 0) {
        // z component of the body's local z axis from quat xyzw: 1 - 2(x^2 + y^2).
        const float* q = s + model::body_index(upright_, model::body_state::kQuat);
        up = 1.0f - 2.0f * (q[0] * q[0] + q[1] * q[1]);
      }
      t.values[0][i] = h;
      t.values[1][i] = up;
      t.total[i] = h + 0.5f * up;
    }
    return t;
  }
  std::vector<std::string> component_names() const override { return {"height", "upright"}; }

  int calls = 0;
  int last_n = 0;
  bool throw_next = false;

 private:
  std::vector<int> bodies_;
  int minus_;
  int upright_;
};

// A leg controller alone on `world`: at every physics step its targets for the legs and the
// abdomen, every other joint at the defined pose. After each step on_step(world) is called;
// it returns false to stop. Returns the time the world diverged, or -1.
template <class OnStep>
double drive_legs(sim::World& world, const LegController& legs, double seconds, OnStep on_step) {
  const model::ModelSpec& spec = world.spec();
  std::vector<double> home(spec.actuators.size(), 0.0);
  for (size_t a = 0; a < home.size(); ++a) home[a] = spec.joints[spec.actuators[a].joint].ref;
  const int steps = static_cast<int>(seconds / spec.option.timestep);
  for (int i = 0; i < steps; ++i) {
    std::vector<double> u = home;
    legs.leg_targets(world, u);
    world.set_controls(u, sim::ControlMode::Position);
    if (world.step() != sim::Status::Ok) return world.time();
    if (!on_step(world)) break;
  }
  return -1.0;
}

}  // namespace grove::plan::testing
