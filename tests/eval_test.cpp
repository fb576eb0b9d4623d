// The evaluation protocol: metric windows, std across rollouts, densities, determinism,
// and a tiny train -> eval -> sweep run end to end.
#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>

#include "env/config.h"
#include "env/vec_env.h"
#include "eval/evaluator.h"
#include "eval/figures.h"
#include "eval/protocol.h"
#include "eval/recipes.h"
#include "eval/report.h"
#include "eval/reproduce.h"
#include "eval/results.h"
#include "eval/run_outcome.h"
#include "eval/seeds.h"
#include "io/config.h"
#include "rl/teacher.h"
#include "rl/trainer.h"
#include "sim/state.h"
#include "tiny_runs.h"

namespace mtc {
namespace {
namespace fs = std::filesystem;

// train.standstill_start_share reaches the training envs (the weights change) but is not an
// env key: the run's env config, which every evaluation reads, keeps the paper's warm-up.
// The ring only.
TEST(TrainConfig, StandstillStartsChangeOnlyTheTraining) {
  rl::RunConfig c = tiny_config("ring", "precise");
  rl::check(c);
  auto digest = [](rl::RunConfig r, const std::string& name) {
    const fs::path d =
        fs::temp_directory_path() / ("mtc_standstill_" + name + "_" + std::to_string(::getpid()));
    fs::remove_all(d);
    rl::TrainOptions t;
    t.out = d.string();
    t.progress = false;
    const std::string w = rl::train(r, t).weights_digest;
    const rl::RunConfig stored = rl::load_run_config((d / "config.yaml").string(), "ring");
    EXPECT_EQ(stored.train.standstill_start_share, r.train.standstill_start_share);
    EXPECT_EQ(stored.env.standstill_start_share, 0.0);
    fs::remove_all(d);
    return w;
  };
  rl::RunConfig stop = c;
  stop.train.standstill_start_share = 1.0;
  stop.train.standstill_start_s = 5.0;
  rl::check(stop);
  EXPECT_NE(digest(c, "off"), digest(stop, "on"));
  rl::RunConfig late = stop;
  late.train.standstill_start_s = 11.0;  // the warm-up is 10 s: it brakes from its start
  EXPECT_NO_THROW(rl::check(late));
  rl::RunConfig merge = tiny_config("merge", "precise");
  merge.train.standstill_start_share = 0.5;
  merge.train.standstill_start_s = 5.0;
  EXPECT_THROW(rl::check(merge), std::invalid_argument);
  // The evaluation's standstill starts (train.eval_standstill_share, mtc eval
  // --standstill-starts): the ring only, too.
  rl::RunConfig merge_eval = tiny_config("merge", "precise");
  merge_eval.train.eval_standstill_share = 1.0;
  EXPECT_THROW(rl::check(merge_eval), std::invalid_argument);
  eval::EvalOptions o;
  o.rollouts = 1;
  o.standstill_start_share = 1.0;
  EXPECT_THROW(eval::evaluate(merge, merge.env, nullptr, o), std::invalid_argument);
}

// One tiny trained run shared by the tests (trained once per process).
const std::string& tiny_run() {
  static const std::string dir = [] {
    const fs::path d = fs::temp_directory_path() / ("mtc_eval_test_" + std::to_string(::getpid()));
    fs::remove_all(d);
    rl::TrainOptions t;
    t.out = d.string();
    t.progress = false;
    rl::train(tiny_config("ring", "precise"), t);
    return d.string();
  }();
  return dir;
}

TEST(EvalProtocol, RingDensityIs22OverLength) {
  EXPECT_DOUBLE_EQ(eval::density_veh_per_km(22, 220.0), 100.0);
  EXPECT_NEAR(eval::density_veh_per_km(22, 290.0), 75.86, 0.01);
  const auto lengths = eval::paper_ring_lengths_m();
  const auto& densities = eval::paper_ring_densities();
  ASSERT_EQ(lengths.size(), densities.size());
  for (size_t k = 0; k < lengths.size(); ++k) {
    EXPECT_NEAR(eval::density_veh_per_km(22, lengths[k]), densities[k], 0.6) << lengths[k];
  }
  const auto settings = eval::sweep_settings("ring");
  ASSERT_EQ(settings.size(), 7u);
  EXPECT_EQ(settings.front().label, "L=290");
  EXPECT_EQ(settings.back().label, "L=210");
}

TEST(EvalProtocol, SweepGridsAreThePapers) {
  EXPECT_EQ(eval::sweep_settings("figure_eight").size(), 8u);  // r = 18, 20, ..., 32
  EXPECT_EQ(eval::sweep_settings("merge").size(), 5u);
  EXPECT_EQ(eval::sweep_settings("bottleneck").size(), 2u);
  EXPECT_EQ(eval::sweep_settings("intersection").size(), 1u);
  const env::EnvConfig c =
      eval::at_setting(env::default_config("merge"), eval::sweep_settings("merge")[3]);
  EXPECT_FALSE(c.randomize_network);
  EXPECT_EQ(c.inflow_vph, 1500.0);
  EXPECT_EQ(c.ramp_inflow_vph, 200.0);
}

TEST(EvalProtocol, StdAcrossRolloutsIsPopulationStd) {
  const env::Moments m = eval::across_rollouts({1.0, 2.0, 3.0, 4.0});
  EXPECT_DOUBLE_EQ(m.mean, 2.5);
  EXPECT_DOUBLE_EQ(m.std, std::sqrt(1.25));  // ddof 0; the sample std would be 1.29
  EXPECT_EQ(eval::across_rollouts({7.0}).std, 0.0);
}

TEST(EvalProtocol, RolloutSeedsAreDistinct) {
  std::set<uint64_t> seeds;
  for (int k = 0; k < 100; ++k) seeds.insert(eval::rollout_seed(0, k));
  for (int k = 0; k < 100; ++k) seeds.insert(eval::rollout_seed(1, k));
  EXPECT_EQ(seeds.size(), 200u);
}

// VecEnv's seed of env i (src/env/vec_env.cpp keeps it private); checked against a VecEnv
// below, so that the disjointness test follows the real derivation.
uint64_t vec_env_seed(uint64_t seed, int32_t i) {
  uint64_t x = seed * 0x9E3779B97F4A7C15ull + static_cast<uint64_t>(i) + 1;
  x = (x ^ (x >> 30)) * 0xBF58476D1CE4E5B9ull;
  x = (x ^ (x >> 27)) * 0x94D049BB133111EBull;
  return x ^ (x >> 31);
}

uint64_t first_state_hash(env::VecEnv& v) {
  std::vector<float> vec(static_cast<size_t>(v.size() * v.vector_dim())), rew(v.size());
  std::vector<uint8_t> term(v.size()), trunc(v.size());
  v.reset({nullptr, vec.data(), rew.data(), term.data(), trunc.data()});
  return sim::hash(v.env(0).state());
}

TEST(EvalProtocol, ReproduceEvalSeedsAreDisjointFromTrainingSeeds) {
  env::EnvConfig c = env::default_config("ring");
  c.observation = "precise";
  c.warmup_steps = 5;
  {  // the mirror above is VecEnv's derivation
    env::VecEnv by_seed(c, 3, 7, 1), by_list(c, std::vector<uint64_t>{vec_env_seed(7, 0)}, 1);
    EXPECT_EQ(first_state_hash(by_seed), first_state_hash(by_list));
  }
  // Training seed s (0..9) seeds its rollout VecEnv with s and its in-training evaluation
  // with s + 1000003 (rl::train); each VecEnv's env i gets vec_env_seed(base, i).
  std::set<uint64_t> training;
  for (uint64_t s = 0; s < 10; ++s) {
    for (uint64_t base : {s, s + eval::kTrainEvalSeedOffset}) {
      EXPECT_NE(base, eval::kReproduceEvalSeed);
      for (int32_t i = 0; i < 256; ++i) training.insert(vec_env_seed(base, i));
    }
  }
  // reproduce's evaluations: rollout k's env seed rollout_seed(base, k), its action noise
  // rollout_seed(base, -1 - g). None is a training env's seed.
  for (int32_t k = -1000; k < 1000; ++k) {
    EXPECT_EQ(training.count(eval::rollout_seed(eval::kReproduceEvalSeed, k)), 0u) << k;
  }
  env::VecEnv eval_env(c, std::vector<uint64_t>{eval::rollout_seed(eval::kReproduceEvalSeed, 0)},
                       1);
  env::VecEnv train_env(c, 1, 0, 1);
  EXPECT_NE(first_state_hash(eval_env), first_state_hash(train_env));
}

// The paper's windows: ring last 100 s, merge the RL period, bottleneck last 500 s.
TEST(EvalMetrics, WindowLengths) {
  eval::EvalOptions o;
  o.rollouts = 2;
  {
    rl::RunConfig c = tiny_config("ring", "precise");
    c.env.randomize_network = false;
    c.env.warmup_steps = 200;
    c.env.horizon_steps = 1200;
    const eval::EvalResult r = eval::evaluate(c, c.env, nullptr, o);
    EXPECT_DOUBLE_EQ(r.speed_window_s, 100.0);
    EXPECT_EQ(r.rollouts[0].length, 1200);
    EXPECT_EQ(r.vehicles, 22);
    EXPECT_NEAR(r.density_veh_per_km, 22000.0 / c.env.ring_length_m, 1e-9);
  }
  {
    rl::RunConfig c = tiny_config("merge", "precise");
    c.env.horizon_steps = 120;  // dt 0.5: 60 s
    const eval::EvalResult r = eval::evaluate(c, eval::at_setting(c.env, {}), nullptr, o);
    EXPECT_DOUBLE_EQ(r.speed_window_s, 60.0);
    EXPECT_EQ(r.paper_metric, "mean_speed");
  }
  {
    rl::RunConfig c = tiny_config("bottleneck", "precise");
    c.env.warmup_steps = 40;
    c.env.horizon_steps = 1000;
    o.rollouts = 1;
    const eval::EvalResult r = eval::evaluate(c, eval::at_setting(c.env, {}), nullptr, o);
    EXPECT_DOUBLE_EQ(r.outflow_window_s, 500.0);
    EXPECT_EQ(r.paper_metric, "outflow");
    EXPECT_GT(r.metric.mean, 0.0);
    // Whole vehicles over 500 s: multiples of 7.2 veh/h.
    EXPECT_NEAR(std::fmod(r.rollouts[0].outflow_vph + 1e-6, 7.2), 0.0, 1e-3);
  }
}

// A distributed sweep sends its results as JSON (rl/work_queue.h): eval_result_from_json
// undoes to_json byte for byte, lane-group queues (intersection), backlogs (merge) and a
// NaN (written as null) included.
TEST(EvalResults, JsonRoundTripIsExact) {
  eval::EvalOptions o;
  o.rollouts = 2;
  for (const std::string env : {"intersection", "merge", "ring"}) {
    rl::RunConfig c = tiny_config(env, "precise");
    c.env.horizon_steps = 120;
    eval::EvalResult r = eval::evaluate(c, eval::at_setting(c.env, {}), nullptr, o);
    if (env == "ring") r.rollouts[1].episode_return = NAN;
    const nlohmann::json j = eval::to_json(r);
    const eval::EvalResult back = eval::eval_result_from_json(nlohmann::json::parse(j.dump()));
    EXPECT_EQ(eval::to_json(back).dump(), j.dump()) << env;
    EXPECT_EQ(back.rollouts.size(), 2u) << env;
    EXPECT_EQ(back.stopped.size(), r.stopped.size()) << env;
    if (env == "ring") {
      EXPECT_TRUE(std::isnan(back.rollouts[1].episode_return));
    }
  }
  {
    bool present = false;
    rl::RunConfig c = tiny_config("intersection", "precise");
    c.env.horizon_steps = 120;
    const eval::EvalResult r = eval::evaluate(c, eval::at_setting(c.env, {}), nullptr, o);
    eval::east_west_queue(eval::eval_result_from_json(eval::to_json(r)), &present);
    EXPECT_TRUE(present);  // the lane groups survive the round trip
  }
  EXPECT_THROW(eval::eval_result_from_json(nlohmann::json::object()), std::exception);
}

// reproduce's typed outcomes read back from a run folder: the sweep exactly (sweep_json of
// the rows read is the file's), a file an older mtc wrote (a key missing) as absent, and an
// eval_sumo.json made with the other action choice dropped.
TEST(EvalResults, RunOutcomeReadsTheRunFolderBack) {
  eval::EvalOptions o;
  o.rollouts = 2;
  rl::RunConfig c = tiny_config("ring", "precise");
  c.env.horizon_steps = 120;
  const eval::EvalResult hv = eval::evaluate(c, eval::at_setting(c.env, {}), nullptr, o);
  eval::SweepRow row;
  row.setting.label = "L=260";
  row.setting.x = 84.6;
  row.policy = hv, row.hv = hv;
  const nlohmann::json rows = eval::sweep_json({row, row});
  const fs::path d = fs::temp_directory_path() / "mtc_run_outcome_test";
  fs::remove_all(d);
  fs::create_directories(d);
  std::ofstream(d / "sweep.json") << nlohmann::json{{"rows", rows}}.dump(2);
  std::ofstream(d / "eval.json") << eval::to_json(hv).dump(2);
  nlohmann::json old = eval::to_json(hv);
  old.erase("backlog_at_end");
  std::ofstream(d / "eval_sumo.json") << old.dump(2);
  std::ofstream(d / "summary.json") << R"({"iterations": 7, "env_steps": 42, "train_seconds": 1.5,
    "weights_digest": "abc"})";
  eval::RunOutcome r = eval::read_run_outcome(d, "ring", "precise", 2, false);
  ASSERT_EQ(r.sweep.size(), 2u);
  EXPECT_EQ(eval::sweep_json(r.sweep).dump(), rows.dump());
  ASSERT_TRUE(r.at_setting.has_value());
  EXPECT_EQ(eval::to_json(*r.at_setting).dump(), eval::to_json(hv).dump());
  EXPECT_FALSE(r.sumo.has_value());  // an older mtc's file
  ASSERT_TRUE(r.trained.has_value());
  EXPECT_EQ(r.trained->iterations, 7);
  EXPECT_EQ(r.trained->weights_digest, "abc");
  EXPECT_EQ(r.seed, 2);
  std::ofstream(d / "eval_sumo.json") << eval::to_json(hv).dump(2);
  EXPECT_TRUE(eval::read_run_outcome(d, "ring", "precise", 2, false).sumo.has_value());
  EXPECT_FALSE(eval::read_run_outcome(d, "ring", "precise", 2, true).sumo.has_value());
  fs::remove(d / "sweep.json");
  fs::remove(d / "summary.json");
  r = eval::read_run_outcome(d, "ring", "precise", 2, false);
  EXPECT_TRUE(r.sweep.empty());
  EXPECT_FALSE(r.trained.has_value());
  fs::remove_all(d);
}

TEST(EvalMetrics, MomentsAreAcrossTheRollouts) {
  rl::RunConfig c = tiny_config("ring", "precise");
  c.env.randomize_network = false;
  eval::EvalOptions o;
  o.rollouts = 4;
  const eval::EvalResult r = eval::evaluate(c, c.env, nullptr, o);
  ASSERT_EQ(r.rollouts.size(), 4u);
  std::vector<double> v;
  std::set<uint64_t> seeds;
  for (const auto& rr : r.rollouts) v.push_back(rr.metric), seeds.insert(rr.seed);
  EXPECT_EQ(seeds.size(), 4u);
  const env::Moments m = eval::across_rollouts(v);
  EXPECT_DOUBLE_EQ(r.metric.mean, m.mean);
  EXPECT_DOUBLE_EQ(r.metric.std, m.std);
  EXPECT_GT(r.metric.std, 0.0);  // distinct seeds, distinct noise
}

TEST(EvalMetrics, StalledRolloutsAreThoseBelowHalfAMetrePerSecond) {
  std::vector<eval::RolloutResult> rs(4);
  rs[0].mean_speed_mps = 0.0, rs[1].mean_speed_mps = 0.49, rs[2].mean_speed_mps = 0.5;
  rs[3].mean_speed_mps = 4.0;
  EXPECT_EQ(eval::count_stalled(rs), 2);
  // An all-HV ring never stalls, and the count reaches eval.json and the sweep CSV.
  rl::RunConfig c = tiny_config("ring", "precise");
  c.env.randomize_network = false;
  eval::EvalOptions o;
  o.rollouts = 2;
  const eval::EvalResult r = eval::evaluate(c, c.env, nullptr, o);
  EXPECT_EQ(r.stalled, 0);
  EXPECT_EQ(eval::to_json(r).at("stalled").get<int>(), 0);
  eval::SweepRow row;
  row.setting.label = "L=260";
  row.setting.x = 260;
  row.policy = r, row.hv = r;
  row.policy.stalled = 3;
  const std::string csv = eval::sweep_csv({row});
  EXPECT_NE(csv.find("policy_stalled,hv_stalled,rollouts"), std::string::npos);
  EXPECT_NE(csv.find(",3,0,2\n"), std::string::npos) << csv;
}

TEST(EvalErrors, MissingRunOrCheckpoint) {
  EXPECT_THROW(
      {
        try {
          eval::load_run("/nonexistent/run");
        } catch (const std::runtime_error& e) {
          EXPECT_NE(std::string(e.what()).find("does not exist"), std::string::npos);
          throw;
        }
      },
      std::runtime_error);
  const fs::path d = fs::temp_directory_path() / ("mtc_eval_nockpt_" + std::to_string(::getpid()));
  fs::create_directories(d);
  EXPECT_THROW(eval::load_run(d.string()), std::runtime_error);  // no config.yaml
  fs::copy_file(fs::path(tiny_run()) / "config.yaml", d / "config.yaml");
  const rl::RunConfig c = eval::load_run(d.string());
  try {
    eval::load_policy(d.string(), c);
    ADD_FAILURE() << "no exception";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("checkpoint.pt"), std::string::npos);
  }
  fs::remove_all(d);
}

std::string recipes_in_tree() { return std::string(MTC_SOURCE_DIR) + "/configs/recipes"; }

rl::RunConfig fast_config(const std::string& env, const std::string& obs) {
  rl::RunConfig c = rl::load_run_config(env::default_config_path(env), env);
  rl::apply_profile(c.train, "fast");
  c.env.observation = obs;
  return c;
}

TEST(EvalRecipes, EveryRecipeFileLoads) {
  std::vector<fs::path> files;
  for (const auto& f : fs::directory_iterator(recipes_in_tree())) {
    if (f.path().extension() == ".yaml") files.push_back(f.path());
  }
  ASSERT_FALSE(files.empty());
  for (const fs::path& f : files) {
    const std::string stem = f.stem().string();
    const size_t dash = stem.rfind('-');
    ASSERT_NE(dash, std::string::npos) << f;
    const std::string env = stem.substr(0, dash), obs = stem.substr(dash + 1);
    rl::RunConfig c = fast_config(env, obs);
    std::vector<std::string> keys;
    EXPECT_NO_THROW(keys = eval::apply_recipe(c, f.string())) << f;
    EXPECT_FALSE(keys.empty()) << f;
    EXPECT_EQ(c.env.observation, obs) << f;
    EXPECT_EQ(c.train.profile, "fast") << f;  // the budget's profile stays
  }
}

TEST(EvalRecipes, TodaysDeviations) {
  // Ring precise and position: the reference's speed scale. Ring image: the paper's reward,
  // two frames 0.5 s apart, the small policy head (results/learning/README.md), the speedometer and
  // the standstill starts (results/speedometer/README.md). Precision stays fp32 (bf16 is emulated,
  // and far slower, on CPUs without AVX512: docs/training.md).
  for (const std::string obs : {"image", "precise", "position"}) {
    rl::RunConfig c = fast_config("ring", obs);
    eval::apply_recipe(c, eval::recipe_path("ring", obs, recipes_in_tree()));
    EXPECT_DOUBLE_EQ(c.env.reward_speed_weight, obs == "image" ? 1.0 : 0.2) << obs;
    EXPECT_EQ(c.train.precision, "fp32") << obs;
  }
  rl::RunConfig img = fast_config("ring", "image");
  eval::apply_recipe(img, eval::recipe_path("ring", "image", recipes_in_tree()));
  EXPECT_EQ(img.env.history_frames, 2);
  EXPECT_EQ(img.env.history_stride_steps, 5);
  EXPECT_EQ(img.train.policy_head_init, "small");
  // Distillation from the precise run on near-deterministic rollouts, best.pt by standstill
  // starts (results/ring_seeds/README.md).
  EXPECT_EQ(img.train.teacher_obs, "precise");
  EXPECT_EQ(img.train.critic_obs, "precise");
  EXPECT_DOUBLE_EQ(img.train.log_std_min, -20.0);
  EXPECT_DOUBLE_EQ(img.train.std_ceiling_final, 0.1);
  EXPECT_EQ(img.train.eval_envs, 4);
  EXPECT_DOUBLE_EQ(img.train.eval_standstill_share, 1.0);
  EXPECT_EQ(img.env.ring_length_range_m[0], 210);  // the student trains on the whole grid
  EXPECT_EQ(img.env.ring_length_range_m[1], 290);
  EXPECT_DOUBLE_EQ(img.env.speedometer_mps, 10.0);  // results/speedometer/README.md
  EXPECT_DOUBLE_EQ(img.train.standstill_start_share, 0.5);
  EXPECT_DOUBLE_EQ(img.train.standstill_start_s, 30.0);
  // Intersection, both observations: a speed cap held for one second, the batch kept at
  // 2400 samples.
  for (const std::string obs : {"image", "precise"}) {
    rl::RunConfig c = fast_config("intersection", obs);
    eval::apply_recipe(c, eval::recipe_path("intersection", obs, recipes_in_tree()));
    EXPECT_EQ(c.env.action_kind, "speed_cap") << obs;
    EXPECT_DOUBLE_EQ(c.env.action_range[0], 0.01) << obs;
    EXPECT_DOUBLE_EQ(c.env.action_range[1], 20.0) << obs;
    EXPECT_EQ(c.env.action_repeat, 10) << obs;
    EXPECT_EQ(c.train.episodes_per_batch, 60) << obs;
    EXPECT_EQ(env::decisions_per_episode(c.env) * c.train.episodes_per_batch, 2400) << obs;
  }
  // Merge, both observations: the mean-speed reward (backlog counted at 0) at 1/100 scale, best.pt
  // ranked by the worst inflow pair's speed with the backlog over all-HV's; precise with the
  // ego layout (the RV's position and its next merge).
  for (const std::string obs : {"image", "precise"}) {
    rl::RunConfig c = fast_config("merge", obs);
    eval::apply_recipe(c, eval::recipe_path("merge", obs, recipes_in_tree()));
    EXPECT_EQ(c.env.reward_kind, "mean_speed") << obs;
    EXPECT_DOUBLE_EQ(c.train.reward_scale, 0.01) << obs;
    EXPECT_EQ(c.train.select_by, "grid_min_gain") << obs;
    EXPECT_EQ(c.env.precise_layout, obs == "precise" ? "ego" : "paper") << obs;
    rl::check(c);
  }
  // Figure eight, both observations: the mean-speed reward, one decision per second, the
  // horizon bootstrap, gamma 0.99, the reward scale, the ego view as the precise state;
  // precise clones the yielding rule for 40 iterations, then PPO; pixels, with the ring's
  // history, distil from the precise run.
  for (const std::string obs : {"image", "precise"}) {
    rl::RunConfig c = fast_config("figure_eight", obs);
    eval::apply_recipe(c, eval::recipe_path("figure_eight", obs, recipes_in_tree()));
    EXPECT_EQ(c.env.reward_kind, "mean_speed") << obs;
    EXPECT_EQ(c.env.action_repeat, 10) << obs;
    EXPECT_TRUE(c.train.bootstrap_horizon) << obs;
    EXPECT_DOUBLE_EQ(c.train.gamma, 0.99) << obs;
    EXPECT_DOUBLE_EQ(c.train.reward_scale, 0.01) << obs;
    EXPECT_EQ(c.env.history_frames, obs == "image" ? 2 : 1) << obs;
    EXPECT_EQ(c.train.episodes_per_batch, obs == "image" ? 20 : 30) << obs;
    EXPECT_EQ(c.env.precise_layout, "ego") << obs;
    EXPECT_EQ(c.train.teacher_rule, obs == "image" ? "none" : "crossing_yield") << obs;
    EXPECT_EQ(c.train.teacher_iterations, obs == "image" ? 100 : 40) << obs;
    EXPECT_EQ(c.train.teacher_obs, obs == "image" ? "precise" : "none") << obs;
    EXPECT_EQ(c.train.select_by, obs == "image" ? "grid_min_gain" : "paper") << obs;
    EXPECT_EQ(c.env.radius_range_m[0], obs == "image" ? 18.0 : 20.0) << obs;
    // The student's view is wider than the paper's 21.25 m; best.pt by 6 episodes per radius.
    EXPECT_DOUBLE_EQ(c.env.camera_radius_m, obs == "image" ? 32.0 : 21.25) << obs;
    if (obs == "image") EXPECT_EQ(c.train.eval_envs, 6);
    rl::check(c);
  }
  // Bottleneck, both observations: the reward scale; pixels also with every state's initial
  // mean at a cap of 18.4 m/s and the minibatches in chunks of 64 (results/bottleneck).
  for (const std::string obs : {"image", "precise"}) {
    rl::RunConfig c = fast_config("bottleneck", obs);
    const std::vector<std::string> keys =
        eval::apply_recipe(c, eval::recipe_path("bottleneck", obs, recipes_in_tree()));
    const std::vector<std::string> image_keys = {"env", "train.reward_scale",
                                                 "train.policy_head_init", "train.policy_mean_init",
                                                 "train.micro_batch"};
    const std::vector<std::string> precise_keys = {"env", "train.reward_scale"};
    EXPECT_EQ(keys, obs == "image" ? image_keys : precise_keys) << obs;
    EXPECT_DOUBLE_EQ(c.train.reward_scale, 0.01) << obs;
    EXPECT_DOUBLE_EQ(c.train.policy_mean_init, obs == "image" ? 0.6 : 0.0) << obs;
    EXPECT_EQ(c.train.micro_batch, obs == "image" ? 64 : 0) << obs;
  }
}

// A recipe's train.teacher_obs: precise becomes, in each seed's image run, teacher_run = the
// precise run of that seed in reproduce's folder; the precise runs stay PPO, and a precise
// recipe cannot name a teacher.
TEST(EvalReproduce, TeacherObsNamesThePreciseRunOfTheSameSeed) {
  const fs::path d = fs::temp_directory_path() / ("mtc_teacher_obs_" + std::to_string(::getpid()));
  fs::create_directories(d);
  std::ofstream(d / "ring-image.yaml") << "env: ring\ntrain:\n  teacher_obs: precise\n";
  eval::ReproduceOptions o;
  o.recipes = d.string();
  o.out = (d / "out").string();
  const rl::RunConfig c = eval::reproduce_run_config(o, "ring", "image", 2);
  EXPECT_EQ(c.train.teacher_obs, "precise");
  EXPECT_EQ(fs::path(c.train.teacher_run), d / "out" / "runs" / "ring-precise-s2");
  EXPECT_EQ(eval::teacher_dir(o, "ring", 2), d / "out" / "runs" / "ring-precise-s2");
  EXPECT_TRUE(eval::reproduce_run_config(o, "ring", "precise", 2).train.teacher_run.empty());
  std::ofstream(d / "ring-precise.yaml") << "env: ring\ntrain:\n  teacher_obs: precise\n";
  EXPECT_THROW(eval::reproduce_run_config(o, "ring", "precise", 2), std::invalid_argument);
  fs::remove_all(d);
}

TEST(EvalRecipes, BadKeysFailWithFileAndLine) {
  const fs::path d = fs::temp_directory_path() / ("mtc_recipes_" + std::to_string(::getpid()));
  fs::create_directories(d);
  const fs::path f = d / "ring-image.yaml";
  auto expect_error = [&](const std::string& text, const std::string& needle) {
    std::ofstream(f) << text;
    rl::RunConfig c = fast_config("ring", "image");
    try {
      eval::apply_recipe(c, f.string());
      ADD_FAILURE() << "no error for: " << text;
    } catch (const io::ConfigError& e) {
      EXPECT_NE(std::string(e.what()).find(needle), std::string::npos) << e.what();
    }
  };
  expect_error("env: ring\nreward:\n  speed_wieght: 0.2  # typo\n", f.string() + ":3:");
  expect_error("env: ring\ntrain:\n  lr: 7  # out of range\n", f.string() + ":3:");
  expect_error("env: merge\n", "is for merge, not ring");
  expect_error("env: ring\ntrain:\n  iterations: 5\n", "'train.iterations' is set by");
  fs::remove_all(d);
}

TEST(EvalReproduce, RunConfigOrderProfileRecipeSet) {
  eval::ReproduceOptions o;
  o.recipes = recipes_in_tree();
  rl::RunConfig c = eval::reproduce_run_config(o, "ring", "image", 2);
  EXPECT_EQ(c.train.profile, "fast");
  EXPECT_DOUBLE_EQ(c.train.lr, 2e-4);  // the fast profile
  EXPECT_EQ(c.env.history_frames, 2);  // the recipe
  EXPECT_EQ(c.train.seed, 2);
  EXPECT_EQ(c.train.iterations, eval::quick_iterations("ring", "image"));
  // The ring/image recipe's measured length, shorter than the other ring observations'.
  EXPECT_EQ(eval::quick_iterations("ring", "image"), 12);
  EXPECT_EQ(eval::reproduce_run_config(o, "ring", "precise", 2).train.iterations,
            eval::quick_iterations("ring"));
  EXPECT_GT(eval::quick_iterations("ring"), 12);
  o.budget = "standard";  // quick's runs, three seeds of them
  EXPECT_EQ(eval::reproduce_run_config(o, "ring", "image", 0).train.iterations,
            eval::quick_iterations("ring", "image"));
  o.budget = "paper";
  c = eval::reproduce_run_config(o, "merge", "image", 0);
  EXPECT_EQ(c.train.profile, "paper");
  EXPECT_EQ(c.train.iterations, 200);
  EXPECT_DOUBLE_EQ(eval::reproduce_run_config(o, "ring", "precise", 0).env.reward_speed_weight,
                   0.2);                // recipes apply in every budget
  o.set = {"reward.speed_weight=0.5"};  // --set wins over the recipe
  c = eval::reproduce_run_config(o, "ring", "image", 0);
  EXPECT_DOUBLE_EQ(c.env.reward_speed_weight, 0.5);
  EXPECT_EQ(eval::budget_seeds("quick"), 1);
  EXPECT_EQ(eval::budget_seeds("standard"), 3);
  EXPECT_EQ(eval::budget_seeds("paper"), 3);
  EXPECT_TRUE(eval::budget_transfer("standard"));
  EXPECT_FALSE(eval::budget_transfer("quick"));
}

TEST(EvalSeeds, MeanAndStudentTInterval) {
  const eval::SeedStats s = eval::seed_stats({1.0, 2.0, 3.0});
  EXPECT_DOUBLE_EQ(s.mean, 2.0);
  ASSERT_TRUE(s.has_ci());
  EXPECT_NEAR(s.hi - s.mean, 4.303 * 1.0 / std::sqrt(3.0), 1e-9);  // t(0.975, 2) s / sqrt(n)
  EXPECT_NEAR(s.mean - s.lo, s.hi - s.mean, 1e-12);
  const eval::SeedStats one = eval::seed_stats({4.2});
  EXPECT_DOUBLE_EQ(one.mean, 4.2);
  EXPECT_FALSE(one.has_ci());
  EXPECT_DOUBLE_EQ(eval::student_t95(1), 12.706);
  EXPECT_DOUBLE_EQ(eval::student_t95(4), 2.776);
  EXPECT_DOUBLE_EQ(eval::student_t95(100), 1.960);
  EXPECT_EQ(eval::seed_run_name("ring", "image", 2), "ring-image-s2");
}

TEST(EvalSeeds, GoalNeedsTheMeanAndNoSeedBelowAllHv) {
  // The mean is above all-HV (3) but one seed is below it: the goal does not hold.
  EXPECT_FALSE(eval::goal_holds(eval::seed_stats({5.0, 6.0, 2.0}), 3.0, true, 3.0));
  EXPECT_TRUE(eval::goal_holds(eval::seed_stats({5.0, 6.0, 3.5}), 3.0, true, 3.0));
  // 98 % of precise (5.0): mean 4.9 meets it, every seed above all-HV.
  EXPECT_TRUE(eval::goal_holds(eval::seed_stats({4.8, 5.0}), 0.98 * 5.0, false, 3.0));
  EXPECT_FALSE(eval::goal_holds(eval::seed_stats({4.0, 5.0}), 0.98 * 5.0, false, 3.0));
  EXPECT_FALSE(eval::goal_holds(eval::seed_stats({}), 1.0, true, 0.0));
}

TEST(EvalSeeds, ProgressCsvByHeaderNameOldAndNew) {
  const fs::path d = fs::temp_directory_path() / ("mtc_progress_" + std::to_string(::getpid()));
  fs::create_directories(d);
  // Old files end at wall_s; new ones have sgd_steps, lr, grad_norm_max after it.
  std::ofstream(d / "old.csv") << "iteration,env_steps,eval_metric_mean,wall_s\n"
                                  "1,100,,1.0\n2,200,3.5,2.0\n3,300,,3.0\n4,400,4.5,4.0\n";
  std::ofstream(d / "new.csv")
      << "iteration,env_steps,episodes,eval_metric_mean,wall_s,sgd_steps,lr,grad_norm_max\n"
         "1,100,6,,1.0,5,0.0002,1.5\n2,200,6,2.5,2.0,10,0.0002,1.2\n4,400,6,5.5,4,20,0.0002,\n";
  const eval::ProgressCurve a = eval::read_eval_curve((d / "old.csv").string());
  const eval::ProgressCurve b = eval::read_eval_curve((d / "new.csv").string());
  ASSERT_EQ(a.metric.size(), 2u);
  EXPECT_DOUBLE_EQ(a.env_steps[1], 400.0);
  EXPECT_DOUBLE_EQ(a.metric[1], 4.5);
  ASSERT_EQ(b.metric.size(), 2u);
  const eval::BandCurve band = eval::band_over_seeds("image", {a, b});
  ASSERT_EQ(band.x.size(), 2u);
  EXPECT_DOUBLE_EQ(band.mean[0], 3.0);
  EXPECT_DOUBLE_EQ(band.lo[1], 4.5);
  EXPECT_DOUBLE_EQ(band.hi[1], 5.5);
  std::ofstream(d / "bad.csv") << "iteration,env_steps\n1,100\n";
  EXPECT_THROW(eval::read_eval_curve((d / "bad.csv").string()), std::runtime_error);
  fs::remove_all(d);
}

TEST(EvalReproduce, EvaluatesBestPtWhenTrainingKeptOne) {
  const fs::path d = fs::temp_directory_path() / ("mtc_eval_best_" + std::to_string(::getpid()));
  fs::create_directories(d);
  EXPECT_EQ(eval::policy_checkpoint(d), "checkpoint.pt");
  std::ofstream(d / "best.pt") << "x";
  EXPECT_EQ(eval::policy_checkpoint(d), "best.pt");
  fs::remove_all(d);
}

TEST(EvalDeterminism, SameRunSameFlagsSameNumbers) {
  const rl::RunConfig c = eval::load_run(tiny_run());
  const auto policy = eval::load_policy(tiny_run(), c);
  env::EnvConfig at = c.env;
  at.randomize_network = false;
  eval::EvalOptions o;
  o.rollouts = 3;
  const std::string a = eval::to_json(eval::evaluate(c, at, policy.get(), o)).dump();
  o.threads = 2;  // threads never change results
  const std::string b = eval::to_json(eval::evaluate(c, at, policy.get(), o)).dump();
  EXPECT_EQ(a, b);
  o.stochastic = true;
  const std::string s = eval::to_json(eval::evaluate(c, at, policy.get(), o)).dump();
  EXPECT_NE(a, s);
  // Recording a time-space diagram leaves the numbers alone.
  o.stochastic = false;
  o.record_time_space = o.record_final_frame = true;
  const eval::EvalResult rec = eval::evaluate(c, at, policy.get(), o);
  EXPECT_EQ(eval::to_json(rec).dump(), a);
  ASSERT_FALSE(rec.time_space.empty());
  EXPECT_NEAR(rec.time_space_road_m, at.ring_length_m, 0.5);  // + four 0.1 m junction lanes
  for (const auto& p : rec.time_space) {
    ASSERT_GE(p.position_m, 0.0f);
    ASSERT_LT(p.position_m, rec.time_space_road_m);
  }
  // Samples every 0.5 s through warm-up and horizon (30 s): 60 samples of 22 vehicles.
  EXPECT_EQ(rec.time_space.size(), 60u * 22u);
  ASSERT_TRUE(rec.final_frame.has_value());
  EXPECT_EQ(rec.final_frame->state.num_active, 22);
}

TEST(EvalEndToEnd, TrainOneIterationEvaluateAndSweep) {
  const rl::RunConfig c = eval::load_run(tiny_run());
  const auto policy = eval::load_policy(tiny_run(), c);
  EXPECT_EQ(eval::policy_info(*policy).iteration, 1);
  eval::EvalOptions o;
  o.rollouts = 2;
  const auto rows = eval::run_sweep(c, *policy, o);
  ASSERT_EQ(rows.size(), 7u);
  for (const auto& r : rows) {
    EXPECT_TRUE(std::isfinite(r.policy.metric.mean));
    EXPECT_GT(r.hv.metric.mean, 0.0);
    EXPECT_FALSE(r.policy.all_hv);
    EXPECT_TRUE(r.hv.all_hv);
  }
  // Denser ring, slower HVs.
  EXPECT_GT(rows.front().hv.metric.mean, rows.back().hv.metric.mean);
  const std::string csv = eval::sweep_csv(rows);
  EXPECT_EQ(std::count(csv.begin(), csv.end(), '\n'), 8);
  EXPECT_EQ(csv.rfind("env,observation,setting,x,density_veh_per_km", 0), 0u);
  std::string warning;
  const std::string png =
      eval::write_grid_figure(tiny_run(), "sweep_figure", "ring", {{"precise", rows}}, &warning);
  EXPECT_TRUE(fs::exists(fs::path(tiny_run()) / "sweep_figure.gp"));
  std::ifstream in(fs::path(tiny_run()) / "sweep_figure.csv");
  std::string header;
  std::getline(in, header);
  EXPECT_EQ(header, "x,all_HV_mean,all_HV_std,precise_mean,precise_std");
  if (std::system("command -v gnuplot >/dev/null 2>&1") == 0) {
    EXPECT_FALSE(png.empty()) << warning;
  }
}

// Trains r on `threads` threads into <temp>/<name>, emptied first: the folder and the
// weights' digest.
// One deterministic rollout of a run folder's policy at its config's own setting: the metric.
static double metric_at_setting(const fs::path& d, const rl::RunConfig& stored) {
  const auto policy = eval::load_policy(d.string(), stored);
  env::EnvConfig at = stored.env;
  at.randomize_network = false;
  eval::EvalOptions o;
  o.rollouts = 1;
  return eval::evaluate(stored, at, policy.get(), o).metric.mean;
}

// train.shared_trunk end to end: a pixel run trains, stores the switch, and its checkpoint
// loads into the same shared network for evaluation (another shape is refused by name).
TEST(EvalEndToEnd, SharedTrunkRunTrainsAndEvaluates) {
  rl::RunConfig c = tiny_config("ring", "image");
  c.train.shared_trunk = true;
  c.train.envs = 2;
  const fs::path d = train_in_temp(c, 1, "mtc_shared_trunk_" + std::to_string(::getpid())).first;
  const rl::RunConfig stored = eval::load_run(d.string());
  EXPECT_TRUE(stored.train.shared_trunk);
  EXPECT_GT(metric_at_setting(d, stored), 0.0);
  rl::RunConfig separate = stored;
  separate.train.shared_trunk = false;
  EXPECT_THROW(eval::load_policy(d.string(), separate), std::runtime_error);
  fs::remove_all(d);
}

// train.critic_obs: precise end to end: a pixel run whose value network sees the precise
// state trains (the same weights on one and two threads, other weights than the CNN
// critic's), stores the switch, and its checkpoint loads for evaluation into the same model
// only; the switch is refused where it cannot apply.
TEST(EvalEndToEnd, PreciseCriticRunTrainsAndEvaluates) {
  rl::RunConfig c = tiny_config("ring", "image");
  c.train.critic_obs = "precise";
  c.train.envs = 2;
  rl::check(c);
  const std::string stem = "mtc_precise_critic_" + std::to_string(::getpid());
  auto train = [&](const rl::RunConfig& r, int threads, const std::string& name) {
    return train_in_temp(r, threads, stem + name);
  };
  const auto [d, one] = train(c, 1, "a");
  EXPECT_EQ(one, train(c, 2, "b").second);
  rl::RunConfig cnn_critic = c;
  cnn_critic.train.critic_obs = "same";
  EXPECT_NE(one, train(cnn_critic, 1, "c").second);
  const rl::RunConfig stored = eval::load_run(d.string());
  EXPECT_EQ(stored.train.critic_obs, "precise");
  EXPECT_GT(metric_at_setting(d, stored), 0.0);
  EXPECT_THROW(eval::load_policy(d.string(), cnn_critic), std::runtime_error);
  for (const char* name : {"a", "b", "c"})
    fs::remove_all(fs::temp_directory_path() / (stem + name));
  rl::RunConfig precise_obs = c;
  precise_obs.env.observation = "precise";
  EXPECT_THROW(rl::check(precise_obs), std::invalid_argument);
  rl::RunConfig shared = c;
  shared.train.shared_trunk = true;
  EXPECT_THROW(rl::check(shared), std::invalid_argument);
}

// train.teacher_run is a text key: any one-line path, through --set and config.yaml alike;
// an empty value is PPO's empty default; a list is not a text.
TEST(TrainConfig, TeacherRunIsAOneLineText) {
  rl::RunConfig r = tiny_config("ring", "image");
  rl::apply_run_overrides(r, {"train.teacher_run=runs/teacher s0"});
  EXPECT_EQ(r.train.teacher_run, "runs/teacher s0");
  r.train.teacher_run = "runs/a: b #c";  // YAML's own characters, quoted by config.yaml
  const fs::path f = fs::temp_directory_path() / ("mtc_teacher_" + std::to_string(::getpid()));
  std::ofstream(f) << rl::to_yaml(r);
  EXPECT_EQ(rl::load_run_config(f.string(), "ring").train.teacher_run, r.train.teacher_run);
  rl::apply_run_overrides(r, {"train.teacher_run="});
  EXPECT_EQ(r.train.teacher_run, "");
  std::ofstream(f) << rl::to_yaml(r);
  EXPECT_EQ(rl::load_run_config(f.string(), "ring").train.teacher_run, "");
  // On the command line the text is taken as written (io::apply_key_value): YAML's own
  // characters need no quoting there, and a flow list is a (strange) folder name, not a list.
  rl::apply_run_overrides(r, {"train.teacher_run=runs/a: b #c"});
  EXPECT_EQ(r.train.teacher_run, "runs/a: b #c");
  rl::apply_run_overrides(r, {"train.teacher_run=[a, b]"});
  EXPECT_EQ(r.train.teacher_run, "[a, b]");
  // A file still holds YAML: a list there is no text.
  std::ofstream(f) << "env: ring\ntrain:\n  teacher_run: [a, b]\n";
  EXPECT_THROW(rl::load_run_config(f.string(), "ring"), io::ConfigError);
  fs::remove(f);
}

// train.teacher_run end to end: a pixel policy distilled from a precise run trains the same
// weights on one and two threads, its distillation loss (progress.csv's policy_loss, a sum
// of squares) falls from the first iteration to the second, the run stores its teacher, and
// a folder that is not a precise run of the environment is refused with its name; without
// best.pt (train.keep_best: false) the same weights and evaluations, the last checkpoint selected.
TEST(EvalEndToEnd, DistillationFromAPreciseTeacherTrains) {
  const std::string stem = "mtc_distill_" + std::to_string(::getpid());
  auto train = [&](const rl::RunConfig& r, int threads, const std::string& name) {
    return train_in_temp(r, threads, stem + name);
  };
  rl::RunConfig teacher = tiny_config("ring", "precise");
  teacher.train.iterations = 2;
  const fs::path tdir = train(teacher, 1, "t").first;
  rl::RunConfig c = tiny_config("ring", "image");
  c.train.teacher_run = tdir.string();
  c.train.iterations = 2;
  c.train.envs = 2;
  c.train.episodes_per_batch = 2;
  c.train.minibatch = 128;
  c.train.eval_every = 0;
  // Every initial mean at 0.6, where the barely trained teacher's are near 0: a loss to lose.
  c.train.policy_head_init = "small";
  c.train.policy_mean_init = 0.6;
  rl::check(c);
  const auto [d, one] = train(c, 1, "a");
  EXPECT_EQ(one, train(c, 2, "b").second);
  auto split_csv = [](const std::string& row) {
    std::vector<std::string> cells;
    std::stringstream in(row);
    for (std::string cell; std::getline(in, cell, ',');) cells.push_back(cell);
    return cells;
  };
  std::ifstream progress(d / "progress.csv");
  std::string line;
  std::getline(progress, line);
  const auto header = split_csv(line);
  const auto col = std::find(header.begin(), header.end(), "policy_loss") - header.begin();
  std::vector<double> loss;
  while (std::getline(progress, line)) loss.push_back(std::stod(split_csv(line).at(col)));
  ASSERT_EQ(loss.size(), 2u);
  EXPECT_GT(loss[0], 0.0);
  EXPECT_LT(loss[1], loss[0]);
  EXPECT_EQ(eval::load_run(d.string()).train.teacher_run, tdir.string());
  rl::RunConfig image_teacher = c;
  image_teacher.train.teacher_run = d.string();  // an image run
  EXPECT_THROW(train(image_teacher, 1, "c"), std::invalid_argument);
  rl::RunConfig no_run = c;
  no_run.train.teacher_run = (fs::temp_directory_path() / (stem + "none")).string();
  try {
    train(no_run, 1, "c");
    ADD_FAILURE() << "a missing teacher was accepted";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find(stem + "none"), std::string::npos) << e.what();
  }
  rl::RunConfig precise_student = teacher;
  precise_student.train.teacher_run = tdir.string();
  EXPECT_THROW(rl::check(precise_student), std::invalid_argument);
  // train.keep_best: false trains the same weights with the same evaluations logged, and
  // leaves no best.pt, so the run's selected policy is its last checkpoint.
  rl::RunConfig evaluated = c;
  evaluated.train.eval_every = 1;
  evaluated.train.eval_envs = 1;
  const auto [with_best, best_digest] = train(evaluated, 1, "e");
  evaluated.train.keep_best = false;
  const auto [without_best, last_digest] = train(evaluated, 1, "f");
  EXPECT_EQ(best_digest, last_digest);
  EXPECT_TRUE(fs::exists(with_best / "best.pt"));
  EXPECT_FALSE(fs::exists(without_best / "best.pt"));
  EXPECT_EQ(eval::policy_checkpoint(without_best), "checkpoint.pt");
  std::ifstream a(with_best / "progress.csv"), b(without_best / "progress.csv");
  std::string ra, rb;
  std::getline(a, ra), std::getline(b, rb);
  while (std::getline(a, ra) && std::getline(b, rb)) {
    const auto ca = split_csv(ra), cb = split_csv(rb);
    const auto e = std::find(header.begin(), header.end(), "eval_metric_mean") - header.begin();
    EXPECT_FALSE(ca.at(e).empty());
    EXPECT_EQ(ca.at(e), cb.at(e));
  }
  {  // teacher_clip_means: mean targets at the action's bounds where the teacher's lie beyond
    env::VecEnv vec(teacher.env, 1, 0, 1);
    const int64_t dim = vec.vector_dim(), slots = vec.num_slots();
    rl::SampleBatch batch;
    batch.resize(1, 3, 0, dim, slots);
    std::fill(batch.vectors.begin(), batch.vectors.end(), 0.5f);
    std::vector<float> labels[2];
    for (const bool clip : {false, true}) {
      rl::RunConfig student = c;
      student.train.teacher_clip_means = clip;
      rl::Teacher t(tdir.string(), student, dim, slots);
      for (auto& p : t.model()->named_parameters()) {
        torch::NoGradGuard no_grad;
        if (p.key() == "pi.head.bias") p.value().narrow(0, 0, slots).fill_(5.0);  // the means
      }
      t.label(batch);
      labels[clip] = batch.teacher_dist;
    }
    for (int64_t k = 0; k < 3 * slots; ++k) {
      const int64_t at = (k / slots) * 2 * slots + k % slots;
      EXPECT_GT(labels[0][at], 2.0f);
      EXPECT_EQ(labels[1][at], 1.0f);
      EXPECT_EQ(labels[0][at + slots], labels[1][at + slots]);  // the log-stds as they are
    }
  }
  rl::RunConfig unresolved = c;  // a recipe's teacher_obs, which only reproduce resolves
  unresolved.train.teacher_run.clear();
  unresolved.train.teacher_obs = "precise";
  try {
    train(unresolved, 1, "c");
    ADD_FAILURE() << "train.teacher_obs without train.teacher_run was accepted";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("train.teacher_run"), std::string::npos) << e.what();
  }
  for (const char* name : {"t", "a", "b", "c", "e", "f"})
    fs::remove_all(fs::temp_directory_path() / (stem + name));
}

// The bottleneck's bars start at 1000 veh/h unless one would be hidden below it.
TEST(EvalFigures, BottleneckAxisStartsAtZeroWhenABarIsBelow1000) {
  const fs::path dir = fs::temp_directory_path() / ("mtc_bn_fig_" + std::to_string(getpid()));
  fs::create_directories(dir);
  auto curve = [](const std::string& name, double a, double b) {
    return eval::GridCurve{name, {"F=2300", "F=2500"}, {2300, 2500}, {{a, 10.0}, {b, 10.0}}};
  };
  auto script = [&](double image_vph) {
    std::string warning;
    eval::write_grid_figure(dir.string(), "bn", "bottleneck",
                            {curve("all-HV", 1680, 1690), curve("image", image_vph, 1450)},
                            &warning);
    std::ifstream in(dir / "bn.gp");
    return std::string(std::istreambuf_iterator<char>(in), {});
  };
  const std::string high = script(1500), low = script(530);
  EXPECT_NE(high.find("set yrange [1000:*]"), std::string::npos) << high;
  EXPECT_NE(high.find("(y axis from 1000)"), std::string::npos);
  EXPECT_NE(low.find("set yrange [0:*]"), std::string::npos) << low;
  EXPECT_EQ(low.find("(y axis from 1000)"), std::string::npos);
  fs::remove_all(dir);
}

}  // namespace
}  // namespace mtc

namespace mtc {
namespace {

// All-HV under the eval protocol is the baseline: no RV is left in a slot (a ring RV that
// stayed flagged as an RV used to be held at its speed by the zero action and jam the ring).
TEST(EvalMetrics, AllHvRingMatchesTheBaseline) {
  rl::RunConfig c = rl::load_run_config(std::string(MTC_SOURCE_DIR) + "/configs/ring.yaml", "ring");
  c.env.randomize_network = false;
  c.env.ring_length_m = 260;
  eval::EvalOptions o;
  o.rollouts = 3;
  const eval::EvalResult r = eval::evaluate(c, c.env, nullptr, o);
  env::BaselineSetting s{"L=260", 0, {}};
  s.overrides.ring_length_m = 260;
  s.overrides.all_hv = true;
  const env::BaselineRow b = env::run_baseline(env::default_config("ring"), "eval", s, 3, 0);
  EXPECT_NEAR(r.metric.mean, b.metric.mean, 0.2);
  for (const auto& rr : r.rollouts) EXPECT_GT(rr.metric, 2.5);
}

}  // namespace
}  // namespace mtc
