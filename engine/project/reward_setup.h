// Reward setup for a run: author (or read) the reward program, validate it in the
// sandbox, compile it, and wrap it in the combined reward r = w_L R_L + w_V R_V + ...
// Each program version is saved in the run folder (reward/program_vN.py with its
// provenance and normalisation record) so a run can always show what it optimised.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "engine/env/step_batch.h"
#include "engine/project/project_file.h"
#include "engine/project/run_observer.h"

namespace grove::model { struct ModelSpec; }
namespace grove::env { class WeightedReward; }
namespace grove::reward { class RewardAuthor; struct LlmConfig; }
namespace grove::reward { class CombinedReward; class FrameSource; class RewardProgram; struct RewardWeights; }
namespace grove::reward::score { class Scorer; }

namespace grove::project {

struct RunReward {
  std::string source;        // the program as authored (before normalisation)
  std::string author;        // offline | llm | file
  std::string provenance;
  std::vector<std::string> rewrites;  // normalisation record, one line each
  std::vector<std::string> components;
  std::shared_ptr<reward::RewardProgram> program;
  std::shared_ptr<reward::CombinedReward> combined;  // what envs and planners call
  // The program inside combined's language term with [reward.component_weights] applied
  // (every weight 1 when the project names none).
  std::shared_ptr<env::WeightedReward> weighted;
  int version = 1;
  bool vision = false;       // a scorer feeds R_V
};

// What the vision term needs from outside the engine: frames for clip/chat scorers
// (render/ provides them), or a ready scorer (tests, the studio).
struct VisionDeps {
  reward::FrameSource* frames = nullptr;
  std::shared_ptr<reward::score::Scorer> scorer;  // wins over [scorer] when set
};

// The one author factory: "offline" (built in) or "llm" (an OpenAI-compatible endpoint, the
// key read by the author from the environment variable the config names). ProjectError for
// any other kind. The project form takes reward.author and [llm]; the LLM transcript goes to
// run_dir and its cache beside the project's runs.
std::unique_ptr<reward::RewardAuthor> make_author(const std::string& kind, const reward::LlmConfig& llm);
std::unique_ptr<reward::RewardAuthor> make_author(const Project& project, const std::string& run_dir);

// The combined reward's weights from [reward] (w_language, w_vision, w_task, w_assist,
// w_posture): one reading for grove run, training and the studio.
reward::RewardWeights reward_weights(const Project& project);
// Gives `combined` the posture layer the project's instruction asks for (skill tasks only;
// none for skills that go down, models without head and feet, or w_posture = 0). Returns
// whether one was attached; the observer hears the mode or why there is none.
bool attach_posture(const Project& project, const model::ModelSpec& spec, reward::CombinedReward& combined,
                    RunObserver* observer = nullptr);

// Throws ProjectError when the author refuses or fails (the message carries the
// author's words and, for the offline author, the nearest supported phrasings), or
// when [scorer] is enabled but its model is missing (the message names the
// `grove models install` command). run_dir may be empty (nothing saved).
RunReward setup_reward(const Project& project, const model::ModelSpec& spec,
                       const std::string& run_dir, RunObserver* observer, const VisionDeps& vision = {});

// The reward of a known program: reward.source compiled (in this process for reward.author
// "offline", in a sandbox child otherwise), its normalisation record, the component weights
// of [reward.component_weights] (always through reward.weighted), the combined weights, the
// posture layer and the vision term. setup_reward and the engine session both build it here.
void build_reward(const Project& project, const model::ModelSpec& spec, RunReward& reward, RunObserver* observer,
                  const VisionDeps& vision = {});

// The regeneration rule fired (seed 000 C.1): ask the author again and compile the
// new program as version old.version + 1 (saved in the run folder). The language
// term of old.combined is not touched: the caller swaps it in between iterations.
// The offline author is deterministic, so it answers with the same program; the
// provenance says so.
RunReward regenerate_reward(const Project& project, const model::ModelSpec& spec, const std::string& run_dir,
                            const RunReward& old);

// Puts reward.program into reward.combined's language term (through reward.weighted when the
// project weights components): the swap of a regenerated or edited program.
void install_language_program(RunReward& reward);

// Writes run_dir/reward/program_vN.py and program_vN.json for reward.version.
void save_reward_version(const RunReward& reward, const std::string& run_dir);

}  // namespace grove::project
