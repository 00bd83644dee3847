// The gait controller on humanoid15 with the assist off: it walks, it turns, and without its
// balance feedback the same gait falls (so the walking tests can fail).
#include "engine/plan/gait_controller.h"

#include <gtest/gtest.h>

#include <cmath>
#include <memory>
#include <string>

#include "engine/model/body_state.h"
#include "engine/plan/predictive_sampler.h"
#include "plan_test_support.h"

namespace grove::plan {
namespace {

constexpr double kPi = 3.14159265358979323846;

struct WalkResult {
  double fell_at = -1.0;  // s, -1 = never (pelvis origin below 0.6 m; standing: 0.975 m)
  double dx = 0.0, dy = 0.0;
  double heading = 0.0;   // rad, pelvis yaw at the end
  double feet_apart = 0.0;  // m: mean left-minus-right foot offset across the heading after 1 s
};

// The gait alone drives the legs and the abdomen; every other joint holds the defined pose.
WalkResult walk(const GaitParams& params, double seconds) {
  auto spec = testing::humanoid15();
  sim::World world(spec);
  GaitController gait(*spec, params);
  EXPECT_TRUE(gait.supported());
  WalkResult r;
  const auto s0 = world.body_states();
  const int left = spec->body_index("left_foot"), right = spec->body_index("right_foot");
  double apart_sum = 0.0;
  int apart_n = 0;
  const double diverged = testing::drive_legs(world, gait, seconds, [&](const sim::World&) {
    const auto s = world.body_states();
    const float* pelvis = s.data() + model::body_index(0);
    r.dx = pelvis[model::body_state::kPos] - s0[model::body_index(0, model::body_state::kPos)];
    r.dy = pelvis[model::body_state::kPos + 1] - s0[model::body_index(0, model::body_state::kPos + 1)];
    const auto q = model::row_quat_wxyz(pelvis);
    r.heading = std::atan2(2 * (q[0] * q[3] + q[1] * q[2]), 1 - 2 * (q[2] * q[2] + q[3] * q[3]));
    if (world.time() > 1.0) {
      const float* l = s.data() + model::body_index(static_cast<size_t>(left));
      const float* rt = s.data() + model::body_index(static_cast<size_t>(right));
      apart_sum += -std::sin(r.heading) * (l[0] - rt[0]) + std::cos(r.heading) * (l[1] - rt[1]);
      r.feet_apart = apart_sum / ++apart_n;
    }
    if (pelvis[model::body_state::kPos + 2] < 0.6) {
      r.fell_at = world.time();
      return false;
    }
    return true;
  });
  if (diverged >= 0) r.fell_at = diverged;
  return r;
}

TEST(GaitController, Humanoid15WalksForwardForTwentySecondsWithoutTheAssist) {
  const WalkResult r = walk(GaitParams{}, 20.0);
  EXPECT_LT(r.fell_at, 0.0) << "fell at " << r.fell_at << " s";
  EXPECT_GT(r.dx, 10.0) << "at least 0.5 m/s forward";
  EXPECT_LT(std::abs(r.dy), 1.5) << "straight ahead";
}

TEST(GaitController, WithoutBalanceFeedbackTheSameGaitFalls) {
  for (int plane = 0; plane < 2; ++plane) {
    GaitParams p;
    if (plane == 0) p.cd = p.cv = 0.0;
    else p.cd_lateral = p.cv_lateral = 0.0;
    const WalkResult r = walk(p, 10.0);
    EXPECT_GT(r.fell_at, 0.0) << (plane == 0 ? "sagittal" : "coronal") << " feedback off: it should fall";
  }
}

TEST(GaitController, Humanoid15WalksBackwardAtTheSpeedAskedWithoutTheAssist) {
  const GaitParams p = gait_for(-0.5, 0.0, 0.0, false);
  EXPECT_DOUBLE_EQ(p.speed, -0.5);
  const WalkResult r = walk(p, 20.0);
  EXPECT_LT(r.fell_at, 0.0) << "fell at " << r.fell_at << " s";
  EXPECT_LT(r.dx, -6.0) << "at least 0.3 m/s backward";
  EXPECT_GT(r.dx, -14.0) << "at most 0.7 m/s backward";
  EXPECT_LT(std::abs(r.dy), 1.5) << "straight back";
  // Faster asks are bounded: the backward walk fell at -0.75 m/s in half of its runs.
  EXPECT_DOUBLE_EQ(gait_for(-3.0, 0.0, 0.0, false).speed, -kGaitMaxBackwardSpeed);
}

TEST(GaitController, BackwardWithoutSagittalFeedbackFallsAndTheForwardGaitDoesNotGoBack) {
  GaitParams p = gait_for(-0.5, 0.0, 0.0, false);
  p.cd = p.cv = 0.0;
  EXPECT_GT(walk(p, 10.0).fell_at, 0.0) << "sagittal feedback off: it should fall";
  GaitParams f;  // the forward walk's parameters steering to -0.5 m/s still walk forward
  f.speed = -0.5;
  EXPECT_GT(walk(f, 10.0).dx, 0.0);
}

// Side steps: to the left and, mirrored, to the right, for 20 s; with the sideways lean and
// speed taken out the same gait steps in place (so the sideways walk comes from them).
TEST(GaitController, Humanoid15StepsSidewaysBothWaysWithoutTheAssist) {
  for (double side : {1.0, -1.0}) {
    const GaitParams p = gait_for(0.0, side, 0.0, false);
    EXPECT_EQ(p.correction_noise, 0.0) << "the side steps fell with the planner's corrections";
    const WalkResult r = walk(p, 20.0);
    EXPECT_LT(r.fell_at, 0.0) << "side " << side << ": fell at " << r.fell_at << " s";
    EXPECT_GT(side * r.dy, 9.0) << "at least 0.45 m/s sideways";
    EXPECT_LT(std::abs(r.dx), 3.0) << "sideways, not forward or back";
  }
  GaitParams in_place = gait_for(0.0, 1.0, 0.0, false);
  in_place.lateral_lean = in_place.lateral_speed = 0.0;
  const WalkResult r = walk(in_place, 10.0);
  EXPECT_LT(std::abs(r.dy), 2.0) << "without the lean it does not travel sideways";
}

// The catwalk: the swing foot goes around the stance foot and comes in across the line. It
// walks with the feet about half as far apart as the forward walk's; without going around, the
// same narrow gait trips over its own feet.
TEST(GaitController, Humanoid15WalksTheCatwalkWithTheFeetCloseAndFallsWithoutTheCircumduction) {
  const GaitParams narrow = gait_for(1.0, 0.0, 0.0, true);
  const WalkResult r = walk(narrow, 10.0), wide = walk(GaitParams{}, 10.0);
  EXPECT_LT(r.fell_at, 0.0) << "fell at " << r.fell_at << " s";
  EXPECT_GT(r.dx, 5.0) << "at least 0.5 m/s forward";
  EXPECT_LT(std::abs(r.dy), 1.5) << "straight ahead";
  EXPECT_LT(r.feet_apart, 0.11) << "the feet close to the centre line";
  EXPECT_GT(wide.feet_apart, 0.15) << "the forward walk's feet are apart (so the bound can fail)";
  GaitParams straight = narrow;
  straight.circumduction = 0.0;
  EXPECT_GT(walk(straight, 10.0).fell_at, 0.0) << "without the circumduction it should fall";
}

TEST(GaitController, TurnsToTheHeadingAndKeepsWalking) {
  for (double turn : {kPi / 2, -kPi / 2}) {
    const GaitParams p = gait_for(1.0, 0.0, turn, false);
    const WalkResult r = walk(p, 10.0);
    EXPECT_LT(r.fell_at, 0.0) << "turn " << turn << ": fell at " << r.fell_at << " s";
    EXPECT_NEAR(r.heading, turn, 0.35) << "turn " << turn;
  }
}

TEST(GaitController, StanceAlternatesOnTheClockAndTheHeadingTurnEnds) {
  auto spec = testing::humanoid15();
  GaitParams p;
  p.turn = 1.0;
  p.heading_rate = 0.5;
  GaitController g(*spec, p);
  EXPECT_EQ(g.stance_at(0.01), 0);
  EXPECT_EQ(g.stance_at(p.period + 0.01), 1);
  EXPECT_EQ(g.stance_at(2 * p.period + 0.01), 0);
  EXPECT_NEAR(g.heading_at(1.0), 0.5, 1e-9);
  EXPECT_NEAR(g.heading_at(5.0), 1.0, 1e-9) << "stops at the turn";
}

TEST(GaitController, OwnsTheLegsAndAbdomenAndAddsThePlannersCorrections) {
  auto spec = testing::humanoid15();
  GaitController g(*spec, GaitParams{});
  sim::World world(spec);
  std::vector<double> home(spec->actuators.size(), 0.0);
  for (size_t a = 0; a < home.size(); ++a) home[a] = spec->joints[spec->actuators[a].joint].ref;
  std::vector<double> base = home, shifted = home;
  const int knee = spec->actuator_index("left_knee"), elbow = spec->actuator_index("left_elbow");
  ASSERT_GE(knee, 0);
  ASSERT_GE(elbow, 0);
  shifted[static_cast<size_t>(knee)] += 0.1;
  shifted[static_cast<size_t>(elbow)] = 0.7;
  g.leg_targets(world, base);
  g.leg_targets(world, shifted);
  EXPECT_NEAR(shifted[static_cast<size_t>(knee)] - base[static_cast<size_t>(knee)], 0.1, 1e-9) << "a correction";
  EXPECT_EQ(shifted[static_cast<size_t>(elbow)], 0.7) << "not the gait's joint: left as given";
  EXPECT_TRUE(g.leg_actuators()[static_cast<size_t>(knee)]);
  EXPECT_TRUE(g.leg_actuators()[static_cast<size_t>(spec->actuator_index("abdomen_y"))]);
  EXPECT_FALSE(g.leg_actuators()[static_cast<size_t>(elbow)]);
}

TEST(GaitController, AModelWithoutLegsIsNotSupportedAndThePlannerRefusesIt) {
  auto arm = testing::arm_model();
  auto g = std::make_shared<GaitController>(*arm, GaitParams{});
  EXPECT_FALSE(g->supported());
  PredictiveSampler planner(arm, PlannerConfig{}, 1.0 / 30.0);
  EXPECT_THROW(planner.set_legs(g), std::invalid_argument);
}

}  // namespace
}  // namespace grove::plan
