// The planner with a gait: the real world and the rollouts step the same state feedback, and
// humanoid15 walks under MPC with the gait's corrections planned against a walking reward.
// (With a reward without the head gate, speed and head terms averaged, it fell: the
// corrections chase speed.)
#include <gtest/gtest.h>

#include <cmath>
#include <memory>

#include "engine/model/body_state.h"
#include "engine/plan/gait_controller.h"
#include "engine/plan/preview.h"
#include "plan_test_support.h"

namespace grove::plan {
namespace {

// Forward pelvis velocity toward 1 m/s and the pelvis upright, gated by the head being up (the
// posture layer's rule: nothing is earned while falling).
class WalkReward : public env::BatchReward {
 public:
  env::RewardTerms evaluate(const env::StepBatch& b) override {
    env::RewardTerms t;
    t.names = {"speed", "upright"};
    t.values.assign(2, std::vector<float>(static_cast<size_t>(b.n), 0.0f));
    t.total.assign(static_cast<size_t>(b.n), 0.0f);
    for (int i = 0; i < b.n; ++i) {
      const float* s = b.body_states.data() + static_cast<size_t>(i) * b.bodies * model::kBodyStateWidth;
      const float vx = s[model::body_index(0, model::body_state::kLinVel)];
      const float head = s[model::body_index(2, model::body_state::kPos + 2)];
      const float* q = s + model::body_index(0, model::body_state::kQuat);
      const float up_z = 1.0f - 2.0f * (q[0] * q[0] + q[1] * q[1]);  // pelvis z axis, world z
      const float gate = 1.0f / (1.0f + std::pow(std::max(0.0f, 1.42f - head) / 0.05f, 2.0f));
      t.values[0][i] = std::exp(-std::abs(vx - 1.0f));
      t.values[1][i] = up_z;
      t.total[i] = gate * (0.5f * t.values[0][i] + 0.5f * up_z);
    }
    return t;
  }
  std::vector<std::string> component_names() const override { return {"speed", "head"}; }
};

struct Outcome {
  double dx = 0.0, min_head = 10.0;
};

Outcome run(double seconds) {
  auto spec = testing::humanoid15();
  PreviewConfig c;
  c.planner.deterministic = true;
  c.planner.seed = 3;
  c.gait = GaitParams{};
  Preview p(spec, c, std::make_shared<WalkReward>());
  const double x0 = p.frame().body_states[model::body_index(0, model::body_state::kPos)];
  Outcome o;
  p.run_for(seconds, [&](const PreviewFrame& f) {
    o.min_head = std::min<double>(o.min_head, f.body_states[model::body_index(2, model::body_state::kPos + 2)]);
    o.dx = f.body_states[model::body_index(0, model::body_state::kPos)] - x0;
    return true;
  });
  return o;
}

TEST(GaitPlanner, Humanoid15WalksUnderMpcWithTheGait) {
  const Outcome walk = run(4.0);
  EXPECT_GT(walk.dx, 2.0) << "walked at >= 0.5 m/s";
  EXPECT_GT(walk.min_head, 1.3) << "stayed up (head at 1.48 m standing)";
}

}  // namespace
}  // namespace grove::plan
