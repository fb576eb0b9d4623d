#include "sim/demand.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace mtc::sim {

int32_t Demand::add_flow(Flow flow, const std::vector<int32_t>& routes) {
  if (routes.empty()) throw std::invalid_argument("flow '" + flow.name + "' has no route");
  if (!(flow.vehs_per_hour >= 0.0)) {
    throw std::invalid_argument("flow '" + flow.name + "': vehs_per_hour must be >= 0");
  }
  if (!(flow.depart_speed_mps >= 0.0)) {
    throw std::invalid_argument("flow '" + flow.name + "': depart speed must be >= 0");
  }
  flow.routes = {static_cast<int32_t>(flow_routes.size()), static_cast<int32_t>(routes.size())};
  flow_routes.insert(flow_routes.end(), routes.begin(), routes.end());
  num_queues = std::max(num_queues, flow.queue + 1);
  flows.push_back(std::move(flow));
  return static_cast<int32_t>(flows.size()) - 1;
}

int64_t due_count(const Flow& f, double t_s) {
  if (f.vehs_per_hour <= 0.0 || t_s + 1e-9 < f.begin_s) return 0;
  const double period = 3600.0 / f.vehs_per_hour;
  const double t = std::min(t_s, f.end_s);
  // The 1e-9 keeps a departure exactly on a step boundary from slipping to the next step.
  return static_cast<int64_t>(std::floor((t - f.begin_s) / period + 1e-9)) + 1;
}

}  // namespace mtc::sim
