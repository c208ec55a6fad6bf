# Table I's nine settings (configs/paper_table1.yaml) with the model error
# doubled: the controller's model mass, length and both at -30 % and +30 %
# (the three stiffness settings with the nominal model as there), on Goals 1
# and 2: 18 trials. scripts/planning.sh runs it once per controller
# (docs/planning.md) into results/planning/table1_30/<controller>/.
protocol:
  path: planned
  skip_unreachable: true
sweep:
  goals:
    - {name: goal1, q: [0.628, 0.385]}
    - {name: goal2, q: [0.471, -0.443]}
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
        - {name: mass0.7, set: {model.mass_scale: 0.7}}
        - {name: mass1.3, set: {model.mass_scale: 1.3}}
        - {name: length0.7, set: {model.length_scale: 0.7}}
        - {name: length1.3, set: {model.length_scale: 1.3}}
        - {name: both0.7, set: {model.mass_scale: 0.7, model.length_scale: 0.7}}
        - {name: both1.3, set: {model.mass_scale: 1.3, model.length_scale: 1.3}}
  group_by: setting
