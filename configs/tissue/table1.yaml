# The soft-tissue study's Table I (scripts/tissue.sh, results/tissue/README.md):
# the nine settings of configs/paper_table1.yaml on Goals 1 and 2, each on
# the rigid limb (tissue none, the paper's) and on relaxed and tensed tissue
# under the paddles (human.tissue, docs/tissue-and-sensing.md), with the
# controller's model blind to the tissue (the paddle's own K) or knowing it
# (model.tissue: K is the paddle in series with the tissue). With no tissue
# model.tissue changes nothing (and is refused), so that option is not run:
# 2 goals x 9 settings x 5 tissue options = 90 trials. The settings are
# configs/paper_table1.yaml's (keep the two the same). scripts/tissue.sh runs
# this as it is (the paper's controller) and with --with
# configs/beyond_paper.yaml.
sweep:
  goals:
    - {name: goal1, q: [0.628, 0.385]}
    - {name: goal2, q: [0.471, -0.443]}
  variations:
    - name: tissue
      options:
        - {name: none}
        - {name: relaxed, set: {human.tissue: relaxed}}
        - {name: relaxed_model, set: {human.tissue: relaxed, model.tissue: true}}
        - {name: tensed, set: {human.tissue: tensed}}
        - {name: tensed_model, set: {human.tissue: tensed, model.tissue: true}}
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
  group_by: [tissue, goal]
