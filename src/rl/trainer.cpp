#include "rl/trainer.h"

#include <fmt/format.h>
#include <torch/torch.h>
#include <unistd.h>

#include <chrono>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <memory>
#include <nlohmann/json.hpp>
#include <sstream>

#include "env/vec_env.h"
#include "io/atomic_file.h"
#include "io/config.h"
#include "io/machine.h"
#include "io/output_dir.h"
#include "io/run_lock.h"
#include "io/tfrecord.h"
#include "rl/batch_gather.h"
#include "rl/checkpoint.h"
#include "rl/evaluation.h"
#include "rl/networks.h"
#include "rl/ppo.h"
#include "rl/rollout.h"
#include "rl/run_folder.h"
#include "rl/teacher.h"
#include "rl/train_log.h"

namespace mtc::rl {
namespace fs = std::filesystem;

namespace {

void check_engine(const RunConfig& cfg, const TrainOptions& opt) {
  if (cfg.train.engine == "native") return;
  if (!opt.engine_factory) {
    throw std::invalid_argument("this run trains on the " + cfg.train.engine +
                                " engine: pass --engine " + cfg.train.engine);
  }
  if (cfg.train.envs != 1 || cfg.train.eval_every != 0) {
    throw std::invalid_argument(
        "training on the " + cfg.train.engine +
        " engine runs one simulation per process: use --envs 1 --set train.eval_every=0 (have " +
        std::to_string(cfg.train.envs) + " envs, eval_every " +
        std::to_string(cfg.train.eval_every) + ")");
  }
}

}  // namespace

namespace {

// Everything one session of a run holds.
struct Session {
  const RunConfig& cfg;
  const TrainOptions& opt;
  const RunFiles& files;
  env::VecEnv& vec;
  Ppo& ppo;
  Rollout& rollout;
  TrainingEvaluation& eval;
  const CheckpointHeader& identity;
  std::string metric;  // the paper's, for progress.csv
  std::string select;  // what the evaluations and best.pt rank by
  CheckpointMeta meta;
  ProcessGroup* group = nullptr;           // null: one process
  DistillationTeacher* teacher = nullptr;  // distillation's (train.teacher_*); null: PPO
  SampleBatch mine;                        // with a group: this rank's slice of the rollout
  bool lead() const { return !group || group->rank() == 0; }
};

// Distillation labels the batch while it lasts (train.teacher_iterations: the first N
// iterations, 0: all); from the first PPO iteration on the batch carries no labels and the
// KL coefficient starts again at kl_coeff (distillation adapted it to KLs PPO never saw).
// Returns whether this iteration distils.
bool label_or_ppo(Session& s, int64_t it, SampleBatch& batch) {
  const int64_t n = s.cfg.train.teacher_iterations;
  if (s.teacher && (n == 0 || it < n)) {
    s.teacher->label(batch);
    return true;
  }
  batch.teacher_dist.clear();
  if (s.teacher && it == n) s.ppo.kl().set_coeff(s.cfg.train.kl_coeff);
  return false;
}

IterationLog run_iteration(Session& s, int64_t it, SampleBatch& batch, RolloutStats& rstats) {
  const int64_t steps = steps_per_env(s.cfg);
  const int64_t episodes_per_env =
      std::max<int64_t>(1, steps / env::decisions_per_episode(s.cfg.env));
  // The same ceiling for this iteration's rollouts and update, so that PPO's ratio compares
  // policies under one ceiling (it changes between iterations, never inside one).
  s.ppo.set_log_std_max(log_std_ceiling(s.cfg.train, it));
  const auto t0 = std::chrono::steady_clock::now();
  s.rollout.collect(steps, static_cast<uint64_t>(it), it * episodes_per_env, false,
                    s.group ? s.mine : batch, rstats);
  if (s.opt.after_rollout) s.opt.after_rollout(it + 1);
  std::vector<EpisodeResult> episodes;
  for (size_t i = 0; i < rstats.episodes.size(); ++i) {
    const env::FinishedEpisode& e = rstats.episodes[i];
    episodes.push_back(
        {rstats.finished_step[i], e.env, e.episode_return, e.metrics.paper_value(s.metric)});
  }
  if (s.group) {
    gather_batch(*s.group, s.cfg.train.envs, s.mine, batch);
    episodes = gather_episodes(*s.group, episodes);
  }
  const bool distils = label_or_ppo(s, it, batch);
  const auto t1 = std::chrono::steady_clock::now();
  s.ppo.compute_advantages(batch);
  const double lr = distils && s.cfg.train.teacher_lr > 0.0 ? s.cfg.train.teacher_lr
                                                            : scheduled_lr(s.cfg.train, it);
  s.ppo.set_lr(lr);
  const PpoStats ps = s.ppo.update(batch, static_cast<uint64_t>(it));
  const auto t2 = std::chrono::steady_clock::now();

  IterationLog l;
  l.iteration = it + 1;
  const int64_t env_steps = steps * s.cfg.train.envs;  // all ranks'
  s.meta.env_steps += env_steps;
  l.env_steps = s.meta.env_steps;
  l.episodes = static_cast<int64_t>(episodes.size());
  double rsum = 0.0, msum = 0.0;
  for (const auto& e : episodes) {
    rsum += e.episode_return;
    msum += e.paper_metric;
  }
  l.reward_mean = l.episodes ? rsum / static_cast<double>(l.episodes) : NAN;
  l.metric_mean = l.episodes ? msum / static_cast<double>(l.episodes) : NAN;
  l.kl = ps.kl, l.kl_coeff = ps.kl_coeff, l.entropy = ps.entropy;
  l.policy_loss = ps.policy_loss, l.vf_loss = ps.vf_loss, l.total_loss = ps.total_loss;
  l.sgd_steps = ps.steps, l.lr = lr, l.grad_norm = ps.grad_norm_max;
  if (s.eval.enabled() && (it + 1) % s.cfg.train.eval_every == 0) {
    l.eval_metric = s.eval.run(s.cfg, s.select);
  }
  l.rollout_s = std::chrono::duration<double>(t1 - t0).count();
  l.update_s = std::chrono::duration<double>(t2 - t1).count();
  const double iter_s = l.rollout_s + l.update_s;
  l.samples_per_s = static_cast<double>(env_steps) / iter_s;
  s.meta.wall_s += iter_s;
  l.wall_s = s.meta.wall_s;
  s.meta.iteration = it + 1;
  return l;
}

// Log first, then checkpoint, then best.pt and best.json: a kill before checkpoint.pt lands
// redoes the iteration on resume (keep_progress_rows drops its row); a kill after it is
// repaired by reconcile_best, as checkpoint.pt then is the best iteration itself.
void save_iteration(Session& s, const IterationLog& l, TrainLog& log) {
  const bool improved =
      s.cfg.train.keep_best && !std::isnan(l.eval_metric) && !(l.eval_metric <= s.meta.best_eval);
  if (improved) s.meta.best_eval = l.eval_metric, s.meta.best_iteration = l.iteration;
  log.record(l);
  const std::string bytes = save_checkpoint(s.files.ckpt, s.ppo, s.meta, s.identity);
  // best.pt: the checkpoint with the highest deterministic evaluation so far, for
  // evaluations that want the selected policy (its iteration is in best.json too).
  if (improved) save_best(s.files, bytes, l.iteration, l.eval_metric, s.select);
  if (s.cfg.train.keep_eval_checkpoints && !std::isnan(l.eval_metric)) {
    save_kept_checkpoint(s.files, bytes, l.iteration);
  }
}

int64_t parameter_count(ActorCritic& model) {
  int64_t n = 0;
  for (const auto& p : model->parameters()) n += p.numel();
  return n;
}

TrainResult run_session(Session& s, const std::string& git_rev, const std::string& model) {
  TrainLog log(s.files.dir, s.files.progress, s.lead(), s.opt.progress && s.lead());
  const uint64_t bytes_before = s.group ? s.group->bytes_out() : 0;
  SampleBatch batch;
  RolloutStats rstats;
  TrainResult result;
  double session_s = 0.0;
  int64_t session_iters = 0;
  for (int64_t it = s.meta.iteration; it < s.cfg.train.iterations; ++it) {
    const IterationLog l = run_iteration(s, it, batch, rstats);
    if (s.lead()) save_iteration(s, l, log);
    session_s += l.rollout_s + l.update_s;
    ++session_iters;
    const double eta = session_s / static_cast<double>(session_iters) *
                       static_cast<double>(s.cfg.train.iterations - l.iteration);
    log.show(l, s.cfg.train.iterations, eta);
    result.last = l;
  }
  log.end();
  result.iterations = s.meta.iteration;
  result.weights_digest = weights_digest(s.ppo.model());
  int world = 1;
  double received_per_iteration = 0.0;  // bytes rank 0's collectives delivered (own included)
  if (s.group) {
    // Every rank took the same steps from the same gradients: check that it holds.
    world = s.group->world();
    received_per_iteration = session_iters == 0
                                 ? 0.0
                                 : static_cast<double>(s.group->bytes_out() - bytes_before) /
                                       static_cast<double>(session_iters);
    const auto digests = s.group->allgather_strings(result.weights_digest, "weights check");
    for (int r = 0; r < world; ++r) {
      if (digests[r] != digests[0]) {
        throw std::runtime_error(fmt::format("rank {}'s weights ({}) differ from rank 0's ({})", r,
                                             digests[r], digests[0]));
      }
    }
  }
  if (!s.lead()) return result;
  const RunConfig& cfg = s.cfg;
  nlohmann::json summary = {{"env", cfg.env.env},
                            {"observation", cfg.env.observation},
                            {"model", model},
                            {"profile", cfg.train.profile},
                            {"seed", cfg.train.seed},
                            {"iterations", s.meta.iteration},
                            {"env_steps", s.meta.env_steps},
                            {"train_seconds", s.meta.wall_s},
                            {"paper_metric", s.metric},
                            {"selected_by", s.select},
                            {"last_paper_metric_mean", result.last.metric_mean},
                            {"last_episode_reward_mean", result.last.reward_mean},
                            {"weights_digest", result.weights_digest},
                            {"threads", s.opt.threads},
                            {"processes", world},
                            {"parameters", parameter_count(s.ppo.model())},
                            {"received_bytes_per_iteration", received_per_iteration},
                            {"engine", cfg.train.engine},
                            {"git_rev", git_rev},
                            {"machine", io::machine_name()},
                            {"finished_utc", io::utc_timestamp()}};
  io::write_file_atomic(s.files.dir + "/summary.json", summary.dump(2) + "\n", "summary");
  return result;
}

}  // namespace

namespace {

// A recipe's teacher_obs names the teacher that `mtc reproduce` resolves; a run cannot.
void check_teacher(const RunConfig& cfg) {
  if (cfg.train.teacher_obs != "none" && cfg.train.teacher_run.empty()) {
    throw std::invalid_argument(
        "train.teacher_obs: precise distils from the precise run that `mtc reproduce` trains "
        "first; with `mtc train`, train a precise run and give its folder as "
        "train.teacher_run (--set train.teacher_run=DIR)");
  }
}

// What a distributed run needs beyond a one-process run's checks.
void check_world(const RunConfig& cfg, int world) {
  if (cfg.train.engine != "native") {
    throw std::invalid_argument("training on the " + cfg.train.engine +
                                " engine runs in one process (no --nproc)");
  }
  if (!cfg.train.teacher_run.empty() || cfg.train.teacher_rule != "none") {
    throw std::invalid_argument(
        "distillation (train.teacher_run, teacher_rule) runs in one process (no --nproc)");
  }
  if (cfg.train.envs < world) {
    throw std::invalid_argument(
        fmt::format("{} processes need at least {} rollout envs (have train.envs {})", world, world,
                    cfg.train.envs));
  }
  if (cfg.train.rollout_blocks % world != 0) {
    throw std::invalid_argument(fmt::format(
        "train.rollout_blocks is {} but {} processes split the rollouts: use --set "
        "train.rollout_blocks={} (a multiple of {}; a one-process run it should equal needs "
        "the same)",
        cfg.train.rollout_blocks, world, world, world));
  }
  if (resolved_shards(cfg) < world) {
    throw std::invalid_argument(fmt::format(
        "train.sgd_shards is {} but {} processes share the update: use --set "
        "train.sgd_shards={} or more (a one-process run it should equal needs the same)",
        resolved_shards(cfg), world, world));
  }
}

// Rank 0's resolved config on every rank, through a private file (the config loader reads
// files; the text is the run's config.yaml).
RunConfig shared_config(ProcessGroup& g, const RunConfig& mine) {
  const std::string text = g.broadcast(g.rank() == 0 ? to_yaml(mine) : "", "config broadcast");
  if (g.rank() == 0) return mine;
  char path[] = "/tmp/mtc-rank-config-XXXXXX";
  const int fd = ::mkstemp(path);
  if (fd < 0) throw std::runtime_error("cannot create a temporary file for rank 0's config");
  ::close(fd);
  RunConfig cfg;
  try {
    io::write_file_atomic(path, text, "rank 0's config");
    cfg = load_run_config(path);
  } catch (...) {
    fs::remove(path);
    throw;
  }
  fs::remove(path);
  return cfg;
}

}  // namespace

RunConfig saved_config(RunConfig cfg) {
  cfg.train.sgd_shards = resolved_shards(cfg);
  return cfg;
}

TrainResult train(RunConfig cfg_in, const TrainOptions& opt) {
  if (opt.out.empty()) throw std::invalid_argument("train needs an output folder (--out)");
  ProcessGroup* const group = opt.group;
  const bool lead = !group || group->rank() == 0;
  const RunFiles files(opt.out);
  std::unique_ptr<io::RunLock> lock;
  RunConfig cfg;
  std::string git_rev;
  if (lead) {
    lock = lock_folder(opt, files);
    cfg = resolve_config(cfg_in, opt, files);
    check(cfg);
    check_teacher(cfg);
    check_engine(cfg, opt);
    if (group) check_world(cfg, group->world());
    git_rev = io::git_revision();  // of the code that starts the run
    cfg = saved_config(cfg);
  }
  if (group) cfg = shared_config(*group, cfg);

  // libtorch itself runs single-threaded; parallelism comes from the env threads and the
  // PPO shards, whose results do not depend on the thread count.
  at::set_num_threads(1);
  const EnvSlice slice = group ? env_slice(cfg.train.envs, group->rank(), group->world())
                               : EnvSlice{0, cfg.train.envs};
  // The training envs' own standstill starts (the evaluation's are train.eval_standstill_share).
  const env::EnvConfig train_env =
      with_standstill_starts(cfg.env, cfg.train, cfg.train.standstill_start_share);
  env::VecEnv vec(train_env, slice.count, static_cast<uint64_t>(cfg.train.seed), opt.threads,
                  slice.first);
  if (cfg.train.engine != "native") vec.set_engine(0, opt.engine_factory());  // before any reset
  const NetSpec spec =
      net_spec(cfg, vec.image_observation() ? vec.image_bytes() : 0, vec.vector_dim());
  Ppo ppo(make_actor_critic(spec, vec.num_slots(), static_cast<uint64_t>(cfg.train.seed)),
          cfg.train, opt.threads);
  if (group) ppo.set_group(group);
  const std::unique_ptr<DistillationTeacher> teacher =
      make_teacher(cfg, vec.vector_dim(), vec.num_slots());
  Rollout rollout(vec, ppo.model(), cfg.env.action_range[0], cfg.env.action_range[1],
                  static_cast<uint64_t>(cfg.train.seed), slice.first, cfg.train.envs,
                  cfg.train.rollout_blocks, teacher != nullptr);
  rollout.set_bootstrap_horizon(cfg.train.bootstrap_horizon);
  TrainingEvaluation eval(cfg, ppo.model(), opt.threads, lead);
  const CheckpointHeader identity = run_identity(cfg, spec, vec.num_slots(), ppo.model());
  const std::string metric = vec.env(0).scenario().paper_metric;
  const std::string select = cfg.train.select_by == "paper" ? metric : cfg.train.select_by;
  StartState st;
  if (lead) {
    st = read_start_state(files, cfg, opt, ppo, identity);
    commit_start(files, cfg, st, select);
  }
  if (group) {
    // Rank 0's weights, Adam state, KL coefficient and counters (a new run's or the
    // checkpoint's) on every rank.
    const std::string state = group->broadcast(
        lead ? checkpoint_bytes(ppo, st.meta, identity) : std::string(), "start state broadcast");
    if (!lead) st.meta = load_checkpoint_bytes(state, "rank 0's start state", ppo);
  }
  Session s{cfg,      opt,    files,  vec,     ppo,   rollout,       eval,
            identity, metric, select, st.meta, group, teacher.get(), {}};
  return run_session(s, git_rev, spec.model);
}

}  // namespace mtc::rl
