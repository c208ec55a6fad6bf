# Ablations, part 1 (results/ablations/README.md): the paper's Table I
# study (Goals 1 and 2, the nine settings of configs/paper_table1.yaml) with
# every controller: the paper's MPC, its QP with one part removed at a time,
# the kinematic baseline, velocity_mpc and tracking_mpc (configs/beyond_paper.yaml).
# 8 controllers x 2 goals x 9 settings = 144 trials; one table row per
# controller and goal. Part 2, the 25 goals: ablations_goals.yaml.
# scripts/ablations.sh runs both into results/ablations/.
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
          set: {"paddles[0].stiffness": 500, "paddles[0].damping": 424,
                "paddles[1].stiffness": 500, "paddles[1].damping": 424}
        - name: k1000
        - name: k2000
          set: {"paddles[0].stiffness": 2000, "paddles[0].damping": 849,
                "paddles[1].stiffness": 2000, "paddles[1].damping": 849}
        - {name: mass-15, set: {model.mass_scale: 0.85}}
        - {name: mass+15, set: {model.mass_scale: 1.15}}
        - {name: length-15, set: {model.length_scale: 0.85}}
        - {name: length+15, set: {model.length_scale: 1.15}}
        - {name: both-15, set: {model.mass_scale: 0.85, model.length_scale: 0.85}}
        - {name: both+15, set: {model.mass_scale: 1.15, model.length_scale: 1.15}}
  group_by: [controller, goal]
