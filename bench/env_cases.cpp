#include "env_cases.h"

#include <benchmark/benchmark.h>

#include <cmath>
#include <string>
#include <vector>

#include "env/environment.h"

namespace mtc::bench {
namespace {

void env_step(benchmark::State& bs, const char* env_name, const char* obs) {
  env::EnvConfig c = env::default_config(env_name);
  c.observation = obs;
  env::Env e(c, 1);
  std::vector<uint8_t> image(e.image_observation() ? e.image_bytes() : 0);
  std::vector<float> vec(e.image_observation() ? 0 : e.vector_dim());
  uint8_t* img = image.empty() ? nullptr : image.data();
  float* v = vec.empty() ? nullptr : vec.data();
  e.reset(img, v);
  std::vector<float> actions(e.num_slots());
  const bool cap = c.action_kind == "speed_cap";
  int64_t t = 0;
  for (auto _ : bs) {
    for (size_t k = 0; k < actions.size(); ++k) {
      actions[k] =
          cap ? 20.0f : static_cast<float>(0.3 * std::sin(0.01 * static_cast<double>(t + k)));
    }
    const env::StepResult r = e.step(actions.data(), img, v);
    ++t;
    if (r.terminated || r.truncated) {
      bs.PauseTiming();
      e.reset(img, v);
      bs.ResumeTiming();
    }
    benchmark::DoNotOptimize(img);
    benchmark::DoNotOptimize(v);
  }
  bs.counters["steps_per_s"] =
      benchmark::Counter(static_cast<double>(bs.iterations()), benchmark::Counter::kIsRate);
}

}  // namespace

void register_env_cases() {
  for (const char* env_name : {"ring", "figure_eight", "intersection", "merge", "bottleneck"}) {
    for (const char* obs : {"image", "precise"}) {
      benchmark::RegisterBenchmark((std::string("env_step/") + env_name + "/" + obs).c_str(),
                                   env_step, env_name, obs);
    }
  }
}

}  // namespace mtc::bench
