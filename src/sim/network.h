#pragma once
// The road network: immutable once built, shared by every environment using it.
//
// Lanes are the unit of driving (no lane changes anywhere in mtc: vehicles keep their
// lane chain and chains merge at junctions). Variable-length relations (a lane's shape
// points, outgoing links, a link's conflicts, a route's lanes) are start/count ranges
// into flat arrays, so the whole network is a handful of vectors indexed by int32.
#include <cstdint>
#include <string>
#include <vector>

namespace mtc::sim {

struct Vec2 {
  double x = 0.0, y = 0.0;
};

struct Range {
  int32_t begin = 0, count = 0;
  int32_t end() const { return begin + count; }
};

struct Lane {
  std::string edge_id;      // SUMO-style edge name ("bottom", ":center_0", ...)
  int32_t lane_number = 0;  // index within its edge, 0 = rightmost
  bool internal = false;    // a junction-internal lane (SUMO ids starting with ':')
  double length_m = 0.0;    // driving length (positions run over [0, length_m])
  double speed_limit_mps = 0.0;
  double width_m = 3.2;
  Range shape;                  // into Network::shape_points; >= 2 points
  double shape_length_m = 0.0;  // geometric length of the polyline; positions scale onto it
  Range links;                  // outgoing links, into Network::links
  Range in_links;               // incoming links, into Network::in_links (for upstream walks)
};

// How a link's traffic yields at its junction (filled in by the junction model).
enum class LinkRule : uint8_t {
  kFree = 0,    // no conflicting traffic (1-in/1-out nodes, ring joints)
  kMajor = 1,   // has priority over every conflicting link
  kMinor = 2,   // yields to the major links it conflicts with
  kZipper = 3,  // merges alternately with the other zipper link into the same lane
};

struct Link {
  int32_t from_lane = -1;
  int32_t to_lane = -1;  // the lane entered: an internal lane or the next edge's lane
  LinkRule rule = LinkRule::kFree;
  Range conflicts;  // into Network::conflicts
  // Where a yielding vehicle waits, in metres into to_lane: 0 at the stop line; > 0 where
  // netconvert splits the connection at an internal junction (SUMO enters such a "cont"
  // link freely and yields at the split, 12.8 m into the merge's top ramp).
  double wait_m = 0.0;
};

// One pair of links whose paths cross or merge, stored once per side. Distances are
// measured from the start of each link's to_lane (the internal junction lane) to the
// conflict point, so both vehicles' arrival times can be compared.
struct Conflict {
  int32_t other_link = -1;
  double distance_m = 0.0;        // along this link's to_lane
  double other_distance_m = 0.0;  // along the other link's to_lane
  // Half the length of this link's path that lies inside the conflict area (the foe lane's
  // half width plus half a vehicle width). A crossing is occupied while a body overlaps
  // [distance - half, distance + half]. Unused for merges.
  double half_length_m = 0.0;
  double other_half_length_m = 0.0;
  bool merge = false;  // both to_lanes end in the same lane (vs. a crossing)
};

// A fixed sequence of lanes. A looping route (ring, figure eight) continues at
// lanes[loop_to] after its last lane; a route with loop_to = -1 ends and the vehicle leaves.
struct Route {
  std::string name;
  Range lanes;  // into Network::route_lanes, route_offsets_m and route_links
  int32_t loop_to = -1;
  double loop_length_m = 0.0;  // length of one lap from lanes[loop_to] (looping routes only)
};

class Network {
 public:
  std::vector<Lane> lanes;
  std::vector<Link> links;
  std::vector<int32_t> in_links;  // link ids grouped by to_lane
  std::vector<Conflict> conflicts;
  std::vector<Vec2> shape_points;
  std::vector<Route> routes;
  std::vector<int32_t> route_lanes;
  std::vector<double> route_offsets_m;  // distance from the route's start to each lane's start
  std::vector<int32_t> route_links;     // link from each route lane to the next (-1 at the end)
  // Junction areas drawn as road in images (e.g. the intersection's square), each a closed
  // polygon: a range into junction_points.
  std::vector<Range> junction_shapes;
  std::vector<Vec2> junction_points;

  int32_t num_lanes() const { return static_cast<int32_t>(lanes.size()); }
  int32_t route_lane(int32_t route, int32_t pos) const {
    return route_lanes[routes[route].lanes.begin + pos];
  }
  double route_offset(int32_t route, int32_t pos) const {
    return route_offsets_m[routes[route].lanes.begin + pos];
  }
  // Driving length of a route's lanes, first to last (one lap for a looping route's lanes).
  double route_length_m(int32_t route) const {
    const Range r = routes[route].lanes;
    return route_offsets_m[r.end() - 1] + lanes[route_lanes[r.end() - 1]].length_m;
  }
  int32_t route_link(int32_t route, int32_t pos) const {
    return route_links[routes[route].lanes.begin + pos];
  }
  // True if any link of the network has conflicts (rings have none: junction logic is skipped).
  bool has_conflicts() const { return !conflicts.empty(); }
  // Index of the link from lane a to lane b, or -1.
  int32_t find_link(int32_t from_lane, int32_t to_lane) const;

  // World position and heading (radians, counter-clockwise from +x) at distance s on a lane.
  Vec2 position(int32_t lane, double s_m) const;
  double heading(int32_t lane, double s_m) const;

  // Total length of the non-internal lanes (the "circumference" of a ring).
  double total_length_m() const;
};

// Builds a Network step by step and validates it (throws std::invalid_argument with a
// message naming the offending lane or route: construction time, never inside step).
class NetworkBuilder {
 public:
  int32_t add_lane(std::string edge_id, int32_t lane_number, double length_m,
                   double speed_limit_mps, const std::vector<Vec2>& shape, bool internal = false,
                   double width_m = 3.2);
  int32_t connect(int32_t from_lane, int32_t to_lane, LinkRule rule = LinkRule::kFree);
  // Sets Link::wait_m of a link returned by connect.
  void set_wait(int32_t link, double wait_m);
  int32_t add_route(std::string name, const std::vector<int32_t>& lanes, int32_t loop_to = -1);
  // Records that links a and b (indices returned by connect) cross, at distances along their
  // to_lanes, with the given half lengths of the conflict area on each.
  void add_crossing(int32_t link_a, int32_t link_b, double dist_a_m, double dist_b_m,
                    double half_a_m, double half_b_m);
  // Records that the to_lanes of links a and b end in the same lane (merge at their ends).
  void add_merge(int32_t link_a, int32_t link_b);
  // A junction area (closed polygon, >= 3 points) drawn as road surface.
  void add_junction_shape(const std::vector<Vec2>& polygon);
  Network build();

 private:
  // build()'s steps: links grouped by source lane (returns each connect() index's final
  // index), then conflicts grouped by link.
  std::vector<int32_t> build_links(Network& net) const;
  void build_conflicts(Network& net, const std::vector<int32_t>& final_index) const;

  struct PendingLink {
    int32_t from, to;
    LinkRule rule;
    double wait_m = 0.0;
  };
  struct PendingConflict {
    int32_t link, other;
    double dist, other_dist, half, other_half;
    bool merge;
  };
  std::vector<PendingConflict> pending_conflicts_;
  Network net_;
  std::vector<PendingLink> pending_links_;
  std::vector<std::vector<int32_t>> pending_routes_;
  std::vector<std::pair<std::string, int32_t>> route_meta_;
};

}  // namespace mtc::sim
