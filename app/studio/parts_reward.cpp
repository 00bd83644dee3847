// Parts: authoring, reward programs and component weights.
#include <httplib.h>
#include <nlohmann/json.hpp>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <stdexcept>

#include "app/studio/parts.h"
#include "engine/plan/preview.h"
#include "engine/learn/trainer.h"
#include "engine/env/weighted_reward.h"
#include "engine/project/reward_setup.h"
#include "engine/reward/combined_reward.h"
#include "engine/reward/program_bodies.h"
#include "engine/reward/llm_author.h"
#include "engine/reward/offline_author.h"
#include "engine/reward/reward_author.h"
#include "engine/reward/reward_program.h"
#include "engine/reward/validate_program.h"

namespace grove::studio {
namespace {

// The author the Instruction panel chose. The LLM key is read by the author from the
// environment variable named in the settings; the studio never sees it.
std::unique_ptr<reward::RewardAuthor> make_author(const InstructionView& v, const std::string& run_dir) {
  if (v.author == "offline") return std::make_unique<reward::OfflineAuthor>();
  reward::LlmConfig c;
  c.base_url = v.base_url;
  c.model = v.model;
  c.api_key_env = v.key_env;
  c.run_dir = run_dir;
  return std::make_unique<reward::LlmAuthor>(c);
}

// New lines of the LLM transcript since `*seen` bytes, for the Log panel.
std::vector<std::string> transcript_lines(const std::string& path, size_t* seen) {
  std::vector<std::string> out;
  std::ifstream in(path);
  if (!in) return out;
  in.seekg(static_cast<std::streamoff>(*seen));
  for (std::string line; std::getline(in, line);) {
    *seen += line.size() + 1;
    if (line.size() > 600) line = line.substr(0, 600) + " ...";
    out.push_back(line);
  }
  return out;
}

}  // namespace

// GET {base_url}/models with the key from the named environment variable (never shown).
void Parts::test_connection(StudioState& st) {
  auto& v = st.instruction;
  std::string base = v.base_url;
  while (!base.empty() && base.back() == '/') base.pop_back();
  size_t scheme = base.find("://");
  if (scheme == std::string::npos || (base.rfind("http://", 0) != 0 && base.rfind("https://", 0) != 0)) {
    v.connection = "not an http(s) URL: " + base;
    throw std::runtime_error(v.connection);
  }
  size_t slash = base.find('/', scheme + 3);
  std::string host = slash == std::string::npos ? base : base.substr(0, slash);
  std::string path = (slash == std::string::npos ? "" : base.substr(slash)) + "/models";
  httplib::Client cli(host);
  cli.set_connection_timeout(5, 0);
  cli.set_read_timeout(10, 0);
  httplib::Headers headers;
  const char* key = v.key_env.empty() ? nullptr : std::getenv(v.key_env.c_str());
  if (key && *key) headers.emplace("Authorization", std::string("Bearer ") + key);
  auto res = cli.Get(path.c_str(), headers);
  if (!res) {
    v.connection = "no answer from " + host + " (" + httplib::to_string(res.error()) + ")";
    log_(Level::Warning, "test connection: " + v.connection);
    return;
  }
  if (res->status != 200) {
    v.connection = "HTTP " + std::to_string(res->status) + " from " + path +
                   (key ? "" : " (no key: $" + v.key_env + " is not set)");
    log_(Level::Warning, "test connection: " + v.connection);
    return;
  }
  std::string models;
  try {
    auto j = nlohmann::json::parse(res->body);
    for (auto& m : j.at("data")) models += (models.empty() ? "" : ", ") + m.at("id").get<std::string>();
  } catch (const std::exception&) {
  }
  bool has = models.find(v.model) != std::string::npos;
  v.connection = "ok: " + host + (models.empty() ? "" : " serves " + models) +
                 (has || models.empty() ? "" : " (model '" + v.model + "' not listed)");
  log_(Level::Info, "test connection: " + v.connection);
}

void Parts::author(const project::Project& p, StudioState& st) {
  auto& iv = st.instruction;
  std::string run_dir = (std::filesystem::path(p.resolve(p.output.dir)) / ("studio-" + p.name)).string();
  if (iv.author == "llm") std::filesystem::create_directories(run_dir);
  auto author = make_author(iv, run_dir);
  log_(Level::Info, "authoring \"" + iv.instruction + "\" with the " + author->name() + " author");
  project_.reward.author = iv.author;
  project_.llm.config.base_url = iv.base_url;
  project_.llm.config.model = iv.model;
  project_.llm.config.api_key_env = iv.key_env;
  reward::AuthorResult r = author->author(iv.instruction, info_);
  if (iv.author == "llm")
    for (auto& line : transcript_lines(run_dir + "/llm_transcript.jsonl", &transcript_seen_))
      log_(Level::Llm, line);
  HistoryEntry h;
  h.instruction = iv.instruction;
  h.author = author->name() + (iv.author == "llm" ? ":" + iv.model : "");
  if (!r.ok) {
    h.outcome = r.message;
    iv.history.push_back(h);
    std::string msg = r.message;
    if (!r.suggestions.empty()) {
      msg += " — try: ";
      for (size_t i = 0; i < r.suggestions.size(); ++i) msg += (i ? "; " : "") + r.suggestions[i];
    }
    iv.status = r.message;
    iv.suggestions = r.suggestions;
    throw std::runtime_error(msg);
  }
  h.source = r.source;
  h.outcome = "ok";
  iv.history.push_back(h);
  iv.status = "authored by " + r.author + ": " + r.provenance;
  iv.suggestions.clear();
  if (iv.author == "llm") log_(Level::Llm, r.provenance);
  set_program(r.source, r.author + ": " + r.provenance, st);
}

// Validates in the sandbox, then swaps the program into the preview and the trainer.
void Parts::set_program(const std::string& source, const std::string& provenance, StudioState& st) {
  if (!spec_) throw std::runtime_error("no model loaded");
  auto& rv = st.reward;
  reward::ValidationResult v = reward::validate_program(source, info_);
  rv.errors.clear();
  if (!v.ok) {
    rv.compiled = false;
    rv.errors.push_back({v.line, v.stage + ": " + v.error});
    // Keep the failing text in the editor so the user can fix it.
    rv.source = source;
    ++rv.source_version;
    throw std::runtime_error("reward program rejected (" + v.stage + (v.line ? ", line " + std::to_string(v.line) : "") +
                             "): " + v.error);
  }
  source_ = source;
  // Only the built-in author's programs run in this process (authored above with the
  // provenance "offline: ..."); edits and files run in a sandbox child.
  source_author_ = provenance.rfind("offline: ", 0) == 0 ? "offline" : "untrusted";
  components_ = v.components;
  // New components start at weight 1; known ones keep the user's weight.
  std::map<std::string, double> kept;
  for (const auto& c : components_) kept[c] = weight_of_.count(c) ? weight_of_[c] : 1.0;
  weight_of_ = kept;
  rv.source = source;
  ++rv.source_version;
  rv.provenance = provenance;
  rv.compiled = true;
  rv.unavailable.clear();
  // The combined reward's terms (weights saved in the project), then the program's own
  // components (named as the combined reward reports them: "language/<name>").
  std::vector<ComponentView> comps;
  const auto& rw = project_.reward;
  for (auto [name, w] : {std::pair<const char*, double>{"language", rw.w_language}, {"vision", rw.w_vision},
                         {"task", rw.w_task}, {"assist", rw.w_assist}, {"posture", rw.w_posture}}) {
    ComponentView cv;
    cv.name = name;
    cv.weight = w;
    comps.push_back(std::move(cv));
  }
  for (const auto& c : components_) {
    ComponentView cv;
    cv.name = "language/" + c;
    cv.weight = weight_of_[c];
    comps.push_back(std::move(cv));
  }
  rv.components = std::move(comps);
  rv.total.clear();
  for (const auto& r : v.normalization.rewrites)
    log_(Level::Info, "program rewrite, line " + std::to_string(r.line) + " [" + r.rule + "]: " + r.before +
                          " -> " + r.after);
  log_(Level::Info, "reward program ok: " + std::to_string(components_.size()) + " components");
  if (preview_) {
    preview_reward_ = make_reward();
    preview_->set_reward(preview_reward_.combined);
    focus_preview();
  }
  if (trainer_) trainer_->swap_reward_program(source_);
  st.training.unavailable.clear();
}

// "language" | "vision" | "task" | "assist": the combined reward's weights (the project's
// [reward] w_* keys, saved with it). "language/<name>": a program component's multiplier
// (saved as [reward.component_weights]).
void Parts::set_weight(const std::string& component, double weight, StudioState& st) {
  auto& rw = project_.reward;
  if (component == "language") rw.w_language = weight;
  else if (component == "vision") rw.w_vision = weight;
  else if (component == "task") rw.w_task = weight;
  else if (component == "assist") rw.w_assist = weight;
  else if (component == "posture") rw.w_posture = weight;
  else if (component.rfind("language/", 0) == 0) weight_of_[component.substr(9)] = weight;
  else throw std::runtime_error("unknown weight '" + component + "'");
  apply_weights();
  if (trainer_) trainer_->set_reward_weights(weight_of_);
}

void Parts::apply_weights() {
  const reward::RewardWeights w = project::reward_weights(project_);
  auto update = [&](RewardStack& s) {
    if (s.weighted) s.weighted->set_weights(weight_of_);
    if (s.combined) s.combined->set_weights(w);
  };
  update(preview_reward_);
  for (auto& s : train_rewards_) update(s);
}

Parts::RewardStack Parts::make_reward() const {
  RewardStack s;
  std::shared_ptr<env::BatchReward> program;
  if (source_author_ == "offline") {
    program.reset(reward::RewardProgram::create(source_, info_).release());
  } else {
    // Untrusted: one sandbox child per source, shared by every stack (its calls are serialised).
    if (!sandboxed_program_ || sandboxed_source_ != source_) {
      sandboxed_program_.reset(reward::RewardProgram::create_sandboxed(source_, info_).release());
      sandboxed_source_ = source_;
    }
    program = sandboxed_program_;
  }
  s.weighted = std::make_shared<env::WeightedReward>(program, weight_of_);
  // The same weights and posture layer as grove run (engine/project/reward_setup.h).
  s.combined = std::make_shared<reward::CombinedReward>(s.weighted, project::reward_weights(project_));
  project::attach_posture(project_, *spec_, *s.combined);
  return s;
}

// The planner explores the joints that move the bodies the program reads (as grove run).
void Parts::focus_preview() {
  if (!preview_) return;
  const reward::BodiesRead read = reward::bodies_read(source_, static_cast<int>(spec_->bodies.size()));
  preview_->set_exploration_focus(read.bodies, read.all);
}

}  // namespace grove::studio
