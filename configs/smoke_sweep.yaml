# Four short trials (two small goals x two stiffnesses), for CI and for
# trying the sweep driver: `limbmpc run configs/smoke_sweep.yaml --out runs/smoke`.
protocol:
  hold_time: 2.0           # s; the paper's 5 s would only lengthen the run
  settle_time: 1.0

sweep:
  goals:
    - {name: up, q: [0.30, 0.05]}
    - {name: bend, q: [0.28, -0.18]}
  variations:
    - name: stiffness
      options:
        - {name: k1000}
        - name: k2000
          set:
            "paddles[0].stiffness": 2000
            "paddles[0].damping": 849
            "paddles[1].stiffness": 2000
            "paddles[1].damping": 849
  group_by: stiffness
