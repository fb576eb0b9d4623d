# configs/recipes/figure_eight-precise.yaml: where `mtc reproduce` trains figure_eight/precise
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
train:
  bootstrap_horizon: true  # the horizon is not in the observation (Pardo et al. 2018)
  gamma: 0.99  # 100 decisions ahead at one per second
  reward_scale: 0.01  # returns of ~460 otherwise: the value network does not fit them
  episodes_per_batch: 30  # 150 decisions per episode: 4500 samples per batch
