// grove rate: a human rating session in the protocol of seed 000 C.3 (terminal
// fallback; the studio uses the same plan and CSV): randomised order per rater,
// repeated items, 0-10 ratings on task completion, motion naturalness, physics.
// Answers come from stdin, so sessions are scriptable.
#include <CLI/CLI.hpp>

#include <fstream>
#include <iostream>
#include <memory>

#include "app/cli/commands.h"
#include "engine/eval/rating_session.h"

namespace grove::cli {

namespace {

struct RateArgs {
  std::string items;
  std::string rater;
  std::string out = "ratings.csv";
  std::string summary;
  std::string summarize;
  uint64_t seed = 1;
  int repeats = 2;
};

void print_summary(const std::string& csv, const std::string& summary_path) {
  eval::RatingSummary s = eval::summarize_ratings(eval::read_ratings_csv(csv));
  eval::write_rating_summary(std::cout, s);
  if (!summary_path.empty()) {
    std::ofstream out(summary_path);
    eval::write_rating_summary(out, s);
    if (!out) throw CliError(kFailure, "cannot write '" + summary_path + "'");
  }
}

void run_rate(const RateArgs& a) {
  try {
    if (!a.summarize.empty()) {
      print_summary(a.summarize, a.summary);
      return;
    }
    if (a.items.empty() || a.rater.empty()) throw CliError(kUsage, "give --items FILE and --rater NAME (or --summarize CSV)");
    auto items = eval::read_rating_items(a.items);
    auto plan = eval::plan_rating_session(items.size(), a.seed, a.rater, a.repeats);
    auto records = eval::run_terminal_session(items, plan, a.rater, std::cin, std::cerr);
    eval::append_ratings_csv(a.out, records);
    std::cerr << records.size() << " ratings appended to " << a.out << "\n";
    print_summary(a.out, a.summary);
  } catch (const CliError&) {
    throw;
  } catch (const std::runtime_error& e) {
    throw CliError(kBadInput, e.what());
  }
}

}  // namespace

void add_rate_command(CLI::App& app) {
  auto a = std::make_shared<RateArgs>();
  CLI::App* cmd = app.add_subcommand("rate", "Human rating session (C.3): clips rated 0-10 on three criteria");
  cmd->add_option("--items", a->items, "CSV clip,instruction,method");
  cmd->add_option("--rater", a->rater, "rater id");
  cmd->add_option("--out", a->out, "ratings CSV (appended)");
  cmd->add_option("--summary", a->summary, "also write the summary here");
  cmd->add_option("--summarize", a->summarize, "only summarise an existing ratings CSV");
  cmd->add_option("--seed", a->seed, "session seed (order differs per rater)");
  cmd->add_option("--repeats", a->repeats, "items shown twice for consistency");
  cmd->footer("Prompts go to stderr, answers are read from stdin (one number per line, q to stop).");
  cmd->callback([a] { run_rate(*a); });
}

}  // namespace grove::cli
