# configs/recipes/ring-image.yaml: where `mtc reproduce` (and scripts/run.sh, through
# `mtc train --config`) trains ring/image differently from the paper (applied after the
# budget's training profile, before --set; docs/evaluation.md). Every key says why it
# deviates. Measured in results/learning/README.md (3 seeds each).
env: ring
# The student trains on rings of the whole evaluation grid, L ~ U{210..290} (the teacher, the
# ring/precise recipe, on the reference's U{220..270}): through reproduce a pick at L = 260 was
# at 82 % of uniform flow at L = 210, outside 220..270; 6 seeds, two fresh evaluation bases:
# 38 and 37 of 42 (seed, length) pairs at 95 % against 36 (results/ring_seeds/README.md, "Wide").
network:
  length_range_m: [210, 290]
# reward.speed_weight stays the paper's 1: with the reference's 0.2 the noisy pixel policy
# fell into a standstill in 2 of 3 seeds (its acceleration penalty on the exploration noise
# outweighs the speed term), with 1 it did not.
observation:
  history_frames: 2  # two frames 0.5 s apart: a still frame does not show the RV's own speed
  history_stride_steps: 5
  # The RV's own speed in the corner the circle mask leaves black: with an empty view a
  # stopped RV saw what a moving one sees, and its mean action held it still for good
  # (results/speedometer/README.md: with the standstill starts below, 0 of 420 rollouts
  # stalled on fresh evaluation seeds, 6 training seeds; the recipe before them: 30).
  speedometer_mps: 10
train:
  # Half the training episodes start the RL period with the RV braked to a stop, so PPO
  # trains the action in the state where the mean action stalled (evaluations never do it).
  standstill_start_share: 0.5
  standstill_start_s: 30
  policy_head_init: small  # mean ~0 and std ~1 in every state at the start, for every seed (Xavier: the initial std differed per seed)
  # Distillation instead of PPO: the image policy regresses onto the means and log-stds of the
  # precise run of the same seed (reproduce and scripts/run.sh train it first) on the states
  # its own rollouts visit; PPO from pixels missed the dense rings in some seeds, a precise
  # policy does not (results/ring_seeds/README.md, "Distillation").
  teacher_obs: precise
  critic_obs: precise  # the value net over the precise state: nothing to learn from pixels
  # No log-std floor, and a std ceiling falling from 1 to 0.1: the late rollouts visit the
  # states the mean action visits in evaluation (6 seeds: 36 of 42 (seed, length) pairs at
  # 95 % of uniform flow on two fresh evaluation bases, against PPO's 30).
  std_ceiling_final: 0.1
  # best.pt ranks 4 episodes that start with the RV held still: a distilled checkpoint that
  # stalled in evaluation stopped behind a wave and never drove off again, which the moving
  # starts of the paper's evaluation rarely showed (results/ring_seeds/README.md, "Selection").
  eval_envs: 4
  eval_standstill_share: 1
