// [reward.component_weights] in a headless run: the language term is the program's total with
// each named component re-weighted, the weights survive a program swap, and a weight on a
// component the program does not have is reported.
#include "engine/project/reward_setup.h"

#include <gtest/gtest.h>

#include <cmath>

#include "engine/env/weighted_reward.h"
#include "engine/model/model_loader.h"
#include "engine/reward/combined_reward.h"
#include "engine/reward/program/reward_program.h"
#include "engine/model/body_state.h"

using namespace grove;

namespace {

struct Messages : project::RunObserver {
  std::vector<std::string> lines;
  void message(const std::string& text) override { lines.push_back(text); }
};

struct Fixture {
  project::Project project;
  std::shared_ptr<model::ModelSpec> spec;
  env::StepBatch batch;
  Fixture() {
    project.file = std::string(GROVE_SOURCE_DIR) + "/projects/quickstart.toml";
    project.task.instruction = "raise both arms above your head";
    // The component weights act inside R_L; the posture layer (its own tests) would gate
    // these synthetic poses and add its own message.
    project.reward.w_posture = 0.0;
    spec = std::make_shared<model::ModelSpec>(model::load_model(std::string(GROVE_SOURCE_DIR) + "/models/humanoid15.xml"));
    const int n = 3, bodies = static_cast<int>(spec->bodies.size());
    batch.resize(n, bodies, 28);
    // Three different poses: bodies at rising heights, upright quaternions.
    for (int i = 0; i < n; ++i)
      for (int b = 0; b < bodies; ++b) {
        float* s = &batch.body_states[(static_cast<size_t>(i) * bodies + b) * model::kBodyStateWidth];
        s[2] = 0.1f * b + 0.3f * i;
        s[model::body_state::kQuatW] = 1.0f;
      }
  }
};

// The component of the program's terms with the largest magnitude in row 0.
size_t strongest(const env::RewardTerms& t) {
  size_t best = 0;
  for (size_t c = 1; c < t.values.size(); ++c)
    if (std::fabs(t.values[c][0]) > std::fabs(t.values[best][0])) best = c;
  return best;
}

}  // namespace

TEST(RewardSetup, ComponentWeightsReweightTheLanguageTerm) {
  Fixture f;
  project::RunReward plain = project::setup_reward(f.project, *f.spec, "", nullptr);
  // Always a WeightedReward (weights set later need a place); with no weights the
  // language term is the program's total, bit for bit.
  ASSERT_NE(plain.weighted, nullptr);
  const env::RewardTerms t = plain.program->evaluate(f.batch);
  const env::RewardTerms tw = plain.weighted->evaluate(f.batch);
  ASSERT_EQ(tw.total.size(), t.total.size());
  for (size_t i = 0; i < t.total.size(); ++i) EXPECT_EQ(tw.total[i], t.total[i]) << "row " << i;
  ASSERT_FALSE(t.names.empty());
  const size_t c = strongest(t);
  ASSERT_GT(std::fabs(t.values[c][0]), 1e-4) << "every component is 0 on the test poses";

  f.project.reward.component_weights = {{t.names[c], 3.0}};
  Messages log;
  project::RunReward weighted = project::setup_reward(f.project, *f.spec, "", &log);
  ASSERT_NE(weighted.weighted, nullptr);
  for (const auto& l : log.lines) EXPECT_EQ(l.find("component_weights"), std::string::npos) << l;
  const env::RewardTerms w = weighted.combined->evaluate(f.batch);
  const env::RewardTerms p = plain.combined->evaluate(f.batch);
  ASSERT_EQ(w.names[0], "language");
  for (size_t i = 0; i < static_cast<size_t>(f.batch.n); ++i) {
    EXPECT_NEAR(w.values[0][i], p.values[0][i] + 2.0f * t.values[c][i], 1e-4) << "row " << i;
    EXPECT_NEAR(w.total[i] - p.total[i], 2.0f * t.values[c][i], 1e-4) << "row " << i;
  }

  // A swapped-in program (regeneration, the studio's editor) keeps the weights.
  weighted.program = std::shared_ptr<reward::RewardProgram>(
      reward::RewardProgram::create(weighted.source, reward::reward_model_info(*f.spec)));
  project::install_language_program(weighted);
  const env::RewardTerms after = weighted.combined->evaluate(f.batch);
  for (size_t i = 0; i < static_cast<size_t>(f.batch.n); ++i) EXPECT_NEAR(after.values[0][i], w.values[0][i], 1e-5);
}

TEST(RewardSetup, AWeightOnAMissingComponentIsReported) {
  Fixture f;
  f.project.reward.component_weights = {{"no_such_component", 2.0}};
  Messages log;
  project::RunReward r = project::setup_reward(f.project, *f.spec, "", &log);
  ASSERT_EQ(log.lines.size(), 1u) << (log.lines.empty() ? "" : log.lines[0] + " | " + log.lines.back());
  EXPECT_NE(log.lines[0].find("reward.component_weights.no_such_component"), std::string::npos) << log.lines[0];
  EXPECT_NE(log.lines[0].find("it has: "), std::string::npos) << log.lines[0];
  // Nothing else changes.
  project::Project none = f.project;
  none.reward.component_weights.clear();
  project::RunReward plain = project::setup_reward(none, *f.spec, "", nullptr);
  const env::RewardTerms a = r.combined->evaluate(f.batch), b = plain.combined->evaluate(f.batch);
  for (size_t i = 0; i < static_cast<size_t>(f.batch.n); ++i) EXPECT_FLOAT_EQ(a.total[i], b.total[i]);
}
