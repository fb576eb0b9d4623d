#pragma once
namespace mtc::bench {
// RL environment steps per second (simulation + observation + reward), one env, one core:
// env_step/<env>/<obs>. Episode resets are excluded from the timing.
void register_env_cases();
}  // namespace mtc::bench
