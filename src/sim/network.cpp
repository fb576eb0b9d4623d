#include "sim/network.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace mtc::sim {
namespace {

double segment_length(Vec2 a, Vec2 b) { return std::hypot(b.x - a.x, b.y - a.y); }

// Finds the segment holding geometric distance d along a lane's shape.
struct ShapeHit {
  Vec2 a, b;
  double t;  // fraction along segment a->b
};

ShapeHit locate(const Network& net, const Lane& lane, double s_m) {
  const double scale = lane.length_m > 0.0 ? lane.shape_length_m / lane.length_m : 0.0;
  double d = std::clamp(s_m, 0.0, lane.length_m) * scale;
  const Vec2* p = net.shape_points.data() + lane.shape.begin;
  for (int32_t k = 0; k + 1 < lane.shape.count; ++k) {
    const double len = segment_length(p[k], p[k + 1]);
    if (d <= len || k + 2 == lane.shape.count) {
      return {p[k], p[k + 1], len > 0.0 ? std::clamp(d / len, 0.0, 1.0) : 0.0};
    }
    d -= len;
  }
  return {p[0], p[0], 0.0};
}

}  // namespace

int32_t Network::find_link(int32_t from_lane, int32_t to_lane) const {
  const Range r = lanes[from_lane].links;
  for (int32_t k = r.begin; k < r.end(); ++k) {
    if (links[k].to_lane == to_lane) return k;
  }
  return -1;
}

Vec2 Network::position(int32_t lane, double s_m) const {
  const ShapeHit h = locate(*this, lanes[lane], s_m);
  return {h.a.x + h.t * (h.b.x - h.a.x), h.a.y + h.t * (h.b.y - h.a.y)};
}

double Network::heading(int32_t lane, double s_m) const {
  const ShapeHit h = locate(*this, lanes[lane], s_m);
  return std::atan2(h.b.y - h.a.y, h.b.x - h.a.x);
}

double Network::total_length_m() const {
  double total = 0.0;
  for (const Lane& l : lanes) {
    if (!l.internal) total += l.length_m;
  }
  return total;
}

int32_t NetworkBuilder::add_lane(std::string edge_id, int32_t lane_number, double length_m,
                                 double speed_limit_mps, const std::vector<Vec2>& shape,
                                 bool internal, double width_m) {
  if (!(length_m > 0.0)) {
    throw std::invalid_argument("lane '" + edge_id + "': length must be > 0");
  }
  if (!(speed_limit_mps > 0.0)) {
    throw std::invalid_argument("lane '" + edge_id + "': speed limit must be > 0");
  }
  if (shape.size() < 2) {
    throw std::invalid_argument("lane '" + edge_id + "': shape needs at least 2 points");
  }
  Lane lane;
  lane.edge_id = std::move(edge_id);
  lane.lane_number = lane_number;
  lane.internal = internal;
  lane.length_m = length_m;
  lane.speed_limit_mps = speed_limit_mps;
  lane.width_m = width_m;
  lane.shape = {static_cast<int32_t>(net_.shape_points.size()), static_cast<int32_t>(shape.size())};
  double geometric = 0.0;
  for (size_t k = 0; k < shape.size(); ++k) {
    if (k > 0) geometric += segment_length(shape[k - 1], shape[k]);
    net_.shape_points.push_back(shape[k]);
  }
  lane.shape_length_m = geometric;
  net_.lanes.push_back(std::move(lane));
  return net_.num_lanes() - 1;
}

int32_t NetworkBuilder::connect(int32_t from_lane, int32_t to_lane, LinkRule rule) {
  if (from_lane < 0 || from_lane >= net_.num_lanes() || to_lane < 0 ||
      to_lane >= net_.num_lanes()) {
    throw std::invalid_argument("connect: lane index out of range");
  }
  pending_links_.push_back({from_lane, to_lane, rule});
  return static_cast<int32_t>(pending_links_.size()) - 1;
}

void NetworkBuilder::set_wait(int32_t link, double wait_m) {
  if (link < 0 || link >= static_cast<int32_t>(pending_links_.size())) {
    throw std::invalid_argument("set_wait: bad link index");
  }
  const double len = net_.lanes[pending_links_[link].to].length_m;
  if (!(wait_m >= 0.0 && wait_m < len)) throw std::invalid_argument("set_wait: outside to_lane");
  pending_links_[link].wait_m = wait_m;
}

int32_t NetworkBuilder::add_route(std::string name, const std::vector<int32_t>& lanes,
                                  int32_t loop_to) {
  if (lanes.empty()) throw std::invalid_argument("route '" + name + "' has no lanes");
  if (loop_to >= static_cast<int32_t>(lanes.size())) {
    throw std::invalid_argument("route '" + name + "': loop_to beyond its last lane");
  }
  pending_routes_.push_back(lanes);
  route_meta_.emplace_back(std::move(name), loop_to);
  return static_cast<int32_t>(pending_routes_.size()) - 1;
}

void NetworkBuilder::add_crossing(int32_t link_a, int32_t link_b, double dist_a_m, double dist_b_m,
                                  double half_a_m, double half_b_m) {
  const auto n = static_cast<int32_t>(pending_links_.size());
  if (link_a < 0 || link_a >= n || link_b < 0 || link_b >= n || link_a == link_b) {
    throw std::invalid_argument("add_crossing: bad link indices");
  }
  pending_conflicts_.push_back({link_a, link_b, dist_a_m, dist_b_m, half_a_m, half_b_m, false});
  pending_conflicts_.push_back({link_b, link_a, dist_b_m, dist_a_m, half_b_m, half_a_m, false});
}

void NetworkBuilder::add_merge(int32_t link_a, int32_t link_b) {
  const auto n = static_cast<int32_t>(pending_links_.size());
  if (link_a < 0 || link_a >= n || link_b < 0 || link_b >= n || link_a == link_b) {
    throw std::invalid_argument("add_merge: bad link indices");
  }
  const double da = net_.lanes[pending_links_[link_a].to].length_m;
  const double db = net_.lanes[pending_links_[link_b].to].length_m;
  pending_conflicts_.push_back({link_a, link_b, da, db, 0.0, 0.0, true});
  pending_conflicts_.push_back({link_b, link_a, db, da, 0.0, 0.0, true});
}

void NetworkBuilder::add_junction_shape(const std::vector<Vec2>& polygon) {
  if (polygon.size() < 3) throw std::invalid_argument("junction shape needs at least 3 points");
  net_.junction_shapes.push_back(
      {static_cast<int32_t>(net_.junction_points.size()), static_cast<int32_t>(polygon.size())});
  net_.junction_points.insert(net_.junction_points.end(), polygon.begin(), polygon.end());
}

std::vector<int32_t> NetworkBuilder::build_links(Network& net) const {
  // Stable: insertion order within a lane is kept.
  std::vector<int32_t> order(pending_links_.size());
  for (size_t k = 0; k < order.size(); ++k) order[k] = static_cast<int32_t>(k);
  std::stable_sort(order.begin(), order.end(), [&](int32_t a, int32_t b) {
    return pending_links_[a].from < pending_links_[b].from;
  });
  std::vector<int32_t> final_index(order.size());
  for (Lane& l : net.lanes) l.links = {0, 0};
  for (int32_t k : order) {
    const PendingLink& p = pending_links_[k];
    Lane& from = net.lanes[p.from];
    if (from.links.count == 0) from.links.begin = static_cast<int32_t>(net.links.size());
    ++from.links.count;
    final_index[k] = static_cast<int32_t>(net.links.size());
    net.links.push_back({p.from, p.to, p.rule, {0, 0}, p.wait_m});
  }
  return final_index;
}

void NetworkBuilder::build_conflicts(Network& net, const std::vector<int32_t>& final_index) const {
  std::vector<PendingConflict> conflicts = pending_conflicts_;
  for (PendingConflict& c : conflicts) {
    c.link = final_index[c.link];
    c.other = final_index[c.other];
  }
  std::stable_sort(
      conflicts.begin(), conflicts.end(),
      [](const PendingConflict& a, const PendingConflict& b) { return a.link < b.link; });
  for (const PendingConflict& c : conflicts) {
    Link& link = net.links[c.link];
    if (link.conflicts.count == 0)
      link.conflicts.begin = static_cast<int32_t>(net.conflicts.size());
    ++link.conflicts.count;
    net.conflicts.push_back({c.other, c.dist, c.other_dist, c.half, c.other_half, c.merge});
  }
}

namespace {

// Incoming links grouped by to_lane.
void index_in_links(Network& net) {
  for (Lane& l : net.lanes) l.in_links = {0, 0};
  for (size_t k = 0; k < net.links.size(); ++k) ++net.lanes[net.links[k].to_lane].in_links.count;
  int32_t begin = 0;
  for (Lane& l : net.lanes) {
    l.in_links.begin = begin;
    begin += l.in_links.count;
    l.in_links.count = 0;
  }
  net.in_links.assign(net.links.size(), -1);
  for (size_t k = 0; k < net.links.size(); ++k) {
    Lane& to = net.lanes[net.links[k].to_lane];
    net.in_links[to.in_links.begin + to.in_links.count++] = static_cast<int32_t>(k);
  }
}

// A route's lanes, offsets and links appended to the network's flat arrays; every step of
// it (and the loop's closing step) must be a link.
Route build_route(Network& net, const std::vector<int32_t>& lanes, const std::string& name,
                  int32_t loop_to) {
  Route route;
  route.name = name;
  route.loop_to = loop_to;
  route.lanes = {static_cast<int32_t>(net.route_lanes.size()), static_cast<int32_t>(lanes.size())};
  double offset = 0.0;
  for (size_t k = 0; k < lanes.size(); ++k) {
    const int32_t lane = lanes[k];
    if (lane < 0 || lane >= net.num_lanes()) {
      throw std::invalid_argument("route '" + route.name + "': lane index out of range");
    }
    const bool last = k + 1 == lanes.size();
    const int32_t next = last ? (route.loop_to >= 0 ? lanes[route.loop_to] : -1) : lanes[k + 1];
    if (next >= 0 && net.find_link(lane, next) < 0) {
      throw std::invalid_argument("route '" + route.name + "': no link from lane '" +
                                  net.lanes[lane].edge_id + "' to '" + net.lanes[next].edge_id +
                                  "'");
    }
    net.route_lanes.push_back(lane);
    net.route_offsets_m.push_back(offset);
    net.route_links.push_back(next >= 0 ? net.find_link(lane, next) : -1);
    offset += net.lanes[lane].length_m;
  }
  if (route.loop_to >= 0) {
    route.loop_length_m = offset - net.route_offsets_m[route.lanes.begin + route.loop_to];
  }
  return route;
}

}  // namespace

Network NetworkBuilder::build() {
  Network net = std::move(net_);
  const std::vector<int32_t> final_index = build_links(net);
  index_in_links(net);
  build_conflicts(net, final_index);
  for (size_t r = 0; r < pending_routes_.size(); ++r) {
    net.routes.push_back(
        build_route(net, pending_routes_[r], route_meta_[r].first, route_meta_[r].second));
  }
  return net;
}

}  // namespace mtc::sim
