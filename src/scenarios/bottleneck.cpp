#include "scenarios/bottleneck.h"

#include <stdexcept>
#include <string>
#include <vector>

#include "scenarios/common.h"

namespace mtc::scenarios {

namespace {

// The normal lanes the rest of the builder refers to, and the four routes (one per lane of
// edge 1).
struct BottleneckLanes {
  int32_t e1[4], e2[4], e3[4], e4[2], e5;
  std::vector<int32_t> routes;
};

// Edges 1-3 of four lanes, zipper to edge 4 of two, zipper to edge 5 of one.
BottleneckLanes bottleneck_network(const BottleneckDef& def, sim::NetworkBuilder& b) {
  const double v = def.speed_limit_mps;
  const double zl = def.zipper_length_m;
  // Lane centres: spread symmetrically about y = 0, lane 0 rightmost (southmost).
  auto y4 = [](int k) { return -4.8 + 3.2 * k; };
  auto y2 = [](int k) { return -1.6 + 3.2 * k; };
  // Drawn x ranges (netconvert): edge 3 ends at 530, the zipper junctions span 530-570 and
  // 810-850; driving lengths are the edges' explicit ones.
  BottleneckLanes out;
  int32_t(&e1)[4] = out.e1, (&e2)[4] = out.e2, (&e3)[4] = out.e3, (&e4)[2] = out.e4;
  int32_t j2[4], j3[4], z4[4], z5[2];
  for (int k = 0; k < 4; ++k) {
    const std::string lane = "_" + std::to_string(k);
    e1[k] = b.add_lane("1", k, 100, v, {{0, y4(k)}, {100, y4(k)}});
    j2[k] = b.add_lane(":2_0" + lane, k, kShortJunctionM, v, {{100, y4(k)}, {100.1, y4(k)}}, true);
    e2[k] = b.add_lane("2", k, 310, v, {{100.1, y4(k)}, {410, y4(k)}});
    j3[k] = b.add_lane(":3_0" + lane, k, kShortJunctionM, v, {{410, y4(k)}, {410.1, y4(k)}}, true);
    e3[k] = b.add_lane("3", k, 140, v, {{410.1, y4(k)}, {530, y4(k)}});
    z4[k] = b.add_lane(":4_0" + lane, k, zl, v, {{530, y4(k)}, {570, y2(k / 2)}}, true);
  }
  for (int k = 0; k < 2; ++k) {
    const std::string lane = "_" + std::to_string(k);
    e4[k] = b.add_lane("4", k, 280, v, {{570, y2(k)}, {810, y2(k)}});
    z5[k] = b.add_lane(":5_0" + lane, k, zl, v, {{810, y2(k)}, {850, 0}}, true);
  }
  const int32_t e5 = out.e5 = b.add_lane("5", 0, 155, v, {{850, 0}, {985, 0}});
  int32_t zip4[4], zip5[2];
  for (int k = 0; k < 4; ++k) {
    b.connect(e1[k], j2[k]);
    b.connect(j2[k], e2[k]);
    b.connect(e2[k], j3[k]);
    b.connect(j3[k], e3[k]);
    zip4[k] = b.connect(e3[k], z4[k], sim::LinkRule::kZipper);
    b.connect(z4[k], e4[k / 2]);
  }
  for (int k = 0; k < 2; ++k) {
    zip5[k] = b.connect(e4[k], z5[k], sim::LinkRule::kZipper);
    b.connect(z5[k], e5);
  }
  b.add_merge(zip4[0], zip4[1]);
  b.add_merge(zip4[2], zip4[3]);
  b.add_merge(zip5[0], zip5[1]);
  for (int k = 0; k < 4; ++k) {
    out.routes.push_back(
        b.add_route("lane_" + std::to_string(k),
                    {e1[k], j2[k], e2[k], j3[k], e3[k], z4[k], e4[k / 2], z5[k / 2], e5}));
  }
  return out;
}

// The five HV classes' flows and the RV flow, on every route.
void bottleneck_demand(const BottleneckDef& def, const std::vector<int32_t>& routes,
                       int32_t rl_type, sim::Demand& d) {
  // all_hv keeps the RV flow (and so the departure times) but drives it with passenger HVs.
  const double rv_rate = def.rv_share * def.inflow_vph;
  const double hv_rate = def.inflow_vph - rv_rate;
  for (int32_t t = 0; t < 5; ++t) {
    sim::Flow f;
    f.name = std::string(kBottleneckHvMix[t].name);
    f.type = t;
    f.vehs_per_hour = kBottleneckHvMix[t].share * hv_rate;
    f.depart_speed_mps = def.depart_speed_mps;
    f.depart_lane = sim::DepartLane::kRandom;
    d.add_flow(f, routes);
  }
  if (rv_rate > 0.0) {
    sim::Flow f;
    f.name = "rl";
    f.type = def.all_hv ? 0 : rl_type;
    f.is_rv = !def.all_hv;
    f.vehs_per_hour = rv_rate;
    f.depart_speed_mps = def.depart_speed_mps;
    f.depart_lane = sim::DepartLane::kRandom;
    d.add_flow(f, routes);
  }
}

// The precise observation's lane segments: edges 1..5 split into 1, 3, 3, 3, 1 segments.
LaneGroup obs_segments(const BottleneckLanes& l) {
  LaneGroup seg{std::string(kObsSegments), {}, {}};
  for (int k = 0; k < 4; ++k) seg.lanes.push_back(l.e1[k]), seg.segments.push_back(1);
  for (int k = 0; k < 4; ++k) seg.lanes.push_back(l.e2[k]), seg.segments.push_back(3);
  for (int k = 0; k < 4; ++k) seg.lanes.push_back(l.e3[k]), seg.segments.push_back(3);
  for (int k = 0; k < 2; ++k) seg.lanes.push_back(l.e4[k]), seg.segments.push_back(3);
  seg.lanes.push_back(l.e5), seg.segments.push_back(1);
  return seg;
}

// One initial vehicle of each type (FLOW's uniform placement on edges 2-5, approximately):
// four side by side 5 m into edge 2, two at 96 m on edge 4.
void place_initial(const BottleneckDef& def, const std::vector<int32_t>& routes, int32_t rl_type,
                   uint64_t seed, Scenario& sc) {
  const int32_t types[6] = {0, 1, 2, 3, 4, def.all_hv ? 0 : rl_type};
  for (int k = 0; k < 6; ++k) {
    sim::VehicleSpec spec;
    spec.type = types[k];
    spec.is_rv = types[k] == rl_type;
    const int lane = k < 4 ? k : 2 * (k - 4);  // edge-4 lanes 0 and 1 via routes 0 and 2
    spec.route = routes[lane];
    spec.route_pos = k < 4 ? 2 : 6;
    spec.pos_m = k < 4 ? 5.0 : 96.0;
    spec.speed_factor = initial_speed_factor(sc.params.types[types[k]], seed, k);
    sim::add_vehicle(sc.network, sc.initial, spec);
  }
}

}  // namespace

Scenario build_bottleneck(const BottleneckDef& def, uint64_t seed) {
  if (!(def.inflow_vph >= 0.0)) throw std::invalid_argument("bottleneck inflow must be >= 0");
  sim::NetworkBuilder b;
  const BottleneckLanes lanes = bottleneck_network(def, b);
  Scenario sc;
  sc.name = "bottleneck";
  sc.network = b.build();
  sc.params.dt_s = def.dt_s;
  for (const HvShare& h : kBottleneckHvMix) {
    sc.params.types.push_back(sumo_idm_type(h.name, h.length_m, def.hv_noise));
  }
  sc.params.types.push_back(sumo_idm_type("rl", 5.0, def.hv_noise));
  const int32_t rl_type = static_cast<int32_t>(sc.params.types.size()) - 1;

  sim::Demand& d = sc.params.demand;
  bottleneck_demand(def, lanes.routes, rl_type, d);
  sc.lane_groups.push_back(obs_segments(lanes));
  sc.warmup_steps = def.warmup_steps;
  sc.horizon_steps = def.horizon_steps;
  sc.paper_metric = "outflow";
  sc.speed_window_s = 500.0;
  sc.outflow_window_s = 500.0;
  // Motorcycles (1.5 m) at 2.5 m gaps are the densest packing.
  const int32_t capacity = capacity_for(sc.network, 4.0);
  sc.initial = sim::make_state(sc.network, static_cast<int32_t>(sc.params.types.size()), capacity,
                               seed, static_cast<int32_t>(d.flows.size()));
  place_initial(def, lanes.routes, rl_type, seed, sc);
  finish(sc);
  return sc;
}

}  // namespace mtc::scenarios
