#include "eval/recording_engine.h"

#include <cmath>

namespace mtc::eval {

RecordingEngine::RecordingEngine(std::unique_ptr<env::Engine> inner, int64_t total_steps,
                                 int64_t sample_every)
    : inner_(inner ? std::move(inner) : env::make_native_engine()),
      total_steps_(total_steps),
      sample_every_(std::max<int64_t>(1, sample_every)) {}

void RecordingEngine::reset(const scenarios::Scenario& sc, sim::State& s) {
  inner_->reset(sc, s);
  ++episode_;
  step_ = 0;
  if (episode_ != 1) return;
  const sim::Network& net = sc.network;
  offsets_.assign(net.lanes.size(), -1.0);
  if (!net.routes.empty()) {
    const sim::Route& r = net.routes[0];
    for (int32_t k = 0; k < r.lanes.count; ++k)
      offsets_[net.route_lane(0, k)] = net.route_offset(0, k);
    loop_ = sc.loop_length_m;
    road_length_m = loop_ > 0 ? loop_ : net.route_length_m(0);
  }
}

void RecordingEngine::step(const scenarios::Scenario& sc, sim::State& s) {
  inner_->step(sc, s);
  ++step_;
  if (episode_ != 1) return;
  if (step_ % sample_every_ == 0) {
    const float t = static_cast<float>(static_cast<double>(step_) * sc.params.dt_s);
    for (int32_t id = 0; id < s.capacity(); ++id) {
      if (!s.active[id] || offsets_[s.lane[id]] < 0) continue;
      double x = offsets_[s.lane[id]] + s.pos_m[id];
      if (loop_ > 0) x = std::fmod(x, loop_);
      samples.push_back(
          {t, static_cast<float>(x), static_cast<float>(s.speed_mps[id]), id, s.is_rv[id] != 0});
    }
  }
  if (step_ == total_steps_) final_frame = FinalFrame{sc.network, sc.params, s};
}

}  // namespace mtc::eval
