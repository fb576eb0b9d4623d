# configs/figure_eight.yaml: every parameter of the figure_eight environment. Defaults are the paper's values
# (the reference code's where the paper is silent); docs/paper-vs-reference.md lists the
# lines that switch to the reference code. Load with: mtc <command> --config configs/figure_eight.yaml
env: figure_eight  # environment name
network:
  radius_m: 25  # loop radius when not randomised
  radius_range_m: [20, 30]  # r ~ U on a 0.1 m grid per reset
  randomize: true  # draw the network size per reset
  all_hv: false  # replace RVs by HVs (baselines)
sim:
  dt_s: 0.1  # simulation step (s)
  warmup_steps: 750  # steps with every vehicle an HV, never returned
  horizon_steps: 1500  # RL steps per episode
  hv_noise: 0.2  # std of the HV acceleration noise (0: reference)
action:
  kind: accel  # accel (m/s^2) or speed_cap (m/s)
  range: [-3, 3]  # bounds of each slot's action
  slots: 1  # controlled RVs (FIFO)
  repeat: 1  # simulation steps each action holds for (1: the paper; a switch for learning's sake)
observation:
  kind: image  # image, precise or position
  camera:
    radius_m: 21.25  # mask radius (m); fixed view: half side
    mask: true  # zero pixels outside the circle
    fixed: false  # fixed view at the junction centre
    anchor: center  # centre the view on the RV's centre or its front bumper (reference)
  history_frames: 1  # each view as its last K frames, newest first (paper: 1)
  history_stride_steps: 1  # steps between the frames of the history
  precise_layout: paper  # precise observation: paper (every vehicle's speed and lap position) or ego (the RV's next crossing and the foes approaching it; a switch for learning's sake)
reward:
  kind: desired_velocity  # desired_velocity (paper) or mean_speed (the paper's metric / v_des; a switch for learning's sake)
  desired_velocity_mps: 10  # figure eight: paper 10, reference 20; merge 20
