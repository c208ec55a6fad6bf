# Table I on the arm: the paper's nine settings (configs/paper_table1.yaml:
# three stiffness/damping pairs with the nominal model, then medium stiffness
# with the controller's model mass, length, and both, at -15 % and +15 %) on
# two goals of the arm's goal map, a low and a high one. The paper's
# controller; scripts/arm.sh runs it into results/arm/table1/.
limb: right_arm
protocol:
  start: [0.15, 0.35]
sweep:
  goals:
    - {name: arm_goal_a, q: [0.5, 0.9]}
    - {name: arm_goal_b, q: [0.9, 1.3]}
  variations:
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
  group_by: goal
