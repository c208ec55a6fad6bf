# The Kalman angle filter's process noise at angle noise sigma 0.01 rad
# (scripts/robustness_filter.sh, results/robustness_filter/README.md, "The
# Kalman filter's process noise"): the paper's controller and tracking_mpc on
# Goals 1 and 2, four seeds, sensing.angle_filter kalman with
# sensing.kalman_process_noise from 0.005 (the default before 763b64b; now
# 0.05) up to 0.1 rad/sqrt(s).
# A larger process noise trusts the controller's predicted motion less (a
# larger gain): less lag behind a model that is wrong, more noise let through.
# 2 controllers x 5 process noises x 4 seeds x 2 goals = 80 trials.
sensing: {angle_filter: kalman, angle_noise: 0.01}
sweep:
  goals:
    - {name: goal1, q: [0.628, 0.385]}
    - {name: goal2, q: [0.471, -0.443]}
  variations:
    - name: controller
      options:
        - {name: paper}
        - {name: tracking, set: {controller.type: tracking_mpc, controller.tracking_mpc.velocity_gain: 9}}
    - name: process_noise
      options:
        - {name: w0.005, set: {sensing.kalman_process_noise: 0.005}}
        - {name: w0.01, set: {sensing.kalman_process_noise: 0.01}}
        - {name: w0.02, set: {sensing.kalman_process_noise: 0.02}}
        - {name: w0.05, set: {sensing.kalman_process_noise: 0.05}}
        - {name: w0.1, set: {sensing.kalman_process_noise: 0.1}}
    - name: seed
      options:
        - {name: seed1, set: {sensing.seed: 1}}
        - {name: seed2, set: {sensing.seed: 2}}
        - {name: seed3, set: {sensing.seed: 3}}
        - {name: seed4, set: {sensing.seed: 4}}
  group_by: none
