#include "scenarios/registry.h"

#include <gtest/gtest.h>

#include <stdexcept>
#include <string>

namespace mtc {
namespace {

std::string error_of(std::string_view name) {
  try {
    scenarios::require_environment(name);
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return "";
}

TEST(Registry, KnownUnknownAndTypos) {
  EXPECT_EQ(scenarios::require_environment("ring").name, "ring");
  EXPECT_NE(error_of("rign").find("did you mean 'ring'"), std::string::npos);
  EXPECT_NE(error_of("highway").find("unknown environment 'highway'"), std::string::npos);
  EXPECT_EQ(error_of("highway").find("did you mean"), std::string::npos);
  for (const auto& e : scenarios::environments()) EXPECT_TRUE(e.implemented) << e.name;
  EXPECT_NE(error_of("figure-eight").find("did you mean 'figure_eight'"), std::string::npos);
  EXPECT_EQ(scenarios::environments().size(), 5u);
}

}  // namespace
}  // namespace mtc
