// grove score: score poses against an instruction with a scorer (clip,
// pose2clip, chat) and rank them.
//   grove score --model humanoid15 --pose up.json --pose down.json "a person raising both arms"
#include <CLI/CLI.hpp>

#include <nlohmann/json.hpp>

#include <algorithm>
#include <iomanip>
#include <iostream>
#include <memory>
#include <numeric>

#include "app/cli/commands.h"
#include "app/cli/score_common.h"
#include "engine/reward/score/scorer.h"
#include "render/frame_source_gl.h"

namespace grove::cli {

namespace {

using namespace grove::reward::score;

struct ScoreArgs {
  std::string model = "humanoid15";
  std::vector<std::string> poses;
  std::string text;
  ScorerConfig config;
  std::string backend;
  bool json = false;
};

void run_score(const ScoreArgs& a) {
  score_cli::guarded([&] {
    if (a.poses.empty()) throw CliError(kUsage, "give at least one --pose FILE");
    if (a.text.empty()) throw CliError(kUsage, "give the instruction TEXT to score against");
    const model::ModelSpec spec = model::load_model(score_cli::model_path(a.model));
    ScoreBatch b;
    b.spec = &spec;
    b.instruction = a.text;
    b.n = static_cast<int>(a.poses.size());
    b.bodies = static_cast<int>(spec.bodies.size());
    for (const std::string& p : a.poses) {
      std::vector<float> s = score_cli::pose_states(spec, p);
      b.body_states.insert(b.body_states.end(), s.begin(), s.end());
    }
    std::unique_ptr<render::GlFrameSource> frames;
    if (a.config.kind != "pose2clip") frames = std::make_unique<render::GlFrameSource>(a.backend);
    ScorerDeps deps;
    deps.frames = frames.get();
    std::unique_ptr<Scorer> scorer;
    try {
      scorer = make_scorer(a.config, deps);
    } catch (const ModelUnavailable&) {
      throw;
    } catch (const std::runtime_error& e) {
      throw CliError(kUnavailable, e.what());
    }
    std::vector<float> s = scorer->score(b);
    std::vector<int> order(s.size());
    std::iota(order.begin(), order.end(), 0);
    std::stable_sort(order.begin(), order.end(), [&](int x, int y) { return s[x] > s[y]; });
    if (a.json) {
      nlohmann::json j = {{"instruction", a.text}, {"scorer", scorer->name()}, {"results", nlohmann::json::array()}};
      for (size_t r = 0; r < order.size(); ++r)
        j["results"].push_back({{"rank", r + 1}, {"pose", a.poses[order[r]]}, {"score", s[order[r]]}});
      std::cout << j.dump(2) << "\n";
      return;
    }
    std::cout << "scorer " << scorer->name() << ", instruction \"" << a.text << "\"\n";
    std::cout << "rank  score      pose\n";
    for (size_t r = 0; r < order.size(); ++r)
      std::cout << std::setw(4) << r + 1 << "  " << std::fixed << std::setprecision(5) << std::setw(9)
                << s[order[r]] << "  " << a.poses[order[r]] << "\n";
  });
}

}  // namespace

void add_score_command(CLI::App& app) {
  auto a = std::make_shared<ScoreArgs>();
  CLI::App* cmd = app.add_subcommand("score", "Score and rank poses against an instruction (clip, pose2clip, chat)");
  cmd->add_option("text", a->text, "the instruction, e.g. \"a person raising both arms\"")->required();
  cmd->add_option("--model", a->model, "character model (file or name in models/)");
  cmd->add_option("--pose", a->poses, "pose file (JSON, engine/model/pose_file.h); repeat for several")->required();
  cmd->add_option("--scorer", a->config.kind, "clip | pose2clip | chat")
      ->check(CLI::IsMember({"clip", "pose2clip", "chat"}));
  cmd->add_option("--style", a->config.style, "render style for clip/chat: studio | sim");
  cmd->add_option("--camera", a->config.camera, "camera for clip/chat");
  cmd->add_option("--views", a->config.views, "ring views averaged per pose");
  cmd->add_option("--clip-model", a->config.clip_model, "CLIP TorchScript model (store name or path)");
  cmd->add_option("--vocab", a->config.clip_vocab, "CLIP BPE vocabulary (store name or path)");
  cmd->add_option("--pose2clip-model", a->config.pose2clip_model, "Pose2CLIP model (store name or path)");
  cmd->add_option("--baseline-lambda", a->config.baseline_lambda, "VLM-RM regularisation (0 = plain cosine)");
  cmd->add_option("--baseline", a->config.baseline_prompt, "VLM-RM baseline prompt");
  cmd->add_option("--endpoint", a->config.chat_endpoint, "chat scorer: OpenAI-compatible base URL");
  cmd->add_option("--chat-model", a->config.chat_model, "chat scorer: model name");
  cmd->add_option("--backend", a->backend, "GL backend for rendering (default headless)");
  cmd->add_flag("--json", a->json, "print JSON");
  cmd->footer("Missing weights: grove models install clip-vit-b32 && grove models install clip-bpe-vocab");
  cmd->callback([a] { run_score(*a); });
}

}  // namespace grove::cli
