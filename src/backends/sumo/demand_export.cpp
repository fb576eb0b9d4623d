#include "backends/sumo/demand_export.h"

#include <set>
#include <stdexcept>

#include "backends/sumo/network_export.h"
#include "backends/sumo/xml_writer.h"

namespace mtc::sumo {
namespace {

std::string join(const std::vector<std::string>& v) {
  std::string s;
  for (const std::string& x : v) {
    if (!s.empty()) s += ' ';
    s += x;
  }
  return s;
}

Attrs vtype_attrs(const sim::VehicleType& t, const std::string& id, const ReferenceSetup& setup) {
  // SUMO's IDM drives SUMO-driven types with mtc's parameters; the types mtc drives get the
  // SUMO parameters FLOW gave them (SUMO drives those only on junction-internal lanes).
  const bool own = sumo_drives(t);
  const sim::IdmParams& p = t.idm;
  return {{"id", id},
          {"carFollowModel", "IDM"},
          {"accel", num(own ? p.accel_mps2 : 2.6)},
          {"decel", num(own ? p.decel_mps2 : t.safe_decel_mps2)},
          {"tau", num(own ? p.time_headway_s : 1.0)},
          {"delta", num(own ? p.delta : 4.0)},
          {"minGap", num(sumo_min_gap(setup, t))},
          {"maxSpeed", num(t.max_speed_mps)},
          {"speedFactor", num(t.speed_factor_mean)},
          {"speedDev", num(t.speed_factor_dev)},
          {"sigma", "0.5"},  // FLOW's value; SUMO's IDM ignores it
          {"impatience", "0.5"},
          {"length", num(t.length_m)},
          {"width", num(t.width_m)},
          {"laneChangeModel", "LC2013"}};
}

std::string depart_lane(const sim::Network& net, const sim::Demand& d, const sim::Flow& f) {
  switch (f.depart_lane) {
    case sim::DepartLane::kRandom:
      return "random";
    case sim::DepartLane::kFree:
      return "free";
    case sim::DepartLane::kFirst:
      break;
  }
  const int32_t r = d.flow_routes[f.routes.begin];
  return std::to_string(net.lanes[net.route_lane(r, 0)].lane_number);
}

}  // namespace

DemandExport export_demand(const scenarios::Scenario& sc, const ReferenceSetup& setup) {
  const sim::Network& net = sc.network;
  DemandExport out;
  out.routes_xml = "<routes>\n";
  std::set<std::string> used;
  for (size_t k = 0; k < sc.params.types.size(); ++k) {
    std::string id = sc.params.types[k].name;
    if (used.count(id)) id += "_" + std::to_string(k);
    used.insert(id);
    out.type_ids.push_back(id);
    out.routes_xml += xml_element("vType", vtype_attrs(sc.params.types[k], id, setup));
  }
  for (int32_t r = 0; r < static_cast<int32_t>(net.routes.size()); ++r) {
    const std::vector<std::string> edges = route_edges(net, r);
    const bool loop = net.routes[r].loop_to >= 0;
    out.route_edge_lists.push_back(edges);
    out.route_ids.emplace_back();
    for (size_t j = 0; j < edges.size(); ++j) {
      std::vector<std::string> e(edges.begin() + static_cast<long>(j), edges.end());
      if (loop) e.insert(e.end(), edges.begin(), edges.begin() + static_cast<long>(j));
      const std::string id = "r" + std::to_string(r) + "_" + std::to_string(j);
      out.route_ids.back().push_back(id);
      out.routes_xml += xml_element("route", {{"id", id}, {"edges", join(e)}});
    }
  }
  const sim::Demand& d = sc.params.demand;
  for (size_t k = 0; k < d.flows.size(); ++k) {
    const sim::Flow& f = d.flows[k];
    // Routes differing only in their lane (bottleneck) are one SUMO route; departLane
    // picks the lane as FLOW's flows did.
    const int32_t r0 = d.flow_routes[f.routes.begin];
    for (int32_t j = f.routes.begin; j < f.routes.end(); ++j) {
      if (out.route_edge_lists[d.flow_routes[j]] != out.route_edge_lists[r0]) {
        throw std::invalid_argument("flow '" + f.name + "' spans routes over different edges");
      }
    }
    if (!(f.vehs_per_hour > 0.0)) {
      out.flow_ids.emplace_back();
      continue;
    }
    const std::string id = "f" + std::to_string(k);
    out.flow_ids.push_back(id);
    out.routes_xml += xml_element("flow", {{"id", id},
                                           {"type", out.type_ids[f.type]},
                                           {"route", out.route_ids[r0][0]},
                                           {"vehsPerHour", num(f.vehs_per_hour)},
                                           {"departLane", depart_lane(net, d, f)},
                                           {"departSpeed", num(f.depart_speed_mps)},
                                           {"begin", num(f.begin_s)},
                                           {"end", num(f.end_s)}});
  }
  out.routes_xml += "</routes>\n";
  return out;
}

}  // namespace mtc::sumo
