# Passive joint moments the controller does not expect: the person's hip,
# knee and ankle resist with Riener & Edrich's passive moments scaled 0 to 3,
# while the controller's model has them at scale 1, on Goals 1 and 2: 8
# trials. scripts/planning.sh runs it once per controller into
# results/planning/passive/<controller>/.
human:
  passive_moments: riener_edrich
model:
  passive_moments: riener_edrich
  passive_scale: 1
protocol:
  path: planned
  skip_unreachable: true
sweep:
  goals:
    - {name: goal1, q: [0.628, 0.385]}
    - {name: goal2, q: [0.471, -0.443]}
  variations:
    - name: passive
      options:
        - {name: passive0, set: {human.passive_scale: 0}}
        - {name: passive1, set: {human.passive_scale: 1}}
        - {name: passive2, set: {human.passive_scale: 2}}
        - {name: passive3, set: {human.passive_scale: 3}}
  group_by: passive
