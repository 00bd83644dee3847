#include "engine/plan/upright_assist.h"

#include <gtest/gtest.h>

#include <cmath>

#include "engine/plan/preview.h"
#include "tests/engine/plan/plan_test_support.h"
#include "engine/model/body_state.h"

namespace grove::plan {
namespace {

TEST(UprightAssist, PushesATiltedRootBackUpAndIsOffByDefault) {
  if (!testing::have_humanoid15()) GTEST_SKIP() << "models/humanoid15.xml not present";
  auto spec = testing::humanoid15();
  sim::World w(spec);
  // Tilt the root 0.2 rad about world x (quat w x y z).
  const double a = 0.2;
  w.set_root_pose({0.0, 0.0, 1.2}, {std::cos(a / 2), std::sin(a / 2), 0.0, 0.0});
  UprightAssistConfig c;
  EXPECT_EQ(apply_upright_assist(w, c), 0.0);  // disabled
  c.enabled = true;
  c.gains.kp = 100.0;
  c.gains.kd = 0.0;
  EXPECT_NEAR(apply_upright_assist(w, c), c.gains.kp * a, 1e-3);
  // The torque rotates back about -x: one step later the tilt rate is negative.
  w.step();
  const auto s = w.body_states();
  EXPECT_LT(s[model::body_state::kAngVel], 0.0f);  // angular velocity x of the root
  c.body = 99;
  EXPECT_EQ(apply_upright_assist(w, c), 0.0);  // out of range: ignored
}

TEST(UprightAssist, PreviewReportsItAndValidatesGains) {
  auto spec = testing::arm_model();
  PreviewConfig c;
  c.planner.rollouts = 2;
  c.planner.horizon = 0.1;
  c.planner.deterministic = true;
  c.assist.enabled = true;
  auto reward = std::make_shared<testing::HeightReward>(std::vector<int>{spec->body_index("hand")});
  Preview p(spec, c, reward);
  EXPECT_TRUE(p.advance(3));
  EXPECT_GE(p.frame().assist_magnitude, 0.0);  // the arm's fixed base stays upright
  c.assist.gains.kp = -1;
  EXPECT_THROW(Preview(spec, c, reward), std::invalid_argument);
}

}  // namespace
}  // namespace grove::plan
