# expect: :3:29: paddles[0].distance: must be >= 0 (got -0.1)
paddles:
  - {link: thigh, distance: -0.1}
