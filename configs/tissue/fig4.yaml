# The soft-tissue study's Fig. 4 (scripts/tissue.sh, results/tissue/README.md):
# the 25 goals of configs/paper_fig4.yaml (keep the two the same) with the
# nominal controller, on the rigid limb and on relaxed and tensed tissue, the
# controller's model blind to the tissue or knowing it (model.tissue; not
# run without tissue, where it changes nothing): 25 x 5 = 125 trials.
# scripts/tissue.sh runs this as it is (the paper's controller) and with
# --with configs/beyond_paper.yaml (whose skip_unreachable reports the goals
# that put the leg into the platform and does not run them).
sweep:
  goals:
    - [0.157, -0.6]
    - [0.157, -0.44]
    - [0.157, -0.28]
    - [0.157, -0.12]
    - [0.157, 0.05]
    - [0.314, -0.6]
    - [0.314, -0.4]
    - [0.314, -0.2]
    - [0.314, 0.0]
    - [0.314, 0.2]
    - [0.471, -0.6]
    - {name: goal2, q: [0.471, -0.443]}
    - [0.471, -0.2]
    - [0.471, 0.1]
    - [0.471, 0.35]
    - [0.628, -0.6]
    - [0.628, -0.3]
    - [0.628, 0.0]
    - {name: goal1, q: [0.628, 0.385]}
    - [0.628, 0.55]
    - [0.785, -0.6]
    - [0.785, -0.3]
    - [0.785, 0.0]
    - [0.785, 0.35]
    - [0.785, 0.7]
  variations:
    - name: tissue
      options:
        - {name: none}
        - {name: relaxed, set: {human.tissue: relaxed}}
        - {name: relaxed_model, set: {human.tissue: relaxed, model.tissue: true}}
        - {name: tensed, set: {human.tissue: tensed}}
        - {name: tensed_model, set: {human.tissue: tensed, model.tissue: true}}
  group_by: tissue
