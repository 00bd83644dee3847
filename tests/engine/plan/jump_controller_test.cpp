// The jump controller on humanoid15 with the assist off: it jumps in place (both feet off the
// floor, the pelvis 0.08 m above standing, as the jump check asks) and stands again, and with
// the balance point at the soles' centre instead of behind it the same jump falls (so the
// jump tests can fail); its rope skips are six small jumps in place.
#include "engine/plan/jump_controller.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <memory>

#include "engine/model/body_state.h"
#include "engine/plan/predictive_sampler.h"
#include "plan_test_support.h"

namespace grove::plan {
namespace {

struct JumpResult {
  double fell_at = -1.0;   // s, -1 = never (head below 1.0 m; standing: 1.47 m)
  int flights = 0;         // times both feet left the floor
  double rise = -1.0;      // m: the pelvis's highest rise above standing while both feet were off
  double lowest_peak = 1e9;  // m: the lowest of the flights' highest rises
  double drift = 0.0;      // m: the pelvis's horizontal distance from its start at the end
  double ended_head = 0.0;  // m: head height at the end
  double feet_apart = 0.0;  // m: the left foot's origin left of the right's at the end
};

// The controller alone drives the legs and the abdomen; every other joint holds the defined pose.
JumpResult jump(const JumpParams& params, double seconds) {
  auto spec = testing::humanoid15();
  sim::World world(spec);
  JumpController c(*spec, params);
  EXPECT_TRUE(c.supported());
  const int head = spec->body_index("head"), lf = spec->body_index("left_foot"), rf = spec->body_index("right_foot");
  const auto s0 = world.body_states();
  const double pelvis0 = s0[model::body_index(0, 2)];
  JumpResult r;
  bool was_air = false;
  double peak = -1.0;
  const double diverged = testing::drive_legs(world, c, seconds, [&](const sim::World&) {
    const auto s = world.body_states();
    const bool air = c.airborne(world);
    if (air && !was_air) ++r.flights;
    if (air) r.rise = std::max<double>(r.rise, s[model::body_index(0, 2)] - pelvis0);
    if (air) peak = std::max<double>(peak, s[model::body_index(0, 2)] - pelvis0);
    if (!air && was_air) r.lowest_peak = std::min(r.lowest_peak, peak), peak = -1.0;
    was_air = air;
    r.ended_head = s[model::body_index(head, 2)];
    r.feet_apart = s[model::body_index(lf, 1)] - s[model::body_index(rf, 1)];
    r.drift = std::hypot(s[model::body_index(0, 0)] - s0[model::body_index(0, 0)],
                         s[model::body_index(0, 1)] - s0[model::body_index(0, 1)]);
    if (r.ended_head < 1.0) {
      r.fell_at = world.time();
      return false;
    }
    return true;
  });
  if (diverged >= 0) r.fell_at = diverged;
  return r;
}

TEST(JumpController, Humanoid15JumpsInPlaceAndStandsAgain) {
  const JumpResult r = jump(JumpParams{}, 10.0);
  EXPECT_LT(r.fell_at, 0.0) << "fell at " << r.fell_at << " s";
  EXPECT_GE(r.flights, 1);
  EXPECT_GE(r.rise, 0.08) << "the jump check's rise";
  EXPECT_LE(r.drift, 0.5) << "the jump check's 'in place'";
  EXPECT_GT(r.ended_head, 1.35) << "standing at the end";
}

// The letter X's jump: the hips abduct in the flight and the feet land apart, where it stands.
TEST(JumpController, ALandingSplayPutsTheFeetApartAndItStandsThere) {
  JumpParams wide;
  wide.land_splay = 0.14;
  const JumpResult r = jump(wide, 10.0);
  EXPECT_LT(r.fell_at, 0.0) << "fell at " << r.fell_at << " s";
  EXPECT_GE(r.feet_apart, 0.42) << "the letter X check's 0.4 m, with a margin";
  EXPECT_LE(r.feet_apart, 0.6);
  EXPECT_GT(r.ended_head, 1.35) << "standing at the end";
  EXPECT_NEAR(jump(JumpParams{}, 10.0).feet_apart, 0.18, 0.03) << "without it the feet land where they were";
}

// Rope skips: six small jumps, each high enough for the jump-rope check (pelvis >= 0.03 m up
// with both feet off), staying in place, then standing.
TEST(JumpController, RopeSkipsAreSixSmallJumpsInPlace) {
  const JumpResult r = jump(rope_skips(), 10.0);
  EXPECT_LT(r.fell_at, 0.0) << "fell at " << r.fell_at << " s";
  EXPECT_EQ(r.flights, 6);
  EXPECT_GE(r.lowest_peak, 0.05) << "every skip clears the check's 0.03 m with a margin";
  EXPECT_LE(r.rise, 0.15) << "small jumps";
  EXPECT_LE(r.drift, 0.3) << "the check's 0.5 m, with a margin";
  EXPECT_GT(r.ended_head, 1.35) << "standing at the end";
}

TEST(JumpController, WithTheBalancePointAtTheSolesCentreTheSameJumpFalls) {
  JumpParams p;
  p.ahead = 0.0;
  const JumpResult r = jump(p, 10.0);
  EXPECT_GE(r.flights, 1) << "it still jumps";
  EXPECT_GT(r.fell_at, 0.0) << "the take-off pitches the body forward and it lands on its toes";
}

TEST(JumpController, PhasesFollowTheClockAndTheFeet) {
  auto spec = testing::humanoid15();
  JumpParams p;
  const JumpController c(*spec, p);
  using P = JumpController::Phase;
  EXPECT_EQ(c.phase_at(p.start - 0.1, false), P::Stand);
  EXPECT_EQ(c.phase_at(p.start + 0.5 * p.crouch, false), P::Crouch);
  EXPECT_EQ(c.phase_at(p.start + p.crouch + 0.5 * p.push, false), P::Push);
  EXPECT_EQ(c.phase_at(p.start + p.crouch + p.push + 0.05, true), P::Flight) << "off the floor";
  EXPECT_EQ(c.phase_at(p.start + p.crouch + p.push + 0.05, false), P::Landing) << "on the floor";
  EXPECT_EQ(c.phase_at(p.start + 5.0 * p.period, false), P::Landing) << "after the last jump: standing";
  sim::World world(spec);
  EXPECT_FALSE(c.airborne(world)) << "the defined pose stands on the floor";
}

TEST(JumpController, ModelsWithoutTheLegJointsAreNotSupported) {
  auto spec = testing::arm_model();
  const JumpController c(*spec, JumpParams{});
  EXPECT_FALSE(c.supported());
  PredictiveSampler planner(spec, PlannerConfig{}, 1.0 / 30.0);
  EXPECT_THROW(planner.set_legs(std::make_shared<JumpController>(*spec, JumpParams{})),
               std::invalid_argument);
}

}  // namespace
}  // namespace grove::plan
