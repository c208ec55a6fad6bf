# expect: :3:9: protocol.goal: is within q_thresh_goal (0.01 rad) of the start pose: no movement to judge (its allowed time T would be 0)
protocol:
  goal: [0.205, -0.1]
