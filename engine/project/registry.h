// The registry: one explicit list of what a project can name — tasks, reward
// authors, scorers and solvers — with a description each. The CLI (`grove list`),
// the studio's choosers, project checks and a test that walks every entry all read
// it. Each kind's factory stays with its library (env::make_task,
// reward::OfflineAuthor/LlmAuthor, reward::score::make_scorer, learn::make_algorithm
// and plan::Preview); the registry names them, so no caller keeps its own list.
#pragma once

#include <string>
#include <vector>

namespace grove::project {

struct RegistryEntry {
  std::string kind;         // "task" | "author" | "scorer" | "solver"
  std::string name;
  std::string description;
};

const std::vector<RegistryEntry>& registry();
std::vector<std::string> registry_names(const std::string& kind);
const RegistryEntry* find_entry(const std::string& kind, const std::string& name);  // null when absent

}  // namespace grove::project
