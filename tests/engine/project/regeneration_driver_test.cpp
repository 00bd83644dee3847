// The regeneration rule (seed 000 C.1) wired to a run: a scorer whose score keeps
// falling below 0.1 makes the driver ask the author again and swap the program.
#include "engine/project/regeneration_driver.h"

#include <gtest/gtest.h>

#include <filesystem>

#include "engine/model/model_loader.h"
#include "engine/reward/combined_reward.h"
#include "engine/reward/program/reward_program.h"
#include "engine/reward/score/scorer.h"
#include "engine/model/body_state.h"

using namespace grove;
namespace fs = std::filesystem;

namespace {

// A scorer scripted by the test: the score of each call comes from a list.
class ScriptedScorer : public reward::score::Scorer {
 public:
  explicit ScriptedScorer(std::vector<float> scores) : scores_(std::move(scores)) {}
  std::string name() const override { return "scripted"; }
  std::vector<float> score(const reward::score::ScoreBatch& b) override {
    float s = scores_[std::min(calls_++, scores_.size() - 1)];
    return std::vector<float>(b.n, s);
  }

 private:
  std::vector<float> scores_;
  size_t calls_ = 0;
};

struct Fixture {
  project::Project project;
  std::shared_ptr<model::ModelSpec> spec;
  std::string run_dir;
  env::StepBatch batch;
  explicit Fixture(const std::string& name) {
    project.file = std::string(GROVE_SOURCE_DIR) + "/projects/quickstart.toml";
    project.task.instruction = "raise both arms above your head";
    project.reward.w_vision = 1.0;
    spec = std::make_shared<model::ModelSpec>(model::load_model(std::string(GROVE_SOURCE_DIR) + "/models/humanoid15.xml"));
    run_dir = (fs::temp_directory_path() / ("grove_regen_" + name)).string();
    fs::remove_all(run_dir);
    fs::create_directories(run_dir);
    batch.resize(2, static_cast<int>(spec->bodies.size()), 28);
    for (int i = 0; i < 2; ++i)
      for (size_t b = 0; b < spec->bodies.size(); ++b) batch.body_states[model::body_index((i * spec->bodies.size() + b), model::body_state::kQuatW)] = 1.0f;
  }
  ~Fixture() { fs::remove_all(run_dir); }
};

}  // namespace

TEST(RegenerationDriver, FallingVisionScoreRegeneratesAndSwaps) {
  Fixture f("falls");
  // 0.5, then eight strict decreases ending below 0.1.
  std::vector<float> s{0.5f, 0.45f, 0.4f, 0.35f, 0.3f, 0.25f, 0.2f, 0.15f, 0.09f};
  project::VisionDeps deps;
  deps.scorer = std::make_shared<ScriptedScorer>(s);
  project::RunReward reward = project::setup_reward(f.project, *f.spec, f.run_dir, nullptr, deps);
  ASSERT_TRUE(reward.vision);
  project::RegenerationDriver driver(f.project, *f.spec, f.run_dir, &reward);
  std::string fired;
  int fired_at = -1;
  for (size_t it = 0; it < s.size(); ++it) {
    env::RewardTerms t = reward.combined->evaluate(f.batch);  // one "iteration" of one step
    ASSERT_EQ(t.names[1], "vision");
    EXPECT_FLOAT_EQ(t.values[1][0], s[it]);
    std::string src = driver.after_iteration();
    if (!src.empty() && fired.empty()) fired = src, fired_at = static_cast<int>(it);
  }
  ASSERT_FALSE(fired.empty()) << "the rule never fired";
  EXPECT_EQ(fired_at, 8);
  int before = reward.combined->language_version();
  EXPECT_EQ(driver.install(fired), "");
  EXPECT_EQ(reward.combined->language_version(), before + 1);
  EXPECT_EQ(reward.version, 2);
  EXPECT_EQ(driver.regenerations(), 1);
  EXPECT_TRUE(fs::exists(fs::path(f.run_dir) / "reward" / "program_v2.py"));
  ASSERT_FALSE(driver.messages().empty());
  // The offline author is deterministic: the note says the program did not change.
  EXPECT_NE(reward.provenance.find("identical"), std::string::npos) << reward.provenance;
}

TEST(RegenerationDriver, SevenDecreasesOrAScoreAboveThresholdDoNotFire) {
  Fixture f("holds");
  std::vector<float> s{0.9f, 0.8f, 0.7f, 0.6f, 0.5f, 0.4f, 0.3f, 0.2f, 0.3f, 0.2f};
  project::VisionDeps deps;
  deps.scorer = std::make_shared<ScriptedScorer>(s);
  project::RunReward reward = project::setup_reward(f.project, *f.spec, f.run_dir, nullptr, deps);
  project::RegenerationDriver driver(f.project, *f.spec, f.run_dir, &reward);
  for (size_t it = 0; it < s.size(); ++it) {
    reward.combined->evaluate(f.batch);
    EXPECT_EQ(driver.after_iteration(), "") << "fired at " << it;
  }
  EXPECT_EQ(driver.regenerations(), 0);
}

TEST(RegenerationDriver, ABrokenSwapKeepsTheOldProgram) {
  Fixture f("broken");
  project::VisionDeps deps;
  deps.scorer = std::make_shared<ScriptedScorer>(std::vector<float>{0.5f});
  project::RunReward reward = project::setup_reward(f.project, *f.spec, f.run_dir, nullptr, deps);
  project::RegenerationDriver driver(f.project, *f.spec, f.run_dir, &reward);
  int before = reward.combined->language_version();
  std::string err = driver.install("def compute_reward(body_pos: Tensor) -> Tensor:\n    return body_pos[:, 0, 2 +\n");
  EXPECT_FALSE(err.empty());
  EXPECT_EQ(reward.combined->language_version(), before);
  EXPECT_EQ(reward.version, 1);
}

TEST(RegenerationDriver, EnabledScorerWithoutItsModelNamesTheInstallCommand) {
  Fixture f("missing");
  f.project.scorer.enabled = true;
  f.project.scorer.config.kind = "pose2clip";
  f.project.scorer.config.pose2clip_model = "/nonexistent/pose2clip.pt";
  try {
    project::setup_reward(f.project, *f.spec, f.run_dir, nullptr, {});
    FAIL() << "accepted a missing scorer model";
  } catch (const project::ProjectError& e) {
    EXPECT_NE(std::string(e.what()).find("[scorer]"), std::string::npos) << e.what();
  }
}
