#include "rl/trainer.h"

#include <fmt/format.h>
#include <signal.h>
#include <torch/torch.h>
#include <unistd.h>

#include <chrono>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <memory>
#include <nlohmann/json.hpp>
#include <sstream>

#include "env/vec_env.h"
#include "io/machine.h"
#include "io/output_dir.h"
#include "io/tfrecord.h"
#include "rl/checkpoint.h"
#include "rl/networks.h"
#include "rl/ppo.h"
#include "rl/rollout.h"

namespace mtc::rl {
namespace fs = std::filesystem;

const char* progress_csv_header() {
  return "iteration,env_steps,episodes,episode_reward_mean,paper_metric_mean,kl,kl_coeff,entropy,"
         "policy_loss,vf_loss,total_loss,eval_metric_mean,rollout_s,update_s,samples_per_s,wall_"
         "s,sgd_steps,lr,grad_norm_max\n";
}

namespace {

std::string csv_row(const IterationLog& l) {
  const std::string eval = std::isnan(l.eval_metric) ? "" : fmt::format("{:.6g}", l.eval_metric);
  return fmt::format(
      "{},{},{},{:.6g},{:.6g},{:.6g},{:.6g},{:.6g},{:.6g},{:.6g},{:.6g},{},{:.3f},{:.3f},"
      "{:.1f},{:.1f},{},{:.6g},{:.6g}\n",
      l.iteration, l.env_steps, l.episodes, l.reward_mean, l.metric_mean, l.kl, l.kl_coeff,
      l.entropy, l.policy_loss, l.vf_loss, l.total_loss, eval, l.rollout_s, l.update_s,
      l.samples_per_s, l.wall_s, l.sgd_steps, l.lr, l.grad_norm);
}

// Keeps the header and the rows of iterations <= last (a killed run may have logged an
// iteration whose checkpoint never landed; it is redone on resume).
void truncate_progress(const std::string& path, int64_t last) {
  std::ifstream in(path);
  std::string line, kept;
  bool header = true;
  while (std::getline(in, line)) {
    if (header || std::atoll(line.c_str()) <= last) kept += line + "\n";
    header = false;
  }
  if (kept.empty()) kept = progress_csv_header();
  io::write_file_atomic(path, kept);
}

std::string duration(double s) {
  if (!std::isfinite(s) || s < 0) return "--";
  const auto t = static_cast<int64_t>(s);
  if (t >= 3600) return fmt::format("{}h{:02}m", t / 3600, t / 60 % 60);
  return fmt::format("{}m{:02}s", t / 60, t % 60);
}

void print_progress(const IterationLog& l, int64_t total, double eta_s, bool tty) {
  const int width = 24;
  const int filled = static_cast<int>(width * l.iteration / std::max<int64_t>(total, 1));
  const std::string bar = std::string(filled, '=') + std::string(width - filled, ' ');
  const std::string eval =
      std::isnan(l.eval_metric) ? "" : fmt::format(" eval {:.4g}", l.eval_metric);
  const std::string text = fmt::format(
      "it {}/{} {:.0f} samples/s reward {:.4g} metric {:.4g}{} kl {:.3g} ETA {}", l.iteration,
      total, l.samples_per_s, l.reward_mean, l.metric_mean, eval, l.kl, duration(eta_s));
  if (tty) {
    fmt::print(stderr, "\r\033[K[{}] {}", bar, text);
  } else {
    fmt::print(stderr, "train: {}\n", text);
  }
}

}  // namespace

TrainResult train(RunConfig cfg, const TrainOptions& opt) {
  if (opt.out.empty()) throw std::invalid_argument("train needs an output folder (--out)");
  const std::string config_path = opt.out + "/config.yaml";
  const std::string ckpt_path = opt.out + "/checkpoint.pt";
  const std::string progress_path = opt.out + "/progress.csv";
  if (opt.resume) {
    if (!fs::exists(config_path)) {
      throw std::runtime_error("cannot resume: '" + opt.out +
                               "' has no config.yaml (not a run folder)");
    }
    const int iterations = cfg.train.iterations;
    cfg = load_run_config(config_path);
    cfg.train.iterations = std::max(cfg.train.iterations, iterations);
  } else if (fs::exists(ckpt_path)) {
    throw std::runtime_error(
        "'" + opt.out +
        "' already holds a run: pass --resume to continue it, or choose another --out");
  }
  check(cfg);
  if (cfg.train.engine != "native") {
    if (!opt.engine_factory) {
      throw std::invalid_argument("this run trains on the " + cfg.train.engine +
                                  " engine: pass --engine " + cfg.train.engine);
    }
    if (cfg.train.envs != 1 || cfg.train.eval_every != 0) {
      throw std::invalid_argument(
          "training on the " + cfg.train.engine +
          " engine runs one simulation per process: use --envs 1 --set train.eval_every=0 "
          "(have " +
          std::to_string(cfg.train.envs) + " envs, eval_every " +
          std::to_string(cfg.train.eval_every) + ")");
    }
  }
  const std::string git_rev = io::git_revision();  // of the code that starts the run
  cfg.train.sgd_shards = resolved_shards(cfg);  // saved resolved: the run does not depend on "auto"
  io::ensure_writable_dir(opt.out);
  io::write_file_atomic(config_path, to_yaml(cfg));

  // libtorch itself runs single-threaded; parallelism comes from the env threads and the
  // PPO shards, whose results do not depend on the thread count.
  at::set_num_threads(1);
  env::VecEnv vec(cfg.env, cfg.train.envs, static_cast<uint64_t>(cfg.train.seed), opt.threads);
  if (cfg.train.engine != "native") vec.set_engine(0, opt.engine_factory());  // before any reset
  const NetSpec spec =
      net_spec(cfg, vec.image_observation() ? vec.image_bytes() : 0, vec.vector_dim());
  Ppo ppo(make_actor_critic(spec, vec.num_slots(), static_cast<uint64_t>(cfg.train.seed)),
          cfg.train, opt.threads);
  Rollout rollout(vec, ppo.model(), cfg.env.action_range[0], cfg.env.action_range[1],
                  static_cast<uint64_t>(cfg.train.seed));
  rollout.set_bootstrap_horizon(cfg.train.bootstrap_horizon);

  // Deterministic evaluation on the environment's evaluation setting, seeds apart from
  // training's.
  env::EnvConfig eval_env = cfg.env;
  eval_env.randomize_network = false;
  std::unique_ptr<env::VecEnv> eval_vec;
  std::unique_ptr<Rollout> eval_rollout;
  if (cfg.train.eval_every > 0) {
    eval_vec =
        std::make_unique<env::VecEnv>(eval_env, cfg.train.eval_envs,
                                      static_cast<uint64_t>(cfg.train.seed) + 1000003, opt.threads);
    eval_rollout =
        std::make_unique<Rollout>(*eval_vec, ppo.model(), cfg.env.action_range[0],
                                  cfg.env.action_range[1], static_cast<uint64_t>(cfg.train.seed));
  }
  SampleBatch eval_batch;

  CheckpointMeta meta;
  if (opt.resume && fs::exists(ckpt_path)) {
    meta = load_checkpoint(ckpt_path, ppo);
    truncate_progress(progress_path, meta.iteration);
  } else {
    io::write_file_atomic(progress_path, progress_csv_header());
  }
  const auto now_s = [] {
    return std::chrono::duration<double>(std::chrono::system_clock::now().time_since_epoch())
        .count();
  };
  io::EventWriter events(opt.out, now_s());
  std::ofstream progress(progress_path, std::ios::app);

  const std::string metric_name = vec.env(0).scenario().paper_metric;
  const int64_t steps = steps_per_env(cfg);
  const int64_t episodes_per_env =
      std::max<int64_t>(1, steps / env::decisions_per_episode(cfg.env));
  const bool tty = isatty(fileno(stderr));
  // Test hook: SIGKILL this process half-way through iteration N (after its rollout), to
  // check that a resumed run ends with the weights of an uninterrupted one.
  const char* kill_at = std::getenv("MTC_TEST_KILL_AT_ITERATION");
  SampleBatch batch;
  RolloutStats rstats;
  TrainResult result;
  double best_eval = -INFINITY;
  if (fs::exists(opt.out + "/best.json")) {
    best_eval = nlohmann::json::parse(std::ifstream(opt.out + "/best.json"))
                    .value("eval_metric_mean", -INFINITY);
  }
  double session_s = 0.0;
  int64_t session_iters = 0;
  for (int64_t it = meta.iteration; it < cfg.train.iterations; ++it) {
    const auto t0 = std::chrono::steady_clock::now();
    rollout.collect(steps, static_cast<uint64_t>(it), it * episodes_per_env, false, batch, rstats);
    if (kill_at && std::atoll(kill_at) == it + 1) ::kill(::getpid(), SIGKILL);
    const auto t1 = std::chrono::steady_clock::now();
    ppo.compute_advantages(batch);
    const double lr = scheduled_lr(cfg.train, it);
    ppo.set_lr(lr);
    const PpoStats ps = ppo.update(batch, static_cast<uint64_t>(it));
    const auto t2 = std::chrono::steady_clock::now();

    IterationLog l;
    l.iteration = it + 1;
    meta.env_steps += rstats.env_steps;
    l.env_steps = meta.env_steps;
    l.episodes = static_cast<int64_t>(rstats.episodes.size());
    double rsum = 0.0, msum = 0.0;
    for (const auto& e : rstats.episodes) {
      rsum += e.episode_return;
      msum += e.metrics.paper_value(metric_name);
    }
    l.reward_mean = l.episodes ? rsum / static_cast<double>(l.episodes) : NAN;
    l.metric_mean = l.episodes ? msum / static_cast<double>(l.episodes) : NAN;
    l.kl = ps.kl, l.kl_coeff = ps.kl_coeff, l.entropy = ps.entropy;
    l.policy_loss = ps.policy_loss, l.vf_loss = ps.vf_loss, l.total_loss = ps.total_loss;
    l.sgd_steps = ps.steps, l.lr = lr, l.grad_norm = ps.grad_norm_max;
    if (eval_rollout && (it + 1) % cfg.train.eval_every == 0) {
      RolloutStats es;
      eval_rollout->collect(env::decisions_per_episode(cfg.env), 0, 0, true, eval_batch, es);
      double sum = 0.0;
      for (const auto& e : es.episodes) sum += e.metrics.paper_value(metric_name);
      l.eval_metric = es.episodes.empty() ? NAN : sum / static_cast<double>(es.episodes.size());
    }
    l.rollout_s = std::chrono::duration<double>(t1 - t0).count();
    l.update_s = std::chrono::duration<double>(t2 - t1).count();
    const double iter_s = l.rollout_s + l.update_s;
    l.samples_per_s = static_cast<double>(rstats.env_steps) / iter_s;
    meta.wall_s += iter_s;
    l.wall_s = meta.wall_s;
    meta.iteration = it + 1;

    // Log first, then checkpoint: a kill between the two redoes this iteration on resume
    // and truncate_progress drops its row.
    progress << csv_row(l) << std::flush;
    events.add_scalars(l.iteration, now_s(),
                       {{"episode_reward_mean", static_cast<float>(l.reward_mean)},
                        {"paper_metric_mean", static_cast<float>(l.metric_mean)},
                        {"kl", static_cast<float>(l.kl)},
                        {"kl_coeff", static_cast<float>(l.kl_coeff)},
                        {"entropy", static_cast<float>(l.entropy)},
                        {"policy_loss", static_cast<float>(l.policy_loss)},
                        {"vf_loss", static_cast<float>(l.vf_loss)},
                        {"total_loss", static_cast<float>(l.total_loss)},
                        {"samples_per_s", static_cast<float>(l.samples_per_s)}});
    if (!std::isnan(l.eval_metric)) {
      events.add_scalars(l.iteration, now_s(),
                         {{"eval_metric_mean", static_cast<float>(l.eval_metric)}});
    }
    events.flush();
    save_checkpoint(ckpt_path, ppo, meta);
    // best.pt: the checkpoint with the highest deterministic evaluation so far (its
    // iteration is in best.json), for evaluations that want the selected policy.
    if (!std::isnan(l.eval_metric) && !(l.eval_metric <= best_eval)) {
      best_eval = l.eval_metric;
      fs::copy_file(ckpt_path, opt.out + "/best.pt.tmp", fs::copy_options::overwrite_existing);
      fs::rename(opt.out + "/best.pt.tmp", opt.out + "/best.pt");
      io::write_file_atomic(opt.out + "/best.json",
                            nlohmann::json{{"iteration", l.iteration},
                                           {"eval_metric_mean", l.eval_metric},
                                           {"paper_metric", metric_name}}
                                    .dump(2) +
                                "\n");
    }

    session_s += iter_s;
    ++session_iters;
    const double eta = session_s / static_cast<double>(session_iters) *
                       static_cast<double>(cfg.train.iterations - l.iteration);
    if (opt.progress) print_progress(l, cfg.train.iterations, eta, tty);
    result.last = l;
  }
  if (opt.progress && tty) fmt::print(stderr, "\n");
  result.iterations = meta.iteration;
  result.weights_digest = weights_digest(ppo.model());
  nlohmann::json summary = {{"env", cfg.env.env},
                            {"observation", cfg.env.observation},
                            {"model", spec.model},
                            {"profile", cfg.train.profile},
                            {"seed", cfg.train.seed},
                            {"iterations", meta.iteration},
                            {"env_steps", meta.env_steps},
                            {"train_seconds", meta.wall_s},
                            {"paper_metric", metric_name},
                            {"last_paper_metric_mean", result.last.metric_mean},
                            {"last_episode_reward_mean", result.last.reward_mean},
                            {"weights_digest", result.weights_digest},
                            {"threads", opt.threads},
                            {"engine", cfg.train.engine},
                            {"git_rev", git_rev},
                            {"machine", io::machine_name()},
                            {"finished_utc", io::utc_timestamp()}};
  io::write_file_atomic(opt.out + "/summary.json", summary.dump(2) + "\n");
  return result;
}

}  // namespace mtc::rl
