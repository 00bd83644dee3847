// Acceptance 1 end to end on the real pieces: humanoid15, the GL frame source
// (studio style), the tiny CLIP-shaped TorchScript model, the clip scorer as the
// reward of a skill task, and one PPO training iteration.
#include <gtest/gtest.h>

#include <cmath>
#include <memory>

#include "engine/env/tasks.h"
#include "engine/env/vec_env.h"
#include "engine/learn/algorithm.h"
#include "engine/model/kinematics.h"
#include "engine/model/model_loader.h"
#include "engine/reward/score/clip_scorer.h"
#include "engine/reward/score/scorer_reward.h"
#include "render/frame_source_gl.h"
#include "render/gl_context.h"
#include "render/mannequin.h"
#include "tests/engine/reward/score/score_fixtures.h"

using namespace grove;
using namespace grove::reward::score;

TEST(RenderChain, GlFramesClipScorerRewardAndOnePpoIteration) {
  std::unique_ptr<render::GlFrameSource> frames;
  try {
    frames = std::make_unique<render::GlFrameSource>();
  } catch (const std::exception& e) {
    GTEST_SKIP() << "no headless GL backend here: " << e.what();
  }
  auto spec = std::make_shared<const model::ModelSpec>(
      model::load_model(std::string(GROVE_SOURCE_DIR) + "/models/humanoid15.xml"));
  const std::string dir = test::temp_dir("render_chain");
  write_tiny_clip_model(dir + "/tiny.pt");
  auto clip = std::shared_ptr<ClipModel>(ClipModel::load(dir + "/tiny.pt"));
  auto text = std::make_shared<ClipText>(
      clip, std::make_shared<const ClipTokenizer>(ClipTokenizer::from_merges_text(test::tiny_merges())));
  ClipScorerOptions o;
  o.style = "studio";
  o.camera = "ring:5";
  auto scorer = std::make_shared<ClipScorer>(text, frames.get(), o);

  // Two poses: render -> preprocess -> encode -> score.
  ScoreBatch b;
  b.spec = spec.get();
  b.instruction = "arms up";
  b.n = 2;
  b.bodies = static_cast<int>(spec->bodies.size());
  std::vector<double> q = model::default_dof_positions(*spec);
  for (int i = 0; i < 2; ++i) {
    std::vector<float> s = model::forward_kinematics(*spec, q);
    b.body_states.insert(b.body_states.end(), s.begin(), s.end());
    for (auto& v : q) v += 0.3;  // second pose differs
  }
  std::vector<float> s;
  try {
    s = scorer->score(b);
  } catch (const render::AssetError& e) {
    GTEST_SKIP() << "studio mannequin asset missing: " << e.what();
  }
  ASSERT_EQ(s.size(), 2u);
  for (float v : s) EXPECT_TRUE(std::isfinite(v));

  // As the reward of a skill task, then one PPO iteration.
  auto reward = std::make_shared<ScorerReward>(scorer, *spec, "arms up");
  env::CharacterEnvConfig cfg;
  cfg.max_steps = 20;
  env::VecEnvOptions vo;
  vo.num_envs = 2;
  env::VecEnv venv([&](int) { return std::make_unique<env::SkillTask>(spec, cfg, reward); }, vo);
  auto algo = learn::make_algorithm("ppo", {{"rollout_steps", "4"}, {"epochs", "1"}, {"minibatches", "1"}},
                                    venv.obs_dim(), venv.act_dim(), 1);
  algo->start(venv, 1);
  learn::IterationStats st = algo->iterate(venv);
  EXPECT_EQ(algo->iterations(), 1);
  EXPECT_EQ(algo->env_steps(), 8);
  (void)st;
}
