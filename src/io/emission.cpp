#include "io/emission.h"

#include <fmt/format.h>

#include <stdexcept>

namespace mtc::io {

std::string vehicle_name(const sim::Params& params, const sim::State& s, int32_t id) {
  return fmt::format("{}_{}", params.types[s.type[id]].name, s.serial[id]);
}

EmissionWriter::EmissionWriter(const std::string& path) : path_(path) {
  f_ = std::fopen(path.c_str(), "w");
  if (!f_) throw std::runtime_error("cannot open '" + path + "' for writing");
  std::fputs("time,id,x,y,speed,headway,leader_id,edge_id,lane_number,relative_position\n", f_);
}

EmissionWriter::~EmissionWriter() {
  if (f_) std::fclose(f_);
}

void EmissionWriter::write(const sim::Network& net, const sim::Params& params, const sim::State& s,
                           double time_s) {
  for (int32_t id = 0; id < s.capacity(); ++id) {
    if (!s.active[id]) continue;
    const sim::Vec2 p = net.position(s.lane[id], s.pos_m[id]);
    const sim::Lane& lane = net.lanes[s.lane[id]];
    const int32_t leader = s.leader[id];
    const std::string leader_name = leader >= 0 ? vehicle_name(params, s, leader) : "";
    const double headway = leader >= 0 ? s.gap_m[id] : -1.0;
    fmt::print(f_, "{:.2f},{},{:.4f},{:.4f},{:.4f},{:.4f},{},{},{},{:.4f}\n", time_s,
               vehicle_name(params, s, id), p.x, p.y, s.speed_mps[id], headway, leader_name,
               lane.edge_id, lane.lane_number, s.pos_m[id]);
  }
  if (std::ferror(f_)) throw std::runtime_error("write error on '" + path_ + "'");
}

}  // namespace mtc::io
