// Parts: authoring, reward programs and component weights.
#include <filesystem>
#include <fstream>
#include <stdexcept>

#include "app/studio/parts/parts.h"
#include "engine/project/session.h"
#include "engine/reward/author/llm_connection.h"

namespace grove::studio {
namespace {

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

// The endpoint's connection test (engine/reward/author/llm_connection.h); the key stays in its
// environment variable.
void Parts::test_connection(StudioState& st) {
  auto& v = st.instruction;
  reward::LlmConfig c;
  c.base_url = v.base_url;
  c.model = v.model;
  c.api_key_env = v.key_env;
  const reward::ConnectionReport r = reward::test_connection(c);
  v.connection = r.text;
  if (r.bad_url) throw std::runtime_error(v.connection);
  log_(r.reached ? Level::Info : Level::Warning, "test connection: " + v.connection);
}

void Parts::author(const project::Project& p, StudioState& st) {
  if (!session_) throw std::runtime_error("no model loaded");
  auto& iv = st.instruction;
  // The Instruction panel's author and endpoint become the session project's (saved with it).
  project::Project& sp = session_->edit_project();
  sp.task.instruction = iv.instruction.empty() ? p.task.instruction : iv.instruction;
  sp.reward.author = iv.author;
  sp.llm.config.base_url = iv.base_url;
  sp.llm.config.model = iv.model;
  sp.llm.config.api_key_env = iv.key_env;
  const std::string run_dir = session_->run_dir();
  log_(Level::Info, "authoring \"" + sp.task.instruction + "\" with the " + iv.author + " author");
  reward::AuthorResult r;
  try {
    r = session_->author();
  } catch (const project::ProjectError& e) {
    throw std::runtime_error(e.what());
  }
  if (iv.author == "llm")
    for (auto& line : transcript_lines(run_dir + "/llm_transcript.jsonl", &transcript_seen_))
      log_(Level::Llm, line);
  HistoryEntry h;
  h.instruction = iv.instruction;
  h.author = iv.author + (iv.author == "llm" ? ":" + iv.model : "");
  if (!r.ok) {
    h.outcome = r.message;
    iv.history.push_back(h);
    std::string msg = r.message;
    if (!r.suggestions.empty()) {
      msg += "; try: ";  // ASCII: the studio font has no dash glyph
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

// Validates in the sandbox (the session), then the program goes into the preview and the
// trainer. Only the built-in author's programs ("offline: ..." provenance) run in this
// process; edits and files run in a sandbox child.
void Parts::set_program(const std::string& source, const std::string& provenance, StudioState& st) {
  if (!session_) throw std::runtime_error("no model loaded");
  auto& rv = st.reward;
  const std::string author = provenance.rfind("offline: ", 0) == 0 ? "offline" : "untrusted";
  reward::ValidationResult v = session_->set_program(source, author, provenance);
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
  rv.source = source;
  ++rv.source_version;
  rv.provenance = provenance;
  rv.compiled = true;
  rv.unavailable.clear();
  show_components(st);
  rv.total.clear();
  for (const auto& r : v.normalization.rewrites)
    log_(Level::Info, "program rewrite, line " + std::to_string(r.line) + " [" + r.rule + "]: " + r.before +
                          " -> " + r.after);
  log_(Level::Info, "reward program ok: " + std::to_string(session_->components().size()) + " components");
  st.training.unavailable.clear();
}

// The combined reward's terms (weights saved in the project), then the program's own
// components (named as the combined reward reports them: "language/<name>").
void Parts::show_components(StudioState& st) {
  std::vector<ComponentView> comps;
  for (const char* name : {"language", "vision", "task", "assist", "posture"}) {
    ComponentView cv;
    cv.name = name;
    cv.weight = session_->weight(name);
    comps.push_back(std::move(cv));
  }
  for (const auto& c : session_->components()) {
    ComponentView cv;
    cv.name = "language/" + c;
    cv.weight = session_->weight(cv.name);
    comps.push_back(std::move(cv));
  }
  st.reward.components = std::move(comps);
}

// "language" | "vision" | "task" | "assist" | "posture": the combined reward's weights (the
// project's [reward] w_* keys, saved with it). "language/<name>": a program component's
// multiplier (saved as [reward.component_weights]). The session applies them to the
// preview and, between iterations, to the training.
void Parts::set_weight(const std::string& component, double weight, StudioState&) {
  if (!session_) throw std::runtime_error("no model loaded");
  try {
    session_->set_weight(component, weight);
  } catch (const std::invalid_argument& e) {
    throw std::runtime_error(e.what());
  }
}

}  // namespace grove::studio
