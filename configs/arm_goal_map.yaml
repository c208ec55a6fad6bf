# The arm's goal map: 20 goals over the right arm's range, upper arm 0.3 to
# 1.1 rad from the platform in 0.2 rad steps, elbow flexed 0.1 to 1.0 rad in
# 0.3 rad steps (forearm = upper arm + elbow), from the arm's start (0.15,
# 0.35). Each goal runs three ways:
#   paper      the paper's controller and settings (configs/arm.yaml);
#   f_break1   the same with the normal-force band's floor (Eq. 13) at 1 N
#              instead of 5 N: at steep poses the arm's weight needs less
#              than 5 N on a paddle;
#   beyond     configs/beyond_paper.yaml's settings (tracking_mpc, a planned
#              path, unreachable goals skipped) with that 1 N floor.
# scripts/arm.sh runs it into results/arm/goal_map/ and explains each failure
# with the holding forces the arm's static balance needs at the goal.
limb: right_arm
protocol:
  start: [0.15, 0.35]
  skip_unreachable: true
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
  variations:
    - name: controller
      options:
        - {name: paper}
        - {name: f_break1, set: {controller.limits.f_break: 1}}
        - name: beyond
          set: {controller.type: tracking_mpc, controller.tracking_mpc.velocity_gain: 9, protocol.path: planned,
                controller.limits.f_break: 1}
  group_by: controller
