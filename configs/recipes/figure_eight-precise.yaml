# configs/recipes/figure_eight-precise.yaml: where `mtc reproduce` trains figure_eight/precise
# differently from the paper (applied after the budget's training profile, before --set;
# docs/evaluation.md). Every key says why it deviates. Measured in results/learning/README.md
# ("Figure eight", rounds 1 and 2) and results/figure_eight_clone/README.md.
env: figure_eight
reward:
  # The desired-velocity reward prefers equal speeds to fast ones: it ranks slower
  # controllers above faster ones (mtc_probe figure_eight_reward). Train on the metric.
  kind: mean_speed
action:
  repeat: 10  # one decision per second: the exploration noise holds instead of averaging out
observation:
  precise_layout: ego  # the RV's view of its next crossing: the yielding rule's own inputs
train:
  bootstrap_horizon: true  # the horizon is not in the observation (Pardo et al. 2018)
  gamma: 0.99  # 100 decisions ahead at one per second
  reward_scale: 0.01  # returns of ~460 otherwise: the value network does not fit them
  episodes_per_batch: 30  # 150 decisions per episode: 4500 samples per batch
  # PPO alone settles at "an RV without noise" (+0.6 %): a yield pays only when it is
  # consistent, which exploration noise around "never yield" does not find. So the first 40
  # iterations clone the hand-written yielding rule (env/crossing_yield.h) on the states this
  # policy visits, then PPO trains on from the clone (through reproduce, 3 seeds: +12 to +19 %
  # over all-HV at every radius by the mean, every seed above; the rule itself +5 to +8 % at
  # one decision per second).
  teacher_rule: crossing_yield
  teacher_iterations: 40
  teacher_lr: 0.003  # the regression's steps (PPO's 2e-4 fits the rule too slowly)
  lr: 0.00005  # PPO's steps from the clone
