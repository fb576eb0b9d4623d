#include "env/environment.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

#include "env/env_spec.h"
#include "env/episode_scenario.h"
#include "scenarios/build.h"
#include "sim/rng.h"
#include "sim/splitmix.h"
#include "sim/step.h"

namespace mtc::env {
namespace {

// Decorrelates (seed, episode) into a scenario seed.
uint64_t mix(uint64_t x) { return sim::splitmix64(x); }

// With network.randomize on an inflow environment, one point of the paper's evaluation grid
// drawn per reset: the inflow (and ramp inflow) an episode trains at, so that a policy trains
// on every setting it is evaluated at (as the ring trains on every length). False: the
// config's own inflow, and `c` is left alone.
bool draw_inflow(const EnvConfig& cfg, const sim::CounterRng& rng, int64_t episode, EnvConfig& c) {
  const GridSpec& grid = environment_spec(cfg.env).grids.front();
  const bool inflows = grid.axis == GridAxis::kInflow || grid.axis == GridAxis::kInflowPair;
  if (!cfg.randomize_network || !inflows || grid.points.empty()) return false;
  const double u = rng.uniform(sim::Stream::kScenario, static_cast<uint64_t>(episode), 9);
  const size_t n = grid.points.size();
  const auto& [inflow, ramp] = grid.points[std::min(n - 1, static_cast<size_t>(u * n))];
  c = cfg;
  c.inflow_vph = inflow;
  if (grid.axis == GridAxis::kInflowPair) c.ramp_inflow_vph = ramp;
  return true;
}

}  // namespace

Env::Env(EnvConfig config, uint64_t seed)
    : cfg_(std::move(config)),
      seed_(seed),
      precise_kind_(precise_kind(cfg_)),
      reward_kind_(reward_kind(cfg_)),
      slot_control_(cfg_.action_kind == "speed_cap" ? sim::Control::kSpeedCap
                                                    : sim::Control::kAccel),
      camera_front_(cfg_.camera_anchor == "front") {
  check(cfg_);
  const double longest_s = std::max({cfg_.outflow_window_s, cfg_.precise_outflow_window_s, 1.0});
  arrivals_.assign(static_cast<size_t>(std::ceil(longest_s / cfg_.dt_s)) + 2, 0);
  clipped_.assign(static_cast<size_t>(cfg_.slots), 0.0f);
  if (image_observation() && cfg_.history_frames > 1) {
    history_depth_ = (cfg_.history_frames - 1) * cfg_.history_stride_steps + 1;
    history_.assign(static_cast<size_t>(views()) * history_depth_ * kImageSize * kImageSize, 0);
    history_vehicle_.assign(static_cast<size_t>(views()), -2);
  }
  // Build episode 0's scenario (so sizes are known) without simulating its warm-up; the
  // caller's reset() starts episode 0 for real.
  start_episode(0);
}

Env::~Env() = default;
Env::Env(Env&&) noexcept = default;
Env& Env::operator=(Env&&) noexcept = default;

int32_t Env::image_channels() const { return views() * cfg_.history_frames; }

void Env::start_episode(int64_t episode) {
  const uint64_t episode_seed = mix(seed_ ^ mix(static_cast<uint64_t>(episode)));
  const sim::CounterRng rng(seed_);
  // Per-reset network size (ring L ~ U{low..high} m, figure eight r ~ U on a 0.1 m grid).
  double length = cfg_.ring_length_m, radius = cfg_.radius_m;
  if (cfg_.randomize_network) {
    const double u = rng.uniform(sim::Stream::kScenario, static_cast<uint64_t>(episode), 7);
    const int lo = cfg_.ring_length_range_m[0], hi = cfg_.ring_length_range_m[1];
    length = lo + std::min(hi - lo, static_cast<int>(u * (hi - lo + 1)));
    const int rlo = static_cast<int>(std::lround(cfg_.radius_range_m[0] * 10));
    const int rhi = static_cast<int>(std::lround(cfg_.radius_range_m[1] * 10));
    radius = (rlo + std::min(rhi - rlo, static_cast<int>(u * (rhi - rlo + 1)))) / 10.0;
  }
  EnvConfig drawn;  // copied only when the inflow is drawn
  const EnvConfig& demand = draw_inflow(cfg_, rng, episode, drawn) ? drawn : cfg_;
  sc_ =
      std::make_unique<scenarios::Scenario>(episode_scenario(demand, length, radius, episode_seed));
  scenarios::Scenario& sc = *sc_;
  s_ = sc.initial;
  slots_ = std::make_unique<RvSlots>(cfg_.slots, s_.capacity());
  vector_dim_ = precise_dim(precise_kind_, cfg_, sc);
  if (image_observation()) {
    // The static road layer depends on the network: rebuild when its size changed.
    const double key = sc.network.total_length_m();
    if (!renderer_ || key != renderer_network_key_) {
      render::Camera cam;
      cam.size = kImageSize;
      cam.radius_m = cfg_.camera_radius_m;
      cam.circle_mask = cfg_.camera_mask;
      renderer_ = std::make_unique<render::BevRenderer>(sc.network, cam);
      renderer_network_key_ = key;
    }
  }
  standstill_from_step_ = std::numeric_limits<int32_t>::max();
  if (cfg_.standstill_start_share > 0.0 &&
      rng.uniform(sim::Stream::kScenario, static_cast<uint64_t>(episode), 8) <
          cfg_.standstill_start_share) {
    // A warm-up shorter than standstill_start_s (tests' tiny episodes) brakes from its start.
    standstill_from_step_ =
        std::max(0, sc.warmup_steps -
                        static_cast<int32_t>(std::lround(cfg_.standstill_start_s / cfg_.dt_s)));
  }
  recorder_ = std::make_unique<EpisodeRecorder>(sc, sc.warmup_steps + sc.horizon_steps);
  std::fill(arrivals_.begin(), arrivals_.end(), s_.arrivals);
  t_ = 0;
}

void Env::reset(uint8_t* image, float* vec) {
  start_episode(episode_++);
  const scenarios::Scenario& sc = *sc_;
  engine_->reset(sc, s_);
  std::fill(arrivals_.begin(), arrivals_.end(), s_.arrivals);
  // Warm-up: every vehicle (RVs too) driven by its driver model; nothing is returned.
  for (int32_t k = 1; k <= sc.warmup_steps; ++k) {
    if (k > standstill_from_step_) hold_rvs_still();
    engine_->step(sc, s_);
    recorder_->add(s_, k);
    arrivals_[static_cast<size_t>(s_.step) % arrivals_.size()] = s_.arrivals;
  }
  slots_->update(s_);
  // A new episode's history starts from its first frame (the warm-up is not recorded).
  std::fill(history_vehicle_.begin(), history_vehicle_.end(), -2);
  observe(image, vec);
}

void Env::hold_rvs_still() {
  // The ring's action bound (1 m/s^2) as the braking; the simulator clips at speed 0.
  constexpr double kBrakeMps2 = 1.0;
  for (int32_t id = 0; id < s_.capacity(); ++id) {
    if (!s_.active[id] || !s_.is_rv[id]) continue;
    s_.control[id] = static_cast<uint8_t>(sim::Control::kAccel);
    s_.command[id] = -kBrakeMps2;
  }
}

double Env::outflow_vph(double window_s) const {
  const auto w = std::min<int64_t>(static_cast<int64_t>(arrivals_.size()) - 1,
                                   std::max<int64_t>(1, std::llround(window_s / cfg_.dt_s)));
  const int64_t now = s_.step;
  // Steps before the episode's start read the arrivals it started with (filled at reset).
  const int64_t then = std::max<int64_t>(0, now - w);
  const int64_t base = arrivals_[static_cast<size_t>(then) % arrivals_.size()];
  return 3600.0 * static_cast<double>(s_.arrivals - base) / (static_cast<double>(w) * cfg_.dt_s);
}

StepResult Env::step(const float* actions, uint8_t* image, float* vec) {
  StepResult r;
  const scenarios::Scenario& sc = *sc_;
  // A non-finite action never reaches the simulator: the episode ends here.
  for (int32_t k = 0; k < cfg_.slots; ++k) r.nonfinite_actions += !std::isfinite(actions[k]);
  if (r.nonfinite_actions > 0) {
    r.terminated = true;
    observe(image, vec);
    return r;
  }
  for (int32_t k = 0; k < cfg_.slots; ++k) {
    clipped_[k] = std::clamp(actions[k], static_cast<float>(cfg_.action_range[0]),
                             static_cast<float>(cfg_.action_range[1]));
  }
  // action.repeat (1: the paper): the actions hold for that many simulation
  // steps, whose rewards add up; the episode still ends at its horizon or a crash.
  double reward = 0.0;
  for (int32_t rep = 0; rep < cfg_.action_repeat && !r.terminated && !r.truncated; ++rep) {
    const float step_reward = sim_step();
    r.crashed = last_step_crashed();
    reward += r.crashed ? 0.0 : step_reward;  // the reference gives 0 on a crash
    r.terminated = r.crashed;
    r.truncated = !r.terminated && t_ >= sc.horizon_steps;
    slots_->update(s_);
  }
  r.reward = static_cast<float>(reward);
  observe(image, vec);
  return r;
}

float Env::sim_step() {
  const scenarios::Scenario& sc = *sc_;
  for (int32_t id = 0; id < s_.capacity(); ++id) {
    // RVs outside the slots drive like HVs (the bottleneck's get the lane limit as cap).
    s_.control[id] = static_cast<uint8_t>(sim::Control::kDriver);
  }
  for (int32_t k = 0; k < cfg_.slots; ++k) {
    const int32_t id = slots_->vehicle(k);
    if (id < 0) continue;
    s_.control[id] = static_cast<uint8_t>(slot_control_);
    s_.command[id] = clipped_[k];
  }
  engine_->step(sc, s_);
  ++t_;
  recorder_->add(s_, sc.warmup_steps + t_);
  arrivals_[static_cast<size_t>(s_.step) % arrivals_.size()] = s_.arrivals;
  return static_cast<float>(compute_reward(reward_kind_, cfg_, sc, s_, *slots_, clipped_.data(),
                                           outflow_vph(cfg_.outflow_window_s)));
}

bool Env::last_step_crashed() const {
  // A crash of a controlled RV (as follower or as leader) terminates the episode.
  if (s_.last_step_collisions == 0) return false;
  const uint8_t* ctl = slots_->controlled();
  for (int32_t id = 0; id < s_.capacity(); ++id) {
    if (!s_.active[id] || s_.gap_m[id] >= 0.0) continue;
    if (ctl[id] || (s_.leader[id] >= 0 && ctl[s_.leader[id]])) return true;
  }
  return false;
}

void Env::render_view(int32_t k, uint8_t* out) {
  if (cfg_.camera_fixed) {
    renderer_->render(sc_->params, s_, slots_->controlled(), sim::Vec2{0.0, 0.0}, out);
    return;
  }
  const int32_t id = slots_->vehicle(k);
  if (id < 0) {
    std::fill(out, out + kImageSize * kImageSize, uint8_t{0});  // empty slot: all black
    return;
  }
  const sim::Vec2 c = camera_front_ ? sc_->network.position(s_.lane[id], s_.pos_m[id])
                                    : render::vehicle_center(sc_->network, sc_->params, s_, id);
  renderer_->render(sc_->params, s_, slots_->controlled(), c, out);
  if (cfg_.speedometer_mps > 0.0) draw_speedometer(s_.speed_mps[id], out);
}

void Env::draw_speedometer(double speed_mps, uint8_t* out) const {
  // The top-left 8 x 8 pixels lie wholly outside the inscribed circle (the mask's), so the
  // patch hides nothing of the road; 8 x 8 is also one window of the CNN's first layer.
  constexpr int kPatch = 8;
  const double level = std::clamp(speed_mps / cfg_.speedometer_mps, 0.0, 1.0);
  const auto gray = static_cast<uint8_t>(std::lround(255.0 * level));
  if (cfg_.speedometer_area == "mask") {
    const std::vector<uint8_t>& keep = renderer_->mask();
    for (size_t i = 0; i < keep.size(); ++i) {
      if (!keep[i]) out[i] = gray;
    }
    return;
  }
  for (int r = 0; r < kPatch; ++r) std::fill_n(out + r * kImageSize, kPatch, gray);
}

void Env::observe_history(uint8_t* image) {
  const size_t frame = static_cast<size_t>(kImageSize) * kImageSize;
  const int32_t depth = history_depth_;
  history_newest_ = (history_newest_ + 1) % depth;
  for (int32_t k = 0; k < views(); ++k) {
    uint8_t* ring = history_.data() + static_cast<size_t>(k) * depth * frame;
    uint8_t* newest = ring + static_cast<size_t>(history_newest_) * frame;
    render_view(k, newest);
    const int32_t who = cfg_.camera_fixed ? -1 : slots_->vehicle(k);
    if (who != history_vehicle_[k]) {
      // No past frames of this view yet: the current one stands in for them.
      for (int32_t d = 0; d < depth; ++d) {
        if (d != history_newest_) std::copy_n(newest, frame, ring + static_cast<size_t>(d) * frame);
      }
      history_vehicle_[k] = who;
    }
    if (!image) continue;
    for (int32_t j = 0; j < cfg_.history_frames; ++j) {
      const int32_t d = ((history_newest_ - j * cfg_.history_stride_steps) % depth + depth) % depth;
      std::copy_n(ring + static_cast<size_t>(d) * frame, frame,
                  image + (static_cast<size_t>(k) * cfg_.history_frames + j) * frame);
    }
  }
}

void Env::observe(uint8_t* image, float* vec) {
  if (image_observation()) {
    if (cfg_.history_frames > 1) {
      observe_history(image);
    } else if (image) {
      const int32_t frame = kImageSize * kImageSize;
      for (int32_t k = 0; k < views(); ++k) render_view(k, image + k * frame);
    }
  }
  // An image env writes the precise state too where asked (a value network on the precise
  // state, train.critic_obs): the same floats a precise env of this config observes.
  if (vec) {
    precise_observation(precise_kind_, cfg_, *sc_, s_, *slots_,
                        outflow_vph(cfg_.precise_outflow_window_s), scratch_, vec);
  }
}

EpisodeMetrics Env::metrics() const { return recorder_->result(s_); }

}  // namespace mtc::env
