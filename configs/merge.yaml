# configs/merge.yaml: every parameter of the merge environment. Defaults are the paper's values
# (the reference code's where the paper is silent); docs/paper-vs-reference.md lists the
# lines that switch to the reference code. Load with: mtc <command> --config configs/merge.yaml
env: merge  # environment name
network:
  inflow_vph: 1500  # main inflow F (veh/h)
  ramp_inflow_vph: 200  # each ramp M (veh/h)
  all_hv: false  # replace RVs by HVs (baselines)
sim:
  dt_s: 0.5  # simulation step (s)
  warmup_steps: 0  # steps with every vehicle an HV, never returned
  horizon_steps: 750  # RL steps per episode
  hv_noise: 0.2  # std of the HV acceleration noise (0: reference)
action:
  kind: accel  # accel (m/s^2) or speed_cap (m/s)
  range: [-1.5, 1.5]  # bounds of each slot's action
  slots: 5  # controlled RVs (FIFO)
  repeat: 1  # simulation steps each action holds for (1: the paper; a switch for learning's sake)
observation:
  kind: image  # image, precise or position
  camera:
    radius_m: 41.25  # mask radius (m); fixed view: half side
    mask: true  # zero pixels outside the circle
    fixed: false  # fixed view at the junction centre
    anchor: center  # centre the view on the RV's centre or its front bumper (reference)
  history_frames: 1  # each view as its last K frames, newest first (paper: 1)
  history_stride_steps: 1  # steps between the frames of the history
reward:
  kind: desired_velocity  # desired_velocity (paper: with the headway term below) or mean_speed (the paper's metric / v_des; a switch for learning's sake)
  desired_velocity_mps: 20  # figure eight: paper 10, reference 20; merge 20
  headway_weight: 0.1  # alpha of the headway term
  headway_max_s: 1  # h_max of the headway term
  clip_at_zero: true  # reward = max(r, 0) (reference)
