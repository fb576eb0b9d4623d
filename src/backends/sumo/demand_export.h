#pragma once
// A scenario's vehicle types, routes and inflows as a SUMO route file, written the way
// FLOW wrote them: vTypes from SumoCarFollowingParams, one route per entry (and, for the
// closed loops, one per start edge, since FLOW re-routes at the last edge instead of
// using one long route), vehsPerHour flows.
#include <cstdint>
#include <string>
#include <vector>

#include "backends/sumo/reference_setup.h"
#include "scenarios/scenario.h"

namespace mtc::sumo {

struct DemandExport {
  std::string routes_xml;
  std::vector<std::string> type_ids;  // SUMO vType id of each mtc type
  std::vector<std::string> flow_ids;  // SUMO flow id of each mtc flow ("" if rate 0)
  // route_ids[r][j]: the SUMO route of mtc route r starting at its j-th edge (looping
  // routes: a full lap from there).
  std::vector<std::vector<std::string>> route_ids;
  std::vector<std::vector<std::string>> route_edge_lists;  // mtc route -> its SUMO edges
};

DemandExport export_demand(const scenarios::Scenario& sc, const ReferenceSetup& setup);

}  // namespace mtc::sumo
