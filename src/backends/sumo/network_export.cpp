#include "backends/sumo/network_export.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <numeric>
#include <set>
#include <stdexcept>

#include "backends/sumo/xml_writer.h"

namespace mtc::sumo {
namespace {

struct Edge {
  std::string id;
  std::vector<int32_t> lanes;  // by lane_number
};

// Union-find over edge endpoints: 2 e = start of edge e, 2 e + 1 = its end.
struct Nodes {
  std::vector<int32_t> parent;
  explicit Nodes(size_t n) : parent(n) { std::iota(parent.begin(), parent.end(), 0); }
  int32_t find(int32_t x) {
    while (parent[x] != x) x = parent[x] = parent[parent[x]];
    return x;
  }
  void unite(int32_t a, int32_t b) { parent[find(a)] = find(b); }
};

sim::Vec2 first_point(const sim::Network& net, int32_t lane) {
  return net.shape_points[net.lanes[lane].shape.begin];
}
sim::Vec2 last_point(const sim::Network& net, int32_t lane) {
  return net.shape_points[net.lanes[lane].shape.end() - 1];
}

// The points where a lane end meets a junction, widened by half a lane each side.
void add_lane_end(const sim::Network& net, int32_t lane, bool at_end, std::vector<sim::Vec2>& out) {
  const sim::Lane& l = net.lanes[lane];
  const sim::Range r = l.shape;
  const sim::Vec2 p = net.shape_points[at_end ? r.end() - 1 : r.begin];
  const sim::Vec2 q = net.shape_points[at_end ? r.end() - 2 : r.begin + 1];
  double dx = p.x - q.x, dy = p.y - q.y;
  const double n = std::hypot(dx, dy);
  if (n <= 0.0) {
    out.push_back(p);
    return;
  }
  dx /= n, dy /= n;
  const double h = l.width_m / 2.0;
  out.push_back({p.x - dy * h, p.y + dx * h});
  out.push_back({p.x + dy * h, p.y - dx * h});
}

double cross(sim::Vec2 o, sim::Vec2 a, sim::Vec2 b) {
  return (a.x - o.x) * (b.y - o.y) - (a.y - o.y) * (b.x - o.x);
}

// Andrew's monotone chain, counter-clockwise.
std::vector<sim::Vec2> convex_hull(std::vector<sim::Vec2> p) {
  std::sort(p.begin(), p.end(),
            [](sim::Vec2 a, sim::Vec2 b) { return a.x < b.x || (a.x == b.x && a.y < b.y); });
  if (p.size() < 3) return p;
  std::vector<sim::Vec2> h(2 * p.size());
  size_t k = 0;
  for (size_t i = 0; i < p.size(); ++i) {
    while (k >= 2 && cross(h[k - 2], h[k - 1], p[i]) <= 0) --k;
    h[k++] = p[i];
  }
  for (size_t i = p.size() - 1, t = k + 1; i > 0; --i) {
    while (k >= t && cross(h[k - 2], h[k - 1], p[i - 1]) <= 0) --k;
    h[k++] = p[i - 1];
  }
  h.resize(k - 1);
  return h;
}

bool inside(const sim::Network& net, sim::Range poly, sim::Vec2 p) {
  bool in = false;
  for (int32_t i = poly.begin, j = poly.end() - 1; i < poly.end(); j = i++) {
    const sim::Vec2 a = net.junction_points[i], b = net.junction_points[j];
    if ((a.y > p.y) != (b.y > p.y) && p.x < (b.x - a.x) * (p.y - a.y) / (b.y - a.y) + a.x) in = !in;
  }
  return in;
}

std::string shape_attr(const std::vector<sim::Vec2>& pts) {
  std::string s;
  for (const sim::Vec2& p : pts) {
    if (!s.empty()) s += ' ';
    s += num(p.x);
    s += ',';
    s += num(p.y);
  }
  return s;
}

// ":center0_2" -> "center0", ":4_0_1" -> "4", ":top_merge_0" -> "top_merge".
std::string node_name_from_internal(std::string id) {
  if (!id.empty() && id[0] == ':') id.erase(0, 1);
  for (;;) {
    const size_t u = id.rfind('_');
    if (u == std::string::npos || u + 1 >= id.size()) break;
    if (!std::all_of(id.begin() + static_cast<long>(u) + 1, id.end(),
                     [](char c) { return c >= '0' && c <= '9'; }))
      break;
    id.erase(u);
  }
  return id;
}

// Normal lanes grouped by edge id, in order of first appearance; edge_of[lane] is its edge
// (-1: internal), out.sumo_lane its SUMO lane id.
std::vector<Edge> group_edges(const sim::Network& net, std::vector<int32_t>& edge_of,
                              NetworkExport& out) {
  std::vector<Edge> edges;
  std::map<std::string, int32_t> edge_index;
  for (int32_t l = 0; l < net.num_lanes(); ++l) {
    const sim::Lane& lane = net.lanes[l];
    if (lane.internal) continue;
    auto [it, fresh] = edge_index.emplace(lane.edge_id, static_cast<int32_t>(edges.size()));
    if (fresh) edges.push_back({lane.edge_id, {}});
    Edge& e = edges[it->second];
    if (static_cast<int32_t>(e.lanes.size()) <= lane.lane_number)
      e.lanes.resize(lane.lane_number + 1, -1);
    e.lanes[lane.lane_number] = l;
    edge_of[l] = it->second;
    out.sumo_lane[l] = lane.edge_id + "_" + std::to_string(lane.lane_number);
  }
  for (const Edge& e : edges) {
    for (int32_t l : e.lanes) {
      if (l < 0) throw std::invalid_argument("edge '" + e.id + "' has a gap in its lane numbers");
      if (net.lanes[l].length_m != net.lanes[e.lanes[0]].length_m) {
        throw std::invalid_argument("edge '" + e.id + "' has lanes of different lengths");
      }
    }
  }
  return edges;
}

// Link chains: normal lane -> internal lanes -> normal lane, into out.chains and
// out.chain_of_lane.
void link_chains(const sim::Network& net, NetworkExport& out) {
  for (int32_t l = 0; l < net.num_lanes(); ++l) {
    if (net.lanes[l].internal) continue;
    for (int32_t k = net.lanes[l].links.begin; k < net.lanes[l].links.end(); ++k) {
      LinkChain c;
      c.from_lane = l;
      int32_t x = net.links[k].to_lane;
      while (net.lanes[x].internal) {
        c.internal.push_back(x);
        c.internal_length_m += net.lanes[x].length_m;
        if (net.lanes[x].links.count != 1) {
          throw std::invalid_argument("internal lane '" + net.lanes[x].edge_id +
                                      "' must have exactly one successor");
        }
        x = net.links[net.lanes[x].links.begin].to_lane;
      }
      c.to_lane = x;
      for (int32_t i : c.internal) out.chain_of_lane[i] = static_cast<int32_t>(out.chains.size());
      out.chains.push_back(std::move(c));
    }
  }
}

struct Node {
  std::string id;
  std::vector<sim::Vec2> ends, hull_points;
  bool zipper = false, junction = false;
};

// The nodes: edge ends (2 e: start, 2 e + 1: end) joined when a link chain or a conflict
// connects them.
struct NodeTable {
  Nodes uf;
  std::map<int32_t, Node> nodes;  // by union-find root
  std::vector<int32_t> roots;     // in order of first appearance (deterministic ids)

  explicit NodeTable(size_t endpoints) : uf(endpoints) {}
  Node& at(int32_t endpoint) {
    const int32_t r = uf.find(endpoint);
    if (!nodes.count(r)) roots.push_back(r);
    return nodes[r];
  }
  const std::string& id(int32_t endpoint) { return nodes[uf.find(endpoint)].id; }
};

NodeTable find_nodes(const sim::Network& net, const std::vector<Edge>& edges,
                     const std::vector<int32_t>& edge_of, const NetworkExport& out) {
  NodeTable t(2 * edges.size());
  for (const LinkChain& c : out.chains)
    t.uf.unite(2 * edge_of[c.from_lane] + 1, 2 * edge_of[c.to_lane]);
  for (size_t k = 0; k < net.links.size(); ++k) {
    const sim::Link& a = net.links[k];
    for (int32_t j = a.conflicts.begin; j < a.conflicts.end(); ++j) {
      const sim::Link& b = net.links[net.conflicts[j].other_link];
      t.uf.unite(2 * edge_of[a.from_lane] + 1, 2 * edge_of[b.from_lane] + 1);
    }
  }
  for (size_t e = 0; e < edges.size(); ++e) {
    for (int side = 0; side < 2; ++side) {
      Node& n = t.at(static_cast<int32_t>(2 * e) + side);
      for (int32_t l : edges[e].lanes) {
        n.ends.push_back(side ? last_point(net, l) : first_point(net, l));
        add_lane_end(net, l, side == 1, n.hull_points);
      }
    }
  }
  for (const LinkChain& c : out.chains) {
    Node& n = t.at(2 * edge_of[c.from_lane] + 1);
    if (n.id.empty() && !c.internal.empty())
      n.id = node_name_from_internal(net.lanes[c.internal[0]].edge_id);
    n.junction |= c.internal_length_m > 1.0;
  }
  for (size_t k = 0; k < net.links.size(); ++k) {
    if (net.links[k].rule == sim::LinkRule::kZipper) {
      t.at(2 * edge_of[net.links[k].from_lane] + 1).zipper = true;
    }
  }
  std::set<std::string> used;
  for (int32_t r : t.roots) {
    Node& n = t.nodes[r];
    std::string base = n.id.empty() ? "n" + std::to_string(used.size()) : n.id;
    std::string id = base;
    for (int k = 1; used.count(id); ++k) id = base + "_" + std::to_string(k);
    n.id = id;
    used.insert(id);
  }
  return t;
}

std::string nodes_xml(const sim::Network& net, const NodeTable& t) {
  std::string xml = "<nodes>\n";
  for (int32_t r : t.roots) {
    const Node& n = t.nodes.at(r);
    sim::Vec2 c{0, 0};
    for (const sim::Vec2& p : n.ends) c.x += p.x, c.y += p.y;
    c.x /= static_cast<double>(n.ends.size());
    c.y /= static_cast<double>(n.ends.size());
    Attrs a = {{"id", n.id}, {"x", num(c.x)}, {"y", num(c.y)}};
    if (n.zipper)
      a.emplace_back("type", "zipper");
    else
      a.emplace_back("type", "priority");
    if (n.junction) {
      std::vector<sim::Vec2> shape;
      for (const sim::Range& poly : net.junction_shapes) {
        if (inside(net, poly, c)) {
          shape.assign(net.junction_points.begin() + poly.begin,
                       net.junction_points.begin() + poly.end());
          break;
        }
      }
      if (shape.empty()) shape = convex_hull(n.hull_points);
      a.emplace_back("shape", shape_attr(shape));
    }
    xml += xml_element("node", a);
  }
  return xml + "</nodes>\n";
}

// An edge's priority: 3 with a major link, 1 with a minor one, else 2.
int edge_priority(const sim::Network& net, const Edge& ed) {
  int priority = 2;
  for (int32_t l : ed.lanes) {
    for (int32_t k = net.lanes[l].links.begin; k < net.lanes[l].links.end(); ++k) {
      if (net.links[k].rule == sim::LinkRule::kMajor) priority = 3;
      if (net.links[k].rule == sim::LinkRule::kMinor) priority = std::min(priority, 1);
    }
  }
  return priority;
}

// The edge's line is the mean of its lane centres (all lanes have the same points, or only
// their ends are used).
std::vector<sim::Vec2> edge_line(const sim::Network& net, const Edge& ed) {
  const sim::Lane& l0 = net.lanes[ed.lanes[0]];
  bool same_points = true;
  for (int32_t l : ed.lanes) same_points &= net.lanes[l].shape.count == l0.shape.count;
  std::vector<sim::Vec2> line;
  const int32_t n_pts = same_points ? l0.shape.count : 2;
  for (int32_t i = 0; i < n_pts; ++i) {
    sim::Vec2 p{0, 0};
    for (int32_t l : ed.lanes) {
      const sim::Range r = net.lanes[l].shape;
      const int32_t idx = same_points ? r.begin + i : (i == 0 ? r.begin : r.end() - 1);
      p.x += net.shape_points[idx].x, p.y += net.shape_points[idx].y;
    }
    p.x /= static_cast<double>(ed.lanes.size());
    p.y /= static_cast<double>(ed.lanes.size());
    line.push_back(p);
  }
  return line;
}

std::string edges_xml(const sim::Network& net, const std::vector<Edge>& edges, NodeTable& t) {
  std::string xml = "<edges>\n";
  for (size_t e = 0; e < edges.size(); ++e) {
    const Edge& ed = edges[e];
    const sim::Lane& l0 = net.lanes[ed.lanes[0]];
    xml += xml_element("edge", {{"id", ed.id},
                                {"from", t.id(static_cast<int32_t>(2 * e))},
                                {"to", t.id(static_cast<int32_t>(2 * e + 1))},
                                {"numLanes", std::to_string(ed.lanes.size())},
                                {"speed", num(l0.speed_limit_mps)},
                                {"priority", std::to_string(edge_priority(net, ed))},
                                {"length", num(l0.length_m)},
                                {"width", num(l0.width_m)},
                                {"spreadType", "center"},
                                {"shape", shape_attr(edge_line(net, ed))}});
  }
  return xml + "</edges>\n";
}

std::string connections_xml(const sim::Network& net, const std::vector<LinkChain>& chains) {
  std::string xml = "<connections>\n";
  for (const LinkChain& c : chains) {
    const sim::Lane& a = net.lanes[c.from_lane];
    const sim::Lane& b = net.lanes[c.to_lane];
    xml += xml_element("connection", {{"from", a.edge_id},
                                      {"to", b.edge_id},
                                      {"fromLane", std::to_string(a.lane_number)},
                                      {"toLane", std::to_string(b.lane_number)}});
  }
  return xml + "</connections>\n";
}

}  // namespace

NetworkExport export_network(const sim::Network& net) {
  NetworkExport out;
  out.sumo_lane.assign(net.num_lanes(), "");
  out.chain_of_lane.assign(net.num_lanes(), -1);
  std::vector<int32_t> edge_of(net.num_lanes(), -1);
  const std::vector<Edge> edges = group_edges(net, edge_of, out);
  link_chains(net, out);
  NodeTable nodes = find_nodes(net, edges, edge_of, out);
  out.nodes_xml = nodes_xml(net, nodes);
  out.edges_xml = edges_xml(net, edges, nodes);
  out.connections_xml = connections_xml(net, out.chains);
  return out;
}

std::vector<std::string> route_edges(const sim::Network& net, int32_t route) {
  std::vector<std::string> edges;
  const sim::Route& r = net.routes[route];
  for (int32_t k = 0; k < r.lanes.count; ++k) {
    const sim::Lane& l = net.lanes[net.route_lane(route, k)];
    if (l.internal) continue;
    if (edges.empty() || edges.back() != l.edge_id) edges.push_back(l.edge_id);
  }
  return edges;
}

int32_t route_edge_index(const sim::Network& net, int32_t route, int32_t route_pos) {
  int32_t idx = -1;
  std::string last;
  const sim::Route& r = net.routes[route];
  for (int32_t k = 0; k < r.lanes.count; ++k) {
    const sim::Lane& l = net.lanes[net.route_lane(route, k)];
    if (!l.internal && l.edge_id != last) {
      ++idx;
      last = l.edge_id;
    }
    if (k == route_pos) return l.internal ? idx + 1 : idx;
  }
  return idx;
}

}  // namespace mtc::sumo
