// `mtc render <env> --network --out file.png`: the whole network with its vehicles after
// some simulated steps, to check geometry by eye.
// `mtc render <env> --frames N --out DIR`: N steps of the RL environment's image observation
// as PNGs (the slot frames side by side) and an animated GIF of the whole network with the
// RVs' observation windows next to their 84x84 views.
// Both take --engine sumo to draw what SUMO 1.15 drives (same State, same renderer).
#include <fmt/format.h>

#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include "commands.h"
#include "engine_flag.h"
#include "env/config.h"
#include "env/engine.h"
#include "env/environment.h"
#include "env/episode_scenario.h"
#include "env/episode_view.h"
#include "io/gif.h"
#include "io/image.h"
#include "io/network_plot.h"
#include "io/output_dir.h"
#include "scenario_flags.h"
#include "scenarios/registry.h"
#include "seed_flag.h"

namespace mtc::app {
namespace {

struct RenderOptions {
  std::string env;
  ScenarioFlags flags;
  bool network = false;
  int64_t frames = 0;
  std::string config;
  std::vector<std::string> set;
  int64_t steps = -1;  // --network: default warm-up or half the horizon; --frames: 0
  uint64_t seed = 0;
  std::string out;
  std::string engine = "native";
};

// The RL environment's observations, step by step, with RVs holding their speed.
void render_frames(const RenderOptions& o) {
  namespace fs = std::filesystem;
  env::EnvConfig c = env::resolve_config(o.env, o.config, o.set);
  o.flags.apply_to(c);
  c.observation = "image";
  const std::string dir = o.out.empty() ? "out/render-" + o.env : o.out;
  io::ensure_writable_dir(dir);
  env::Env e(c, o.seed);
  e.set_engine(make_engine(o.engine));
  std::vector<uint8_t> obs(e.image_bytes());
  e.reset(obs.data(), nullptr);
  env::EpisodeView view(e);
  std::vector<uint8_t> canvas(static_cast<size_t>(view.width()) * view.height());
  const int32_t channels = e.image_channels(), side = env::kImageSize;
  std::vector<uint8_t> strip(static_cast<size_t>(channels) * side * side);
  io::GifWriter gif((fs::path(dir) / "episode.gif").string(), view.width(), view.height(),
                    std::max(2, static_cast<int>(std::lround(100 * c.dt_s))));
  // Hold speed: zero acceleration, or the lane limit as speed cap.
  std::vector<float> actions(
      e.num_slots(), c.action_kind == "speed_cap" ? static_cast<float>(c.action_range[1]) : 0.0f);
  for (int64_t k = 0; k < o.steps; ++k) {  // --steps: simulated before the first frame
    const env::StepResult r = e.step(actions.data(), obs.data(), nullptr);
    if (r.terminated || r.truncated) e.reset(obs.data(), nullptr);
  }
  for (int64_t k = 0; k < o.frames; ++k) {
    // Frames side by side: row y of channel ch goes to strip[y][ch * side ...].
    for (int32_t ch = 0; ch < channels; ++ch) {
      for (int32_t y = 0; y < side; ++y) {
        std::copy_n(obs.data() + (static_cast<size_t>(ch) * side + y) * side, side,
                    strip.data() + static_cast<size_t>(y) * channels * side + ch * side);
      }
    }
    io::write_png_gray((fs::path(dir) / fmt::format("obs_{:05d}.png", k)).string(), strip.data(),
                       channels * side, side);
    view.compose(e, obs.data(), canvas.data());
    gif.add_frame(canvas.data());
    const env::StepResult r = e.step(actions.data(), obs.data(), nullptr);
    if (r.terminated || r.truncated) e.reset(obs.data(), nullptr);
  }
  gif.close();
  // The last composed picture as a PNG too, for documents.
  io::write_png_gray((fs::path(dir) / "overview.png").string(), canvas.data(), view.width(),
                     view.height());
  fmt::print(
      "wrote {} observation PNGs (obs_*.png, {} frame(s) of 84x84 each) episode.gif and "
      "overview.png to {}/\n",
      o.frames, channels, dir);
}

void run_render(const RenderOptions& o) {
  if (o.frames > 0 && o.network)
    throw std::invalid_argument("render: give --network or --frames, not both");
  if (o.frames > 0) {
    render_frames(o);
    return;
  }
  if (!o.network) throw std::invalid_argument("render: give --network or --frames N");
  env::EnvConfig c = env::resolve_config(o.env, o.config, o.set);
  o.flags.apply_to(c);
  const scenarios::Scenario sc = env::episode_scenario(c, o.seed);
  namespace fs = std::filesystem;
  fs::path out = o.out.empty() ? fs::path("out") / ("network-" + o.env + ".png") : fs::path(o.out);
  if (out.extension() != ".png") throw std::invalid_argument("render: --out must name a .png file");
  const std::string dir = out.has_parent_path() ? out.parent_path().string() : ".";
  io::ensure_writable_dir(dir);
  sim::State s = sc.initial;
  const std::unique_ptr<env::Engine> engine = make_engine(o.engine);
  engine->reset(sc, s);
  const int64_t steps =
      o.steps >= 0 ? o.steps : std::max<int64_t>(sc.warmup_steps, sc.horizon_steps / 2);
  for (int64_t k = 0; k < steps; ++k) engine->step(sc, s);
  std::string warning;
  const std::string title = fmt::format("{}{} after {} steps ({:.0f} s), {} vehicles, seed {}",
                                        o.env, o.engine == "native" ? "" : " (" + o.engine + ")",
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
  cmd->add_option("--frames", o->frames,
                  "Write N steps of image observations (PNGs + GIF) to --out DIR")
      ->check(CLI::Range(int64_t{1}, int64_t{100000}));
  cmd->add_option("--config", o->config, "Environment config (default configs/<env>.yaml)")
      ->check(CLI::ExistingFile);
  cmd->add_option("--set", o->set, "Config overrides key=value (repeatable)");
  cmd->add_option("--steps", o->steps,
                  "Steps to simulate first (default: warm-up or half the horizon)")
      ->check(CLI::Range(int64_t{0}, int64_t{1} << 40));
  cmd->add_option("--seed", o->seed, "Seed")->check(seed_range());
  add_engine_flag(cmd, o->engine);
  cmd->add_option("--out", o->out,
                  "--network: PNG file (default out/network-<env>.png); --frames: folder");
  cmd->callback([o] { run_render(*o); });
}

}  // namespace mtc::app
