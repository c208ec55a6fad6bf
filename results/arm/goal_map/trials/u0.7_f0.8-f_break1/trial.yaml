limb: right_arm
scene:
  model: ""
  timestep: 0.001
  paddle_hinge_damping: 20
  noslip_iterations: -1
controller:
  type: "paper_mpc"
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
  goal: [0.7, 0.8]
  q_step: 0.01
  q_thresh: 0.05
  q_thresh_goal: 0.01
  hold_time: 5
  settle_time: 2
  speed: 0.017
  cap_factor: 3
  path: straight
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
  links:
    - {name: "upper_arm", length: 0.29, mass: 2.35, radius: 0.045, com_fraction: 0.5}
    - {name: "forearm", length: 0.26, mass: 1.9, radius: 0.038, com_fraction: 0.7024291497975709}
paddles:
  - {link: "upper_arm", distance: 0.145, stiffness: 1000, damping: 600}
  - {link: "forearm", distance: 0.13, stiffness: 1000, damping: 600}
model:
  gravity_form: paper_eq20
  mass_scale: 1
  length_scale: 1
  passive_moments: none
  passive_scale: 1
