# mtc run config (resolved): environment and trainer
env: intersection  # environment name
network:
  all_hv: false  # replace RVs by HVs (baselines)
sim:
  dt_s: 0.1  # simulation step (s)
  warmup_steps: 0  # steps with every vehicle an HV, never returned
  horizon_steps: 400  # RL steps per episode
  hv_noise: 0.2  # std of the HV acceleration noise (0: reference)
action:
  kind: speed_cap  # accel (m/s^2) or speed_cap (m/s)
  range: [0.01, 20]  # bounds of each slot's action
  slots: 5  # controlled RVs (FIFO)
  repeat: 10  # simulation steps each action holds for; their rewards add up (1: the paper)
observation:
  kind: image  # image, precise or position
  camera:
    radius_m: 40  # mask radius (m); fixed view: half side
    mask: false  # zero pixels outside the circle
    fixed: true  # fixed view at the junction centre
    anchor: center  # centre the view on the RV's centre or its front bumper (reference)
  history_frames: 1  # each view as its last K frames, newest first (paper: 1)
  history_stride_steps: 1  # steps between the frames of the history
  speedometer_mps: 0  # the RV's speed as the gray level of its view's top-left 8x8 corner, white at this speed (0: off, paper)
  speedometer_area: corner  # where the speedometer's gray is drawn: corner (the top-left 8x8) or mask (every pixel the circle mask leaves black)
reward:
  stop_penalty: 0.2  # per vehicle at a standstill
train:
  profile: fast  # paper or fast (the values it set are below)
  model: auto  # auto (cnn for images, mlp otherwise), cnn or mlp
  mlp_hidden: 256  # width of the two tanh layers
  gamma: 0.999  # discount
  lambda: 0.97  # GAE lambda
  clip: 0.3  # PPO surrogate clip
  vf_clip: 10  # value clip
  vf_coeff: 1  # value-loss coefficient
  entropy_coeff: 0  # entropy bonus
  kl_coeff: 0.2  # initial adaptive-KL coefficient
  kl_target: 0.02  # KL target
  lr: 0.0002  # Adam learning rate
  lr_schedule: constant  # constant (reference) or linear (from lr down to 0 at train.iterations)
  grad_clip: 0  # clip each minibatch gradient's global L2 norm to this (0: off, the reference)
  kl_stop: 0  # end an iteration's SGD passes once a minibatch's mean KL exceeds this (0: off)
  bootstrap_horizon: false  # an episode cut by the horizon bootstraps from the value of its last state (false: the return ends there, as FLOW + RLlib did)
  reward_scale: 1  # rewards times this before GAE: value targets of order 1 (1: the reference; reported rewards stay unscaled)
  free_log_std: false  # policy log-std: a learned vector, the same in every state (false: a network output, the reference)
  log_std_init: 0  # initial value of the free log-std (normalised action units; 0: std 1)
  policy_mean_init: 0  # the policy's initial mean in normalised action units, as its output bias (0: the reference); with policy_head_init small the same in every state
  policy_head_init: xavier  # CNN policy output layer: xavier (reference) or small (normc 0.01: mean ~0, std ~1)
  shared_trunk: false  # the value function a linear head on the policy network's trunk, one trunk pass for both (false: a separate value network, the reference's vf_share_layers False)
  critic_obs: same  # what the value network sees: same (the policy's observation, the reference) or precise (image runs: the precise state through an MLP; the policy still sees only pixels)
  teacher_run: ""  # a precise run's folder: distil its policy into this image policy on the states this one visits (DAgger) instead of PPO (empty: PPO)
  teacher_obs: none  # precise: `mtc reproduce` distils from the precise run of the same environment and seed, which it trains first (sets teacher_run); none: teacher_run alone decides
  teacher_clip_means: false  # distillation's mean targets clipped to [-1, 1], the normalised action range, where a mean beyond acts as its bound (false: the teacher's means as they are)
  teacher_rule: none  # a hand-written teacher instead of a run: crossing_yield (the figure eight's yielding rule, read from observation.precise_layout ego), for image and precise policies; none: teacher_run decides
  teacher_log_std: -1  # the log-std (normalised action units) a teacher_rule's labels ask for
  teacher_iterations: 0  # distil for the first N iterations only, then PPO from the distilled policy (0: the whole run distils)
  teacher_lr: 0  # Adam's learning rate while distilling (0: train.lr)
  log_std_min: -20  # floor under the policy's log-std in normalised action units (-20: none)
  std_ceiling_final: 0  # ceiling on the policy's std, falling log-linearly from 1 at the first iteration to this at the last (normalised action units; 0: none, the reference)
  standstill_start_share: 0  # ring: share of training episodes whose RV brakes and holds still for the warm-up's last standstill_start_s (0: none, the paper; evaluations never)
  standstill_start_s: 30  # how long before the RL period such an RV starts braking (s; a shorter warm-up: from its start)
  sgd_iters: 5  # SGD passes over the batch per iteration
  minibatch: 512  # SGD minibatch size
  precision: fp32  # fp32, or bf16 for the SGD passes (fp32 master weights and Adam; see docs/training.md)
  sgd_shards: 2  # minibatch gradient in this many parts, run in parallel (0: 2 for cnn, 1 for mlp); results depend on it, not on --threads
  micro_batch: 0  # each shard's part of a minibatch in forward/backward chunks of at most this many samples, gradients summed (0: at once); faster for large CNN minibatches, changes rounding
  rollout_blocks: 1  # rollout forward passes over this many fixed blocks of envs (1: one pass over all); results depend on it; N processes need a multiple of N
  channels_last: true  # fp32 SGD passes: convolutions in channels-last layout (faster here; changes rounding)
  fused_adam: true  # one fused, threaded pass for gradient sum + Adam + replica copies (false: libtorch's Adam; same formula, different rounding)
  engine: native  # the rollouts' simulator: native, or sumo (one env, no evaluations during training)
  episodes_per_batch: 60  # train batch = horizon x this
  envs: 6  # rollout environments
  iterations: 60  # training iterations
  eval_every: 2  # deterministic evaluation every N iterations (0: never)
  select_by: paper  # what the evaluation during training and best.pt rank by: paper (the environment's metric), mean_speed_with_backlog (waiting vehicles at speed 0), or grid_min_gain (eval_envs episodes at every setting of the evaluation grid, the worst setting's metric over all-HV's, waiting vehicles at speed 0; 1 = all-HV)
  eval_envs: 2  # episodes per evaluation
  eval_randomize: false  # evaluation networks drawn as in training (same episodes every time) instead of the evaluation setting
  eval_standstill_share: 0  # share of the evaluation's episodes whose RV is held still at the warm-up's end (train.standstill_start_s), as training's standstill starts
  keep_eval_checkpoints: false  # keep each evaluated iteration's checkpoint as checkpoints/it<NNNN>.pt
  keep_best: true  # write best.pt, the checkpoint of the highest evaluation (false: none, so the selected policy is the last checkpoint; the evaluations are still logged)
  seed: 2  # the run's seed (mtc train --seed)
