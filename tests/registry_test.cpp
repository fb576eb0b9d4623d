#include "scenarios/registry.h"

#include <gtest/gtest.h>

#include <stdexcept>
#include <string>

#include "env/env_spec.h"
#include "scenarios/build.h"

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

// Every registered environment has one spec, found by its name and by its id, and the spec's
// facts agree with what the builder makes (the metric, the size parameters).
TEST(Registry, OneSpecPerEnvironment) {
  ASSERT_EQ(env::environment_specs().size(), scenarios::environments().size());
  for (const scenarios::EnvironmentInfo& e : scenarios::environments()) {
    const env::EnvironmentSpec& s = env::environment_spec(e.name);
    EXPECT_EQ(s.id, e.id) << e.name;
    EXPECT_EQ(&env::environment_spec(e.id), &s) << e.name;
    EXPECT_EQ(&scenarios::environment(e.id), &e) << e.name;
    ASSERT_FALSE(s.grids.empty()) << e.name;
    EXPECT_EQ(s.grids[0].name, "eval") << e.name;
    const scenarios::Scenario sc = scenarios::build_scenario(e.name, {}, 1);
    const bool outflow = s.metric == env::PaperMetric::kOutflow;
    EXPECT_EQ(sc.paper_metric, outflow ? "outflow" : "mean_speed") << e.name;
    EXPECT_EQ(sc.loop_length_m > 0.0, e.params.length || e.params.radius) << e.name;
  }
  EXPECT_EQ(env::find_environment_spec("highway"), nullptr);
  EXPECT_THROW(env::environment_spec("highway"), std::invalid_argument);
}

}  // namespace
}  // namespace mtc
