# The arm's goal map (configs/arm_goal_map.yaml's 20 goals) with the 1 N
# force floor beyond_paper uses there. scripts/planning.sh runs it once per
# controller into results/planning/arm/<controller>/.
limb: right_arm
controller:
  limits: {f_break: 1}
protocol:
  start: [0.15, 0.35]
  path: planned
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
