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
  kind: accel  # accel (m/s^2) or speed_cap (m/s)
  range: [-7, 7]  # bounds of each slot's action
  slots: 5  # controlled RVs (FIFO)
observation:
  kind: image  # image, precise or position
  camera:
    radius_m: 25  # mask radius (m); fixed view: half side
    mask: false  # zero pixels outside the circle
    fixed: true  # fixed view at the junction centre
    anchor: center  # centre the view on the RV's centre or its front bumper (reference)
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
  sgd_iters: 5  # SGD passes over the batch per iteration
  minibatch: 512  # SGD minibatch size
  precision: bf16  # fp32, or bf16 for the SGD passes (fp32 master weights and Adam; see docs/training.md)
  sgd_shards: 2  # minibatch gradient in this many parts, run in parallel (0: 2 for cnn, 1 for mlp); results depend on it, not on --threads
  channels_last: true  # fp32 SGD passes: convolutions in channels-last layout (faster here; changes rounding)
  fused_adam: true  # one fused, threaded pass for gradient sum + Adam + replica copies (false: libtorch's Adam; same formula, different rounding)
  engine: native  # the rollouts' simulator: native, or sumo (one env, no evaluations during training)
  episodes_per_batch: 6  # train batch = horizon x this
  envs: 6  # rollout environments
  iterations: 60  # training iterations
  eval_every: 2  # deterministic evaluation every N iterations (0: never)
  eval_envs: 2  # episodes per evaluation
  seed: 0  # the run's seed (mtc train --seed)
