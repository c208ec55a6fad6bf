# Paper Table I: nine trials for each of Goal 1 and Goal 2.
#
# The paper varies stiffness/damping over three settings and the modelled
# leg's mass and length by +-15 %, but does not spell out its nine trials.
# Our reading: the three settings (500/424, 1000/600, 2000/849 N/m, N s/m)
# with the nominal model, then with medium stiffness the controller's model
# mass at -15 % and +15 %, its length at -15 % and +15 %, and both together at
# -15 % and +15 % (3 + 6 = 9).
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
        - {name: mass-15, set: {model.mass_scale: 0.85}}
        - {name: mass+15, set: {model.mass_scale: 1.15}}
        - {name: length-15, set: {model.length_scale: 0.85}}
        - {name: length+15, set: {model.length_scale: 1.15}}
        - {name: both-15, set: {model.mass_scale: 0.85, model.length_scale: 0.85}}
        - {name: both+15, set: {model.mass_scale: 1.15, model.length_scale: 1.15}}
  group_by: goal
