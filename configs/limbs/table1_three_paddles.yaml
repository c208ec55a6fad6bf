# Table I's nine settings (configs/paper_table1.yaml) on the leg with three paddles
# (thigh, shank, heel): the stiffness settings change all three paddles.
limb: right_leg_heel
sweep:
  goals:
    - {name: goal1, q: [0.628, 0.385]}
    - {name: goal2, q: [0.471, -0.443]}
  variations:
    - name: setting
      options:
        - name: k500
          set: {"paddles[0].stiffness": 500, "paddles[0].damping": 424, "paddles[1].stiffness": 500, "paddles[1].damping": 424, "paddles[2].stiffness": 500, "paddles[2].damping": 424}
        - name: k1000
        - name: k2000
          set: {"paddles[0].stiffness": 2000, "paddles[0].damping": 849, "paddles[1].stiffness": 2000, "paddles[1].damping": 849, "paddles[2].stiffness": 2000, "paddles[2].damping": 849}
        - {name: mass-15, set: {model.mass_scale: 0.85}}
        - {name: mass+15, set: {model.mass_scale: 1.15}}
        - {name: length-15, set: {model.length_scale: 0.85}}
        - {name: length+15, set: {model.length_scale: 1.15}}
        - {name: both-15, set: {model.mass_scale: 0.85, model.length_scale: 0.85}}
        - {name: both+15, set: {model.mass_scale: 1.15, model.length_scale: 1.15}}
  group_by: goal
