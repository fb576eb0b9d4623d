#pragma once
// The environments mtc knows, so every command reports an unknown name the same way, and
// the one place a name becomes an EnvId: code below the registry switches on the id or
// reads a spec's fields, never compares names (tests/env_name_lint.sh checks).
//
// Everything known about one environment is its spec, split by the layer whose types the
// facts need (scenarios knows no env or eval types): this registry holds the name, id and
// the scenario parameters it takes; env/env_spec.h holds the rest (config defaults and
// schema, reward/observation/metric/action kinds, evaluation grids, the paper's numbers,
// figure layout, SUMO settings), keyed by the same id. docs/architecture.md says how to add
// an environment.
#include <span>
#include <string>
#include <string_view>

namespace mtc::scenarios {

enum class EnvId { kRing, kFigureEight, kIntersection, kMerge, kBottleneck };

// Which of the builder's overrides (scenarios/build.h Overrides) an environment has; the
// config schema offers the matching keys and the CLI the matching flags.
struct ScenarioParams {
  bool length = false;       // ring circumference (and the RV's warm-up driver)
  bool radius = false;       // figure eight loop radius
  bool inflow = false;       // main inflow F
  bool ramp_inflow = false;  // merge on-ramp inflow M
};

struct EnvironmentInfo {
  std::string_view name;
  bool implemented;
  std::string_view summary;
  EnvId id;
  ScenarioParams params;
};

std::span<const EnvironmentInfo> environments();

// The environment called `name`; throws std::invalid_argument with the list of known
// names (and a hint for near misses) when there is none or it is not implemented yet.
const EnvironmentInfo& require_environment(std::string_view name);
// The environment called `name`, or null (no error: for callers with a default).
const EnvironmentInfo* find_environment(std::string_view name);
const EnvironmentInfo& environment(EnvId id);

}  // namespace mtc::scenarios
