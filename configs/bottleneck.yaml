# configs/bottleneck.yaml: every parameter of the bottleneck environment. Defaults are the paper's values
# (the reference code's where the paper is silent); docs/paper-vs-reference.md lists the
# lines that switch to the reference code. Load with: mtc <command> --config configs/bottleneck.yaml
env: bottleneck  # environment name
network:
  inflow_vph: 2500  # main inflow F (veh/h)
  all_hv: false  # replace RVs by HVs (baselines)
sim:
  dt_s: 0.5  # simulation step (s)
  warmup_steps: 40  # steps with every vehicle an HV, never returned
  horizon_steps: 1000  # RL steps per episode
  hv_noise: 0.2  # std of the HV acceleration noise (0: reference)
action:
  kind: speed_cap  # accel (m/s^2) or speed_cap (m/s)
  range: [0.01, 23]  # bounds of each slot's action
  slots: 15  # controlled RVs (FIFO)
  repeat: 1  # simulation steps each action holds for (1: the paper; a switch for learning's sake)
observation:
  kind: image  # image, precise or position
  camera:
    radius_m: 25  # mask radius (m); fixed view: half side
    mask: true  # zero pixels outside the circle
    fixed: false  # fixed view at the junction centre
    anchor: center  # centre the view on the RV's centre or its front bumper (reference)
  history_frames: 1  # each view as its last K frames, newest first (paper: 1)
  history_stride_steps: 1  # steps between the frames of the history
  precise_outflow_window_s: 20  # precise observation's outflow window: paper 20 s, reference 10 s
reward:
  outflow_window_s: 10  # paper 10 s, reference 5 s
  outflow_scale_vph: 2000  # reward = outflow / scale
