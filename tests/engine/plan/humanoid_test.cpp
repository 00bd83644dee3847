// The planner on the real humanoid15 with a torch-free "hands up" reward.
#include <gtest/gtest.h>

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

}  // namespace
}  // namespace grove::plan
