#include "backends/sumo/sumo_engine.h"

#include <libsumo/libsumo.h>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <stdexcept>
#include <unordered_map>
#include <unordered_set>
#include <vector>

#include "backends/sumo/demand_export.h"
#include "backends/sumo/lane_map.h"
#include "backends/sumo/network_export.h"
#include "backends/sumo/reference_setup.h"
#include "backends/sumo/run_dir.h"
#include "backends/sumo/xml_writer.h"
#include "sim/driver.h"
#include "sim/rng.h"

namespace mtc::sumo {
namespace {

std::atomic<int> g_engines{0};  // libsumo: one simulation per process

// FLOW's commanded speeds last 1 ms, i.e. they set the next step's speed.
constexpr double kSlowDownS = 0.001;
// The reference's lower bound of the bottleneck speed cap.
constexpr double kMinSpeedCapMps = 0.01;

bool is_internal(const std::string& edge) { return !edge.empty() && edge[0] == ':'; }

// netconvert writes lengths with 2 decimals: a vehicle placed at the very end of an mtc
// lane must not land beyond SUMO's rounded length (SUMO would warn and move it).
double depart_pos(double pos_m, double lane_length_m) {
  return std::min(pos_m, std::floor(lane_length_m * 100.0) / 100.0);
}

}  // namespace

struct SumoEngine::Impl {
  SumoOptions opt;
  RunDir dir;
  std::string net_path;
  std::string last_nodes, last_edges, last_connections;  // the loaded network's export
  NetworkExport net_ex;
  DemandExport dem;
  ReferenceSetup setup;
  LaneMap lanes;
  SumoCounters counters;
  std::vector<uint8_t> mtc_drives;  // per type
  std::vector<double> min_gap;      // per type: SUMO minGap (getLeader reports gap - minGap)

  // Vehicle names <-> state slots.
  std::vector<std::string> name_of;  // per slot
  std::unordered_map<std::string, int32_t> slot_of;
  std::vector<uint32_t> seen;  // per slot: generation it was last seen in
  uint32_t generation = 0;
  std::vector<uint8_t> capped;               // per slot: setMaxSpeed in force
  std::vector<std::string> route_last_edge;  // per slot: last edge of its SUMO route (loops)
  std::unordered_map<std::string, sim::VehicleSpec> initial;  // by name, until it appears
  std::unordered_set<std::string> arrived;

  explicit Impl(SumoOptions o) : opt(std::move(o)), dir(opt.run_dir, opt.keep_files) {}

  void load(const scenarios::Scenario& sc, const sim::State& s, const std::string& rou) {
    std::vector<std::string> args = {"-n",
                                     net_path,
                                     "-r",
                                     rou,
                                     "--step-length",
                                     num(sc.params.dt_s),
                                     "--no-step-log",
                                     "true",
                                     "--duration-log.disable",
                                     "true",
                                     "--time-to-teleport",
                                     "-1",
                                     "--collision.check-junctions",
                                     "true",
                                     "--seed",
                                     std::to_string(sumo_seed(s))};
    if (setup.no_warnings) args.insert(args.end(), {"--no-warnings", "true"});
    if (libsumo::Simulation::isLoaded()) {
      libsumo::Simulation::load(args);
    } else {
      std::vector<std::string> cmd = {"sumo"};
      cmd.insert(cmd.end(), args.begin(), args.end());
      libsumo::Simulation::start(cmd);
    }
  }

  int64_t sumo_seed(const sim::State& s) const {
    if (opt.sumo_seed >= 0) return opt.sumo_seed;
    return static_cast<int64_t>((s.seed ^ (s.seed >> 31)) & 0x7fffffffull);
  }

  // The mtc route and route position of a vehicle first seen on mtc lane `lane`.
  static int32_t find_route_pos(const sim::Network& net, int32_t route, int32_t lane) {
    const sim::Route& r = net.routes[route];
    for (int32_t k = 0; k < r.lanes.count; ++k) {
      if (net.route_lane(route, k) == lane) return k;
    }
    return -1;
  }

  void set_modes(const std::string& name) {
    libsumo::Vehicle::setSpeedMode(name, setup.speed_mode);
    libsumo::Vehicle::setLaneChangeMode(name, setup.lane_change_mode);
  }

  int32_t flow_of(const std::string& name) const {
    // Flow vehicles are named "<flow id>.<n>" by SUMO.
    const size_t dot = name.rfind('.');
    if (dot == std::string::npos) return -1;
    const std::string id = name.substr(0, dot);
    for (size_t f = 0; f < dem.flow_ids.size(); ++f) {
      if (dem.flow_ids[f] == id) return static_cast<int32_t>(f);
    }
    return -1;
  }

  // A vehicle SUMO has and the state does not: a departure (or a delayed initial vehicle, or
  // one back from a teleport).
  int32_t adopt(const scenarios::Scenario& sc, sim::State& s, const std::string& name) {
    sim::VehicleSpec spec;
    int32_t flow = -1;
    if (auto it = initial.find(name); it != initial.end()) {
      spec = it->second;
      initial.erase(it);
    } else {
      flow = flow_of(name);
      if (flow < 0) throw std::runtime_error("SUMO vehicle '" + name + "' belongs to no flow");
      const sim::Flow& f = sc.params.demand.flows[flow];
      spec.type = f.type;
      spec.is_rv = f.is_rv;
      spec.route = sc.params.demand.flow_routes[f.routes.begin];
    }
    spec.speed_factor = libsumo::Vehicle::getSpeedFactor(name);
    const int32_t id = sim::add_vehicle(sc.network, s, spec);
    if (id < 0) throw std::runtime_error("state capacity exceeded by SUMO's vehicles");
    if (flow >= 0) {
      ++s.flow_inserted[flow];
      ++s.inserted;
    }
    name_of[id] = name;
    slot_of[name] = id;
    capped[id] = 0;
    route_last_edge[id].clear();
    set_modes(name);
    // Route candidates of a flow differ by lane (bottleneck): take the one SUMO chose.
    if (flow >= 0) {
      const sim::Flow& f = sc.params.demand.flows[flow];
      const int32_t lane = lanes.to_mtc(libsumo::Vehicle::getLaneID(name), 0.0).lane;
      for (int32_t k = f.routes.begin; k < f.routes.end(); ++k) {
        const int32_t r = sc.params.demand.flow_routes[k];
        if (find_route_pos(sc.network, r, lane) >= 0) {
          s.route[id] = r;
          break;
        }
      }
    }
    return id;
  }

  void retire(sim::State& s, int32_t id, bool arrival) {
    // A vehicle that left without arriving was teleported (SUMO's collision action): it comes
    // back under its name, and is adopted again as what it was.
    if (!arrival) {
      sim::VehicleSpec again;
      again.type = s.type[id], again.is_rv = s.is_rv[id] != 0, again.route = s.route[id];
      initial[name_of[id]] = again;
    }
    s.active[id] = 0;
    s.lane[id] = -1;
    s.pos_m[id] = 0.0;
    s.speed_mps[id] = 0.0;
    s.leader[id] = -1;
    s.gap_m[id] = sim::kNoGap;
    s.stop_dist_m[id] = sim::kNoGap;
    s.speed_cap_mps[id] = sim::kNoGap;
    --s.num_active;
    s.index_dirty = true;
    if (arrival) ++s.arrivals;
    slot_of.erase(name_of[id]);
    name_of[id].clear();
  }

  // After a SUMO step: every vehicle's lane, position, speed, acceleration and leader.
  void mirror(const scenarios::Scenario& sc, sim::State& s) {
    const sim::Network& net = sc.network;
    ++generation;
    arrived.clear();
    for (const std::string& a : libsumo::Simulation::getArrivedIDList()) arrived.insert(a);
    const std::vector<std::string> ids = libsumo::Vehicle::getIDList();
    for (const std::string& name : ids) {
      auto it = slot_of.find(name);
      const int32_t id = it != slot_of.end() ? it->second : adopt(sc, s, name);
      seen[id] = generation;
      const MtcPosition p =
          lanes.to_mtc(libsumo::Vehicle::getLaneID(name), libsumo::Vehicle::getLanePosition(name));
      if (p.lane >= 0) {
        int32_t rp = find_route_pos(net, s.route[id], p.lane);
        if (rp < 0) {  // SUMO took a lane off the mtc route: adopt the route that has it
          for (int32_t r = 0; r < static_cast<int32_t>(net.routes.size()) && rp < 0; ++r) {
            rp = find_route_pos(net, r, p.lane);
            if (rp >= 0) s.route[id] = r;
          }
        }
        if (rp >= 0) {
          s.index_dirty |= s.lane[id] != p.lane;
          if (s.lane[id] != p.lane) s.lane_since[id] = s.step;
          s.lane[id] = p.lane;
          s.route_pos[id] = rp;
          s.pos_m[id] = p.pos_m;
        }
      }
      s.speed_mps[id] = libsumo::Vehicle::getSpeed(name);
      s.accel_mps2[id] = libsumo::Vehicle::getAcceleration(name);
      s.odometer_m[id] = libsumo::Vehicle::getDistance(name);
    }
    for (int32_t id = 0; id < s.capacity(); ++id) {
      if (s.active[id] && seen[id] != generation) retire(s, id, arrived.count(name_of[id]) > 0);
    }
    const int32_t colliding = libsumo::Simulation::getCollidingVehiclesNumber();
    counters.collisions += colliding;
    counters.teleports += libsumo::Simulation::getStartingTeleportNumber();
    s.last_step_collisions = colliding;
    s.collisions += colliding;
    s.backlog = static_cast<int64_t>(libsumo::Simulation::getPendingVehicles().size());

    // Lane index and the native derived fields, then SUMO's own leaders on top.
    const int64_t collisions = s.collisions;
    const int32_t last = s.last_step_collisions;
    sim::refresh(net, sc.params, s);
    s.collisions = collisions;
    s.last_step_collisions = last;
    for (int32_t id = 0; id < s.capacity(); ++id) {
      if (!s.active[id]) continue;
      const auto [lead, dist] = libsumo::Vehicle::getLeader(name_of[id], sc.params.lookahead_m);
      const auto it = lead.empty() ? slot_of.end() : slot_of.find(lead);
      if (it == slot_of.end()) {
        s.leader[id] = -1;
        s.gap_m[id] = sim::kNoGap;
      } else {
        s.leader[id] = it->second;
        s.gap_m[id] = dist + min_gap[s.type[id]];  // SUMO reports the gap minus minGap
      }
    }
    reroute_loops(sc, s);
  }

  // FLOW's ContinuousRouter: a vehicle on the last edge of its (one-lap) route gets the lap
  // starting at that edge.
  void reroute_loops(const scenarios::Scenario& sc, sim::State& s) {
    for (int32_t id = 0; id < s.capacity(); ++id) {
      if (!s.active[id] || sc.network.routes[s.route[id]].loop_to < 0) continue;
      const std::string edge = libsumo::Vehicle::getRoadID(name_of[id]);
      if (is_internal(edge)) continue;
      std::string& last = route_last_edge[id];
      const std::vector<std::string>& edges = dem.route_edge_lists[s.route[id]];
      if (last.empty()) last = libsumo::Vehicle::getRoute(name_of[id]).back();
      if (edge != last) continue;
      const auto at = std::find(edges.begin(), edges.end(), edge);
      if (at == edges.end()) continue;
      std::vector<std::string> lap(at, edges.end());
      lap.insert(lap.end(), edges.begin(), at);
      libsumo::Vehicle::setRoute(name_of[id], lap);
      last = lap.back();
    }
  }

  // Before a SUMO step: mtc's commands, the reference's way.
  void command(const scenarios::Scenario& sc, sim::State& s) {
    const sim::Network& net = sc.network;
    const double dt = sc.params.dt_s;
    const double sqrt_dt = std::sqrt(dt);
    const sim::CounterRng rng(s.seed);
    double noise[4] = {0, 0, 0, 0};
    int32_t noise_block = -1;
    for (int32_t id = 0; id < s.capacity(); ++id) {
      if (!s.active[id]) continue;
      const std::string& name = name_of[id];
      const sim::VehicleType& vt = sc.params.types[s.type[id]];
      const auto ctl = static_cast<sim::Control>(s.control[id]);
      if (ctl == sim::Control::kSpeedCap) {
        libsumo::Vehicle::setMaxSpeed(name, std::max(s.command[id], kMinSpeedCapMps));
        capped[id] = 1;
      } else if (capped[id]) {
        libsumo::Vehicle::setMaxSpeed(name, vt.max_speed_mps);
        capped[id] = 0;
      }
      const double v = s.speed_mps[id];
      if (ctl == sim::Control::kAccel) {
        libsumo::Vehicle::slowDown(name, std::max(v + s.command[id] * dt, 0.0), kSlowDownS);
        continue;
      }
      // FLOW-IDM drivers: the native driver code and noise stream, commanded through
      // slowDown; on junction-internal lanes FLOW leaves them to SUMO.
      if (!mtc_drives[s.type[id]] || net.lanes[s.lane[id]].internal) continue;
      const int32_t leader = s.leader[id];
      const double v_lead = leader >= 0 ? s.speed_mps[leader] : 0.0;
      double max_speed =
          std::min(vt.max_speed_mps, s.speed_factor[id] * net.lanes[s.lane[id]].speed_limit_mps);
      if (ctl == sim::Control::kSpeedCap)
        max_speed = std::min(max_speed, std::max(0.0, s.command[id]));
      const double v0 =
          std::max(vt.v0_from_lane ? max_speed : std::min(vt.idm.v0_mps, max_speed), 1e-3);
      double a = sim::idm_accel(vt.idm, v0, v, v_lead, s.gap_m[id], leader >= 0);
      if (vt.noise_sigma > 0.0) {
        if (id / 4 != noise_block) {
          noise_block = id / 4;
          rng.normal4(sim::Stream::kDriverNoise, static_cast<uint64_t>(s.step),
                      static_cast<uint32_t>(noise_block), noise);
        }
        a += sqrt_dt * vt.noise_sigma * noise[id % 4];
      }
      libsumo::Vehicle::slowDown(name, std::max(v + a * dt, 0.0), kSlowDownS);
    }
  }
};

SumoEngine::SumoEngine(SumoOptions options) {
  if (g_engines.fetch_add(1) != 0) {
    g_engines.fetch_sub(1);
    throw std::runtime_error("only one SUMO engine per process (libsumo runs one simulation)");
  }
  ensure_sumo_home();
  try {
    impl_ = std::make_unique<Impl>(std::move(options));
  } catch (...) {
    g_engines.fetch_sub(1);
    throw;
  }
}

SumoEngine::~SumoEngine() {
  if (libsumo::Simulation::isLoaded()) {
    try {
      libsumo::Simulation::close();
    } catch (...) {  // closing is best effort
    }
  }
  impl_.reset();
  g_engines.fetch_sub(1);
}

const SumoCounters& SumoEngine::episode_counters() const { return impl_->counters; }
const std::string& SumoEngine::net_file() const { return impl_->net_path; }
const std::string& SumoEngine::run_dir() const { return impl_->dir.path(); }
double SumoEngine::max_lane_length_difference_m() const {
  return impl_->lanes.max_length_difference_m();
}

void SumoEngine::reset(const scenarios::Scenario& sc, sim::State& s) {
  Impl& m = *impl_;
  m.setup = reference_setup(sc.name);
  NetworkExport ex = export_network(sc.network);
  if (m.net_path.empty() || ex.nodes_xml != m.net_ex.nodes_xml ||
      ex.edges_xml != m.net_ex.edges_xml || ex.connections_xml != m.net_ex.connections_xml) {
    m.net_path = m.dir.build_network(ex);
  }
  m.net_ex = std::move(ex);
  m.dem = export_demand(sc, m.setup);
  const std::string rou = m.dir.write("routes.rou.xml", m.dem.routes_xml);
  m.mtc_drives.clear();
  m.min_gap.clear();
  for (const sim::VehicleType& t : sc.params.types) {
    m.mtc_drives.push_back(!sumo_drives(t));
    m.min_gap.push_back(sumo_min_gap(m.setup, t));
  }
  m.load(sc, s, rou);
  m.lanes.build(sc.network, m.net_ex);
  m.counters = {};

  // The initial vehicles, placed as FLOW did: added at rest, inserted by one SUMO step.
  const int32_t cap = s.capacity();
  m.name_of.assign(cap, "");
  m.slot_of.clear();
  m.seen.assign(cap, 0);
  m.capped.assign(cap, 0);
  m.route_last_edge.assign(cap, "");
  m.initial.clear();
  std::vector<std::pair<std::string, int32_t>> placed;
  for (int32_t id = 0; id < cap; ++id) {
    if (!s.active[id]) continue;
    if (sc.network.lanes[s.lane[id]].internal) {
      throw std::invalid_argument("SUMO engine: initial vehicle " + std::to_string(id) +
                                  " stands on a junction-internal lane");
    }
    const std::string name = m.dem.type_ids[s.type[id]] + "_" + std::to_string(s.serial[id]);
    const int32_t edge = route_edge_index(sc.network, s.route[id], s.route_pos[id]);
    libsumo::Vehicle::add(name, m.dem.route_ids[s.route[id]][edge], m.dem.type_ids[s.type[id]],
                          "now", std::to_string(sc.network.lanes[s.lane[id]].lane_number),
                          num(depart_pos(s.pos_m[id], sc.network.lanes[s.lane[id]].length_m)),
                          num(s.speed_mps[id]));
    sim::VehicleSpec spec;
    spec.type = s.type[id];
    spec.is_rv = s.is_rv[id];
    spec.route = s.route[id];
    spec.route_pos = s.route_pos[id];
    spec.pos_m = s.pos_m[id];
    spec.speed_factor = s.speed_factor[id];
    m.initial[name] = spec;
    placed.emplace_back(name, id);
  }
  // Initial vehicles keep their slots (and so their noise streams).
  for (const auto& [name, id] : placed) {
    m.name_of[id] = name;
    m.slot_of[name] = id;
    m.initial.erase(name);
  }
  libsumo::Simulation::step();  // FLOW's reset step: the initial vehicles appear
  const std::vector<std::string> departed = libsumo::Simulation::getDepartedIDList();
  const std::unordered_set<std::string> inserted(departed.begin(), departed.end());
  for (const auto& [name, id] : placed) {
    if (!inserted.count(name)) {
      // SUMO could not insert it yet: it re-enters as a new slot when it does.
      sim::VehicleSpec spec;
      spec.type = s.type[id];
      spec.is_rv = s.is_rv[id];
      spec.route = s.route[id];
      spec.route_pos = s.route_pos[id];
      spec.speed_factor = s.speed_factor[id];
      m.initial[name] = spec;
      continue;
    }
    libsumo::Vehicle::setSpeedFactor(name, s.speed_factor[id]);
    m.set_modes(name);
  }
  m.mirror(sc, s);
  m.counters.steps = 0;
}

void SumoEngine::step(const scenarios::Scenario& sc, sim::State& s) {
  impl_->command(sc, s);
  libsumo::Simulation::step();
  impl_->mirror(sc, s);
  ++s.step;
  ++impl_->counters.steps;
}

}  // namespace mtc::sumo
