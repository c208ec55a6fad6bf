# expect: :3:45: paddles[0].stiffness: too stiff for the explicit integrator
paddles:
  - {link: thigh, distance: 0.2, stiffness: 1e9}
  - {link: shank, distance: 0.198}
