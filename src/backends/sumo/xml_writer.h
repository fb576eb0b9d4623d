#pragma once
// A minimal writer for SUMO's flat XML inputs: one element per line, attributes escaped.
#include <string>
#include <string_view>
#include <utility>
#include <vector>

namespace mtc::sumo {

using Attrs = std::vector<std::pair<std::string, std::string>>;

std::string xml_escape(std::string_view s);
// "<tag k="v" .../>\n", indented by four spaces.
std::string xml_element(std::string_view tag, const Attrs& attrs);
// Shortest round-tripping decimal text of x (so exported data is exact and deterministic).
std::string num(double x);

}  // namespace mtc::sumo
