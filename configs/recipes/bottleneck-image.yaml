# configs/recipes/bottleneck-image.yaml: where `mtc reproduce` trains bottleneck/image differently
# from the paper (applied after the budget's training profile, before --set; docs/evaluation.md).
# Every key says why it deviates. Measured in results/learning/README.md ("Bottleneck").
env: bottleneck
train:
  # The outflow reward (about 0.8 per step) sums to returns in the hundreds at gamma 0.999,
  # more than the value network fits in a quick budget; the early policy's random low caps
  # block the zippers and it is slow to stop drawing them. Precise, seed 0, 40 iterations:
  # -1.8 / -1.4 % vs all-HV at 2300 / 2500 veh/h without this, +0.4 / -0.6 % with it.
  reward_scale: 0.01
  # The action is a speed cap in [0.01, 23] m/s, the mean 0 a cap of 11.5 m/s, where caps
  # block the zippers (mtc_probe bottleneck). With Xavier's random initial means the image
  # policies stayed 2-14 % below all-HV after 20 iterations (3 seeds); starting every state's
  # mean at 0.6 (a cap of 18.4 m/s) they are at all-HV's outflow (results/bottleneck/README.md).
  policy_head_init: small
  policy_mean_init: 0.6
  # Not a learning deviation: the fast profile's 512-sample minibatches of 15-channel frames
  # run forward and backward in chunks of 64 per shard, the same gradient up to rounding,
  # 1.5x the samples per second (bench case ppo_update/sharded_fp32_mb512_micro64/c15).
  micro_batch: 64
