// grove reward: author, check and evaluate reward programs.
//   grove reward author "INSTRUCTION" [--author offline|llm] [--model M] [--llm-base-url URL]
//                       [--llm-model NAME] [--llm-api-key-env VAR] [--out FILE] [--no-cache] ...
//   grove reward check FILE [--model M]
//   grove reward eval FILE --states states.csv [--model M]
//   grove reward cache clear (--run-dir DIR | --cache-dir DIR)
// Programs read from files are untrusted: checked and evaluated in the sandbox child.
#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>

#include <filesystem>
#include <fstream>
#include <iostream>
#include <sstream>

#include "engine/model/body_state.h"
#include "app/cli/commands.h"
#include "engine/model/input_file.h"
#include "engine/model/model_loader.h"
#include "engine/project/reward_setup.h"
#include "engine/reward/author/reward_author.h"
#include "engine/reward/http_chat_client.h"
#include "engine/reward/program/reward_program.h"
#include "engine/reward/program/state_batches.h"
#include "engine/reward/program/validate_program.h"
#include "engine/sim/state_csv.h"

namespace grove::cli {

namespace {

namespace fs = std::filesystem;

// --model: a file path, or a name under models/ ("humanoid15"); empty = humanoid15.
reward::RewardModelInfo load_reward_model(const std::string& m) {
  std::string path = m.empty() ? "humanoid15" : m;
  if (path.find('/') == std::string::npos && path.find('.') == std::string::npos)
    path = std::string(GROVE_SOURCE_DIR) + "/models/" + path + ".xml";
  if (!fs::exists(path)) {
    if (m.empty()) return reward::humanoid15_info();
    throw CliError(kBadInput, "model not found: " + path);
  }
  try {
    return reward::reward_model_info(model::load_model(path));
  } catch (const std::exception& e) {
    throw CliError(kBadInput, e.what());
  }
}

// Regular files of bounded size only: /dev/zero or a FIFO as a program must not hang or fill the memory.
std::string read_file(const std::string& path) {
  try {
    return model::read_input_file(path, model::kMaxTextFileBytes, "reward program");
  } catch (const model::InputFileError& e) {
    throw CliError(kBadInput, e.what());
  }
}

struct AuthorOpts {
  std::string instruction, author = "offline", model, out, run_dir, cache_dir;
  bool no_cache = false;
  reward::LlmConfig llm;
};

void run_author(const AuthorOpts& o) {
  if (o.instruction.find_first_not_of(" \t\r\n") == std::string::npos)
    throw CliError(kUsage, "the instruction is empty: say what the character should do, e.g. grove reward author "
                           "\"raise both arms above the head\"");
  auto info = load_reward_model(o.model);
  std::unique_ptr<reward::RewardAuthor> a;
  if (o.author != "offline" && o.author != "llm") throw CliError(kUsage, "--author must be offline or llm");
  reward::LlmConfig c = o.llm;
  c.run_dir = o.run_dir;
  c.cache_dir = o.cache_dir.empty() && !o.run_dir.empty() ? o.run_dir + "/llm_cache" : o.cache_dir;
  if (o.no_cache) c.cache_dir.clear();
  a = project::make_author(o.author, c);  // the one author factory (engine/project/reward_setup.h)
  auto r = a->author(o.instruction, info);
  if (!r.ok) {
    const bool unavailable = r.unavailable;  // exit 4: the endpoint, not the instruction, failed
    std::string msg = r.message;
    if (!r.suggestions.empty()) msg += "\nNearest supported phrasings:";
    for (const auto& s : r.suggestions) msg += "\n  - " + s;
    throw CliError(unavailable ? kUnavailable : kFailure, msg);
  }
  if (o.out.empty()) std::cout << r.source;
  else {
    std::ofstream f(o.out);
    f << r.source;
    if (!f) throw CliError(kFailure, "cannot write " + o.out);
  }
  std::cerr << r.provenance << "\n";
  if (!r.message.empty()) std::cerr << r.message << "\n";
  std::cerr << r.validation.report();
}

// A program the sandbox rejects is an invalid input file (3), whatever the stage (limits,
// normalise, compile, ops, dry run, time or memory); a sandbox that cannot start is 4.
int rejection_code(const std::string& stage) { return stage == "sandbox" ? kUnavailable : kBadInput; }

void run_check(const std::string& file, const std::string& model) {
  auto info = load_reward_model(model);
  reward::RewardSandbox box;
  auto v = box.validate(read_file(file), info);
  std::cout << v.report();
  // Which isolation layers the child applied (when it was started: oversized sources are refused before).
  if (box.isolation().rlimits || !box.isolation().notes.empty())
    std::cerr << "sandbox: " << box.isolation().summary() << "\n";
  if (!v.ok) throw CliError(rejection_code(v.stage), file + ": " + v.stage + " error" +
                                                        (v.line ? " at line " + std::to_string(v.line) : std::string()));
}

void run_eval(const std::string& file, const std::string& states, const std::string& model) {
  auto info = load_reward_model(model);
  const std::string src = read_file(file);
  sim::StateTrajectory t;
  try {
    t = sim::read_state_csv(states);
  } catch (const std::exception& e) {
    throw CliError(kBadInput, e.what());
  }
  if (t.bodies() != static_cast<int>(info.body_names.size()))
    throw CliError(kBadInput, states + " has " + std::to_string(t.bodies()) + " bodies, model " + info.name +
                                  " has " + std::to_string(info.body_names.size()));
  env::StepBatch b;
  reward::size_batch(b, t.frames(), t.bodies(), static_cast<int>(info.dof_names.size()));
  for (int i = 0; i < t.frames(); ++i) {
    std::vector<float> row(t.states.begin() + static_cast<long>(i) * t.bodies() * model::kBodyStateWidth,
                           t.states.begin() + static_cast<long>(i + 1) * t.bodies() * model::kBodyStateWidth);
    reward::set_batch_row(b, i, row, t.frames() > 1 ? float(i) / float(t.frames() - 1) : 0.0f);
  }
  // Untrusted code: validate on these very states in the sandbox first.
  auto v = reward::validate_program(src, info, &b);
  if (!v.ok) throw CliError(rejection_code(v.stage), file + ": " + v.report());
  // Evaluated in the sandbox child as well: only the numbers come back.
  env::RewardTerms terms;
  try {
    auto prog = reward::RewardProgram::create_sandboxed(src, info);
    terms = prog->evaluate(b);
  } catch (const reward::ProgramError& e) {
    throw CliError(rejection_code(e.stage), file + ": " + e.stage + " error" +
                                                (e.line ? " at line " + std::to_string(e.line) : "") + ": " + e.what());
  }
  nlohmann::json j;
  j["frames"] = t.frames();
  double s = 0;
  for (float x : terms.total) s += x;
  j["mean_total"] = terms.total.empty() ? 0.0 : s / terms.total.size();
  j["total"] = terms.total;
  for (size_t c = 0; c < terms.names.size(); ++c) {
    double m = 0;
    for (float x : terms.values[c]) m += x;
    j["components"][terms.names[c]] = {{"mean", terms.values[c].empty() ? 0.0 : m / terms.values[c].size()},
                                      {"values", terms.values[c]}};
  }
  std::cout << j.dump(2) << "\n";
}

}  // namespace

void add_reward_command(CLI::App& app) {
  CLI::App* r = app.add_subcommand("reward", "Author, check and evaluate reward programs (TorchScript)");
  r->require_subcommand(1);

  auto o = std::make_shared<AuthorOpts>();
  CLI::App* au = r->add_subcommand("author", "Write a reward program for an instruction (source on stdout)");
  au->add_option("instruction", o->instruction, "the instruction, e.g. \"bow at a right angle\"")->required();
  au->add_option("--author", o->author, "offline (built in, no network) or llm")->check(CLI::IsMember({"offline", "llm"}));
  au->add_option("--model", o->model, "model file or name under models/ (default humanoid15)");
  au->add_option("--out", o->out, "write the program here instead of stdout");
  au->add_option("--llm-base-url", o->llm.base_url, "OpenAI-compatible base URL, e.g. http://localhost:11434/v1");
  au->add_option("--llm-model", o->llm.model, "model name at the endpoint");
  au->add_option("--llm-api-key-env", o->llm.api_key_env, "environment variable holding the API key ('' for none)");
  au->add_option("--llm-temperature", o->llm.temperature, "sampling temperature");
  au->add_option("--llm-samples", o->llm.samples, "replies per round");
  au->add_option("--llm-rounds", o->llm.max_rounds, "feedback rounds (K)");
  au->add_option("--llm-timeout", o->llm.timeout_s,
                 "seconds per request, in total (connect, send and the whole reply), not only per read");
  au->add_option("--run-dir", o->run_dir, "where the LLM transcript (and cache) go");
  au->add_option("--cache-dir", o->cache_dir,
                 "LLM reply cache (default RUN_DIR/llm_cache); holds only replies whose code validated");
  au->add_flag("--no-cache", o->no_cache, "neither read nor write the LLM reply cache");
  au->callback([o] { run_author(*o); });

  auto file = std::make_shared<std::string>();
  auto model = std::make_shared<std::string>();
  auto states = std::make_shared<std::string>();
  CLI::App* ck = r->add_subcommand(
      "check", "Size-check, normalise, compile, op-check (allow-list) and dry-run a reward program in the sandbox");
  ck->add_option("file", *file, "reward program (.py)")->required();
  ck->add_option("--model", *model, "model file or name (default humanoid15)");
  ck->callback([file, model] { run_check(*file, *model); });

  CLI::App* ev = r->add_subcommand(
      "eval", "Validate, then evaluate a reward program on a states CSV in the sandbox (JSON on stdout)");
  ev->add_option("file", *file, "reward program (.py)")->required();
  ev->add_option("--states", *states, "states CSV (engine/sim/state_csv.h)")->required();
  ev->add_option("--model", *model, "model file or name (default humanoid15)");
  ev->callback([file, states, model] { run_eval(*file, *states, *model); });

  auto cache_dir = std::make_shared<std::string>();
  auto cache_run = std::make_shared<std::string>();
  CLI::App* ca = r->add_subcommand("cache", "Manage the LLM reply cache");
  ca->require_subcommand(1);
  CLI::App* cl = ca->add_subcommand("clear", "Delete every cached LLM reply in a cache folder");
  cl->add_option("--cache-dir", *cache_dir, "the cache folder (as given to reward author --cache-dir)");
  cl->add_option("--run-dir", *cache_run, "clears DIR/llm_cache (reward author --run-dir DIR) and DIR/.llm_cache "
                                           "(a project's output folder, where grove run keeps it)");
  cl->callback([cache_dir, cache_run] {
    if (cache_dir->empty() && cache_run->empty()) throw CliError(kUsage, "give --cache-dir or --run-dir");
    int n = 0;
    if (!cache_dir->empty()) n += reward::cache_clear(*cache_dir);
    if (!cache_run->empty()) n += reward::cache_clear(*cache_run + "/llm_cache") + reward::cache_clear(*cache_run + "/.llm_cache");
    std::cout << "removed " << n << " cached repl" << (n == 1 ? "y" : "ies") << "\n";
  });
}

}  // namespace grove::cli
