# The dense goal map (the grid of configs/goal_map_dense.yaml: 134 goals
# between the platform and the knee's hyperextension line) for the planning
# study: one controller per run, set by scripts/planning.sh, into
# results/planning/dense/<controller>/. The path is planned around the
# platform, as beyond_paper's; goals the leg cannot reach are reported and
# not run.
protocol:
  path: planned
  skip_unreachable: true
sweep:
  goal_grid:
    thigh: [0.1, 0.2, 0.3, 0.4, 0.5, 0.6, 0.7, 0.8, 0.9, 1.0]
    shank: [-0.8, -0.7, -0.6, -0.5, -0.4, -0.3, -0.2, -0.1, 0.0, 0.1, 0.2, 0.3, 0.4, 0.5, 0.6, 0.7, 0.8, 0.9]
    max_knee: -0.01
