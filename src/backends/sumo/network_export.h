#pragma once
// mtc's Network as SUMO plain XML (nodes, edges, connections) for netconvert.
//
// mtc stores lanes, links and conflicts, not nodes, so the nodes are recovered from the
// topology: an edge's end and the next edge's start are one node when a link joins them,
// and links that cross or merge share a node. Edges keep mtc's explicit lengths and lane
// centre lines (spreadType center); a junction with real internal lanes gets a custom
// shape (mtc's junction polygon, or the hull of the lane ends meeting there) so netconvert
// cuts the edges where mtc's lanes end and builds internal lanes of the same lengths.
// Link rules become edge priorities (major 3, free 2, minor 1) and zipper links a zipper
// node, so right of way is mtc's, not a netconvert tie-break.
#include <cstdint>
#include <string>
#include <vector>

#include "sim/network.h"

namespace mtc::sumo {

// A normal lane, the internal lanes of one link chain through a junction, the lane after.
struct LinkChain {
  int32_t from_lane = -1, to_lane = -1;
  std::vector<int32_t> internal;  // mtc internal lanes in driving order (may be empty)
  double internal_length_m = 0.0;
};

struct NetworkExport {
  std::string nodes_xml, edges_xml, connections_xml;
  std::vector<LinkChain> chains;
  // Per mtc lane: the SUMO lane id of a normal lane ("" for internal lanes, which SUMO
  // names itself: the engine finds them through the chain they belong to).
  std::vector<std::string> sumo_lane;
  std::vector<int32_t> chain_of_lane;  // internal lanes: index into chains, else -1
};

// Throws std::invalid_argument for networks SUMO cannot represent this way (an edge whose
// lanes differ in length, an internal lane with several successors).
NetworkExport export_network(const sim::Network& net);

// The SUMO edges a route drives, in order (one lap of a looping route from its lane 0).
std::vector<std::string> route_edges(const sim::Network& net, int32_t route);
// Index into route_edges of the edge that holds route position `route_pos` (an internal
// lane counts as the edge after it).
int32_t route_edge_index(const sim::Network& net, int32_t route, int32_t route_pos);

}  // namespace mtc::sumo
