#pragma once
// Positions on SUMO lanes as positions on mtc lanes.
//
// Normal lanes have the same ids and lengths in both. SUMO names junction-internal lanes
// itself and may split one link's path into several internal lanes (internal junctions),
// so each link chain (network_export.h) is matched by topology: the SUMO connection from
// the chain's normal lane to the next normal lane, followed through its internal lanes.
// A position along SUMO's chain maps to the same fraction of mtc's chain.
#include <cstdint>
#include <string>
#include <unordered_map>
#include <vector>

#include "backends/sumo/network_export.h"
#include "sim/network.h"

namespace mtc::sumo {

struct MtcPosition {
  int32_t lane = -1;  // -1: a SUMO lane mtc does not know
  double pos_m = 0.0;
};

class LaneMap {
 public:
  // Reads the loaded SUMO network through libsumo (call after the simulation is loaded).
  // Throws std::runtime_error if a normal lane or a connection of `ex` is missing in SUMO.
  void build(const sim::Network& net, const NetworkExport& ex);
  MtcPosition to_mtc(const std::string& sumo_lane, double sumo_pos_m) const;
  // Largest |SUMO length - mtc length| over the lanes (internal chains included), in m.
  double max_length_difference_m() const { return max_diff_m_; }

 private:
  struct Ref {
    int32_t lane = -1;      // normal lanes: the mtc lane; internal: -1
    int32_t chain = -1;     // internal lanes: index into chains
    double offset_m = 0.0;  // start of this SUMO lane along its chain
  };
  struct Chain {
    double sumo_length_m = 0.0;
    std::vector<int32_t> mtc_lanes;
    std::vector<double> mtc_offsets_m;
    double mtc_length_m = 0.0;
    int32_t from_lane = -1;  // where a vehicle on a junction mtc has no lanes for is shown
  };
  std::unordered_map<std::string, Ref> refs_;
  std::vector<Chain> chains_;
  const sim::Network* net_ = nullptr;
  double max_diff_m_ = 0.0;
};

}  // namespace mtc::sumo
