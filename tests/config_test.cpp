// Config loading: every environment's file loads, and bad files fail with file:line:hint.
#include "env/config.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>

#include "io/config.h"

namespace mtc {
namespace {

// A folder of this process's own, so that parallel test runs cannot read each other's
// files; removed when the test binary exits.
struct OwnTempDir {
  std::filesystem::path path =
      std::filesystem::temp_directory_path() / ("mtc_config_test_" + std::to_string(::getpid()));
  OwnTempDir() { std::filesystem::create_directories(path); }
  ~OwnTempDir() {
    std::error_code ec;
    std::filesystem::remove_all(path, ec);
  }
};

std::string temp_file(const std::string& name, const std::string& text) {
  static const OwnTempDir dir;
  const auto path = dir.path / name;
  std::ofstream(path) << text;
  return path.string();
}

std::string error_of(const std::string& path) {
  try {
    env::load_config(path);
  } catch (const std::exception& e) {
    return e.what();
  }
  return "";
}

TEST(Config, EveryEnvironmentFileLoadsToItsDefaults) {
  for (const char* e : {"ring", "figure_eight", "intersection", "merge", "bottleneck"}) {
    const std::string path = std::string(MTC_SOURCE_DIR) + "/configs/" + e + ".yaml";
    const env::EnvConfig c = env::load_config(path);
    EXPECT_EQ(c.env, e);
    // The file holds every parameter: it dumps back to exactly the defaults.
    EXPECT_EQ(env::to_yaml(c), env::to_yaml(env::default_config(e))) << e;
  }
  const env::EnvConfig ring = env::default_config("ring");
  EXPECT_EQ(ring.horizon_steps, 3000);
  EXPECT_EQ(ring.warmup_steps, 3000);
  EXPECT_DOUBLE_EQ(ring.camera_radius_m, 28.75);
  const env::EnvConfig bn = env::default_config("bottleneck");
  EXPECT_EQ(bn.slots, 15);
  EXPECT_EQ(bn.action_kind, "speed_cap");
  EXPECT_DOUBLE_EQ(env::default_config("intersection").action_range[1], 7.0);  // paper, not 5
  EXPECT_DOUBLE_EQ(env::default_config("figure_eight").desired_velocity_mps, 10.0);
}

TEST(Config, RoundTripsThroughYaml) {
  env::EnvConfig c = env::default_config("merge");
  c.inflow_vph = 1300;
  c.observation = "precise";
  c.headway_weight = 0.25;
  const std::string path = temp_file("mtc_roundtrip.yaml", env::to_yaml(c));
  const env::EnvConfig back = env::load_config(path);
  EXPECT_EQ(env::to_yaml(back), env::to_yaml(c));
  EXPECT_DOUBLE_EQ(back.inflow_vph, 1300);
}

TEST(Config, UnknownKeyNamesFileLineAndHint) {
  const std::string path = temp_file("mtc_typo.yaml", "env: ring\nnetwork:\n  lenght_m: 230\n");
  const std::string err = error_of(path);
  EXPECT_NE(err.find("mtc_typo.yaml:3:3"), std::string::npos) << err;
  EXPECT_NE(err.find("unknown key 'network.lenght_m'"), std::string::npos) << err;
  EXPECT_NE(err.find("did you mean 'network.length_m'"), std::string::npos) << err;
}

TEST(Config, WrongTypesAndRangesAreRejected) {
  EXPECT_NE(error_of(temp_file("mtc_t1.yaml", "env: ring\nsim:\n  dt_s: fast\n"))
                .find("must be a number"),
            std::string::npos);
  EXPECT_NE(
      error_of(temp_file("mtc_t2.yaml", "env: ring\nsim:\n  dt_s: -1\n")).find("out of range"),
      std::string::npos);
  EXPECT_NE(
      error_of(temp_file("mtc_t3.yaml", "env: ring\nsim:\n  warmup_steps: 2.5\n")).find("integer"),
      std::string::npos);
  EXPECT_NE(error_of(temp_file("mtc_t4.yaml", "env: ring\nobservation:\n  kind: lidar\n"))
                .find("one of image"),
            std::string::npos);
  // A key of another environment is unknown here.
  EXPECT_NE(error_of(temp_file("mtc_t5.yaml", "env: merge\nnetwork:\n  length_m: 230\n"))
                .find("unknown key"),
            std::string::npos);
  EXPECT_NE(
      error_of(temp_file("mtc_t6.yaml", "sim:\n  dt_s: 0.1\n")).find("must name its environment"),
      std::string::npos);
  EXPECT_NE(error_of(temp_file("mtc_t7.yaml", "env: highway\n")).find("unknown environment"),
            std::string::npos);
  EXPECT_NE(error_of("/nonexistent/x.yaml").find("cannot read"), std::string::npos);
  // Inconsistent values: position observations exist only on the ring.
  EXPECT_NE(error_of(temp_file("mtc_t8.yaml", "env: merge\nobservation:\n  kind: position\n"))
                .find("one of"),
            std::string::npos);
}

TEST(Config, OverridesUseTheSameSchema) {
  env::EnvConfig c = env::default_config("ring");
  env::apply_overrides(c, {"observation.kind=precise", "reward.speed_weight=0.2",
                           "network.length_range_m=[230, 240]"});
  EXPECT_EQ(c.observation, "precise");
  EXPECT_DOUBLE_EQ(c.reward_speed_weight, 0.2);
  EXPECT_EQ(c.ring_length_range_m[0], 230);
  EXPECT_THROW(env::apply_overrides(c, {"reward.speed_wieght=1"}), io::ConfigError);
  EXPECT_THROW(env::apply_overrides(c, {"novalue"}), io::ConfigError);
}

// A text value (a run folder's path) goes in as written, with no YAML quoting on the
// command line: ": " and " #" would otherwise read as a mapping and a comment.
TEST(Config, TextOverridesNeedNoYamlQuoting) {
  std::string path;
  io::ConfigField field;
  field.key = "train.teacher_run", field.type = io::ConfigField::Type::kText, field.target = &path;
  const std::vector<io::ConfigField> schema = {field};
  io::apply_key_value("train.teacher_run=runs/a: b #1", schema);
  EXPECT_EQ(path, "runs/a: b #1");
  io::apply_key_value("train.teacher_run=back\\slash \"q\"", schema);
  EXPECT_EQ(path, "back\\slash \"q\"");
  io::apply_key_value("train.teacher_run='quoted: yes'", schema);  // YAML's quoting, as in a file
  EXPECT_EQ(path, "quoted: yes");
  io::apply_key_value("train.teacher_run=", schema);
  EXPECT_EQ(path, "");
}

}  // namespace
}  // namespace mtc
