# configs/recipes/figure_eight-image.yaml: where `mtc reproduce` trains figure_eight/image
# differently from the paper (applied after the budget's training profile, before --set;
# docs/evaluation.md). Every key says why it deviates. Measured in results/learning/README.md
# ("Figure eight", rounds 1 and 2).
env: figure_eight
reward:
  # The desired-velocity reward prefers equal speeds to fast ones: it ranks slower
  # controllers above faster ones (mtc_probe figure_eight_reward). Train on the metric.
  kind: mean_speed
action:
  repeat: 10  # one decision per second: the exploration noise holds instead of averaging out
observation:
  history_frames: 2  # a still frame shows no speeds (the ring/image recipe's history)
  history_stride_steps: 5
train:
  bootstrap_horizon: true  # the horizon is not in the observation (Pardo et al. 2018)
  gamma: 0.99  # 100 decisions ahead at one per second
  reward_scale: 0.01  # returns of ~460 otherwise: the value network does not fit them
  policy_head_init: small  # mean ~0, std ~1 in every state for every seed (ring/image recipe)
  log_std_min: -1  # the ring/image recipe's floor
  # 10 episodes (1500 samples) per batch: the quick budget's 40 iterations at ~25 s each on
  # one core (30 episodes take ~75 s per iteration)
  episodes_per_batch: 10
