// One configuration of a project's environments and planner for `grove run` and the studio:
// sim.solver_iterations and the assist reach the worlds they build.
#include "engine/project/run_configs.h"

#include <gtest/gtest.h>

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
  EXPECT_EQ(pc.solver_iterations, 7);
  EXPECT_EQ(pc.planner.rollouts, p.solver.mpc.rollouts);
  EXPECT_EQ(pc.planner.seed, p.sim.seed);
  plan::Preview preview(spec, pc, reward.combined);
  EXPECT_EQ(preview.world().options().solver_iterations, 7);

  // The default stays the World's own.
  project::Project d;
  EXPECT_EQ(project::preview_config(d).solver_iterations, sim::WorldOptions{}.solver_iterations);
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
  EXPECT_EQ(tc.assist_kp, pc.assist.kp);
  EXPECT_EQ(tc.assist_kd, pc.assist.kd);
  EXPECT_EQ(tc.assist_max, pc.assist.max);
  EXPECT_EQ(tc.solver_iterations, project::world_options(p).solver_iterations);
  EXPECT_EQ(pc.solver_iterations, project::world_options(p).solver_iterations);
}
