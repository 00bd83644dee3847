// One configuration of a project's environments and planner for `grove run` and the studio:
// sim.solver_iterations and the assist reach the worlds they build.
#include "engine/project/run_configs.h"

#include <gtest/gtest.h>

#include "engine/env/character_env.h"
#include "engine/env/env.h"
#include "engine/model/model_loader.h"
#include "engine/project/reward_setup.h"
#include "engine/reward/combined_reward.h"

using namespace grove;

namespace {

project::Project quickstart() {
  project::Project p = project::load_project(std::string(GROVE_SOURCE_DIR) + "/projects/quickstart.toml");
  p.sim.solver_iterations = 7;
  return p;
}

std::shared_ptr<const model::ModelSpec> humanoid() {
  return std::make_shared<const model::ModelSpec>(
      model::load_model(std::string(GROVE_SOURCE_DIR) + "/models/humanoid15.xml"));
}

}  // namespace

TEST(RunConfigs, SolverIterationsReachTheEnvsAndThePlannersWorld) {
  project::Project p = quickstart();
  auto spec = humanoid();
  project::RunReward reward = project::setup_reward(p, *spec, "", nullptr);
  env::TaskConfig tc = project::task_config(p, spec, reward.combined);
  EXPECT_EQ(tc.max_steps, static_cast<int>(p.task.episode_seconds * p.sim.control_hz));
  auto e = env::make_task(tc);
  EXPECT_EQ(e->world().options().solver_iterations, 7);

  plan::PreviewConfig pc = project::preview_config(p);
  EXPECT_EQ(pc.world.solver_iterations, 7);
  EXPECT_EQ(pc.planner.rollouts, p.solver.mpc.rollouts);
  EXPECT_EQ(pc.planner.seed, p.sim.seed);
  plan::Preview preview(spec, pc, reward.combined);
  EXPECT_EQ(preview.world().options().solver_iterations, 7);

  // The default stays the World's own.
  project::Project d;
  EXPECT_EQ(project::preview_config(d).world.solver_iterations, sim::WorldOptions{}.solver_iterations);
}

TEST(RunConfigs, SkillTaskWithoutRewardNamesTheProject) {
  project::Project p = quickstart();
  try {
    project::task_config(p, humanoid(), nullptr);
    FAIL() << "no error";
  } catch (const project::ProjectError& e) {
    EXPECT_NE(std::string(e.what()).find("quickstart.toml"), std::string::npos) << e.what();
  }
}

TEST(RunConfigs, SolverIterationsOutOfRangeAreNamed) {
  project::Project p = quickstart();
  p.sim.solver_iterations = 0;
  bool named = false;
  for (const auto& s : project::check_project(p)) named = named || s.find("sim.solver_iterations") != std::string::npos;
  EXPECT_TRUE(named);
}

// The assist gains are resolved once (0 in the file = sim/upright_assist.h's default) and the
// task and the planner get the same numbers.
TEST(RunConfigs, AssistGainsResolvedOnceForTaskAndPlanner) {
  project::Project p = quickstart();
  p.assist.upright = true;
  const sim::UprightAssistGains def;
  sim::UprightAssistGains g = project::assist_gains(p);
  EXPECT_EQ(g.kp, def.kp);
  EXPECT_EQ(g.kd, def.kd);
  p.assist.kp = 123.0;
  p.assist.kd = 4.5;
  g = project::assist_gains(p);
  EXPECT_EQ(g.kp, 123.0);
  EXPECT_EQ(g.kd, 4.5);
  EXPECT_EQ(g.max, def.max);
  auto reward = std::make_shared<reward::CombinedReward>(nullptr, project::reward_weights(p));
  const env::TaskConfig tc = project::task_config(p, humanoid(), reward);
  const plan::PreviewConfig pc = project::preview_config(p);
  EXPECT_EQ(tc.assist.kp, pc.assist.gains.kp);
  EXPECT_EQ(tc.assist.kd, pc.assist.gains.kd);
  EXPECT_EQ(tc.assist.max, pc.assist.gains.max);
  EXPECT_EQ(tc.world.solver_iterations, project::world_options(p).solver_iterations);
  EXPECT_EQ(pc.world.solver_iterations, project::world_options(p).solver_iterations);
  // The env gets the struct whole: the gains it pushes with are the project's.
  auto e = env::make_task(tc);
  const auto* ce = dynamic_cast<const env::CharacterEnv*>(e.get());
  ASSERT_NE(ce, nullptr);
  EXPECT_EQ(ce->config().assist.kp, 123.0);
  EXPECT_EQ(ce->config().assist.kd, 4.5);
  EXPECT_EQ(ce->config().world.solver_iterations, 7);
}

// The owners check their structs once, for every stage that takes them: an invalid struct
// is refused by the task factory, the preview and grove check with the same field named.
TEST(RunConfigs, OwnersRefuseInvalidStructsEverywhere) {
  sim::WorldOptions bad_world;
  bad_world.solver_iterations = 0;
  EXPECT_NE(sim::check_world_options(bad_world).find("solver_iterations"), std::string::npos);
  EXPECT_EQ(sim::check_world_options(sim::WorldOptions{}), "");
  sim::UprightAssistGains bad_gains;
  bad_gains.kd = -2;
  EXPECT_NE(sim::check_assist_gains(bad_gains).find("kd = -2"), std::string::npos);
  EXPECT_EQ(sim::check_assist_gains(sim::UprightAssistGains{}), "");

  env::TaskConfig tc;
  tc.task = "hold";
  tc.spec = humanoid();
  tc.world = bad_world;
  EXPECT_THROW(env::make_task(tc), std::invalid_argument);
  tc.world = {};
  tc.assist = bad_gains;
  EXPECT_THROW(env::make_task(tc), std::invalid_argument);

  plan::PreviewConfig pc;
  pc.assist.gains = bad_gains;
  try {
    plan::Preview preview(humanoid(), pc, nullptr);
    FAIL() << "no error";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("preview.assist.kd"), std::string::npos) << e.what();
  }

  project::Project p = quickstart();
  p.assist.kd = -2;
  bool named = false;
  for (const auto& s : project::check_project(p)) named = named || s.find("assist.kd") != std::string::npos;
  EXPECT_TRUE(named);
}

// The skill's planning hints (reward/author/plan_hints.h) reach the planner: a held body-part
// pose gets key poses and the bounded target speed, a motion (a throw) neither, a lowering
// skill key poses at full speed; a project's own max_target_speed or held_pose_target_speed = 0 wins.
TEST(RunConfigs, PlanHintsOfTheInstructionReachThePlanner) {
  project::Project p = quickstart();
  EXPECT_EQ(p.solver.mpc.held_pose_target_speed, 3.0) << "on by default, with the two-foot stance (plan_hints.h)";
  EXPECT_FALSE(project::preview_config(p).planner.key_poses);
  auto cfg = [&](const std::string& instruction) {
    p.task.instruction = instruction;
    return project::preview_config(p).planner;
  };
  plan::PlannerConfig hips = cfg("put your hands on your hips");
  EXPECT_TRUE(hips.key_poses);
  EXPECT_DOUBLE_EQ(hips.max_target_speed, 3.0);
  plan::PlannerConfig throw_ball = cfg("throw a ball");
  EXPECT_FALSE(throw_ball.key_poses);
  EXPECT_EQ(throw_ball.max_target_speed, 0.0);
  plan::PlannerConfig bow = cfg("bow at a right angle");
  EXPECT_TRUE(bow.key_poses);
  EXPECT_EQ(bow.max_target_speed, 0.0);
  // "raise both arms" moves far from standing too, but key poses made it fail (README, 'Key poses').
  EXPECT_FALSE(cfg("raise both arms above the head").key_poses);

  p.solver.mpc.max_target_speed = 1.25;
  EXPECT_DOUBLE_EQ(cfg("put your hands on your hips").max_target_speed, 1.25);
  p.solver.mpc.max_target_speed = 0.0;
  p.solver.mpc.held_pose_target_speed = 0.0;
  hips = cfg("put your hands on your hips");
  EXPECT_FALSE(hips.key_poses);
  EXPECT_EQ(hips.max_target_speed, 0.0);
}

// Moving skills get the gait (plan/gait_controller.h) with their turn; standing skills, the
// directions the gait does not walk yet and `gait = false` do not.
TEST(RunConfigs, WalkingAndTurningGetTheGaitOthersDoNot) {
  project::Project p = quickstart();
  auto gait = [&](const std::string& instruction) {
    p.task.instruction = instruction;
    return project::preview_config(p).gait;
  };
  ASSERT_TRUE(gait("walk forward").has_value());
  EXPECT_EQ(gait("walk forward")->turn, 0.0);
  ASSERT_TRUE(gait("turn left").has_value());
  EXPECT_NEAR(gait("turn left")->turn, 3.14159265 / 2, 1e-6);
  EXPECT_NEAR(gait("turn right by 45 degrees")->turn, -3.14159265 / 4, 1e-6);
  EXPECT_TRUE(gait("walking while sipping water").has_value());
  EXPECT_DOUBLE_EQ(project::preview_config(p).planner.max_target_speed, p.solver.mpc.held_pose_target_speed)
      << "the cup at the mouth is a held pose: its targets bounded";
  EXPECT_DOUBLE_EQ(gait("walk forward").has_value() ? project::preview_config(p).planner.max_target_speed : -1, 0.0)
      << "walking alone: the arms unbounded";
  EXPECT_FALSE(gait("raise both arms above the head").has_value());
  ASSERT_TRUE(gait("walk backward slowly").has_value());
  EXPECT_DOUBLE_EQ(gait("walk backward slowly")->speed, -0.5) << "backward, at the speed asked";
  ASSERT_TRUE(gait("walk sideways to the left").has_value()) << "side steps";
  EXPECT_GT(gait("walk sideways to the left")->lateral_speed, 0.0);
  EXPECT_DOUBLE_EQ(project::preview_config(p).planner.max_target_speed, 1.0) << "the arms bounded";
  EXPECT_LT(gait("walk sideways to the right")->lateral_speed, 0.0);
  EXPECT_FALSE(gait("run forward at 3 m/s").has_value()) << "nor does it run";
  p.solver.mpc.gait = false;
  EXPECT_FALSE(gait("walk forward").has_value());
}

TEST(RunConfigs, OneLegPosesGetTheStanceOnTheNamedLeg) {
  project::Project p = quickstart();
  auto stance = [&](const std::string& instruction) {
    p.task.instruction = instruction;
    return project::preview_config(p).stance;
  };
  ASSERT_TRUE(stance("stand on one leg").has_value());
  EXPECT_EQ(stance("stand on one leg")->support, 0) << "the left leg unless named";
  EXPECT_EQ(stance("stand on the right leg")->support, 1);
  ASSERT_TRUE(stance("bend the right knee").has_value());
  EXPECT_EQ(stance("bend the right knee")->support, 0) << "the other leg stands";
  ASSERT_TRUE(stance("raise the left knee").has_value());
  EXPECT_EQ(stance("raise the left knee")->support, 1) << "the other leg stands";
  EXPECT_GT(stance("raise the left knee")->free_hip, 1.0) << "the knee raise: the thigh forward";
  EXPECT_LT(stance("bend the right knee")->free_hip, 0.5) << "a bent knee: the foot behind";
  EXPECT_EQ(stance("lift your leg")->support, 0) << "the right leg unless named";
  ASSERT_TRUE(stance("kick with the left leg").has_value());
  EXPECT_EQ(stance("kick with the left leg")->support, 1);
  EXPECT_GE(stance("kick with the left leg")->kick_knee, 0.0) << "a kick from the chamber";
  EXPECT_LT(stance("raise the left knee")->kick_knee, 0.0) << "a knee raise does not kick";
  // A hop stands on the named leg and hops on it, the arms at most 1 rad/s.
  ASSERT_TRUE(stance("hop on the left leg").has_value());
  EXPECT_EQ(stance("hop on the left leg")->support, 0);
  EXPECT_GE(stance("hop on the left leg")->hop_count, 1);
  EXPECT_EQ(stance("hop on the right leg")->support, 1);
  EXPECT_EQ(stance("stand on one leg")->hop_count, 0) << "a stand does not hop";
  p.task.instruction = "hop on the left leg";
  EXPECT_DOUBLE_EQ(project::preview_config(p).planner.max_target_speed, 1.0);
  ASSERT_TRUE(stance("hop").has_value());
  EXPECT_EQ(stance("hop")->support, 0) << "on the left leg unless named";
  EXPECT_FALSE(stance("raise both arms above the head").has_value());
  EXPECT_FALSE(stance("walk forward").has_value());
  // Held arm poses stand on both feet; a knee to the chest moves a leg and is not held on both
  // feet; arm motions keep the sampler's legs.
  ASSERT_TRUE(stance("put your hands on your hips").has_value());
  EXPECT_EQ(stance("put your hands on your hips")->support, 2);
  ASSERT_TRUE(stance("put both hands on the head").has_value());
  EXPECT_EQ(stance("put both hands on the head")->support, 2);
  EXPECT_FALSE(stance("make the letter Y").has_value());
  EXPECT_FALSE(stance("throw a ball").has_value());
  EXPECT_FALSE(stance("bring the right knee to the chest").has_value() &&
               stance("bring the right knee to the chest")->support == 2);
  // A wave on one leg stands on the named leg with the arm's targets bounded; a wave alone keeps
  // the sampler's legs and no bound (a wave is a motion).
  p.task.instruction = "wave with the left hand while standing on one leg";
  ASSERT_TRUE(project::preview_config(p).stance.has_value());
  EXPECT_EQ(project::preview_config(p).stance->support, 0);
  EXPECT_DOUBLE_EQ(project::preview_config(p).planner.max_target_speed, 2.0);
  EXPECT_FALSE(stance("wave the right hand").has_value());
  EXPECT_DOUBLE_EQ(project::preview_config(p).planner.max_target_speed, 0.0);
  EXPECT_FALSE(project::preview_config(p).planner.key_poses && stance("stand on one leg").has_value());
  p.solver.mpc.stance = false;
  EXPECT_FALSE(stance("stand on one leg").has_value());
}

// A squat, alone or with arm skills, squats on the stance controller from its step's start; with
// a gait, a one-leg pose or a kneel it does not.
TEST(RunConfigs, ASquatGetsTheStanceSquatFromItsStep) {
  project::Project p = quickstart();
  p.task.episode_seconds = 10.0;
  auto stance = [&](const std::string& instruction) {
    p.task.instruction = instruction;
    return project::preview_config(p).stance;
  };
  ASSERT_TRUE(stance("squat").has_value());
  EXPECT_EQ(stance("squat")->support, 2);
  EXPECT_GT(stance("squat")->knee, 1.2) << "both knees bent";
  EXPECT_FALSE(stance("squat")->yaw_servo);
  EXPECT_EQ(stance("squat")->start, 0.0);
  EXPECT_FALSE(project::preview_config(p).planner.key_poses) << "the legs are the controller's";
  ASSERT_TRUE(stance("raise your arms then squat").has_value());
  EXPECT_DOUBLE_EQ(stance("raise your arms then squat")->start, 5.0) << "the second of two steps";
  ASSERT_TRUE(stance("squat then raise your arms").has_value());
  EXPECT_EQ(stance("squat then raise your arms")->start, 0.0);
  EXPECT_FALSE(stance("walk forward then squat").has_value());
  EXPECT_FALSE(stance("kneel then squat").has_value());
  EXPECT_FALSE(stance("put your hands on your hips").has_value() && stance("put your hands on your hips")->knee > 0.5);
  p.solver.mpc.stance = false;
  EXPECT_FALSE(stance("squat").has_value());
}

TEST(RunConfigs, AJumpInPlaceGetsTheJumpController) {
  project::Project p = quickstart();
  auto jump = [&](const std::string& instruction) {
    p.task.instruction = instruction;
    return project::preview_config(p).jump;
  };
  ASSERT_TRUE(jump("jump in place").has_value());
  EXPECT_EQ(jump("jump in place")->jumps, 1) << "one jump, then standing";
  EXPECT_FALSE(project::preview_config(p).planner.key_poses) << "the legs are the controller's";
  EXPECT_FALSE(jump("jump forward").has_value()) << "its forward jump falls: the sampler keeps it";
  ASSERT_TRUE(jump("jump rope").has_value()) << "rope skips";
  EXPECT_EQ(jump("jump rope")->jumps, plan::rope_skips().jumps);
  EXPECT_DOUBLE_EQ(project::preview_config(p).planner.max_target_speed, 1.0) << "the arms bounded while skipping";
  EXPECT_FALSE(jump("raise both arms above the head").has_value());
  EXPECT_EQ(jump("jump in place")->land_splay, 0.0);
  ASSERT_TRUE(jump("make the letter X").has_value()) << "a jump to a wide stance";
  EXPECT_GT(jump("make the letter X")->land_splay, 0.1);
  EXPECT_GT(project::preview_config(p).planner.max_target_speed, 0.0) << "the arms bounded during the jump";
  EXPECT_FALSE(jump("make the letter Y").has_value());
  p.solver.mpc.jump = false;
  EXPECT_FALSE(jump("jump in place").has_value());
}

TEST(RunConfigs, KneelingAndSittingGetTheirKeyframes) {
  project::Project p = quickstart();
  auto keyframes = [&](const std::string& instruction) {
    p.task.instruction = instruction;
    return project::preview_config(p).keyframes;
  };
  ASSERT_TRUE(keyframes("kneel down").has_value());
  EXPECT_FALSE(keyframes("kneel down")->frames.empty());
  EXPECT_FALSE(project::preview_config(p).planner.key_poses) << "the legs are the controller's";
  ASSERT_TRUE(keyframes("sit down").has_value());
  EXPECT_NE(keyframes("sit down")->frames.back().targets, keyframes("kneel down")->frames.back().targets);
  EXPECT_FALSE(keyframes("squat").has_value());
  EXPECT_FALSE(keyframes("raise your arms then kneel").has_value()) << "the keyframes start from standing at t = 0";
  p.solver.mpc.keyframes = false;
  EXPECT_FALSE(keyframes("kneel down").has_value());
}
