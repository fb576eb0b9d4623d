// `mtc render <env> --network --out file.png`: the whole network with its vehicles after
// some simulated steps, to check geometry by eye. (Per-step BEV observations come with the
// renderer of the RL environments.)
#include <filesystem>
#include <memory>
#include <string>

#include <fmt/format.h>

#include "commands.h"
#include "io/network_plot.h"
#include "io/output_dir.h"
#include "scenario_flags.h"
#include "sim/step.h"

namespace mtc::app {
namespace {

struct RenderOptions {
  std::string env;
  ScenarioFlags flags;
  bool network = false;
  int64_t steps = -1;
  uint64_t seed = 0;
  std::string out;
};

void run_render(const RenderOptions& o) {
  if (!o.network) {
    throw std::invalid_argument(
        "render: only --network is implemented so far (BEV observation frames come with the "
        "RL environment)");
  }
  const scenarios::Scenario sc = scenarios::build_scenario(o.env, o.flags.overrides(), o.seed);
  namespace fs = std::filesystem;
  fs::path out = o.out.empty() ? fs::path("out") / ("network-" + o.env + ".png") : fs::path(o.out);
  if (out.extension() != ".png") throw std::invalid_argument("render: --out must name a .png file");
  const std::string dir = out.has_parent_path() ? out.parent_path().string() : ".";
  io::ensure_writable_dir(dir);
  sim::State s = sc.initial;
  const int64_t steps = o.steps >= 0 ? o.steps : std::max<int64_t>(sc.warmup_steps, sc.horizon_steps / 2);
  for (int64_t k = 0; k < steps; ++k) sim::step(sc.network, sc.params, s);
  std::string warning;
  const std::string title = fmt::format("{} after {} steps ({:.0f} s), {} vehicles, seed {}", o.env,
                                        steps, steps * sc.params.dt_s, s.num_active, o.seed);
  const std::string png =
      io::write_network_plot(dir, out.stem().string(), title, sc.network, sc.params, s, &warning);
  if (png.empty()) throw std::runtime_error(warning);
  fmt::print("wrote {}\n", png);
}

}  // namespace

void add_render_command(CLI::App& app) {
  auto o = std::make_shared<RenderOptions>();
  CLI::App* cmd = app.add_subcommand("render", "Draw an environment's network with its vehicles");
  cmd->add_option("env", o->env, "Environment name (see 'mtc envs')")->required();
  o->flags.add_to(cmd);
  cmd->add_flag("--network", o->network, "Draw the whole network");
  cmd->add_option("--steps", o->steps, "Steps to simulate first (default: warm-up or half the horizon)")
      ->check(CLI::Range(int64_t{0}, int64_t{1} << 40));
  cmd->add_option("--seed", o->seed, "Seed");
  cmd->add_option("--out", o->out, "PNG file to write (default out/network-<env>.png)");
  cmd->callback([o] { run_render(*o); });
}

}  // namespace mtc::app
