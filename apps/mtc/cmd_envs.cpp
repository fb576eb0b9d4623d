// `mtc envs`: the environments and whether they are implemented.
#include <fmt/format.h>

#include "commands.h"
#include "env/config.h"
#include "scenarios/registry.h"

namespace mtc::app {

void add_envs_command(CLI::App& app) {
  CLI::App* cmd = app.add_subcommand("envs", "List the environments");
  cmd->callback([] {
    fmt::print("{:<14} {:<26} {:<6} {:<18} {}\n", "environment", "config", "slots", "action",
               "summary");
    for (const auto& e : scenarios::environments()) {
      const std::string name(e.name);
      const env::EnvConfig c = env::default_config(name);
      fmt::print("{:<14} {:<26} {:<6} {:<18} {}\n", name, env::default_config_path(name), c.slots,
                 fmt::format("{} [{}, {}]", c.action_kind, c.action_range[0], c.action_range[1]),
                 e.summary);
    }
  });
}

}  // namespace mtc::app
