# A dense goal map: 134 goals between the platform and the knee's
# hyperextension line (thigh 0.1 to 1.0 rad in 0.1 rad steps, shank from
# -0.8 rad in 0.1 rad steps up to 0.01 rad short of the thigh; the start pose
# (0.2, -0.1), no movement, is left out), each run with
# the paper's controller and with beyond_paper's (configs/beyond_paper.yaml).
# Goals the leg cannot reach are reported (reachable: false) and not run, for
# both. scripts/goal_map.sh runs it into results/beyond/ and plots both maps.
protocol:
  skip_unreachable: true
sweep:
  goal_grid:
    thigh: [0.1, 0.2, 0.3, 0.4, 0.5, 0.6, 0.7, 0.8, 0.9, 1.0]
    shank: [-0.8, -0.7, -0.6, -0.5, -0.4, -0.3, -0.2, -0.1, 0.0, 0.1, 0.2, 0.3, 0.4, 0.5, 0.6, 0.7, 0.8, 0.9]
    max_knee: -0.01
  variations:
    - name: controller
      options:
        - {name: paper}
        - name: beyond
          set: {controller.type: tracking_mpc, controller.tracking_mpc.velocity_gain: 9, protocol.path: planned}
  group_by: controller
