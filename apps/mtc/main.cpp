// mtc: mixed traffic control from pixels. Entry point: subcommands live in cmd_*.cpp.
#include <fmt/format.h>

#include <CLI/CLI.hpp>
#include <cstdio>
#include <exception>
#include <string>

#include "commands.h"

int main(int argc, char** argv) {
  CLI::App app{"mtc: train robot vehicles to control mixed traffic from bird's-eye-view pixels"};
  app.require_subcommand(1);
  mtc::app::add_simulate_command(app);
  mtc::app::add_bench_command(app);
  mtc::app::add_envs_command(app);
  mtc::app::add_baseline_command(app);
  mtc::app::add_render_command(app);
  mtc::app::add_train_command(app);
  mtc::app::add_validate_command(app);
  mtc::app::add_eval_command(app);
  mtc::app::add_sweep_command(app);
  mtc::app::add_reproduce_command(app);
  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForAllHelp& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    // One readable line and a non-zero exit for any bad flag or value.
    fmt::print(stderr, "mtc: {} (see 'mtc --help')\n", e.what());
    return 2;
  } catch (const std::exception& e) {
    // One line, whatever threw: libtorch's errors carry a stack trace after the first line.
    const std::string what = e.what();
    fmt::print(stderr, "mtc: {}\n", what.substr(0, what.find('\n')));
    return 1;
  } catch (...) {
    fmt::print(stderr, "mtc: failed with an unknown error\n");
    return 1;
  }
  return 0;
}
