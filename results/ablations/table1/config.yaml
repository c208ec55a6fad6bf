# limbmpc resolved config: the base config with every default, then the sweep section.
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
  variations:
    - name: controller
      options:
        - {name: paper}
        - {name: no_force_cost, set: {controller.type: paper_mpc_no_force_cost}}
        - {name: no_friction_cone, set: {controller.type: paper_mpc_no_friction_cone}}
        - {name: no_normal_band, set: {controller.type: paper_mpc_no_normal_band}}
        - {name: no_step_limit, set: {controller.type: paper_mpc_no_step_limit}}
        - {name: kinematic, set: {controller.type: kinematic}}
        - {name: velocity, set: {controller.type: velocity_mpc, controller.velocity_mpc.velocity_gain: 9}}
        - {name: tracking, set: {controller.type: tracking_mpc, controller.tracking_mpc.velocity_gain: 9}}
    - name: setting
      options:
        - name: k500
          set: {"paddles[0].stiffness": 500, "paddles[0].damping": 424, "paddles[1].stiffness": 500, "paddles[1].damping": 424}
        - name: k1000
        - name: k2000
          set: {"paddles[0].stiffness": 2000, "paddles[0].damping": 849, "paddles[1].stiffness": 2000, "paddles[1].damping": 849}
        - {name: mass-15, set: {model.mass_scale: 0.85}}
        - {name: mass+15, set: {model.mass_scale: 1.15}}
        - {name: length-15, set: {model.length_scale: 0.85}}
        - {name: length+15, set: {model.length_scale: 1.15}}
        - {name: both-15, set: {model.mass_scale: 0.85, model.length_scale: 0.85}}
        - {name: both+15, set: {model.mass_scale: 1.15, model.length_scale: 1.15}}
  group_by: [controller, goal]
