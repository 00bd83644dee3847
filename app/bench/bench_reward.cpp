// grove bench reward: per-step cost of a typical reward program (the offline author's
// "bow at a right angle", and a seed 000 LLM-style program) for N = 64, 1024, 4096 envs,
// in process and in the sandbox child (how untrusted programs run: batch to shared
// memory, one round trip, results back), against the physics cost of one step
// (World::step of the same model, times N).
#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>

#include <chrono>
#include <filesystem>
#include <iostream>

#include "app/cli/commands.h"
#include "engine/model/model_loader.h"
#include "engine/project/reward_setup.h"
#include "engine/reward/author/reward_author.h"
#include "engine/reward/program/reward_program.h"
#include "engine/reward/program/state_batches.h"
#include "engine/sim/world.h"

namespace grove::cli {

namespace {
using Clock = std::chrono::steady_clock;

const char* kLlmStyle = R"(@torch.jit.script
def compute_llm_reward(self):
    body_pos = self.infos["state_embeds"][:, :15, :3]
    body_vel = self.infos["state_embeds"][:, :15, 7:10]
    torso_pos = body_pos[:, 1, :]
    left_hand_pos = body_pos[:, SMPL_BONE_ORDER_NAMES.index("left_hand"), :]
    right_hand_pos = body_pos[:, SMPL_BONE_ORDER_NAMES.index("right_hand"), :]
    temp_hand_torso = 0.2
    temp_hands = 0.2
    left_hand_reward = torch.exp(-torch.norm(left_hand_pos - torso_pos, dim=1) / temp_hand_torso)
    right_hand_reward = torch.exp(-torch.norm(right_hand_pos - torso_pos, dim=1) / temp_hand_torso)
    hands_proximity_reward = torch.exp(-torch.norm(left_hand_pos - right_hand_pos, dim=1) / temp_hands)
    llm_rewards = (left_hand_reward + right_hand_reward + hands_proximity_reward) / 3.0
    reward_components = {"left_hand_reward": left_hand_reward, "right_hand_reward": right_hand_reward,
                         "hands_proximity_reward": hands_proximity_reward}
    return llm_rewards
)";

double time_program(env::BatchReward& p, const env::StepBatch& b, int reps) {
  p.evaluate(b);  // warm-up (TorchScript profiles the first runs)
  p.evaluate(b);
  auto t0 = Clock::now();
  for (int i = 0; i < reps; ++i) p.evaluate(b);
  return std::chrono::duration<double>(Clock::now() - t0).count() / reps;
}
}  // namespace

void add_bench_reward(CLI::App& bench) {
  auto model = std::make_shared<std::string>("humanoid15");
  auto reps = std::make_shared<int>(20);
  CLI::App* c = bench.add_subcommand(
      "reward", "Per-step reward program cost for N = 64, 1024, 4096: in process, in the sandbox, vs physics");
  c->add_option("--model", *model, "model name under models/ or a file");
  c->add_option("--reps", *reps, "timed evaluations per size");
  c->callback([model, reps] {
    std::string path = *model;
    if (path.find('/') == std::string::npos && path.find('.') == std::string::npos)
      path = std::string(GROVE_SOURCE_DIR) + "/models/" + path + ".xml";
    std::shared_ptr<model::ModelSpec> spec;
    reward::RewardModelInfo info = reward::humanoid15_info();
    if (std::filesystem::exists(path)) {
      spec = std::make_shared<model::ModelSpec>(model::load_model(path));
      info = reward::reward_model_info(*spec);
    }
    // The engine's one author factory (engine/project/reward_setup.h), as a run uses it.
    auto author = project::make_author("offline", {});
    auto authored = author->author("bow at a right angle", info);
    if (!authored.ok) throw CliError(kFailure, authored.message);
    auto offline = reward::RewardProgram::create(authored.source, info);
    std::unique_ptr<reward::RewardProgram> llm, offline_sb, llm_sb;
    if (info.body_index("left_hand") >= 0) llm = reward::RewardProgram::create(kLlmStyle, info);
    // The same programs as untrusted code: every call in the sandbox child.
    try {
      offline_sb = reward::RewardProgram::create_sandboxed(authored.source, info);
      if (llm) llm_sb = reward::RewardProgram::create_sandboxed(kLlmStyle, info);
    } catch (const reward::ProgramError& e) {
      throw CliError(kFailure, std::string("the reward sandbox failed (") + e.stage + "): " + e.what());
    }
    // Physics: one World step of this model (the cost per env per step).
    double physics = -1.0;
    if (spec) {
      try {
        sim::World w(spec);
        for (int i = 0; i < 20; ++i) w.step();
        auto t0 = Clock::now();
        const int steps = 500;
        for (int i = 0; i < steps; ++i) w.step();
        physics = std::chrono::duration<double>(Clock::now() - t0).count() / steps;
      } catch (const std::exception&) {
        physics = -1.0;
      }
    }
    nlohmann::json j;
    j["benchmark"] = "reward";
    j["model"] = info.name;
    j["physics_seconds_per_env_step"] = physics;
    j["sandbox_isolation"] = offline_sb->isolation_summary();
    // One env per call (how a skill task's env asks for its reward): the round trip alone.
    {
      auto one = reward::dry_batch(info, 1, 1);
      const int r1 = std::max(*reps, 50);
      j["n1_offline_bow_seconds_per_call"] = time_program(*offline, one, r1);
      j["n1_offline_bow_sandboxed_seconds_per_call"] = time_program(*offline_sb, one, r1);
    }
    for (int n : {64, 1024, 4096}) {
      auto b = reward::dry_batch(info, n, 1);
      nlohmann::json row;
      row["n"] = n;
      double t_off = time_program(*offline, b, *reps);
      row["offline_bow_seconds_per_step"] = t_off;
      const double t_off_sb = time_program(*offline_sb, b, *reps);
      row["offline_bow_sandboxed_seconds_per_step"] = t_off_sb;
      row["offline_bow_sandbox_overhead_seconds_per_step"] = t_off_sb - t_off;
      if (llm) {
        const double t_llm = time_program(*llm, b, *reps);
        const double t_llm_sb = time_program(*llm_sb, b, *reps);
        row["llm_style_seconds_per_step"] = t_llm;
        row["llm_style_sandboxed_seconds_per_step"] = t_llm_sb;
        row["llm_style_sandboxed_over_in_process"] = t_llm > 0 ? t_llm_sb / t_llm : 0.0;
      }
      if (physics > 0) {
        row["physics_seconds_per_step"] = physics * n;
        row["reward_over_physics"] = t_off / (physics * n);
      }
      j["sizes"].push_back(row);
    }
    std::cout << j.dump(2) << "\n";
  });
}

}  // namespace grove::cli
