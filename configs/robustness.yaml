# Robustness to imperfect sensing (README "Imperfect sensing"): the paper's
# controller and tracking_mpc on Goals 1 and 2 with one sensing defect at a
# time: Gaussian noise on the joint angles (sigma 0.005, 0.01, 0.02 rad), on
# each paddle force component (sigma 1, 2, 5 N), or a latency (50, 100,
# 200 ms), against exact sensing; four noise seeds each.
# 2 controllers x 10 conditions x 4 seeds x 2 goals = 160 trials; one table
# row per controller and condition (over both goals and the seeds).
# scripts/robustness.sh runs it into results/robustness/ and plots it.
sweep:
  goals:
    - {name: goal1, q: [0.628, 0.385]}
    - {name: goal2, q: [0.471, -0.443]}
  variations:
    - name: controller
      options:
        - {name: paper}
        - {name: tracking, set: {controller.type: tracking_mpc, controller.tracking_mpc.velocity_gain: 9}}
    - name: sensing
      options:
        - {name: exact}
        - {name: angle0.005, set: {sensing.angle_noise: 0.005}}
        - {name: angle0.01, set: {sensing.angle_noise: 0.01}}
        - {name: angle0.02, set: {sensing.angle_noise: 0.02}}
        - {name: force1, set: {sensing.force_noise: 1}}
        - {name: force2, set: {sensing.force_noise: 2}}
        - {name: force5, set: {sensing.force_noise: 5}}
        - {name: latency0.05, set: {sensing.latency: 0.05}}
        - {name: latency0.1, set: {sensing.latency: 0.1}}
        - {name: latency0.2, set: {sensing.latency: 0.2}}
    - name: seed
      options:
        - {name: seed1, set: {sensing.seed: 1}}
        - {name: seed2, set: {sensing.seed: 2}}
        - {name: seed3, set: {sensing.seed: 3}}
        - {name: seed4, set: {sensing.seed: 4}}
  group_by: [controller, sensing]
