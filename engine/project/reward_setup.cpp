#include "engine/project/reward_setup.h"

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <sstream>

#include <nlohmann/json.hpp>

#include "engine/model/body_state.h"
#include "engine/env/weighted_reward.h"
#include "engine/model/input_file.h"
#include "engine/model/model_spec.h"
#include "engine/project/run_folder.h"
#include "engine/reward/combined_reward.h"
#include "engine/reward/author/llm_author.h"
#include "engine/reward/author/offline_author.h"
#include "engine/reward/posture_reward.h"
#include "engine/project/pose_source.h"
#include "engine/reward/program/reward_program.h"
#include "engine/reward/score/scorer.h"
#include "engine/reward/score/scorer_reward.h"
#include "engine/reward/program/validate_program.h"

namespace grove::project {

namespace fs = std::filesystem;

namespace {

// A regular file of bounded size (a FIFO or /dev/zero as reward.program must not hang or
// fill the memory).
std::string read_text(const std::string& path) {
  try {
    return model::read_input_file(path, model::kMaxTextFileBytes, "reward program");
  } catch (const model::InputFileError& e) {
    throw ProjectError(e.what());
  }
}

std::string refusal_text(const reward::AuthorResult& r) {
  std::string msg = r.author + " author: " + r.message;
  if (!r.validation.ok && !r.validation.error.empty()) msg += "\n" + r.validation.error;
  if (!r.suggestions.empty()) {
    msg += "\nsupported phrasings close to it:";
    for (const auto& s : r.suggestions) msg += "\n  - " + s;
  }
  return msg;
}

}  // namespace

namespace {

void attach_vision(const Project& project, const model::ModelSpec& spec, const VisionDeps& deps, RunReward& out) {
  std::shared_ptr<reward::score::Scorer> scorer = deps.scorer;
  if (!scorer) {
    if (!project.scorer.enabled) return;
    reward::score::ScorerDeps sd;
    sd.frames = deps.frames;
    try {
      scorer = reward::score::make_scorer(project.scorer.config, sd);
    } catch (const std::exception& e) {
      throw ProjectError(project.file + ": [scorer] " + project.scorer.config.kind + ": " + e.what());
    }
  }
  // The ScorerReward keeps a pointer to the spec: the caller's spec outlives the run.
  out.combined->set_vision(std::make_shared<reward::score::ScorerReward>(scorer, spec, project.task.instruction));
  out.vision = true;
}

}  // namespace

std::unique_ptr<reward::RewardAuthor> make_author(const std::string& kind, const reward::LlmConfig& llm) {
  if (kind == "llm") return std::make_unique<reward::LlmAuthor>(llm);
  if (kind == "offline") return std::make_unique<reward::OfflineAuthor>();
  throw ProjectError("reward.author: '" + kind + "' is not an author (offline | llm)");
}

std::unique_ptr<reward::RewardAuthor> make_author(const Project& project, const std::string& run_dir) {
  if (project.reward.author == "llm") {
    reward::LlmConfig cfg = project.llm.config;
    cfg.run_dir = run_dir;
    if (cfg.cache_dir.empty() && !run_dir.empty())
      cfg.cache_dir = (fs::path(project.resolve(project.output.dir)) / ".llm_cache").string();
    return make_author("llm", cfg);
  }
  return make_author("offline", {});
}

reward::RewardWeights reward_weights(const Project& project) {
  reward::RewardWeights w;
  w.language = project.reward.w_language;
  w.vision = project.reward.w_vision;
  w.task = project.reward.w_task;
  w.assist = project.reward.w_assist;
  w.posture = project.reward.w_posture;
  return w;
}

bool attach_posture(const Project& project, const model::ModelSpec& spec, reward::CombinedReward& combined,
                    RunObserver* observer) {
  if (project.task.name != "skill" || project.reward.w_posture <= 0.0) return false;
  std::string why;
  std::shared_ptr<reward::PostureReward> posture = reward::make_posture_reward(spec, project.task.instruction, &why);
  if (!posture) {
    if (observer) observer->message("posture: " + why);
    return false;
  }
  combined.set_posture(posture);
  if (observer)
    observer->message(std::string("posture: mode ") + reward::to_string(posture->mode()) +
                      " (balance and head-height terms, weight " + std::to_string(project.reward.w_posture) + ")");
  return true;
}

RunReward setup_reward(const Project& project, const model::ModelSpec& spec, const std::string& run_dir,
                       RunObserver* observer, const VisionDeps& vision) {
  reward::RewardModelInfo info = reward::reward_model_info(spec);
  RunReward out;
  if (observer) observer->progress("author", 0.0, project.reward.author);
  if (!project.reward.program.empty()) {
    // A fixed program: validated in the sandbox like any authored one.
    std::string path = project.resolve(project.reward.program);
    out.source = read_text(path);
    out.author = "file";
    out.provenance = "read from " + path;
    reward::ValidationResult v = reward::validate_program(out.source, info);
    if (!v.ok) throw ProjectError(path + ": reward program rejected (" + v.stage + "): " + v.error);
  } else if (!project.task.pose_image.empty()) {
    // The photo is the instruction: "hold this pose" (pose_source.h), with the posture terms below.
    PoseSource ps = pose_reward_source(project, spec);
    out.source = ps.source;
    out.author = "pose";
    out.provenance = ps.provenance;
    reward::ValidationResult v = reward::validate_program(out.source, info);
    if (!v.ok) throw ProjectError(project.file + ": task.pose_image: the pose program was rejected (" + v.stage + "): " + v.error);
  } else {
    std::unique_ptr<reward::RewardAuthor> author = make_author(project, run_dir);
    reward::AuthorResult r = author->author(project.task.instruction, info);
    if (!r.ok && r.unavailable)
      throw ResourceUnavailable("cannot author a reward for \"" + project.task.instruction + "\": " + refusal_text(r));
    if (!r.ok) throw ProjectError("cannot author a reward for \"" + project.task.instruction + "\": " + refusal_text(r));
    out.source = r.source;
    out.author = r.author;
    out.provenance = r.provenance;
  }
  build_reward(project, spec, out, observer, vision);
  if (observer) observer->progress("author", 1.0, out.author);
  if (!run_dir.empty()) save_reward_version(out, run_dir);
  return out;
}

void build_reward(const Project& project, const model::ModelSpec& spec, RunReward& out, RunObserver* observer,
                  const VisionDeps& vision) {
  reward::RewardModelInfo info = reward::reward_model_info(spec);
  // Only the built-in author's programs run in this process; every other one (LLM, file)
  // lives in a sandbox child for every call (reward_program.h).
  std::unique_ptr<reward::RewardProgram> program = reward::RewardProgram::create_for(out.author, out.source, info);
  std::istringstream rewrites(program->normalization().rewrites_text());
  for (std::string line; std::getline(rewrites, line);)
    if (!line.empty()) out.rewrites.push_back(line);
  out.program = std::move(program);
  const reward::RewardWeights w = reward_weights(project);
  std::shared_ptr<env::BatchReward> language(out.program);
  // Always behind a WeightedReward, so weights set later (the studio's sliders, a trainer
  // command) have a place to go; a weight of 1 leaves the total bit-identical.
  out.weighted = std::make_shared<env::WeightedReward>(language, project.reward.component_weights);
  language = out.weighted;
  if (!project.reward.component_weights.empty()) {
    // A weight on a component this program does not have changes nothing: say so. The
    // program names its components when it runs: once, on the defined pose.
    env::StepBatch probe;
    probe.resize(1, static_cast<int>(info.body_names.size()), static_cast<int>(info.dof_names.size()));
    for (size_t b = 0; b < info.body_names.size(); ++b) {
      for (int k = 0; k < 3; ++k) probe.body_states[model::body_index(b, model::body_state::kPos + k)] = static_cast<float>(info.rest_pos[b][k]);
      probe.body_states[model::body_index(b, model::body_state::kQuatW)] = 1.0f;  // identity quaternion
    }
    out.program->evaluate(probe);
    const std::vector<std::string> names = out.program->component_names();
    std::string have;
    for (const auto& n : names) have += (have.empty() ? "" : ", ") + n;
    for (const auto& [name, weight] : project.reward.component_weights)
      if (std::find(names.begin(), names.end(), name) == names.end() && observer)
        observer->message("warning: " + project.file + ": reward.component_weights." + name +
                          ": the reward program has no component '" + name + "' (it has: " + have +
                          "); the weight is ignored");
  }
  out.combined = std::make_shared<reward::CombinedReward>(language, w);
  attach_posture(project, spec, *out.combined, observer);
  attach_vision(project, spec, vision, out);
}

RunReward regenerate_reward(const Project& project, const model::ModelSpec& spec, const std::string& run_dir,
                            const RunReward& old) {
  reward::RewardModelInfo info = reward::reward_model_info(spec);
  RunReward out = old;
  out.version = old.version + 1;
  if (old.author == "file") {
    out.provenance = "regeneration asked, but the program is a fixed file: kept (" + old.provenance + ")";
  } else {
    reward::AuthorResult r = make_author(project, run_dir)->author(project.task.instruction, info);
    if (!r.ok && r.unavailable) throw ResourceUnavailable("regeneration: the author failed: " + refusal_text(r));
    if (!r.ok) throw ProjectError("regeneration: the author failed: " + refusal_text(r));
    out.source = r.source;
    out.provenance = "regenerated (seed 000 C.1: vision score fell 8 times in a row below 0.1): " + r.provenance;
    if (r.source == old.source) out.provenance += " [identical to the previous version: this author is deterministic]";
  }
  out.program = std::shared_ptr<reward::RewardProgram>(reward::RewardProgram::create_for(out.author, out.source, info));
  out.rewrites.clear();
  std::istringstream rewrites(out.program->normalization().rewrites_text());
  for (std::string line; std::getline(rewrites, line);)
    if (!line.empty()) out.rewrites.push_back(line);
  if (!run_dir.empty()) save_reward_version(out, run_dir);
  return out;
}

void install_language_program(RunReward& reward) {
  std::shared_ptr<env::BatchReward> program(reward.program);
  // Through the weights (always there since build_reward); re-installing the weighted term
  // counts the swap in the combined reward's language_version.
  if (reward.weighted) {
    reward.weighted->swap_program(program);
    reward.combined->swap_language(reward.weighted);
  } else {
    reward.combined->swap_language(program);
  }
}

void save_reward_version(const RunReward& reward, const std::string& run_dir) {
  const RunFolder folder(run_dir);
  fs::create_directories(folder.reward_dir());
  const std::string py = folder.reward_program(reward.version);
  write_file_atomic(py, reward.source);
  nlohmann::json meta = {{"version", reward.version},
                         {"author", reward.author},
                         {"provenance", reward.provenance},
                         {"rewrites", reward.rewrites}};
  write_file_atomic(py.substr(0, py.size() - 3) + ".json", meta.dump(2) + "\n");
}

}  // namespace grove::project
