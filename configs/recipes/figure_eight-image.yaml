# configs/recipes/figure_eight-image.yaml: where `mtc reproduce` trains figure_eight/image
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
  history_frames: 2  # a still frame shows no speeds (the ring/image recipe's history)
  history_stride_steps: 5
  precise_layout: ego  # the precise state the teacher and the critic read (as the teacher's)
  # The teacher yields from 40 m before the crossing for foes within 30 m of it; the paper's
  # 21.25 m view shows neither from there. A 32 m view, 3 seeds, dev seed 1000: image at 98 %
  # of precise at 7 of 8 radii against 2, 98.9 % by the mean against 97.3 %
  # (results/figure_eight_clone/README.md, cam32-e6).
  camera:
    radius_m: 32
train:
  bootstrap_horizon: true  # the horizon is not in the observation (Pardo et al. 2018)
  gamma: 0.99  # 100 decisions ahead at one per second
  reward_scale: 0.01  # returns of ~460 otherwise: the value network does not fit them
  policy_head_init: small  # mean ~0, std ~1 in every state for every seed (ring/image recipe)
  log_std_min: -1  # the ring/image recipe's floor
  # Distillation instead of PPO, as on the ring: the pixel policy regresses onto the precise
  # run of the same seed (reproduce trains it first: the yielding rule cloned, then PPO) on
  # the states its own rollouts visit. PPO from pixels stayed at "an RV without noise".
  teacher_obs: precise
  teacher_lr: 0.001  # PPO's 2e-4 fits too slowly
  # Then 50 iterations of PPO from the student (3 seeds, dev seed 1000: image at 97.3 % of
  # precise by the mean, 8 of 24 cells at 98 % or more, against 96.5 % and 3 distilling to the
  # end; results/figure_eight_clone/README.md).
  teacher_iterations: 100
  lr: 0.00005
  critic_obs: precise  # the value net over the precise state: nothing to learn from pixels
  episodes_per_batch: 20  # 3000 samples per batch, ~3.5 s per iteration on one core
  # A distilled student stalls the figure eight at some radius in most evaluations (one at
  # r = 25 did not see it): best.pt by the worst radius of the grid against all-HV, and the
  # student trains on the grid's radii (3 seeds, dev seed 1000: worst radius +9.0 % against
  # +2.0 % on 20-30 m). 6 episodes per radius: with 2, the 32 m view's seed 1 kept a
  # checkpoint that jams 3 of 10 rollouts at r = 30 (results/figure_eight_clone/README.md).
  select_by: grid_min_gain
  eval_envs: 6
network:
  radius_range_m: [18, 32]
