#include "backends/sumo/lane_map.h"

#include <libsumo/libsumo.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace mtc::sumo {

void LaneMap::build(const sim::Network& net, const NetworkExport& ex) {
  net_ = &net;
  refs_.clear();
  chains_.clear();
  max_diff_m_ = 0.0;
  for (int32_t l = 0; l < net.num_lanes(); ++l) {
    if (net.lanes[l].internal) continue;
    const std::string& id = ex.sumo_lane[l];
    double len = 0.0;
    try {
      len = libsumo::Lane::getLength(id);
    } catch (const libsumo::TraCIException&) {
      throw std::runtime_error("SUMO network lacks lane " + id);
    }
    max_diff_m_ = std::max(max_diff_m_, std::abs(len - net.lanes[l].length_m));
    refs_[id] = {l, -1, 0.0};
  }
  for (const LinkChain& c : ex.chains) {
    Chain ch;
    ch.from_lane = c.from_lane;
    for (int32_t i : c.internal) {
      ch.mtc_lanes.push_back(i);
      ch.mtc_offsets_m.push_back(ch.mtc_length_m);
      ch.mtc_length_m += net.lanes[i].length_m;
    }
    const std::string& from = ex.sumo_lane[c.from_lane];
    const std::string& to = ex.sumo_lane[c.to_lane];
    std::string via;
    for (const libsumo::TraCIConnection& k : libsumo::Lane::getLinks(from)) {
      if (k.approachedLane == to) via = k.approachedInternal;
    }
    const int32_t index = static_cast<int32_t>(chains_.size());
    // Follow SUMO's internal lanes of this connection up to the next normal lane.
    for (int guard = 0; !via.empty() && via[0] == ':' && guard < 16; ++guard) {
      refs_[via] = {-1, index, ch.sumo_length_m};
      ch.sumo_length_m += libsumo::Lane::getLength(via);
      std::string next;
      for (const libsumo::TraCIConnection& k : libsumo::Lane::getLinks(via))
        next = k.approachedLane;
      via = next;
    }
    if (via.empty() && ch.sumo_length_m == 0.0) {
      // No internal lane in SUMO: check the connection exists at all.
      bool found = false;
      for (const libsumo::TraCIConnection& k : libsumo::Lane::getLinks(from))
        found |= k.approachedLane == to;
      if (!found)
        throw std::runtime_error("SUMO network lacks the connection " + from + " -> " + to);
    }
    max_diff_m_ = std::max(max_diff_m_, std::abs(ch.sumo_length_m - ch.mtc_length_m));
    chains_.push_back(std::move(ch));
  }
}

MtcPosition LaneMap::to_mtc(const std::string& sumo_lane, double sumo_pos_m) const {
  const auto it = refs_.find(sumo_lane);
  if (it == refs_.end()) return {};
  const Ref& r = it->second;
  if (r.lane >= 0) return {r.lane, std::clamp(sumo_pos_m, 0.0, net_->lanes[r.lane].length_m)};
  const Chain& c = chains_[r.chain];
  if (c.mtc_lanes.empty() || c.sumo_length_m <= 0.0) {
    return {c.from_lane, net_->lanes[c.from_lane].length_m};  // at the end of the lane before
  }
  const double x =
      std::clamp((r.offset_m + sumo_pos_m) / c.sumo_length_m, 0.0, 1.0) * c.mtc_length_m;
  size_t k = c.mtc_lanes.size() - 1;
  while (k > 0 && c.mtc_offsets_m[k] > x) --k;
  const int32_t lane = c.mtc_lanes[k];
  return {lane, std::min(x - c.mtc_offsets_m[k], net_->lanes[lane].length_m)};
}

}  // namespace mtc::sumo
