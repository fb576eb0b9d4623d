#pragma once
// The rewards of ENVIRONMENTS.md (paper values by default; EnvConfig switches to the
// reference code's constants).
#include "env/config.h"
#include "env/slots.h"
#include "scenarios/scenario.h"

namespace mtc::env {

enum class RewardKind { kWave, kDesiredVelocity, kMeanSpeed, kDelay, kMergeHeadway, kOutflow };

RewardKind reward_kind(const EnvConfig& c);

// max(|v_des 1| - |v - v_des 1|, 0) / |v_des 1| over all vehicles (FLOW's desired_velocity).
double desired_velocity(const sim::State& s, double v_des);

// actions: the clipped per-slot actions applied this step. outflow_vph: over the reward window.
double compute_reward(RewardKind kind, const EnvConfig& c, const scenarios::Scenario& sc,
                      const sim::State& s, const RvSlots& slots, const float* actions,
                      double outflow_vph);

}  // namespace mtc::env
