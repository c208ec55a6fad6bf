# expect: :3:45: paddles[0].stiffness: must be > 0 (got -1000)
paddles:
  - {link: thigh, distance: 0.2, stiffness: -1000}
