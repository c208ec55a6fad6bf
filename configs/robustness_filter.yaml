# The angle filter against angle noise (scripts/robustness_filter.sh,
# results/robustness_filter/README.md): configs/robustness.yaml's angle-noise
# conditions (sigma 0.005, 0.01, 0.02 rad, four seeds each), exact sensing and
# the longest latency (0.2 s), for the paper's controller and tracking_mpc
# (beyond_paper's controller) on Goals 1 and 2, with sensing.angle_filter
# lowpass and kalman at their default settings (docs/tissue-and-sensing.md).
# The protocol decides on what the filter gives (the sensed protocol), success
# and every metric are judged on the true state. Without a filter these
# conditions are results/robustness (configs/robustness.yaml), not rerun here.
# A seed is a variation only where there is noise.
# 2 filters x 2 controllers x (1 + 12 + 1) sensing options x 2 goals = 112 trials.
sweep:
  goals:
    - {name: goal1, q: [0.628, 0.385]}
    - {name: goal2, q: [0.471, -0.443]}
  variations:
    - name: filter
      options:
        - {name: lowpass, set: {sensing.angle_filter: lowpass}}
        - {name: kalman, set: {sensing.angle_filter: kalman}}
    - name: controller
      options:
        - {name: paper}
        - {name: tracking, set: {controller.type: tracking_mpc, controller.tracking_mpc.velocity_gain: 9}}
    - name: sensing
      options:
        - {name: exact}
        - {name: angle0.005_seed1, set: {sensing.angle_noise: 0.005, sensing.seed: 1}}
        - {name: angle0.005_seed2, set: {sensing.angle_noise: 0.005, sensing.seed: 2}}
        - {name: angle0.005_seed3, set: {sensing.angle_noise: 0.005, sensing.seed: 3}}
        - {name: angle0.005_seed4, set: {sensing.angle_noise: 0.005, sensing.seed: 4}}
        - {name: angle0.01_seed1, set: {sensing.angle_noise: 0.01, sensing.seed: 1}}
        - {name: angle0.01_seed2, set: {sensing.angle_noise: 0.01, sensing.seed: 2}}
        - {name: angle0.01_seed3, set: {sensing.angle_noise: 0.01, sensing.seed: 3}}
        - {name: angle0.01_seed4, set: {sensing.angle_noise: 0.01, sensing.seed: 4}}
        - {name: angle0.02_seed1, set: {sensing.angle_noise: 0.02, sensing.seed: 1}}
        - {name: angle0.02_seed2, set: {sensing.angle_noise: 0.02, sensing.seed: 2}}
        - {name: angle0.02_seed3, set: {sensing.angle_noise: 0.02, sensing.seed: 3}}
        - {name: angle0.02_seed4, set: {sensing.angle_noise: 0.02, sensing.seed: 4}}
        - {name: latency0.2, set: {sensing.latency: 0.2}}
  group_by: none
