// The whole chain with a tiny CLIP-shaped TorchScript model built here:
// render (fake frame source) -> preprocess -> encode -> score -> reward; and
// Pose2CLIP dataset -> training -> scorer.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <memory>
#include <fstream>
#include <random>

#include "engine/reward/score/clip_model.h"
#include "engine/reward/score/clip_preprocess.h"
#include "engine/reward/score/clip_scorer.h"
#include "engine/reward/score/pose2clip_dataset.h"
#include "engine/reward/score/pose2clip_model.h"
#include "engine/reward/score/pose2clip_scorer.h"
#include "engine/reward/score/scorer_reward.h"
#include "tests/engine/reward/score/score_fixtures.h"

namespace fs = std::filesystem;
using namespace grove;
using namespace grove::reward::score;

namespace {

struct Chain {
  model::ModelSpec spec = test::toy_spec();
  std::string dir = test::temp_dir("chain");
  std::shared_ptr<ClipModel> clip;
  std::shared_ptr<ClipText> text;
  test::BlobFrames frames;
  Chain() {
    const std::string model_path = dir + "/tiny_clip.pt";
    write_tiny_clip_model(model_path, TinyClipOptions{});
    clip = std::shared_ptr<ClipModel>(ClipModel::load(model_path));
    auto tok = std::make_shared<const ClipTokenizer>(ClipTokenizer::from_merges_text(test::tiny_merges()));
    text = std::make_shared<ClipText>(clip, tok);
  }
  ScoreBatch batch(int n, uint64_t seed) const {
    ScoreBatch b;
    b.spec = &spec;
    b.instruction = "arms up";
    b.n = n;
    b.bodies = 3;
    b.dofs = 2;
    std::mt19937 rng(static_cast<unsigned>(seed));
    std::uniform_real_distribution<double> u(-1.5, 1.5);
    for (int i = 0; i < n; ++i) {
      std::vector<double> q{u(rng), u(rng)};
      auto s = test::toy_forward(q);
      b.body_states.insert(b.body_states.end(), s.begin(), s.end());
      b.dof_pos.push_back(static_cast<float>(q[0]));
      b.dof_pos.push_back(static_cast<float>(q[1]));
    }
    return b;
  }
};

}  // namespace

TEST(ClipPreprocess, ResizeShortSideCropAndNormalise) {
  reward::Image img;
  img.width = 448;
  img.height = 300;
  img.rgb.assign(static_cast<size_t>(448) * 300 * 3, 0);
  for (size_t i = 0; i < img.rgb.size(); i += 3) {
    img.rgb[i] = 255;
    img.rgb[i + 1] = 128;
    img.rgb[i + 2] = 0;
  }
  std::vector<float> x = clip_preprocess(img, 224);
  ASSERT_EQ(x.size(), 3u * 224 * 224);
  const size_t plane = 224 * 224;
  EXPECT_NEAR(x[100], (1.0f - kClipMean[0]) / kClipStd[0], 1e-4);
  EXPECT_NEAR(x[plane + 100], (128 / 255.0f - kClipMean[1]) / kClipStd[1], 1e-4);
  EXPECT_NEAR(x[2 * plane + 100], (0.0f - kClipMean[2]) / kClipStd[2], 1e-4);
  reward::Image empty;
  EXPECT_THROW(clip_preprocess(empty, 224), std::runtime_error);
  reward::Image big = downscale_to_fit(img, 100);
  EXPECT_EQ(big.width, 100);
  EXPECT_EQ(big.height, 67);
}

TEST(ClipModel, TinyTorchScriptModelLoadsThroughTheRealLoader) {
  Chain c;
  EXPECT_EQ(c.clip->feature_dim(), 32);
  EXPECT_EQ(c.clip->input_resolution(), 224);
  std::vector<float> t = c.clip->encode_text(std::vector<int64_t>(77 * 2, 5), 2);
  EXPECT_EQ(t.size(), 64u);
  // Not a CLIP module: refused with the file named.
  const std::string junk = c.dir + "/junk.pt";
  std::ofstream(junk) << "not a model";
  try {
    ClipModel::load(junk);
    FAIL() << "junk loaded";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("junk.pt"), std::string::npos);
  }
}

TEST(ScoreChain, RenderPreprocessEncodeScoreReward) {
  Chain c;
  ClipScorerOptions o;
  o.views = 2;
  o.batch_size = 3;
  auto scorer = std::make_shared<ClipScorer>(c.text, &c.frames, o);
  ScoreBatch b = c.batch(5, 1);
  std::vector<float> s = scorer->score(b);
  ASSERT_EQ(s.size(), 5u);
  EXPECT_EQ(c.frames.calls, 10);
  for (float v : s) {
    EXPECT_TRUE(std::isfinite(v));
    EXPECT_LE(std::abs(v), 1.0001f);
  }
  EXPECT_EQ(scorer->score(b), s);  // deterministic
  // Different poses give different scores.
  EXPECT_NE(s[0], s[1]);

  // VLM-RM: lambda 0 is the cosine; lambda 1 projects on the baseline->goal direction.
  ClipScorerOptions vo = o;
  vo.baseline_lambda = 1.0;
  vo.baseline_prompt = "hello world";
  ClipScorer vlm(c.text, &c.frames, vo);
  std::vector<float> sv = vlm.score(b);
  ASSERT_EQ(sv.size(), 5u);
  for (float v : sv) EXPECT_TRUE(std::isfinite(v));
  EXPECT_NE(sv, s);
  std::vector<float> g = c.text->embedding("arms up");
  std::vector<float> same = clip_similarity(g, 1, 32, g, nullptr, 0.0);
  EXPECT_NEAR(same[0], 1.0f, 1e-5);

  // As a reward: one component "semantic", totals = weight * score.
  ScorerReward reward(scorer, c.spec, "arms up", 2.0f);
  env::StepBatch sb;
  sb.n = 5;
  sb.bodies = 3;
  sb.dofs = 2;
  sb.body_states = b.body_states;
  sb.dof_pos = b.dof_pos;
  env::RewardTerms t = reward.evaluate(sb);
  ASSERT_EQ(t.names, std::vector<std::string>{"semantic"});
  for (int i = 0; i < 5; ++i) {
    EXPECT_FLOAT_EQ(t.values[0][i], s[i]);
    EXPECT_FLOAT_EQ(t.total[i], 2.0f * s[i]);
  }
  // Missing frame source: a clear error, not a crash.
  ClipScorer blind(c.text, nullptr, o);
  EXPECT_THROW(blind.score(b), std::runtime_error);
}

TEST(ScoreChain, Pose2ClipDatasetTrainingScorer) {
  Chain c;
  PoseLibrary lib(c.spec);
  lib.add_random(400, 3, [](const std::vector<double>& q) { return test::toy_forward(q); });
  // A rollout sampled 1 in 5, and a pose file duplicate of a rollout frame.
  std::vector<float> rollout;
  for (int f = 0; f < 50; ++f) {
    auto s = test::toy_forward({0.02 * f, -0.01 * f});
    rollout.insert(rollout.end(), s.begin(), s.end());
  }
  lib.add_rollout(rollout, 50, 5, "walk");
  EXPECT_EQ(lib.size(), 410u);
  lib.add_pose(test::toy_forward({0.0, 0.0}), "same-as-frame-0");
  int dropped = lib.deduplicate(0.05);
  EXPECT_GE(dropped, 1);
  const int poses = static_cast<int>(lib.size());

  DatasetOptions o;
  o.out_dir = c.dir + "/dataset";
  o.views = 5;
  o.shard_size = 128;
  o.progress = false;
  DatasetSummary d = build_pose2clip_dataset(c.spec, lib, *c.clip, c.frames, o);
  EXPECT_EQ(d.pairs, poses);
  EXPECT_EQ(d.shards, (poses + 127) / 128);
  EXPECT_EQ(d.input_dim, 9);
  EXPECT_EQ(d.feature_dim, 32);
  EXPECT_EQ(c.frames.calls, poses * 5);
  // Resumable: a second run over the same library finds every shard complete.
  DatasetSummary again = build_pose2clip_dataset(c.spec, lib, *c.clip, c.frames, o);
  EXPECT_EQ(again.resumed_pairs, poses);
  EXPECT_EQ(c.frames.calls, poses * 5);

  Pose2ClipData data = load_pose2clip_dataset(o.out_dir);
  ASSERT_EQ(data.n, poses);
  Pose2ClipTrainOptions to;
  to.batch_size = 64;
  to.epochs = 60;
  to.lr = 3e-3;  // the tiny data set needs a larger step than E.2's 1e-4
  to.progress = false;
  const std::string model_path = c.dir + "/p2c.pt";
  Pose2ClipTrainReport rep = train_pose2clip(data, model_path, to);
  EXPECT_GT(rep.val_cosine, 0.9) << "validation cosine " << rep.val_cosine;
  EXPECT_TRUE(fs::exists(model_path + ".json"));
  EXPECT_EQ(rep.sha256.size(), 64u);

  auto p2c = std::shared_ptr<const Pose2ClipModel>(Pose2ClipModel::load(model_path));
  EXPECT_EQ(p2c->input_dim(), 9);
  Pose2ClipScorer scorer(p2c, c.text);
  ClipScorerOptions co;
  co.views = 5;
  ClipScorer clip_scorer(c.text, &c.frames, co);
  ScoreBatch b = c.batch(16, 9);
  std::vector<float> predicted = scorer.pose_features(b);
  std::vector<float> rendered = clip_scorer.pose_features(b);
  double mean_cos = 0;
  for (int i = 0; i < 16; ++i) {
    double dot = 0;
    for (int k = 0; k < 32; ++k) dot += predicted[i * 32 + k] * rendered[i * 32 + k];
    mean_cos += dot / 16;
  }
  EXPECT_GT(mean_cos, 0.9);
  std::vector<float> s = scorer.score(b);
  ASSERT_EQ(s.size(), 16u);
  for (float v : s) EXPECT_TRUE(std::isfinite(v));

  // A flipped byte is caught by the checksum.
  {
    std::fstream f(model_path, std::ios::in | std::ios::out | std::ios::binary);
    f.seekp(200);
    char ch;
    f.seekg(200);
    f.get(ch);
    f.seekp(200);
    f.put(static_cast<char>(ch ^ 0x5A));
  }
  EXPECT_THROW(Pose2ClipModel::load(model_path), std::runtime_error);
}

TEST(PoseAngles, EulerXyzRoundTripAndLocalRotations) {
  for (auto e : std::vector<std::array<double, 3>>{{0.3, -0.4, 1.2}, {-2.0, 0.1, 0.5}, {0, 0, 0}}) {
    auto q = euler_xyz_to_quat(e[0], e[1], e[2]);
    auto back = quat_to_euler_xyz(q[0], q[1], q[2], q[3]);
    for (int k = 0; k < 3; ++k) EXPECT_NEAR(back[k], e[k], 1e-9);
  }
  model::ModelSpec spec = test::toy_spec();
  auto s = test::toy_forward({0.4, -0.7}, 0.9);
  std::vector<float> a = body_euler_angles(spec, s.data());
  ASSERT_EQ(a.size(), 9u);
  EXPECT_NEAR(a[2], 0.9, 1e-5);   // root: global yaw
  EXPECT_NEAR(a[3], 0.4, 1e-5);   // torso relative to pelvis
  EXPECT_NEAR(a[6], -0.7, 1e-5);  // head relative to torso; lint: not a body state
  EXPECT_NEAR(a[7], 0.0, 1e-5);  // lint: not a body state
  std::vector<float> m = smpl_pose_input(spec, s.data());
  ASSERT_EQ(m.size(), 73u);
  EXPECT_NEAR(m[3 * 3 + 0], 0.4, 1e-5);   // torso -> spine1
  EXPECT_NEAR(m[12 * 3 + 0], -0.7, 1e-5); // head -> neck
  EXPECT_NEAR(m[72], 1.0, 1e-6);          // root height
  EXPECT_EQ(smpl_joint_for_body("left_upper_arm"), 16);
  EXPECT_EQ(smpl_joint_for_body("right_shin"), 5);
  EXPECT_EQ(smpl_joint_for_body("right_hand"), 21);
  EXPECT_EQ(smpl_joint_for_body("left_foot"), 7);
}

TEST(ScoreChain, Pose2ClipMVariantSmplInput) {
  Chain c;
  PoseLibrary lib(c.spec);
  lib.add_random(60, 5, [](const std::vector<double>& q) { return test::toy_forward(q); });
  DatasetOptions o;
  o.out_dir = c.dir + "/dataset_m";
  o.variant = "pose2clip-m";
  o.views = 2;
  o.progress = false;
  DatasetSummary d = build_pose2clip_dataset(c.spec, lib, *c.clip, c.frames, o);
  EXPECT_EQ(d.input_dim, 73);
  Pose2ClipTrainOptions to;
  to.epochs = 3;
  to.batch_size = 32;
  to.progress = false;
  train_pose2clip(load_pose2clip_dataset(o.out_dir), c.dir + "/p2cm.pt", to);
  auto m = std::shared_ptr<const Pose2ClipModel>(Pose2ClipModel::load(c.dir + "/p2cm.pt"));
  EXPECT_EQ(m->variant(), "pose2clip-m");
  EXPECT_EQ(m->input_dim(), 73);
  Pose2ClipScorer scorer(m, c.text);
  std::vector<float> s = scorer.score(c.batch(4, 2));
  ASSERT_EQ(s.size(), 4u);
  for (float v : s) EXPECT_TRUE(std::isfinite(v));
}
