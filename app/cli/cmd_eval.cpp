// grove eval matrix: the matrix similarity score of seed 000 D.2 (Table A2) for
// each method -- sim render + CLIP, studio render + CLIP, Pose2CLIP -- against a
// ground-truth similarity matrix (CSV, or from a rating CSV); or for matrices
// given as CSV files.
#include <CLI/CLI.hpp>

#include <nlohmann/json.hpp>

#include <filesystem>
#include <iomanip>
#include <iostream>
#include <memory>
#include <sstream>

#include "app/cli/commands.h"
#include "app/cli/score_common.h"
#include "engine/eval/matrix_score.h"
#include "engine/reward/score/scorer.h"
#include "render/frame_source_gl.h"

namespace grove::cli {

namespace {

namespace fs = std::filesystem;
using namespace grove::reward::score;

struct MatrixArgs {
  std::string ground_truth;
  std::string ratings;
  std::vector<std::string> matrices;  // NAME=FILE
  std::string model = "humanoid15";
  std::vector<std::string> poses;
  std::string methods = "sim-clip,studio-clip,pose2clip";
  ScorerConfig config;
  std::string out;
  bool json = false;
};

std::vector<std::string> split(const std::string& s, char sep) {
  std::vector<std::string> out;
  std::stringstream ss(s);
  std::string item;
  while (std::getline(ss, item, sep))
    if (!item.empty()) out.push_back(item);
  return out;
}

// Method matrix: rows = poses (file stems), cols = the ground truth's descriptions.
eval::SimilarityMatrix method_matrix(const std::string& method, const model::ModelSpec& spec,
                                     const std::vector<std::string>& poses, const std::vector<std::string>& descs,
                                     const ScorerConfig& base, render::GlFrameSource* frames) {
  ScorerConfig c = base;
  if (method == "sim-clip") {
    c.kind = "clip";
    c.style = "sim";
  } else if (method == "studio-clip") {
    c.kind = "clip";
    c.style = "studio";
  } else if (method == "vlm-rm") {
    c.kind = "clip";
    c.style = "sim";
    if (c.baseline_lambda <= 0) c.baseline_lambda = 0.5;
  } else if (method == "pose2clip") {
    c.kind = "pose2clip";
  } else {
    throw CliError(kUsage, "unknown method '" + method + "' (sim-clip, studio-clip, vlm-rm, pose2clip)");
  }
  ScorerDeps deps;
  deps.frames = frames;
  std::unique_ptr<Scorer> scorer = make_scorer(c, deps);
  ScoreBatch b;
  b.spec = &spec;
  b.n = static_cast<int>(poses.size());
  b.bodies = static_cast<int>(spec.bodies.size());
  eval::SimilarityMatrix m;
  for (const std::string& p : poses) {
    std::vector<float> s = score_cli::pose_states(spec, p);
    b.body_states.insert(b.body_states.end(), s.begin(), s.end());
    m.rows.push_back(fs::path(p).stem().string());
  }
  m.cols = descs;
  m.values.assign(m.rows.size() * m.cols.size(), 0.0);
  for (size_t j = 0; j < descs.size(); ++j) {
    b.instruction = descs[j];
    std::vector<float> s = scorer->score(b);
    for (size_t i = 0; i < poses.size(); ++i) m.at(i, j) = s[i];
  }
  return m;
}

void run_matrix(const MatrixArgs& a) {
  score_cli::guarded([&] {
    if (a.ground_truth.empty() == a.ratings.empty())
      throw CliError(kUsage, "give exactly one of --ground-truth MATRIX.csv or --ratings RATINGS.csv");
    eval::SimilarityMatrix gt;
    try {
      gt = a.ground_truth.empty() ? eval::ground_truth_from_ratings(a.ratings) : eval::read_matrix_csv(a.ground_truth);
    } catch (const std::runtime_error& e) {
      throw CliError(kBadInput, e.what());
    }
    std::vector<std::pair<std::string, eval::SimilarityMatrix>> methods;
    for (const std::string& spec : a.matrices) {
      size_t eq = spec.find('=');
      if (eq == std::string::npos) throw CliError(kUsage, "--matrix takes NAME=FILE, got '" + spec + "'");
      try {
        methods.emplace_back(spec.substr(0, eq), eval::read_matrix_csv(spec.substr(eq + 1)));
      } catch (const std::runtime_error& e) {
        throw CliError(kBadInput, e.what());
      }
    }
    if (!a.poses.empty()) {
      const model::ModelSpec spec = model::load_model(score_cli::model_path(a.model));
      std::unique_ptr<render::GlFrameSource> frames;
      for (const std::string& m : split(a.methods, ',')) {
        if (m != "pose2clip" && !frames) frames = std::make_unique<render::GlFrameSource>();
        try {
          methods.emplace_back(m, method_matrix(m, spec, a.poses, gt.cols, a.config, frames.get()));
        } catch (const ModelUnavailable&) {
          throw;
        }
        if (!a.out.empty()) {
          fs::create_directories(a.out);
          eval::write_matrix_csv(a.out + "/" + m + ".csv", methods.back().second);
        }
      }
    }
    if (methods.empty()) throw CliError(kUsage, "nothing to score: give --matrix NAME=FILE or --pose FILE with --methods");
    nlohmann::json j = {{"ground_truth", a.ground_truth.empty() ? a.ratings : a.ground_truth},
                        {"poses", gt.rows.size()}, {"descriptions", gt.cols.size()}, {"scores", nlohmann::json::object()}};
    for (const auto& [name, m] : methods) {
      double s;
      try {
        s = eval::matrix_score(m, gt);
      } catch (const std::runtime_error& e) {
        throw CliError(kBadInput, name + ": " + e.what());
      }
      j["scores"][name] = s;
    }
    if (a.json) {
      std::cout << j.dump(2) << "\n";
      return;
    }
    std::cout << "matrix similarity vs ground truth (" << gt.rows.size() << " poses x " << gt.cols.size()
              << " descriptions)\n";
    for (const auto& [name, m] : methods)
      std::cout << "  " << std::left << std::setw(16) << name << std::fixed << std::setprecision(4)
                << j["scores"][name].get<double>() << "\n";
  });
}

}  // namespace

void add_eval_command(CLI::App& app) {
  CLI::App* ev = app.add_subcommand("eval", "Evaluations (matrix similarity score of seed 000 D.2)");
  ev->require_subcommand(1);
  auto a = std::make_shared<MatrixArgs>();
  CLI::App* m = ev->add_subcommand("matrix", "Matrix similarity of methods' pose x description matrices vs ground truth");
  m->add_option("--ground-truth", a->ground_truth, "ground-truth matrix CSV (pose,<description>...)");
  m->add_option("--ratings", a->ratings, "ground truth from ratings CSV (rater,pose,description,similarity)");
  m->add_option("--matrix", a->matrices, "a method's matrix as NAME=FILE (repeatable)");
  m->add_option("--model", a->model, "character model for --pose");
  m->add_option("--pose", a->poses, "pose files (rows; names = file stems, matching the ground truth)");
  m->add_option("--methods", a->methods, "comma list: sim-clip, studio-clip, vlm-rm, pose2clip");
  m->add_option("--clip-model", a->config.clip_model, "CLIP model (store name or path)");
  m->add_option("--vocab", a->config.clip_vocab, "CLIP vocabulary (store name or path)");
  m->add_option("--pose2clip-model", a->config.pose2clip_model, "Pose2CLIP model (store name or path)");
  m->add_option("--camera", a->config.camera, "camera for the rendered methods");
  m->add_option("--views", a->config.views, "ring views averaged per pose");
  m->add_option("--out", a->out, "write each computed method matrix as CSV here");
  m->add_flag("--json", a->json, "print JSON");
  m->callback([a] { run_matrix(*a); });
}

}  // namespace grove::cli
