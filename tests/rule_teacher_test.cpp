// Distillation from a hand-written rule (train.teacher_rule) and cloning then PPO
// (train.teacher_iterations): the labels are the rule's, the config refuses what the rule
// cannot read, and a run switches from distillation to PPO at the same iteration whether or
// not it was resumed in between.
#include "rl/rule_teacher.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "env/crossing_yield.h"
#include "env/precise_obs.h"
#include "env/vec_env.h"
#include "rl/sample_batch.h"
#include "tiny_runs.h"

namespace mtc {
namespace {
namespace fs = std::filesystem;

rl::RunConfig ego_config() {
  rl::RunConfig c = tiny_config("figure_eight", "precise");
  c.env.precise_layout = "ego";
  c.train.teacher_rule = "crossing_yield";
  c.train.teacher_log_std = -0.7;
  return c;
}

// One slot's ego floats (env/precise_obs.cpp's order) for a 250 m lap.
std::vector<float> ego(double v, double to_crossing_m, int foes_near, bool foe_on_it) {
  const double lap = 250.0;
  std::vector<float> o(env::kCrossingEgoDim, 0.0f);
  o[0] = static_cast<float>(v / 30.0);
  o[1] = static_cast<float>(to_crossing_m / lap);
  o[4] = static_cast<float>(foes_near / 14.0);
  o[5] = foe_on_it ? 1.0f : 0.0f;
  o[8] = static_cast<float>(lap / 500.0);
  return o;
}

// The labels are the rule's acceleration over the action range [-3, 3] (clipped to [-1, 1])
// and train.teacher_log_std: braking to stop 6 m short while a foe is near or on the
// crossing within 40 m of it, full acceleration otherwise.
TEST(RuleTeacher, LabelsAreTheYieldingRulesActions) {
  const rl::RunConfig c = ego_config();
  rl::CrossingYieldTeacher t(c, env::kCrossingEgoDim, 1);
  const env::CrossingYield rule;
  const double brake = env::crossing_yield_accel(rule, 5.0, 20.0, true);
  EXPECT_NEAR(brake, -25.0 / 28.0, 1e-12);  // v^2 / (2 (20 - 6))
  EXPECT_NEAR(t.action(ego(5, 20, 1, false).data()), brake / 3.0, 1e-6);
  EXPECT_NEAR(t.action(ego(5, 20, 0, true).data()), brake / 3.0, 1e-6);  // a foe on it
  EXPECT_EQ(t.action(ego(5, 20, 0, false).data()), 1.0);                 // no foe: full speed
  EXPECT_EQ(t.action(ego(5, 50, 3, false).data()), 1.0);                 // not yet deciding
  EXPECT_EQ(t.action(ego(12, 10, 2, false).data()), -1.0);               // -36 m/s^2, the bound
  rl::SampleBatch b;
  b.resize(1, 2, 0, env::kCrossingEgoDim, 1);
  const auto a = ego(5, 20, 1, false), n = ego(5, 20, 0, false);
  std::copy(a.begin(), a.end(), b.vectors.begin());
  std::copy(n.begin(), n.end(), b.vectors.begin() + env::kCrossingEgoDim);
  t.label(b);
  ASSERT_EQ(b.teacher_dist.size(), 4u);
  EXPECT_NEAR(b.teacher_dist[0], brake / 3.0, 1e-6);
  EXPECT_FLOAT_EQ(b.teacher_dist[1], -0.7f);
  EXPECT_EQ(b.teacher_dist[2], 1.0f);
  EXPECT_FLOAT_EQ(b.teacher_dist[3], -0.7f);
}

// The rule reads the ego view: another layout, a second teacher, a speed-cap action or
// teacher_iterations without a teacher are refused before any training.
TEST(RuleTeacher, ConfigRefusesWhatTheRuleCannotRead) {
  EXPECT_NO_THROW(rl::check(ego_config()));
  rl::RunConfig image = ego_config();
  image.env.observation = "image";
  EXPECT_NO_THROW(rl::check(image));
  rl::RunConfig paper_layout = ego_config();
  paper_layout.env.precise_layout = "paper";
  EXPECT_THROW(rl::check(paper_layout), std::invalid_argument);
  rl::RunConfig ring = tiny_config("ring", "precise");
  ring.train.teacher_rule = "crossing_yield";
  EXPECT_THROW(rl::check(ring), std::invalid_argument);
  rl::RunConfig two = image;
  two.train.teacher_run = "runs/x";
  EXPECT_THROW(rl::check(two), std::invalid_argument);
  rl::RunConfig no_teacher = tiny_config("figure_eight", "precise");
  no_teacher.train.teacher_iterations = 2;
  EXPECT_THROW(rl::check(no_teacher), std::invalid_argument);
  rl::RunConfig cap = ego_config();
  cap.env.action_kind = "speed_cap";
  cap.env.action_range[0] = 0.01, cap.env.action_range[1] = 15.0;
  env::VecEnv vec(cap.env, 1, 0, 1);
  EXPECT_THROW(rl::CrossingYieldTeacher(cap, vec.vector_dim(), vec.num_slots()),
               std::invalid_argument);
  rl::RunConfig c = ego_config();
  env::VecEnv ego_vec(c.env, 1, 0, 1);
  EXPECT_NO_THROW(rl::CrossingYieldTeacher(c, ego_vec.vector_dim(), ego_vec.num_slots()));
  EXPECT_THROW(rl::CrossingYieldTeacher(c, ego_vec.vector_dim() + 1, ego_vec.num_slots()),
               std::invalid_argument);
}

std::vector<std::vector<std::string>> progress_rows(const fs::path& d) {
  std::ifstream in(d / "progress.csv");
  std::vector<std::vector<std::string>> rows;
  for (std::string line; std::getline(in, line);) {
    std::vector<std::string> cells;
    std::stringstream row(line);
    for (std::string cell; std::getline(row, cell, ',');) cells.push_back(cell);
    rows.push_back(cells);
  }
  return rows;
}

// Two iterations of distillation, then PPO: the third iteration's KL coefficient is
// kl_coeff again (distillation had moved it), the weights differ from distilling throughout
// and from PPO throughout, and a run stopped after the second iteration and resumed trains
// the same weights as one that never stopped, on one thread or two.
TEST(RuleTeacher, ClonesThenSwitchesToPpoAtTheSameIterationWhenResumed) {
  const std::string stem = "mtc_rule_teacher_" + std::to_string(::getpid());
  rl::RunConfig c = ego_config();
  c.train.iterations = 3;
  c.train.teacher_iterations = 2;
  c.train.teacher_lr = 1e-3;
  c.train.envs = 2;
  c.train.episodes_per_batch = 2;
  c.train.minibatch = 128;
  c.train.eval_every = 0;
  const auto [d, switched] = train_in_temp(c, 1, stem + "a");
  const auto rows = progress_rows(d);
  ASSERT_EQ(rows.size(), 4u);
  const auto col = [&](const std::string& name) {
    return std::find(rows[0].begin(), rows[0].end(), name) - rows[0].begin();
  };
  const auto kl = col("kl_coeff"), lr = col("lr");
  ASSERT_NE(std::stod(rows[2].at(kl)), c.train.kl_coeff);  // distillation moved it
  EXPECT_EQ(std::stod(rows[3].at(kl)), c.train.kl_coeff);
  EXPECT_EQ(std::stod(rows[1].at(lr)), 1e-3);
  EXPECT_EQ(std::stod(rows[3].at(lr)), c.train.lr);
  EXPECT_EQ(train_in_temp(c, 2, stem + "b").second, switched);
  rl::RunConfig all = c;
  all.train.teacher_iterations = 0;
  EXPECT_NE(train_in_temp(all, 1, stem + "c").second, switched);
  rl::RunConfig ppo = c;
  ppo.train.teacher_rule = "none";
  ppo.train.teacher_iterations = 0;
  EXPECT_NE(train_in_temp(ppo, 1, stem + "d").second, switched);
  rl::RunConfig first = c;
  first.train.iterations = 2;
  const fs::path r = train_in_temp(first, 1, stem + "e").first;
  rl::TrainOptions resume;
  resume.out = r.string();
  resume.resume = true;
  resume.progress = false;
  EXPECT_EQ(rl::train(c, resume).weights_digest, switched);
  for (const char* s : {"a", "b", "c", "d", "e"})
    fs::remove_all(fs::temp_directory_path() / (stem + s));
}

}  // namespace
}  // namespace mtc
