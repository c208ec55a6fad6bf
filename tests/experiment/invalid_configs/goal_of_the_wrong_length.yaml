# expect: :3:9: protocol.goal: expected 2 numbers
protocol:
  goal: [0.6, 0.4, 0.1]
