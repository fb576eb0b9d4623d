# configs/recipes/merge-precise.yaml: where `mtc reproduce` trains merge/precise differently from the
# paper (applied after the budget's training profile, before --set; docs/evaluation.md).
# Every key says why it deviates. Measured in results/learning/README.md ("Merge").
env: merge
observation:
  # The paper's five floats per RV (its speed, leader and follower) do not say where the RV is
  # or what the ramps hold; its image shows both. With the RV's position, its next merge and the
  # ramp vehicle nearest that merge, on development seeds 1000 / 2000, 3 seeds: cells below
  # all-HV (paper's metric) 1 / 0 of 15 against 6 / 1, mean gain with the waiting vehicles at 0
  # +6.6 / +8.4 % against +1.1 / +3.5 % (results/merge_ego/README.md).
  precise_layout: ego
reward:
  # The paper's desired-velocity reward is highest for equal speeds and its headway term
  # rewards gaps, so it ranks some slower controllers above faster ones (tools/probes:
  # probes/merge_slow.csv); train on the paper's metric itself, the mean speed / v_des.
  kind: mean_speed
train:
  # Returns in the hundreds at gamma 0.999 are too large for the value network to fit in a quick
  # budget (mean speed without this: -16 to -0 % vs all-HV on seed 0; with it +0 to +11 %).
  reward_scale: 0.01
  # best.pt is the iteration whose evaluation ranks first. By the paper's in-network speed a
  # policy that holds the inflow outside the network ranks first (seeds 0 and 2 of the image
  # runs kept 49-67 vehicles out), so rank by the speed with the waiting vehicles at 0; and
  # at every inflow pair, by the worst pair's ratio to all-HV: a checkpoint picked at
  # 1500/200 alone was below all-HV at other pairs (results/merge_long/README.md).
  select_by: grid_min_gain
  # Ten episodes at each pair per evaluation (cheap for precise): the picks' honest cells below
  # all-HV on development seeds 1000 / 2000, 3 seeds: 6 / 1 of 15, against 7 / 2 with two per
  # pair and 9 / 5 for two episodes at 1500/200 (results/merge_long/README.md, section 6).
  eval_envs: 10
