#pragma once
// The paper's evaluation protocol, torch-free: rollout seeds, densities, the grids the
// sweeps run and how a grid setting is applied to a run's environment config.
#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include "env/baseline.h"
#include "env/config.h"

namespace mtc::eval {

// Density of `vehicles` on a loop of `length_m` metres, in veh/km (ring: 22 / L).
double density_veh_per_km(int vehicles, double length_m);

// The ring lengths of the paper's Fig. 3 densities [76, 80, 85, 90, 95, 100, 104.5] veh/km
// (the authors' plotting notebook): L 290, 275, 259, 244, 232, 220, 210 m.
const std::vector<double>& paper_ring_densities();
std::vector<double> paper_ring_lengths_m();

// The seed of evaluation rollout k: distinct per k, and disjoint in practice from the
// training envs' seeds (a different derivation salt).
uint64_t rollout_seed(uint64_t eval_seed, int32_t k);

// The evaluation seed (EvalOptions::seed) of every `mtc reproduce` evaluation. Training
// seeds its VecEnv with train.seed (0..N-1) and its in-training evaluation with
// train.seed + 1000003; this base is far from both for any seed count below 10^9, and the
// rollouts' env seeds are rollout_seed(base, k) (a different derivation from VecEnv's), so
// no evaluation episode is a training episode (tested for training seeds 0..9).
inline constexpr uint64_t kReproduceEvalSeed = 1'000'000'007;
// The seed offset of rl::train's in-training evaluation envs (src/rl/trainer.cpp).
inline constexpr uint64_t kTrainEvalSeedOffset = 1'000'003;

// The settings `mtc sweep` evaluates for env: the ring at the paper's seven densities, the
// other environments' "eval" grid from env::paper_grids (figure eight r 18..32, the
// intersection's single setting, the five merge pairs, bottleneck F 2300 / 2500).
std::vector<env::BaselineSetting> sweep_settings(std::string_view env);

// A run's env config at one setting (env/baseline.h).
using env::at_setting;

// Mean and population std (numpy's default, ddof 0) across rollouts.
env::Moments across_rollouts(const std::vector<double>& values);

}  // namespace mtc::eval
