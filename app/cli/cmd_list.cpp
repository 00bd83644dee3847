// grove list [KIND]: what a project can name — tasks, authors, scorers, solvers —
// straight from the registry (engine/project/registry.h).
#include <CLI/CLI.hpp>

#include <cstdio>

#include "app/cli/commands.h"
#include "engine/project/registry.h"

namespace grove::cli {

void add_list_command(CLI::App& app) {
  auto kind = std::make_shared<std::string>();
  auto* cmd = app.add_subcommand("list", "List the tasks, reward authors, scorers and solvers a project can name");
  cmd->add_option("KIND", *kind, "task | author | scorer | solver (default: all)")
      ->check(CLI::IsMember({"task", "author", "scorer", "solver"}));
  cmd->callback([kind] {
    std::string last;
    for (const auto& e : project::registry()) {
      if (!kind->empty() && e.kind != *kind) continue;
      if (e.kind != last) std::printf("%s%ss:\n", last.empty() ? "" : "\n", e.kind.c_str());
      last = e.kind;
      std::printf("  %-12s %s\n", e.name.c_str(), e.description.c_str());
    }
  });
}

}  // namespace grove::cli
