// Project-file sections for the later stages of a run: the reward author, the LLM
// endpoint, the vision scorer and the solver. Each wraps the owning library's config
// struct, so its defaults stay in exactly one place (LlmConfig, ScorerConfig,
// PlannerConfig, PpoConfig, SacConfig, DqnConfig) and only the project-facing keys
// are listed here.
#pragma once

#include <cstdint>
#include <map>
#include <string>

#include "engine/learn/hyperparams.h"
#include "engine/plan/planner_config.h"
#include "engine/project/config_fields.h"
#include "engine/project/registry.h"
#include "engine/reward/author/llm_config.h"
#include "engine/reward/score/scorer.h"

namespace grove::project {

struct RewardSection {
  std::string author = "offline";
  std::string program;        // a fixed reward program file instead of authoring
  double w_language = 1.0;    // w_L of r = w_L R_L + w_V R_V (seed 000)
  double w_vision = 0.0;      // w_V: 0 unless a scorer is enabled
  double w_task = 0.0;        // task / expert term
  double w_assist = 0.0;      // penalty on the upright assist magnitude
  double w_posture = 0.3;     // posture and balance layer R_P (reward/posture_reward.h); 0 = off
  bool regenerate = true;     // seed 000 C.1 regeneration rule (needs a scorer)
  // Multipliers of the program's own components inside R_L (env/weighted_reward.h): what the
  // studio's component sliders save, so a headless replay optimises the same reward.
  std::map<std::string, double> component_weights;
  template <class V> void visit(V& v) {
    v.field("author", Choice{&author, registry_names("author")}, "who writes the reward program: offline | llm");
    v.field("program", program, "use this reward program file (TorchScript) instead of authoring one");
    v.field("w_language", w_language, "weight of the language (program) reward R_L");
    v.field("w_vision", w_vision, "weight of the vision score R_V (needs [scorer] enabled)");
    v.field("w_task", w_task, "weight of the task's expert reward");
    v.field("w_assist", w_assist, "penalty weight on the upright-assist magnitude");
    v.field("w_posture", w_posture,
            "weight of the posture and balance terms every skill that keeps its feet gets (head height, "
            "capture-point balance, CoM and joint velocity); 0 = off, and then nothing gates the skill reward");
    v.field("regenerate", regenerate, "ask the author again when the vision score keeps falling (seed 000 C.1)");
    v.field("component_weights", component_weights,
            "multipliers of the reward program's components, e.g. { arms_up = 2.0 } (default 1 each)");
  }
};

// The API key itself is never in a project: only the name of its environment variable.
struct LlmSection {
  reward::LlmConfig config;
  template <class V> void visit(V& v) {
    v.field("base_url", config.base_url, "OpenAI-compatible endpoint, e.g. http://localhost:11434/v1 (Ollama)");
    v.field("model", config.model, "model name at the endpoint");
    v.field("temperature", config.temperature, "sampling temperature");
    v.field("samples", config.samples, "replies per round");
    v.field("timeout_s", config.timeout_s, "seconds per HTTP request");
    v.field("rounds", config.max_rounds, "feedback rounds (Eureka loop)");
    v.field("max_tokens", config.max_tokens, "reply length limit");
    v.field("api_key_env", config.api_key_env, "NAME of the environment variable holding the API key");
    v.field("max_retries", config.max_retries, "retries on 429, 5xx and timeouts");
  }
};

struct ScorerSection {
  bool enabled = false;  // no CLIP weights ship with grove: opt in after `grove models install`
  reward::score::ScorerConfig config;
  // R_V is computed on every reward evaluation; pose2clip is the fast path (no rendering).
  template <class V> void visit(V& v) {
    v.field("enabled", enabled, "use a vision-language scorer for R_V (scored every step)");
    config.visit(v);
  }
};

struct SolverSection {
  std::string name = "mpc";
  int64_t iterations = 200;       // ppo/sac/dqn training iterations
  int checkpoint_every = 10;
  int eval_episodes = 5;
  double mpc_seconds = 0.0;       // mpc: simulated seconds (0 = task.episode_seconds)
  plan::PlannerConfig mpc;
  learn::PpoConfig ppo;
  learn::SacConfig sac;
  learn::DqnConfig dqn;
  template <class V> void visit(V& v) {
    v.field("name", Choice{&name, registry_names("solver")}, "solver: mpc (instant preview) | ppo | sac | dqn");
    v.field("iterations", iterations, "training iterations (ppo, sac, dqn)");
    v.field("checkpoint_every", checkpoint_every, "iterations between resume checkpoints");
    v.field("eval_episodes", eval_episodes, "evaluation episodes after training");
    v.field("mpc_seconds", mpc_seconds, "mpc: simulated seconds to plan (0 = task.episode_seconds)");
    v.section("mpc", mpc);
    v.section("ppo", ppo);
    v.section("sac", sac);
    v.section("dqn", dqn);
  }
};

}  // namespace grove::project
