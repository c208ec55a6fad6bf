# expect: :4:45: paddles[1].damping: too stiff for the explicit integrator
paddles:
  - {link: thigh, distance: 0.2}
  - {link: shank, distance: 0.198, damping: 5000}
