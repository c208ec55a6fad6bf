# limbmpc resolved config: the base config with every default, then the sweep section.
scene:
  model: ""
  timestep: 0.001
  paddle_hinge_damping: 20
  noslip_iterations: -1
controller:
  type: "tracking_mpc"
  rate_hz: 3
  weights: {alpha: 5e+09, beta: 500, gamma: 1}
  limits:
    hip: [-0.785, 2.051]
    knee: [-1.824, -0.01]
    step: 0.01
    mu: 0.15
    f_break: 5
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
  start: [0.2, -0.1]
  goal: [0.628, 0.385]
  q_step: 0.01
  q_thresh: 0.05
  q_thresh_goal: 0.01
  hold_time: 5
  settle_time: 2
  speed: 0.017
  cap_factor: 3
  path: straight
  clearance_margin: 0.01
  skip_unreachable: false
metrics:
  max_slip: 0.015
  lost_contact_time: 1
human:
  preset: paper_ragdoll
  passive_moments: none
  passive_scale: 1
leg:
  gravity: 9.81
  # links: the person's nominal leg (human)
paddles:
  - {link: "thigh", distance: 0.2, stiffness: 1000, damping: 600}
  - {link: "shank", distance: 0.198, stiffness: 1000, damping: 600}
model:
  gravity_form: paper_eq20
  mass_scale: 1
  length_scale: 1
  passive_moments: human
  # passive_scale: human.passive_scale
sweep:
  goals:
    - {name: goal1, q: [0.628, 0.385]}
    - {name: goal2, q: [0.471, -0.443]}
    - {name: goal3, q: [0.942, 0.742]}
  variations:
    - name: body
      options:
        - {name: male_p05, set: {human.preset: male_p05}}
        - {name: male_p50, set: {human.preset: male_p50}}
        - {name: male_p95, set: {human.preset: male_p95}}
        - {name: female_p05, set: {human.preset: female_p05}}
        - {name: female_p50, set: {human.preset: female_p50}}
        - {name: female_p95, set: {human.preset: female_p95}}
    - name: passive
      options:
        - {name: none}
        - {name: healthy, set: {human.passive_moments: riener_edrich, human.passive_scale: 1}}
        - {name: stiff, set: {human.passive_moments: riener_edrich, human.passive_scale: 2}}
    - name: model
      options:
        - {name: h}
        - {name: no_h, set: {model.passive_moments: none}}
  group_by: body
