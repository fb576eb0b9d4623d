#pragma once
// The environments mtc knows, so every command reports an unknown name the same way.
#include <span>
#include <string>
#include <string_view>

namespace mtc::scenarios {

struct EnvironmentInfo {
  std::string_view name;
  bool implemented;
  std::string_view summary;
};

std::span<const EnvironmentInfo> environments();

// The environment called `name`; throws std::invalid_argument with the list of known
// names (and a hint for near misses) when there is none or it is not implemented yet.
const EnvironmentInfo& require_environment(std::string_view name);

}  // namespace mtc::scenarios
