#include "scenarios/intersection.h"

#include <stdexcept>

#include "scenarios/common.h"

namespace mtc::scenarios {

namespace {

// The incoming edges' names as FLOW's 1x1 grid calls them (north, south, east, west);
// the flows are named after them.
constexpr const char* kIncoming[4] = {"right0_0", "left1_0", "bot0_0", "top0_1"};

struct Approach {
  const char* in;
  const char* internal;
  const char* out;
  sim::Vec2 start, entry, exit, end;
};

// Approaches 0, 1 north/south (major), 2, 3 east/west (minor).
struct Approaches {
  int32_t in_lane[4], route[4];
};

// The four approaches through one junction square, and their crossings.
Approaches intersection_network(const IntersectionDef& def, sim::NetworkBuilder& b) {
  const double len = def.approach_length_m, h = def.junction_half_m, v = def.speed_limit_mps;
  const double o = 1.6;  // lane centres 1.6 m right of the axes (right-hand traffic)
  const double cross = 2.0 * h;
  // Edge names as FLOW's 1x1 grid calls them.
  const Approach ap[4] = {
      {kIncoming[0], ":center0_0", "right1_0", {o, -len}, {o, -h}, {o, h}, {o, len}},     // north
      {kIncoming[1], ":center0_1", "left0_0", {-o, len}, {-o, h}, {-o, -h}, {-o, -len}},  // south
      {kIncoming[2], ":center0_2", "bot0_1", {-len, -o}, {-h, -o}, {h, -o}, {len, -o}},   // east
      {kIncoming[3], ":center0_3", "top0_0", {len, o}, {h, o}, {-h, o}, {-len, o}},       // west
  };
  Approaches out;
  int32_t link[4];
  int32_t(&route)[4] = out.route;
  int32_t(&in_lane)[4] = out.in_lane;
  for (int k = 0; k < 4; ++k) {
    in_lane[k] = b.add_lane(ap[k].in, 0, len, v, {ap[k].start, ap[k].entry});
    const int32_t mid = b.add_lane(ap[k].internal, 0, cross, v, {ap[k].entry, ap[k].exit}, true);
    const int32_t exit = b.add_lane(ap[k].out, 0, len, v, {ap[k].exit, ap[k].end});
    link[k] = b.connect(in_lane[k], mid, k < 2 ? sim::LinkRule::kMajor : sim::LinkRule::kMinor);
    b.connect(mid, exit);
    route[k] = b.add_route(std::string(ap[k].in) + "->" + ap[k].out, {in_lane[k], mid, exit});
  }
  b.add_junction_shape({{-h, -h}, {h, -h}, {h, h}, {-h, h}});
  // Each N/S internal lane crosses each E/W one: the nearer foe lane at h - 1.6 = 7.8 m,
  // the farther at h + 1.6 = 11.0 m from the internal lane's start.
  const double near = h - o, far = h + o, half_area = 1.6 + 0.9;
  b.add_crossing(link[0], link[2], near, far, half_area, half_area);  // north x east
  b.add_crossing(link[0], link[3], far, near, half_area, half_area);  // north x west
  b.add_crossing(link[1], link[3], near, far, half_area, half_area);  // south x west
  b.add_crossing(link[1], link[2], far, near, half_area, half_area);  // south x east
  return out;
}

// One flow per approach (an insertion queue each); the RVs come from north and south.
void intersection_demand(const IntersectionDef& def, const Approaches& a, sim::Demand& d) {
  for (int k = 0; k < 4; ++k) {
    const bool ns = k < 2;
    const double total = ns ? def.ns_inflow_vph : def.ew_inflow_vph;
    // all_hv keeps the RV flow (and so the departure times) but drives it with HVs.
    const double rv_rate = ns ? def.rv_share * total : 0.0;
    sim::Flow f;
    f.queue = k;
    f.depart_speed_mps = def.depart_speed_mps;
    f.depart_lane = sim::DepartLane::kFree;
    f.name = std::string(kIncoming[k]) + "_human";
    f.type = 0;
    f.vehs_per_hour = total - rv_rate;
    d.add_flow(f, {a.route[k]});
    if (rv_rate > 0.0) {
      f.name = std::string(kIncoming[k]) + "_rl";
      f.type = def.all_hv ? 0 : 1;
      f.is_rv = !def.all_hv;
      f.vehs_per_hour = rv_rate;
      d.add_flow(f, {a.route[k]});
    }
  }
}

}  // namespace

Scenario build_intersection(const IntersectionDef& def, uint64_t seed) {
  if (!(def.approach_length_m > def.junction_half_m))
    throw std::invalid_argument("intersection approaches must be longer than the junction");
  if (def.rv_share < 0.0 || def.rv_share > 1.0)
    throw std::invalid_argument("rv_share must be in [0, 1]");
  sim::NetworkBuilder b;
  const Approaches ap = intersection_network(def, b);
  const int32_t(&route)[4] = ap.route;
  const int32_t(&in_lane)[4] = ap.in_lane;
  Scenario sc;
  sc.name = "intersection";
  sc.network = b.build();
  sc.params.dt_s = def.dt_s;
  sim::VehicleType hv = sumo_idm_type("human", 5.0, def.hv_noise);
  hv.max_speed_mps = def.max_speed_mps;
  hv.idm.decel_mps2 = def.decel_mps2;
  hv.safe_decel_mps2 = def.decel_mps2;
  sim::VehicleType rv = hv;
  rv.name = "rl";
  sc.params.types = {hv, rv};

  sim::Demand& d = sc.params.demand;
  intersection_demand(def, ap, d);
  sc.warmup_steps = def.warmup_steps;
  sc.horizon_steps = def.horizon_steps;
  sc.paper_metric = "mean_speed";
  sc.speed_window_s = def.horizon_steps * def.dt_s;
  sc.outflow_window_s = def.horizon_steps * def.dt_s;
  sc.lane_groups = {{"north_south_approaches", {in_lane[0], in_lane[1]}},
                    {std::string(kEastWestApproaches), {in_lane[2], in_lane[3]}},
                    {"eastbound_approach", {in_lane[2]}},
                    {"westbound_approach", {in_lane[3]}},
                    // The precise observation's edge order: incoming (east-, north-, west-,
                    // southbound), then all eight edges.
                    {std::string(kObsIncoming), {in_lane[2], in_lane[0], in_lane[3], in_lane[1]}},
                    {std::string(kObsEdges), {in_lane[2], in_lane[0], in_lane[3], in_lane[1]}}};
  for (int k : {2, 0, 3, 1}) {
    sc.lane_groups.back().lanes.push_back(sc.network.route_lane(route[k], 2));
  }
  // Room for every lane packed with 5 m cars at 2.5 m gaps.
  const int32_t capacity = capacity_for(sc.network, 7.5);
  sc.initial = sim::make_state(sc.network, 2, capacity, seed, static_cast<int32_t>(d.flows.size()));
  // One HV on each incoming edge, 6 m from its start, at rest (FLOW's "custom" spacing).
  for (int k = 0; k < 4; ++k) {
    sim::VehicleSpec spec;
    spec.type = 0;
    spec.route = route[k];
    spec.pos_m = 6.0;
    spec.speed_factor = initial_speed_factor(hv, seed, k);
    sim::add_vehicle(sc.network, sc.initial, spec);
  }
  finish(sc);
  return sc;
}

}  // namespace mtc::scenarios
