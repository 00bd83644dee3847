// grove bench score: per-pose cost of render + CLIP versus Pose2CLIP, batched
// (GROVE credits Pose2CLIP with skipping the renderer entirely). Uses the
// installed CLIP ViT-B/32 and Pose2CLIP when present; otherwise CLIP's
// ViT-B/32 architecture with random weights (the same cost as the released
// model) and an untrained Pose2CLIP of the real architecture, and says so in the
// JSON. --tiny swaps in the tiny test model (fast, but understates CLIP's cost).
#include <CLI/CLI.hpp>

#include <nlohmann/json.hpp>

#include <chrono>
#include <filesystem>
#include <iostream>
#include <memory>
#include <random>

#include "engine/model/body_state.h"
#include "app/cli/commands.h"
#include "app/cli/process_info.h"
#include "app/cli/score_common.h"
#include "engine/reward/score/clip_architecture.h"
#include "engine/reward/score/clip_scorer.h"
#include "engine/reward/score/pose2clip_scorer.h"
#include "engine/reward/score/pose_angles.h"
#include "render/frame_source_gl.h"

namespace grove::cli {

namespace {

namespace fs = std::filesystem;
using namespace grove::reward::score;
using Clock = std::chrono::steady_clock;

struct BenchArgs {
  int poses = 32;
  int envs = 1024;
  int repeats = 3;
  std::string style = "studio";
  int views = 1;
  bool force_tiny = false;
};

double seconds_since(Clock::time_point t0) { return std::chrono::duration<double>(Clock::now() - t0).count(); }

const char* kTinyMerges = "#version: 0.2\na r\nar m\narm s</w>\nu p</w>\n";

void run_bench(const BenchArgs& a) {
  nlohmann::json j = {{"benchmark", "score"}};
  const BlasInfo blas = loaded_blas();
  j["blas"] = blas.path;
  if (blas.reference) j["blas_warning"] = "reference BLAS: LibTorch runs ~15x slower; install libopenblas0-openmp";
  score_cli::guarded([&] {
    const model::ModelSpec spec = model::load_model(score_cli::model_path("humanoid15"));
    ModelStore store;
    const fs::path tmp = fs::temp_directory_path() / "grove_bench_score";
    fs::create_directories(tmp);

    // CLIP: real when installed, else its architecture with random weights (or the tiny test model).
    std::shared_ptr<ClipText> text;
    bool real_clip = !a.force_tiny && store.installed("clip-vit-b32") && store.installed("clip-bpe-vocab");
    if (real_clip) {
      auto model = std::shared_ptr<ClipModel>(ClipModel::load(store.resolve("clip-vit-b32")));
      text = std::make_shared<ClipText>(model, std::make_shared<const ClipTokenizer>(store.resolve("clip-bpe-vocab")));
      j["clip_model"] = "clip-vit-b32";
    } else if (!a.force_tiny) {
      const ClipArchitecture arch = ClipArchitecture::vit_b32();
      const std::string p = (tmp / "clip_vit_b32_random.pt").string();
      std::cerr << "grove bench score: no CLIP installed; building " << arch.describe() << " with random weights\n";
      write_random_clip_model(p, arch);
      auto model = std::shared_ptr<ClipModel>(ClipModel::load(p));
      fs::remove(p);  // ~600 MB; loaded into memory already
      text = std::make_shared<ClipText>(model, std::make_shared<const ClipTokenizer>(ClipTokenizer::from_merges_text(kTinyMerges)));
      j["clip_model"] = "ViT-B/32 architecture, random weights (timing only)";
      j["clip_architecture"] = arch.describe();
      j["note"] = "no real CLIP installed (grove models install clip-vit-b32 clip-bpe-vocab): the encoder has the "
                  "released ViT-B/32 shape and cost, but its scores are meaningless";
    } else {
      const std::string p = (tmp / "tiny_clip.pt").string();
      write_tiny_clip_model(p, TinyClipOptions{});
      auto model = std::shared_ptr<ClipModel>(ClipModel::load(p));
      text = std::make_shared<ClipText>(model, std::make_shared<const ClipTokenizer>(ClipTokenizer::from_merges_text(kTinyMerges)));
      j["clip_model"] = "tiny-test-model";
      j["note"] = "the tiny CLIP-shaped test model understates the real encoder's cost, so the ratio is a lower bound";
    }
    const int d = text->model().feature_dim();

    // Pose2CLIP: installed (matching feature size) or an untrained one of the same architecture.
    std::shared_ptr<const Pose2ClipModel> p2c;
    if (!a.force_tiny && store.installed("pose2clip")) {
      auto m = std::shared_ptr<const Pose2ClipModel>(Pose2ClipModel::load(store.resolve("pose2clip")));
      if (m->feature_dim() == d) p2c = m;
    }
    if (p2c) {
      j["pose2clip_model"] = "pose2clip";
    } else {
      Pose2ClipData data;
      data.n = 64;
      data.input_dim = pose2clip_input_dim("pose2clip", spec);
      data.feature_dim = d;
      data.variant = "pose2clip";
      data.model_name = spec.name;
      std::mt19937 rng(1);
      std::normal_distribution<float> g;
      for (int i = 0; i < data.n * data.input_dim; ++i) data.inputs.push_back(g(rng));
      for (int i = 0; i < data.n * d; ++i) data.features.push_back(g(rng));
      Pose2ClipTrainOptions t;
      t.epochs = 1;
      t.batch_size = 64;
      t.progress = false;
      const std::string p = (tmp / "p2c_untrained.pt").string();
      train_pose2clip(data, p, t);
      p2c = std::shared_ptr<const Pose2ClipModel>(Pose2ClipModel::load(p));
      j["pose2clip_model"] = "untrained (same architecture; timing only)";
    }

    // Random poses within the joint limits.
    PoseLibrary lib(spec);
    lib.add_random(a.poses, 7, [&](const std::vector<double>& q) { return model::forward_kinematics(spec, q); });
    ScoreBatch b;
    b.spec = &spec;
    b.instruction = "a person raising both arms";
    b.n = a.poses;
    b.bodies = static_cast<int>(spec.bodies.size());
    for (const PoseSample& p : lib.poses()) b.body_states.insert(b.body_states.end(), p.body_states.begin(), p.body_states.end());

    render::GlFrameSource frames;
    ClipScorerOptions co;
    co.style = a.style;
    co.views = a.views;
    co.batch_size = 32;
    ClipScorer clip(text, &frames, co);
    clip.score(b);  // warm-up (context, shaders, text embedding)
    // Render only, then render + CLIP.
    auto t0 = Clock::now();
    for (int r = 0; r < a.repeats; ++r)
      for (int i = 0; i < b.n; ++i) {
        std::vector<float> s(b.body_states.begin() + i * b.bodies * model::kBodyStateWidth, b.body_states.begin() + (i + 1) * b.bodies * model::kBodyStateWidth);
        reward::FrameRequest req;
        req.style = a.style;
        frames.render(spec, s, req);
      }
    const double render_per_view = seconds_since(t0) / (a.repeats * b.n);
    t0 = Clock::now();
    for (int r = 0; r < a.repeats; ++r) clip.score(b);
    const double clip_per_pose = seconds_since(t0) / (a.repeats * b.n);

    Pose2ClipScorer pose2clip(p2c, text);
    pose2clip.score(b);
    t0 = Clock::now();
    const int p2c_reps = 50;
    for (int r = 0; r < p2c_reps; ++r) pose2clip.score(b);
    const double p2c_per_pose = seconds_since(t0) / (p2c_reps * b.n);
    // Batched over many envs (what training sees).
    ScoreBatch big = b;
    big.n = a.envs;
    big.body_states.clear();
    for (int i = 0; i < a.envs; ++i) {
      const auto& p = lib.poses()[i % lib.size()].body_states;
      big.body_states.insert(big.body_states.end(), p.begin(), p.end());
    }
    pose2clip.score(big);
    t0 = Clock::now();
    for (int r = 0; r < 5; ++r) pose2clip.score(big);
    const double p2c_batched_per_pose = seconds_since(t0) / (5.0 * a.envs);

    j["poses"] = a.poses;
    j["style"] = a.style;
    j["image_size"] = 224;
    j["views_per_pose"] = a.views;
    j["render_per_view_ms"] = render_per_view * 1e3;
    j["render_clip_per_pose_ms"] = clip_per_pose * 1e3;
    j["pose2clip_per_pose_ms"] = p2c_per_pose * 1e3;
    j["pose2clip_batched_envs"] = a.envs;
    j["pose2clip_batched_per_pose_ms"] = p2c_batched_per_pose * 1e3;
    j["ratio"] = clip_per_pose / p2c_per_pose;
    j["ratio_batched"] = clip_per_pose / p2c_batched_per_pose;
    j["target_ratio"] = 1000;
  });
  std::cout << j.dump(2) << "\n";
}

}  // namespace

void add_bench_score(CLI::App& bench) {
  auto a = std::make_shared<BenchArgs>();
  CLI::App* cmd = bench.add_subcommand("score", "Per-pose cost: render + CLIP vs Pose2CLIP (JSON)");
  cmd->add_option("--poses", a->poses, "poses per batch");
  cmd->add_option("--envs", a->envs, "batch size for the batched Pose2CLIP measurement");
  cmd->add_option("--repeats", a->repeats, "timed repetitions of render + CLIP");
  cmd->add_option("--style", a->style, "render style: studio | sim");
  cmd->add_option("--views", a->views, "rendered views per pose for render + CLIP (seed 000 renders 5)")
      ->check(CLI::Range(1, 16));
  cmd->add_flag("--tiny", a->force_tiny,
                "use the tiny test models (fast, understates CLIP's cost) even when real ones are installed");
  cmd->callback([a] { run_bench(*a); });
}

}  // namespace grove::cli
