#include "render_cases.h"

#include <benchmark/benchmark.h>

#include <algorithm>
#include <string>
#include <vector>

#include "env/config.h"
#include "env/episode_scenario.h"
#include "render/bev.h"
#include "scenarios/build.h"
#include "sim/step.h"

namespace mtc::bench {
namespace {

// The paper's views: metric radii, RV-centred and masked, except the intersection's fixed
// 50 m x 50 m square at the junction centre.
struct View {
  const char* env;
  double radius_m;
  bool circle_mask;
  bool at_junction;
};

// One frame of the scene the RL period sees: the scenario after its warm-up (at least 200
// steps, so inflow networks are populated), centred on the first RV, drawn as the RV.
// `with_center` also times vehicle_center, which the environment calls per RV per frame.
void render_frame(benchmark::State& bs, View v, bool with_center) {
  const scenarios::Scenario sc = env::episode_scenario(env::resolve_config(v.env, "", {}), 1);
  sim::State s = sc.initial;
  for (int k = 0; k < std::max(sc.warmup_steps, 200); ++k) sim::step(sc.network, sc.params, s);
  int32_t rv = -1;
  for (int32_t id = 0; id < s.capacity() && rv < 0; ++id) {
    if (s.active[id] && s.is_rv[id]) rv = id;
  }
  for (int32_t id = 0; id < s.capacity() && rv < 0; ++id) {
    if (s.active[id]) rv = id;
  }
  std::vector<uint8_t> draw_as_rv(s.capacity(), 0);
  if (rv >= 0) draw_as_rv[rv] = 1;
  render::Camera cam;
  cam.radius_m = v.radius_m;
  cam.circle_mask = v.circle_mask;
  render::BevRenderer renderer(sc.network, cam);
  std::vector<uint8_t> img(static_cast<size_t>(cam.size) * cam.size);
  const sim::Vec2 fixed =
      v.at_junction || rv < 0 ? sim::Vec2{} : render::vehicle_center(sc.network, sc.params, s, rv);
  for (auto _ : bs) {
    const sim::Vec2 c = with_center && !v.at_junction && rv >= 0
                            ? render::vehicle_center(sc.network, sc.params, s, rv)
                            : fixed;
    renderer.render(sc.params, s, draw_as_rv.data(), c, img.data());
    benchmark::DoNotOptimize(img.data());
    benchmark::ClobberMemory();
  }
  const double frames = static_cast<double>(bs.iterations());
  bs.counters["frames_per_s"] = benchmark::Counter(frames, benchmark::Counter::kIsRate);
  bs.counters["ns_per_frame"] =
      benchmark::Counter(frames * 1e-9, benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
  bs.counters["vehicles"] = s.num_active;
}

}  // namespace

void register_render_cases() {
  const View views[] = {{"ring", 28.75, true, false},
                        {"figure_eight", 21.25, true, false},
                        {"intersection", 25.0, false, true},
                        {"merge", 41.25, true, false},
                        {"bottleneck", 25.0, true, false}};
  for (const View& v : views) {
    benchmark::RegisterBenchmark((std::string("render/") + v.env).c_str(), render_frame, v, false);
  }
  // The environment's per-RV cost: locate the RV's centre, then render.
  benchmark::RegisterBenchmark("render/ring_with_center", render_frame, views[0], true);
  benchmark::RegisterBenchmark("render/bottleneck_with_center", render_frame, views[4], true);
}

}  // namespace mtc::bench
