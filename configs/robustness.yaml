# Robustness to imperfect sensing (docs/sensing.md): the paper's controller
# and tracking_mpc on Goals 1 and 2 with one sensing defect at a time:
# Gaussian noise on the joint angles (sigma 0.005, 0.01, 0.02 rad), on each
# paddle force component (sigma 1, 2, 5 N), or a latency (50, 100, 200 ms),
# against exact sensing.
# A seed is a variation only where there is noise: each noisy condition runs
# four seeds (<condition>_seed<k>), exact sensing and latency alone one trial
# each (a seed changes nothing there; an earlier version ran those four
# times over, the same trial again).
# 2 controllers x (1 + 3 + 6 x 4) sensing options x 2 goals = 112 trials.
# No group table (group_by: none): scripts/robustness.sh's report
# (scripts/study_reports.py) counts and averages per controller, condition
# and goal over the seeds, from summary.csv, and plots it.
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
        - {name: force1_seed1, set: {sensing.force_noise: 1, sensing.seed: 1}}
        - {name: force1_seed2, set: {sensing.force_noise: 1, sensing.seed: 2}}
        - {name: force1_seed3, set: {sensing.force_noise: 1, sensing.seed: 3}}
        - {name: force1_seed4, set: {sensing.force_noise: 1, sensing.seed: 4}}
        - {name: force2_seed1, set: {sensing.force_noise: 2, sensing.seed: 1}}
        - {name: force2_seed2, set: {sensing.force_noise: 2, sensing.seed: 2}}
        - {name: force2_seed3, set: {sensing.force_noise: 2, sensing.seed: 3}}
        - {name: force2_seed4, set: {sensing.force_noise: 2, sensing.seed: 4}}
        - {name: force5_seed1, set: {sensing.force_noise: 5, sensing.seed: 1}}
        - {name: force5_seed2, set: {sensing.force_noise: 5, sensing.seed: 2}}
        - {name: force5_seed3, set: {sensing.force_noise: 5, sensing.seed: 3}}
        - {name: force5_seed4, set: {sensing.force_noise: 5, sensing.seed: 4}}
        - {name: latency0.05, set: {sensing.latency: 0.05}}
        - {name: latency0.1, set: {sensing.latency: 0.1}}
        - {name: latency0.2, set: {sensing.latency: 0.2}}
  group_by: none
