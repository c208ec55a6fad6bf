# The dense goal map's straight-knee edge (configs/goal_map_dense.yaml is 134
# goals; this is the subset where the leg is statically unstable on its
# paddles and controllers fail): every grid goal with the knee 0.1 or 0.2 rad
# short of straight (shank = thigh - 0.1 and thigh - 0.2, thigh 0.3 to 1.0),
# plus (0.785, 0.7), which beyond_paper does not hold. 17 goals.
# scripts/planning.sh runs it once per controller into
# results/planning/edge/<controller>/.
protocol:
  path: planned
  skip_unreachable: true
sweep:
  goals:
    - {name: t0.3_s0.2, q: [0.3, 0.2]}
    - {name: t0.3_s0.1, q: [0.3, 0.1]}
    - {name: t0.4_s0.3, q: [0.4, 0.3]}
    - {name: t0.4_s0.2, q: [0.4, 0.2]}
    - {name: t0.5_s0.4, q: [0.5, 0.4]}
    - {name: t0.5_s0.3, q: [0.5, 0.3]}
    - {name: t0.6_s0.5, q: [0.6, 0.5]}
    - {name: t0.6_s0.4, q: [0.6, 0.4]}
    - {name: t0.7_s0.6, q: [0.7, 0.6]}
    - {name: t0.7_s0.5, q: [0.7, 0.5]}
    - {name: t0.785_s0.7, q: [0.785, 0.7]}
    - {name: t0.8_s0.7, q: [0.8, 0.7]}
    - {name: t0.8_s0.6, q: [0.8, 0.6]}
    - {name: t0.9_s0.8, q: [0.9, 0.8]}
    - {name: t0.9_s0.7, q: [0.9, 0.7]}
    - {name: t1.0_s0.9, q: [1.0, 0.9]}
    - {name: t1.0_s0.8, q: [1.0, 0.8]}
