# The paper's settings plus what helps, from the goal-map study
# (results/beyond/README.md):
# - tracking_mpc: the paper's QP asked to cancel the leg's motion away from
#   its target (velocity_gain 9 per s: 3 per step at 3 Hz). Near a straight
#   knee the leg is statically
#   unstable on 1000 N/m paddles, and the paper's MPC, which only ever adds
#   increments to x_eq, is a pure integrator: it cannot hold there. The
#   damping term adds the proportional action it lacks; following the
#   waypoints is not slowed.
# - a path planned around the platform when the straight line would touch it
#   (it never does from the paper's start pose with this body and scene, but
#   other bodies, starts and goals can need it);
# - goals the leg cannot reach (their pose puts it into the platform) are
#   reported and not run.
# Use as it is, with --set 'protocol.goal=[a,b]', or as a sweep's base.
controller:
  type: tracking_mpc
  tracking_mpc: {velocity_gain: 9}   # 1/s
protocol:
  path: planned
  skip_unreachable: true
