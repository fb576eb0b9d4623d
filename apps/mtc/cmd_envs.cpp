// `mtc envs`: the environments and whether they are implemented.
#include <fmt/format.h>

#include "commands.h"
#include "scenarios/registry.h"

namespace mtc::app {

void add_envs_command(CLI::App& app) {
  CLI::App* cmd = app.add_subcommand("envs", "List the environments");
  cmd->callback([] {
    for (const auto& e : scenarios::environments()) {
      fmt::print("{:<14} {:<16} {}\n", e.name, e.implemented ? "implemented" : "not yet", e.summary);
    }
  });
}

}  // namespace mtc::app
