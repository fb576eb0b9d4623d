# configs/intersection.yaml: every parameter of the intersection environment. Defaults are the paper's values
# (the reference code's where the paper is silent); docs/paper-vs-reference.md lists the
# lines that switch to the reference code. Load with: mtc <command> --config configs/intersection.yaml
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
  repeat: 1  # simulation steps each action holds for (1: the paper; a switch for learning's sake)
observation:
  kind: image  # image, precise or position
  camera:
    radius_m: 25  # mask radius (m); fixed view: half side
    mask: false  # zero pixels outside the circle
    fixed: true  # fixed view at the junction centre
    anchor: center  # centre the view on the RV's centre or its front bumper (reference)
  history_frames: 1  # each view as its last K frames, newest first (paper: 1)
  history_stride_steps: 1  # steps between the frames of the history
reward:
  stop_penalty: 0.2  # per vehicle at a standstill
