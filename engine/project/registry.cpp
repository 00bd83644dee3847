#include "engine/project/registry.h"

#include "engine/env/task_registry.h"
#include "engine/learn/algorithm.h"
#include "engine/reward/score/scorer.h"

namespace grove::project {

namespace {

std::vector<RegistryEntry> build() {
  std::vector<RegistryEntry> r;
  for (const auto& t : env::task_list()) r.push_back({"task", t.name, t.description});
  r.push_back({"author", "offline", "built-in deterministic author over a documented vocabulary (no network)"});
  r.push_back({"author", "llm", "any OpenAI-compatible /v1/chat/completions endpoint (Ollama, llama.cpp, vLLM, OpenAI)"});
  for (const auto& s : reward::score::scorer_names()) r.push_back({"scorer", s, reward::score::scorer_description(s)});
  r.push_back({"solver", "mpc", "predictive-sampling MPC over spline PD targets: instant, no training"});
  for (const auto& a : learn::algorithm_names()) {
    std::string d = a == "ppo"   ? "proximal policy optimisation (GAE, KL-adaptive learning rate)"
                    : a == "sac" ? "soft actor-critic (twin Q, automatic temperature)"
                                 : "DQN over a factorised discrete action space (5 bins per joint)";
    r.push_back({"solver", a, d});
  }
  return r;
}

}  // namespace

const std::vector<RegistryEntry>& registry() {
  static const std::vector<RegistryEntry> entries = build();
  return entries;
}

std::vector<std::string> registry_names(const std::string& kind) {
  std::vector<std::string> out;
  for (const auto& e : registry())
    if (e.kind == kind) out.push_back(e.name);
  return out;
}

const RegistryEntry* find_entry(const std::string& kind, const std::string& name) {
  for (const auto& e : registry())
    if (e.kind == kind && e.name == name) return &e;
  return nullptr;
}

}  // namespace grove::project
