# Ablations, part 2 (results/ablations/README.md): the 25 goals of
# configs/paper_fig4.yaml with every controller of ablations.yaml. Goals the
# leg cannot reach (6 of 25: the goal pose puts it into the platform) are
# reported and not run. 8 x 25 = 200 trials; one table row per controller.
protocol:
  skip_unreachable: true
sweep:
  goals:
    - [0.157, -0.6]
    - [0.157, -0.44]
    - [0.157, -0.28]
    - [0.157, -0.12]
    - [0.157, 0.05]
    - [0.314, -0.6]
    - [0.314, -0.4]
    - [0.314, -0.2]
    - [0.314, 0.0]
    - [0.314, 0.2]
    - [0.471, -0.6]
    - {name: goal2, q: [0.471, -0.443]}
    - [0.471, -0.2]
    - [0.471, 0.1]
    - [0.471, 0.35]
    - [0.628, -0.6]
    - [0.628, -0.3]
    - [0.628, 0.0]
    - {name: goal1, q: [0.628, 0.385]}
    - [0.628, 0.55]
    - [0.785, -0.6]
    - [0.785, -0.3]
    - [0.785, 0.0]
    - [0.785, 0.35]
    - [0.785, 0.7]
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
  group_by: controller
