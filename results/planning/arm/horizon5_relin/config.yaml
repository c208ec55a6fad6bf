# limbmpc resolved config: the base config with every default, then the sweep section.
limb: right_arm
scene:
  model: ""
  timestep: 0.001
  paddle_hinge_damping: 20
  noslip_iterations: -1
controller:
  type: "horizon_mpc"
  rate_hz: 3
  weights: {alpha: 5e+09, beta: 500, gamma: 1}
  limits:
    shoulder: [-1.047, 3.142]
    elbow: [0.01, 2.618]
    step: 0.01
    mu: 0.15
    f_break: 1
    f_discomfort: 150
  solver: active_set
  soft_mode: true
  geometric_stiffness: false
  velocity_gain: 3
  horizon_mpc:
    relinearise: true
  infeasible_streak: 45
sensing:
  angle_noise: 0
  force_noise: 0
  angle_bias: []
  force_bias: []
  latency: 0
  force_filter_hz: 0
  seed: 1
protocol:
  start: [0.15, 0.35]
  goal: [0.6, 1]
  q_step: 0.01
  q_thresh: 0.05
  q_thresh_goal: 0.01
  hold_time: 5
  settle_time: 2
  speed: 0.017
  cap_factor: 3
  path: planned
  clearance_margin: 0.01
  skip_unreachable: true
metrics:
  max_slip: 0.015
  lost_contact_time: 1
human:
  preset: paper_ragdoll
  passive_moments: none
  passive_scale: 1
leg:
  gravity: 9.81
  # links: the person's nominal arm (human)
paddles:
  - {link: "upper_arm", distance: 0.145, stiffness: 1000, damping: 600}
  - {link: "forearm", distance: 0.13, stiffness: 1000, damping: 600}
model:
  gravity_form: paper_eq20
  mass_scale: 1
  length_scale: 1
  passive_moments: human
  # passive_scale: human.passive_scale
sweep:
  goals:
    - {name: u0.3_f0.4, q: [0.3, 0.4]}
    - {name: u0.3_f0.7, q: [0.3, 0.7]}
    - {name: u0.3_f1, q: [0.3, 1]}
    - {name: u0.3_f1.3, q: [0.3, 1.3]}
    - {name: u0.5_f0.6, q: [0.5, 0.6]}
    - {name: u0.5_f0.9, q: [0.5, 0.9]}
    - {name: u0.5_f1.2, q: [0.5, 1.2]}
    - {name: u0.5_f1.5, q: [0.5, 1.5]}
    - {name: u0.7_f0.8, q: [0.7, 0.8]}
    - {name: u0.7_f1.1, q: [0.7, 1.1]}
    - {name: u0.7_f1.4, q: [0.7, 1.4]}
    - {name: u0.7_f1.7, q: [0.7, 1.7]}
    - {name: u0.9_f1, q: [0.9, 1]}
    - {name: u0.9_f1.3, q: [0.9, 1.3]}
    - {name: u0.9_f1.6, q: [0.9, 1.6]}
    - {name: u0.9_f1.9, q: [0.9, 1.9]}
    - {name: u1.1_f1.2, q: [1.1, 1.2]}
    - {name: u1.1_f1.5, q: [1.1, 1.5]}
    - {name: u1.1_f1.8, q: [1.1, 1.8]}
    - {name: u1.1_f2.1, q: [1.1, 2.1]}
