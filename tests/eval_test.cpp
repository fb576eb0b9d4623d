// The evaluation protocol: metric windows, std across rollouts, densities, determinism,
// and a tiny train -> eval -> sweep run end to end.
#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <set>

#include "eval/evaluator.h"
#include "eval/figures.h"
#include "eval/protocol.h"
#include "eval/reproduce.h"
#include "eval/results.h"
#include "rl/trainer.h"

namespace mtc {
namespace {
namespace fs = std::filesystem;

rl::RunConfig tiny_config(const std::string& env, const std::string& obs) {
  rl::RunConfig c =
      rl::load_run_config(std::string(MTC_SOURCE_DIR) + "/configs/" + env + ".yaml", env);
  rl::apply_profile(c.train, "fast");
  c.env.observation = obs;
  c.train.iterations = 1;
  c.env.warmup_steps = 100;
  c.env.horizon_steps = 200;
  return c;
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
  eval::SweepRow row{{"L=260", 260, {}}, r, r};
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

TEST(EvalReproduce, RecipeOverridesApplyWhereTheyShould) {
  auto has = [](const std::vector<std::string>& v, const std::string& x) {
    return std::find(v.begin(), v.end(), x) != v.end();
  };
  const auto ring_precise = eval::recipe_overrides("ring", "precise", "quick");
  EXPECT_TRUE(has(ring_precise, "reward.speed_weight=0.2"));
  EXPECT_FALSE(has(ring_precise, "train.precision=bf16"));  // bf16 is for the CNN only
  EXPECT_TRUE(has(eval::recipe_overrides("merge", "image", "quick"), "train.precision=bf16"));
  EXPECT_TRUE(eval::recipe_overrides("merge", "image", "paper").empty());
  // Every override is a valid key of the run schema (a typo would throw here).
  rl::RunConfig c = rl::load_run_config(env::default_config_path("ring"), "ring");
  EXPECT_NO_THROW(rl::apply_run_overrides(c, eval::recipe_overrides("ring", "image", "quick")));
  EXPECT_DOUBLE_EQ(c.env.reward_speed_weight, 0.2);
  EXPECT_EQ(c.train.precision, "bf16");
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
  const env::BaselineRow b = env::run_baseline("ring", "eval", s, 3, 0);
  EXPECT_NEAR(r.metric.mean, b.metric.mean, 0.2);
  for (const auto& rr : r.rollouts) EXPECT_GT(rr.metric, 2.5);
}

}  // namespace
}  // namespace mtc
