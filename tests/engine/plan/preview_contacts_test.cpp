// The preview publishes the executed step's contact points with their forces (the studio's
// contact-force and support-polygon overlays draw them): standing, they are on the feet and
// carry the body's weight.
#include <gtest/gtest.h>

#include "engine/plan/preview.h"
#include "engine/reward/combined_reward.h"
#include "engine/reward/posture_reward.h"
#include "tests/engine/plan/plan_test_support.h"

namespace grove::plan {
namespace {

TEST(PreviewContacts, FramesCarryTheFeetContactsAndTheirForces) {
  auto spec = testing::humanoid15();
  auto combined = std::make_shared<reward::CombinedReward>(nullptr);
  combined->set_posture(reward::make_posture_reward(*spec, "stand still"));
  PreviewConfig c;
  c.planner.deterministic = true;
  Preview p(spec, c, combined);
  ASSERT_TRUE(p.advance(30)) << p.frame().error;  // one simulated second
  const PreviewFrame f = p.frame();
  ASSERT_FALSE(f.contact_points.empty());
  const int lf = spec->body_index("left_foot"), rf = spec->body_index("right_foot");
  double fz = 0;
  for (const sim::ContactPoint& cp : f.contact_points) {
    EXPECT_TRUE(cp.body == lf || cp.body == rf) << spec->bodies[static_cast<size_t>(cp.body)].name;
    EXPECT_EQ(cp.other, -1);
    fz += cp.force[2];
  }
  const double weight = spec->total_mass() * 9.81;
  EXPECT_NEAR(fz, weight, 0.3 * weight) << "the planner's small motions move the load, not carry it off";
}

}  // namespace
}  // namespace grove::plan
