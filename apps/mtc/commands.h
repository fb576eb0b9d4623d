#pragma once
// One function per subcommand: each registers its flags on the app and a callback.
#include <CLI/CLI.hpp>

namespace mtc::app {

void add_simulate_command(CLI::App& app);
void add_bench_command(CLI::App& app);
void add_envs_command(CLI::App& app);
void add_baseline_command(CLI::App& app);
void add_render_command(CLI::App& app);
void add_train_command(CLI::App& app);
void add_validate_command(CLI::App& app);
void add_eval_command(CLI::App& app);
void add_sweep_command(CLI::App& app);
void add_reproduce_command(CLI::App& app);

}  // namespace mtc::app
