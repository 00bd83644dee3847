// The stance controller on humanoid15 with the assist off: it stands on either leg with the
// other foot lifted, and without its sideways balance feedback the same pose falls (so the
// one-leg tests can fail).
#include "engine/plan/stance_controller.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <memory>
#include <string>
#include <vector>

#include "engine/model/body_state.h"
#include "engine/plan/preview.h"
#include "engine/reward/posture_reward.h"
#include "plan_test_support.h"

namespace grove::plan {
namespace {

// The controller alone drives the legs and the abdomen; every other joint holds the defined pose.
// on_step(at, dt) after each physics step, at(body, axis) a body's position. Returns the time it
// fell (the pelvis origin below 0.6 m; standing: 0.975 m) or diverged, or -1.
template <class OnStep>
double alone(const StanceParams& params, double seconds, OnStep on_step) {
  auto spec = testing::humanoid15();
  sim::World world(spec);
  StanceController stance(*spec, params);
  EXPECT_TRUE(stance.supported());
  double fell_at = -1.0;
  const double diverged = testing::drive_legs(world, stance, seconds, [&](const sim::World&) {
    const auto s = world.body_states();
    auto at = [&](int b, int k) -> double { return s[model::body_index(b, model::body_state::kPos + k)]; };
    on_step(at, spec->option.timestep);
    if (at(0, 2) < 0.6) {
      fell_at = world.time();
      return false;
    }
    return true;
  });
  return diverged >= 0 ? diverged : fell_at;
}

struct StandResult {
  double fell_at = -1.0;    // s, -1 = never (pelvis origin below 0.6 m; standing: 0.975 m)
  double lifted = 0.0;      // s with the free foot >= 0.1 m above the support foot
  double support_moved = 0.0;  // m: the support foot's largest horizontal displacement
};

StandResult stand(const StanceParams& params, double seconds) {
  auto spec = testing::humanoid15();
  const int feet[2] = {spec->body_index("left_foot"), spec->body_index("right_foot")};
  const int sup = feet[params.support], fre = feet[1 - params.support];
  const auto s0 = sim::World(spec).body_states();
  StandResult r;
  r.fell_at = alone(params, seconds, [&](auto at, double dt) {
    if (at(fre, 2) - at(sup, 2) >= 0.1) r.lifted += dt;
    r.support_moved = std::max(r.support_moved, std::hypot(at(sup, 0) - s0[model::body_index(sup, 0)],
                                                           at(sup, 1) - s0[model::body_index(sup, 1)]));
  });
  return r;
}

TEST(StanceController, Humanoid15StandsOnEitherLegForTenSecondsWithTheOtherFootUp) {
  for (int support : {0, 1}) {
    const StandResult r = stand(stance_for(support), 10.0);
    EXPECT_LT(r.fell_at, 0.0) << "support " << support << ": fell at " << r.fell_at << " s";
    EXPECT_GT(r.lifted, 7.0) << "support " << support << ": the free foot up for most of the 8 s after the lift";
    EXPECT_LT(r.support_moved, 0.1) << "support " << support << ": the support foot stays where it stood";
  }
}

// s with the free knee (the free shin's origin) within 0.3 m below the pelvis: the knee-raise
// check's criterion (eval/pose_checks.cpp lift_leg).
double knee_up_seconds(const StanceParams& params, double seconds, double* fell_at) {
  auto spec = testing::humanoid15();
  const int shin = spec->body_index(params.support == 0 ? "right_shin" : "left_shin");
  double up = 0.0;
  *fell_at = alone(params, seconds, [&](auto at, double dt) {
    if (at(shin, 2) >= at(0, 2) - 0.3) up += dt;
  });
  return up;
}

TEST(StanceController, Humanoid15RaisesEitherKneeAndStandsTenSeconds) {
  for (int support : {0, 1}) {
    double fell = 0.0;
    const double up = knee_up_seconds(knee_raise_for(support), 10.0, &fell);
    EXPECT_LT(fell, 0.0) << "support " << support << ": fell at " << fell << " s";
    EXPECT_GT(up, 6.0) << "support " << support << ": the knee up for most of the time after the lift (2.5 s)";
  }
}

TEST(StanceController, AKneeRaiseWithTheBalancePointAtTheSolesCentreFalls) {
  // The one-leg stand's balance point (the sole's centre) under the same raised thigh: the body
  // is pulled forward off the sole.
  StanceParams p = knee_raise_for(0);
  p.foot_ahead = stance_for(0).foot_ahead;
  double fell = 0.0;
  knee_up_seconds(p, 10.0, &fell);
  EXPECT_GT(fell, 0.0) << "it should fall";
}

// The kick check's criterion (eval/motion_checks.cpp kick): the highest the free foot gets
// while it is >= 0.3 m in front of the pelvis.
double kick_height(const StanceParams& params, double seconds, double* fell_at) {
  auto spec = testing::humanoid15();
  const int foot = spec->body_index(params.support == 0 ? "right_foot" : "left_foot");
  double best = 0.0;
  *fell_at = alone(params, seconds, [&](auto at, double) {
    if (at(foot, 0) - at(0, 0) >= 0.3) best = std::max(best, at(foot, 2));
  });
  return best;
}

TEST(StanceController, AKickTakesTheFootHighAndAheadTheChamberDoesNot) {
  // Alone (the arms still) to just after the kick (2.9 s): the chamber is held under the
  // planner, whose arms balance it (StancePlanner below); alone it fell about 1.5 s later.
  for (int support : {0, 1}) {
    double fell = 0.0;
    EXPECT_GE(kick_height(kick_for(support), 3.3, &fell), 0.4) << "support " << support;
    EXPECT_LT(fell, 0.0) << "support " << support << ": fell at " << fell << " s";
    StanceParams chamber = kick_for(support);
    chamber.kick_knee = -1.0;
    EXPECT_LT(kick_height(chamber, 3.3, &fell), 0.3) << "support " << support << ": the chamber alone stays short";
  }
}

TEST(StanceController, OneKickAfterTheLiftThenTheChamber) {
  auto spec = testing::humanoid15();
  const StanceController c(*spec, kick_for(1));
  const StanceParams& p = c.params();
  const double first = p.shift + p.dwell + p.lift + p.kick_delay;
  EXPECT_DOUBLE_EQ(c.free_knee_at(first - 0.01), p.free_knee);
  EXPECT_DOUBLE_EQ(c.free_knee_at(first + 0.5 * p.kick_time), p.kick_knee);
  EXPECT_DOUBLE_EQ(c.free_knee_at(first + p.kick_time + 0.01), p.free_knee);
  EXPECT_DOUBLE_EQ(c.free_knee_at(first + p.kick_period + 0.5 * p.kick_time), p.free_knee) << "one kick";
  StanceParams again = p;
  again.kick_count = 0;
  const StanceController d(*spec, again);
  EXPECT_DOUBLE_EQ(d.free_knee_at(first + p.kick_period + 0.5 * p.kick_time), p.kick_knee) << "without end";
  EXPECT_DOUBLE_EQ(StanceController(*spec, knee_raise_for(1)).free_knee_at(first + 0.1), knee_raise_for(1).free_knee)
      << "a knee raise does not kick";
}

// A hop alone (the arms still): flights with both feet off the floor and the pelvis above its
// standing height, the free foot up, and standing on the support foot to the end.
struct HopResult {
  double fell_at = -1.0;
  int flights = 0;          // with the pelvis >= 0.04 m above standing (the hop check's rise)
  double free_up = 0.0;     // s with the free foot >= 0.05 m above its standing height
};

HopResult hop(const StanceParams& params, double seconds) {
  auto spec = testing::humanoid15();
  const int feet[2] = {spec->body_index("left_foot"), spec->body_index("right_foot")};
  const int sup = feet[params.support], fre = feet[1 - params.support];
  const auto s0 = sim::World(spec).body_states();
  const double pelvis0 = s0[model::body_index(0, 2)];
  const double z0[2] = {s0[model::body_index(sup, 2)], s0[model::body_index(fre, 2)]};
  HopResult r;
  bool in_air = false;
  double rise = -1.0;
  r.fell_at = alone(params, seconds, [&](auto at, double dt) {
    if (at(fre, 2) - z0[1] >= 0.05) r.free_up += dt;
    const bool air = at(sup, 2) - z0[0] >= 0.015 && at(fre, 2) - z0[1] >= 0.015;
    if (air) {
      rise = std::max(rise, at(0, 2) - pelvis0);
      in_air = true;
    } else if (in_air) {
      if (rise >= 0.04) ++r.flights;
      in_air = false;
      rise = -1.0;
    }
  });
  return r;
}

TEST(StanceController, Humanoid15HopsOnEitherFootAndStandsOnItAfter) {
  for (int support : {0, 1}) {
    const HopResult r = hop(hop_for(support), 10.0);
    EXPECT_LT(r.fell_at, 0.0) << "support " << support << ": fell at " << r.fell_at << " s";
    EXPECT_EQ(r.flights, hop_for(support).hop_count) << "support " << support;
    EXPECT_GT(r.free_up, 6.0) << "support " << support << ": the free foot up from the lift to the end";
  }
}

TEST(StanceController, AHopWithoutItsPlacementInTheAirFalls) {
  StanceParams p = hop_for(0);
  p.hop_cd = p.hop_cv = p.hop_cd_lat = p.hop_cv_lat = 0.0;
  const HopResult r = hop(p, 10.0);
  EXPECT_GE(r.flights, 1) << "it still hops";
  EXPECT_GT(r.fell_at, 0.0) << "without the landing placement it should fall";
}

TEST(StanceController, AHopCrouchesPushesStraightFliesAndSettles) {
  auto spec = testing::humanoid15();
  const StanceController c(*spec, hop_for(0));
  const StanceParams& p = c.params();
  const double first = p.shift + p.dwell + p.lift + p.hop_delay;
  EXPECT_EQ(c.hop_at(first - 0.01).knee, 0.0);
  EXPECT_GT(c.hop_at(first + 0.9 * p.hop_dip).knee, 0.5 * p.hop_crouch) << "the crouch";
  const StanceController::Hop push = c.hop_at(first + p.hop_dip + 0.5 * p.hop_push);
  EXPECT_DOUBLE_EQ(push.knee, -p.knee) << "the support knee straight";
  EXPECT_DOUBLE_EQ(push.ankle, p.hop_toe);
  EXPECT_FALSE(push.air);
  const StanceController::Hop air = c.hop_at(first + p.hop_dip + p.hop_push + 0.5 * p.hop_air);
  EXPECT_TRUE(air.air);
  EXPECT_DOUBLE_EQ(air.knee, p.hop_land);
  EXPECT_EQ(c.hop_at(first + p.hop_dip + p.hop_push + p.hop_air + p.hop_settle + 0.01).knee, 0.0) << "settled";
  EXPECT_EQ(c.hop_at(first + p.hop_count * p.hop_period + 0.5 * p.hop_dip).knee, 0.0) << "hop_count hops";
  EXPECT_EQ(StanceController(*spec, stance_for(0)).hop_at(first + 0.5 * p.hop_dip).knee, 0.0) << "a stand does not hop";
}

TEST(StanceController, WithoutSidewaysBalanceTheSamePoseFalls) {
  StanceParams p = stance_for(0);
  p.ka_lateral = p.kv_lateral = 0.0;
  EXPECT_GT(stand(p, 10.0).fell_at, 0.0) << "sideways feedback off: it should fall";
}

TEST(StanceController, WeightFirstThenTheLift) {
  auto spec = testing::humanoid15();
  const StanceController c(*spec, stance_for(1));
  const StanceParams& p = c.params();
  EXPECT_EQ(c.ramp_at(0.5 * p.shift), 0.0) << "no lift while the weight moves";
  EXPECT_GT(c.shift_at(0.5 * p.shift), 0.3);
  EXPECT_EQ(c.shift_at(p.shift + 0.01), 1.0);
  EXPECT_EQ(c.ramp_at(p.shift + p.dwell + p.lift + 0.01), 1.0);
  StanceParams both;  // a pose on both feet ramps from the start and never shifts
  const StanceController d(*spec, both);
  EXPECT_EQ(d.shift_at(5.0), 0.0);
  EXPECT_GT(d.ramp_at(0.5 * both.lift), 0.0);
}

// On both feet (held arm poses): it stands 10 s with the feet where they were.
TEST(StanceController, BothFeetStandsTenSecondsWhereItStood) {
  auto spec = testing::humanoid15();
  const int lf = spec->body_index("left_foot"), rf = spec->body_index("right_foot");
  double apart = 0.0, drift = 0.0;
  const double fell = alone(both_feet_for(), 10.0, [&](auto at, double) {
    apart = at(lf, 1) - at(rf, 1);
    drift = std::max(drift, std::hypot(at(0, 0), at(0, 1)));
  });
  EXPECT_LT(fell, 0.0) << "fell at " << fell << " s";
  EXPECT_NEAR(apart, 0.18, 0.02) << "the feet at hip width";
  EXPECT_LT(drift, 0.05) << "the pelvis over the feet";
}

// The squat: the pelvis below the check's 0.68 m (70 % of standing) from the end of the descent
// to the end, both feet flat where they stood; with the hips' yaw servo on (as on straight legs)
// the same squat does not hold (so the test can fail).
TEST(StanceController, Humanoid15SquatsOnBothFeetAndHoldsIt) {
  auto spec = testing::humanoid15();
  const int lf = spec->body_index("left_foot"), rf = spec->body_index("right_foot");
  auto squat = [&](const StanceParams& p, double* low, double* feet_moved) {
    const auto s0 = sim::World(spec).body_states();
    *low = 0.0;
    *feet_moved = 0.0;
    return alone(p, 10.0, [&](auto at, double dt) {
      if (at(0, 2) <= 0.68 && at(lf, 2) < 0.1 && at(rf, 2) < 0.1) *low += dt;
      for (int f : {lf, rf})
        *feet_moved = std::max(*feet_moved, std::hypot(at(f, 0) - s0[model::body_index(f, 0)],
                                                        at(f, 1) - s0[model::body_index(f, 1)]));
    });
  };
  double low = 0.0, moved = 0.0;
  const double fell = squat(squat_for(), &low, &moved);
  EXPECT_LT(fell, 0.0) << "fell at " << fell << " s";
  EXPECT_GT(low, 6.0) << "s with the pelvis at squat depth and the feet down";
  EXPECT_LT(moved, 0.05) << "m: the feet stay where they stood";
  StanceParams yaw = squat_for();
  yaw.yaw_servo = true;
  double low_yaw = 0.0;
  const double fell_yaw = squat(yaw, &low_yaw, &moved);
  EXPECT_TRUE(fell_yaw >= 0.0 || low_yaw < 0.5 * low) << "fell at " << fell_yaw << " s, low " << low_yaw << " s";
}

TEST(StanceController, ModelsWithoutTheLegJointsAreNotSupported) {
  auto spec = testing::arm_model();
  const StanceController c(*spec, stance_for(0));
  EXPECT_FALSE(c.supported());
  PredictiveSampler planner(spec, PlannerConfig{}, 1.0 / 30.0);
  EXPECT_THROW(planner.set_legs(std::make_shared<StanceController>(*spec, stance_for(0))), std::invalid_argument);
}

// Under the planner as a project runs a stance skill (seed 1, deterministic): the legs the
// controller's, the rest planned against the posture layer of `instruction` (reward/
// posture_reward.h: the balance terms a project adds to every skill's program), the bodies the
// skill's reward reads as the exploration focus and the arms and neck background joints (at full
// noise the arms threw it over). The real world and the rollouts step the same feedback.
// on_frame(at) per control step, at(body, axis) a body's position; returns the lowest head height.
template <class OnFrame>
double under_planner(const StanceParams& stance, const std::string& instruction, const std::vector<int>& focus,
                     double seconds, OnFrame on_frame, double max_target_speed = 0.0) {
  auto spec = testing::humanoid15();
  PreviewConfig c;
  c.planner.deterministic = true;
  c.planner.seed = 1;
  c.planner.max_target_speed = max_target_speed;
  c.stance = stance;
  std::shared_ptr<env::BatchReward> posture = reward::make_posture_reward(*spec, instruction);
  EXPECT_NE(posture, nullptr);
  Preview p(spec, c, posture);
  EXPECT_TRUE(p.has_leg_controller());
  p.set_exploration_focus(focus, false);
  double min_head = 10.0;
  p.run_for(seconds, [&](const PreviewFrame& f) {
    auto at = [&](int b, int k) -> double { return f.body_states[model::body_index(b, model::body_state::kPos + k)]; };
    min_head = std::min(min_head, at(2, 2));
    on_frame(at);
    return true;
  });
  return min_head;
}

const double kStep = 1.0 / PreviewConfig{}.control_hz;  // s per frame of under_planner

TEST(StancePlanner, Humanoid15StandsOnOneLegUnderMpc) {
  auto spec = testing::humanoid15();
  const int lf = spec->body_index("left_foot"), rf = spec->body_index("right_foot");
  double lifted = 0.0;
  const double min_head = under_planner(stance_for(0), "stand on one leg", {lf, rf}, 5.0, [&](auto at) {
    if (at(rf, 2) - at(lf, 2) >= 0.1) lifted += kStep;
  });
  EXPECT_GT(min_head, 1.3) << "stayed up (head at 1.48 m standing)";
  EXPECT_GT(lifted, 2.0) << "the right foot up after the 2.1 s shift and lift";
}

// The knee raise was tuned here: parameters that stood alone fell under the planner's arm motions.
TEST(StancePlanner, Humanoid15RaisesTheLeftKneeUnderMpc) {
  auto spec = testing::humanoid15();
  const int shin = spec->body_index("left_shin");
  double up = 0.0;
  const double min_head = under_planner(knee_raise_for(1), "raise the left knee", {0, shin}, 6.0, [&](auto at) {
    if (at(shin, 2) >= at(0, 2) - 0.3) up += kStep;
  });
  EXPECT_GT(min_head, 1.3) << "stayed up (head at 1.48 m standing)";
  EXPECT_GT(up, 3.5) << "the knee up from about 1.6 s";
}

// It kicks and stands to 8 s, 5 s after the kick.
TEST(StancePlanner, Humanoid15KicksWithTheLeftLegUnderMpcAndStands) {
  auto spec = testing::humanoid15();
  const int foot = spec->body_index("left_foot");
  double high = 0.0;
  const double min_head = under_planner(kick_for(1), "kick with the left leg", {0, foot}, 8.0, [&](auto at) {
    if (at(foot, 0) - at(0, 0) >= 0.3) high = std::max(high, at(foot, 2));
  });
  EXPECT_GT(min_head, 1.3) << "stayed up (head at 1.48 m standing)";
  EXPECT_GE(high, 0.4) << "the kick: the foot high and ahead of the pelvis";
}

// It hops and stands to 7 s, 4 s after the hop (the planner has the arms, at most 1 rad/s as the
// plan hint bounds them).
TEST(StancePlanner, Humanoid15HopsOnTheLeftLegUnderMpcAndStands) {
  auto spec = testing::humanoid15();
  const int lf = spec->body_index("left_foot"), rf = spec->body_index("right_foot");
  double highest_left = 0.0;
  const double left0 = sim::World(spec).body_states()[model::body_index(lf, 2)];
  const double min_head = under_planner(hop_for(0), "hop on the left leg", {0, lf, rf}, 7.0, [&](auto at) {
    if (at(rf, 2) - at(lf, 2) >= 0.05) highest_left = std::max(highest_left, at(lf, 2) - left0);
  }, 1.0);
  EXPECT_GT(min_head, 1.3) << "stayed up (head at 1.48 m standing)";
  EXPECT_GT(highest_left, 0.03) << "the left foot left the floor with the right one up";
}

}  // namespace
}  // namespace grove::plan
