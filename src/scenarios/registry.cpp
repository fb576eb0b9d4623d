#include "scenarios/registry.h"

#include <algorithm>
#include <array>
#include <stdexcept>

namespace mtc::scenarios {
namespace {

constexpr std::array<EnvironmentInfo, 5> kEnvironments = {{
    {"ring",
     true,
     "one-lane ring road, 21 HVs + 1 RV, stop-and-go waves",
     EnvId::kRing,
     {.length = true}},
    {"figure_eight",
     true,
     "two loops joined by a crossing, 13 HVs + 1 RV",
     EnvId::kFigureEight,
     {.radius = true}},
    {"intersection",
     true,
     "one-lane 4-way priority junction with inflows",
     EnvId::kIntersection,
     {}},
    {"merge",
     true,
     "highway with two on-ramps",
     EnvId::kMerge,
     {.inflow = true, .ramp_inflow = true}},
    {"bottleneck",
     true,
     "heterogeneous 4-2-1 lane bottleneck",
     EnvId::kBottleneck,
     {.inflow = true}},
}};

// Levenshtein distance, for "did you mean" hints on typos.
size_t edit_distance(std::string_view a, std::string_view b) {
  std::array<size_t, 64> prev{}, cur{};
  if (b.size() >= prev.size()) return b.size();
  for (size_t j = 0; j <= b.size(); ++j) prev[j] = j;
  for (size_t i = 1; i <= a.size(); ++i) {
    cur[0] = i;
    for (size_t j = 1; j <= b.size(); ++j) {
      const size_t sub = prev[j - 1] + (a[i - 1] == b[j - 1] ? 0 : 1);
      cur[j] = std::min({prev[j] + 1, cur[j - 1] + 1, sub});
    }
    prev = cur;
  }
  return prev[b.size()];
}

}  // namespace

std::span<const EnvironmentInfo> environments() { return kEnvironments; }

const EnvironmentInfo* find_environment(std::string_view name) {
  for (const EnvironmentInfo& e : kEnvironments) {
    if (e.name == name) return &e;
  }
  return nullptr;
}

const EnvironmentInfo& environment(EnvId id) {
  for (const EnvironmentInfo& e : kEnvironments) {
    if (e.id == id) return e;
  }
  throw std::invalid_argument("environment id out of range");
}

const EnvironmentInfo& require_environment(std::string_view name) {
  std::string known;
  const EnvironmentInfo* closest = nullptr;
  size_t best = 3;  // suggest only names within two edits
  for (const EnvironmentInfo& e : kEnvironments) {
    if (e.name == name) {
      if (!e.implemented) {
        throw std::invalid_argument("environment '" + std::string(name) +
                                    "' is not implemented yet");
      }
      return e;
    }
    if (!known.empty()) known += ", ";
    known += e.name;
    const size_t d = edit_distance(name, e.name);
    if (d < best) {
      best = d;
      closest = &e;
    }
  }
  // The name can come from a damaged file: control characters are shown escaped so the
  // refusal stays one line (found by tests/fuzz/config_fuzz).
  std::string shown;
  for (const char ch : name) {
    const auto u = static_cast<unsigned char>(ch);
    if (u < 0x20 || u == 0x7f) {
      static const char* hex = "0123456789abcdef";
      shown += "\\x";
      shown += hex[u >> 4];
      shown += hex[u & 15];
    } else {
      shown += ch;
    }
  }
  std::string msg = "unknown environment '" + shown + "'";
  if (closest) msg += " (did you mean '" + std::string(closest->name) + "'?)";
  msg += "; known: " + known;
  throw std::invalid_argument(msg);
}

}  // namespace mtc::scenarios
