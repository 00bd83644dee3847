// Walks the registry: every task builds and steps, every author answers, every
// solver and scorer the project accepts is known to its library.
#include "engine/project/registry.h"

#include <gtest/gtest.h>

#include <set>

#include "engine/env/task_registry.h"
#include "engine/learn/algorithm.h"
#include "engine/model/model_loader.h"
#include "engine/project/project_file.h"
#include "engine/reward/author/offline_author.h"
#include "engine/reward/program/reward_inputs.h"
#include "engine/reward/program/reward_program.h"
#include <cmath>
#include "engine/reward/score/scorer.h"

using namespace grove;

TEST(Registry, HasEveryKindAndUniqueNames) {
  std::set<std::string> seen;
  for (const auto& e : project::registry()) {
    EXPECT_FALSE(e.description.empty()) << e.kind << " " << e.name;
    EXPECT_TRUE(seen.insert(e.kind + "/" + e.name).second) << "duplicate " << e.kind << "/" << e.name;
  }
  for (const char* kind : {"task", "author", "scorer", "solver"})
    EXPECT_FALSE(project::registry_names(kind).empty()) << kind;
  EXPECT_NE(project::find_entry("solver", "mpc"), nullptr);
  EXPECT_EQ(project::find_entry("solver", "genetic"), nullptr);
}

TEST(Registry, EveryTaskBuildsResetsAndSteps) {
  auto spec = std::make_shared<const model::ModelSpec>(
      model::load_model(std::string(GROVE_SOURCE_DIR) + "/models/humanoid15.xml"));
  for (const auto& name : project::registry_names("task")) {
    env::TaskConfig tc;
    tc.task = name;
    const env::TaskInfo* info = env::find_task(name);
    ASSERT_NE(info, nullptr) << name;
    if (info->needs_reward) {
      // A skill needs a reward program: the offline author writes one.
      tc.spec = spec;
      reward::OfflineAuthor author;
      auto r = author.author("raise both arms above your head", reward::reward_model_info(*spec));
      ASSERT_TRUE(r.ok) << r.message;
      tc.reward = std::shared_ptr<env::BatchReward>(reward::RewardProgram::create(r.source, reward::reward_model_info(*spec)));
    }
    std::unique_ptr<env::Env> e = env::make_task(tc);
    env::Info i;
    std::vector<float> obs = e->reset(1, env::ResetOptions{}, &i);
    EXPECT_EQ(static_cast<int>(obs.size()), e->obs_dim()) << name;
    env::StepResult s = e->step(std::vector<float>(e->act_dim(), 0.0f));
    EXPECT_EQ(static_cast<int>(s.obs.size()), e->obs_dim()) << name;
    EXPECT_TRUE(std::isfinite(s.reward)) << name;
  }
}

TEST(Registry, SolversAndScorersAreKnownToTheirLibraries) {
  std::set<std::string> algos;
  for (const auto& a : learn::algorithm_names()) algos.insert(a);
  for (const auto& s : project::registry_names("solver")) {
    if (s != "mpc") {
      EXPECT_TRUE(algos.count(s)) << s;
    }
  }
  std::set<std::string> scorers;
  for (const auto& s : reward::score::scorer_names()) scorers.insert(s);
  for (const auto& s : project::registry_names("scorer")) EXPECT_TRUE(scorers.count(s)) << s;
}

TEST(Registry, ProjectChoicesFollowTheRegistry) {
  // A solver the registry lacks is rejected by the project reader with the list.
  try {
    project::parse_project("schema = 1\n[solver]\nname = \"genetic\"\n", "x.toml");
    FAIL() << "accepted an unknown solver";
  } catch (const project::ProjectError& e) {
    std::string msg = e.what();
    for (const auto& s : project::registry_names("solver")) EXPECT_NE(msg.find(s), std::string::npos) << msg;
  }
}
