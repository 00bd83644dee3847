// The planner on the real humanoid15 with a torch-free "hands up" reward.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <string>
#include <utility>

#include "engine/plan/preview.h"
#include "tests/engine/plan/plan_test_support.h"

namespace grove::plan {
namespace {

using testing::HeightReward;

TEST(PlannerHumanoid15, RaisesTheHandsRelativeToTheHeadVersusHolding) {
  if (!testing::have_humanoid15()) GTEST_SKIP() << "models/humanoid15.xml not present";
  auto spec = testing::humanoid15();
  const int head = spec->body_index("head");
  const int lh = spec->body_index("left_hand");
  const int rh = spec->body_index("right_hand");
  const int pelvis = spec->body_index("pelvis");
  ASSERT_GE(head, 0);
  ASSERT_GE(lh, 0);
  ASSERT_GE(rh, 0);
  auto reward = std::make_shared<HeightReward>(std::vector<int>{lh, rh}, head, pelvis);

  PreviewConfig c;
  c.planner.rollouts = 10;
  c.planner.horizon = 0.4;
  c.planner.knots = 3;
  c.planner.deterministic = true;
  c.planner.seed = 5;

  PreviewConfig hold_cfg = c;
  hold_cfg.planner.noise = 0.0;
  hold_cfg.planner.rollouts = 1;
  Preview hold(spec, hold_cfg, reward);
  ASSERT_TRUE(hold.run_for(2.0)) << hold.frame().error;
  const PreviewFrame h = hold.frame();

  Preview mpc(spec, c, reward);
  ASSERT_TRUE(mpc.run_for(2.0)) << mpc.frame().error;
  const PreviewFrame m = mpc.frame();
  ASSERT_EQ(m.component_names[0], "height");
  // Holding keeps the hands at the hips, ~0.8 m below the head; the planner lifts them.
  EXPECT_LT(h.components[0], -0.5f);
  EXPECT_GT(m.components[0], h.components[0] + 0.3f)
      << "hold " << h.components[0] << " mpc " << m.components[0];
  EXPECT_GT(m.reward, h.reward);
  EXPECT_FALSE(m.diverged);
}

// Contacts and QuickStep's constraint reordering included: same seed, same numbers.
TEST(PlannerHumanoid15, DeterministicModeRepeatsWithContacts) {
  if (!testing::have_humanoid15()) GTEST_SKIP() << "models/humanoid15.xml not present";
  auto spec = testing::humanoid15();
  auto run = [&] {
    auto reward = std::make_shared<HeightReward>(
        std::vector<int>{spec->body_index("left_hand"), spec->body_index("right_hand")});
    PreviewConfig c;
    c.planner.rollouts = 6;
    c.planner.horizon = 0.3;
    c.planner.deterministic = true;
    c.planner.seed = 9;
    Preview p(spec, c, reward);
    std::vector<std::vector<double>> controls;
    std::vector<float> last;
    for (int i = 0; i < 12; ++i) {
      EXPECT_TRUE(p.advance(1));
      controls.push_back(p.frame().controls);
    }
    last = p.frame().body_states;
    return std::make_pair(controls, last);
  };
  const auto a = run();
  const auto b = run();
  EXPECT_EQ(a.first, b.first);
  EXPECT_EQ(a.second, b.second);
}

// max_target_speed bounds how fast the executed targets of the arms, neck and waist move; the
// legs (the support joints, down to the feet on the floor) keep their quick balance steps.
TEST(PlannerHumanoid15, TargetSpeedBoundHoldsForTheUpperBodyNotTheLegs) {
  if (!testing::have_humanoid15()) GTEST_SKIP() << "models/humanoid15.xml not present";
  auto spec = testing::humanoid15();
  auto reward = std::make_shared<HeightReward>(
      std::vector<int>{spec->body_index("left_hand"), spec->body_index("right_hand")});
  auto steps = [&](double bound) {
    PreviewConfig c;
    c.planner.rollouts = 8;
    c.planner.horizon = 0.3;
    c.planner.noise = 0.3;
    c.planner.home_candidate = false;
    c.planner.deterministic = true;
    c.planner.max_target_speed = bound;
    Preview p(spec, c, reward);
    std::vector<double> prev = p.frame().controls;
    // The largest per-step change of any upper-body and of any leg target.
    double upper = 0, legs = 0;
    for (int i = 0; i < 30; ++i) {
      EXPECT_TRUE(p.advance(1)) << p.frame().error;
      const std::vector<double>& u = p.frame().controls;
      if (prev.size() == u.size())
        for (size_t a = 0; a < u.size(); ++a) {
          const std::string& name = spec->joints[static_cast<size_t>(spec->actuators[a].joint)].name;
          const bool leg = name.find("hip") != std::string::npos || name.find("knee") != std::string::npos ||
                           name.find("ankle") != std::string::npos;
          (leg ? legs : upper) = std::max(leg ? legs : upper, std::abs(u[a] - prev[a]));
        }
      prev = u;
    }
    return std::make_pair(upper, legs);
  };
  const double dt = 1.0 / 30.0, bound = 1.0;
  const auto [free_upper, free_legs] = steps(0.0);
  const auto [upper, legs] = steps(bound);
  EXPECT_GT(free_upper, 2 * bound * dt) << "without the bound the arms jump";
  // Cubic interpolation between bounded knots may overshoot a little.
  EXPECT_LE(upper, 1.5 * bound * dt);
  EXPECT_GT(legs, 2 * bound * dt) << "the legs are not bounded";
  (void)free_legs;
}

}  // namespace
}  // namespace grove::plan
