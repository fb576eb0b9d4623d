# configs/ring.yaml: every parameter of the ring environment. Defaults are the paper's values
# (the reference code's where the paper is silent); docs/paper-vs-reference.md lists the
# lines that switch to the reference code. Load with: mtc <command> --config configs/ring.yaml
env: ring  # environment name
network:
  length_m: 260  # circumference when not randomised
  length_range_m: [220, 270]  # L ~ U{low..high} per reset
  randomize: true  # draw the network size per reset
  all_hv: false  # replace RVs by HVs (baselines)
sim:
  dt_s: 0.1  # simulation step (s)
  warmup_steps: 3000  # steps with every vehicle an HV, never returned
  horizon_steps: 3000  # RL steps per episode
  hv_noise: 0.2  # std of the HV acceleration noise (0: reference)
  rv_warmup: paper  # how the RV drives during warm-up
action:
  kind: accel  # accel (m/s^2) or speed_cap (m/s)
  range: [-1, 1]  # bounds of each slot's action
  slots: 1  # controlled RVs (FIFO)
  repeat: 1  # simulation steps each action holds for (1: the paper; a switch for learning's sake)
observation:
  kind: image  # image, precise or position
  camera:
    radius_m: 28.75  # mask radius (m); fixed view: half side
    mask: true  # zero pixels outside the circle
    fixed: false  # fixed view at the junction centre
    anchor: center  # centre the view on the RV's centre or its front bumper (reference)
  history_frames: 1  # each view as its last K frames, newest first (paper: 1)
  history_stride_steps: 1  # steps between the frames of the history
reward:
  speed_weight: 1  # paper 1, reference 0.2
  accel_penalty: 4  # weight of mean |a_RV|
