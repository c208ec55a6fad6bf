# expect: :6:49: paddles[2].pitch_stiffness: must be in [0, 1000]
limb: right_leg_heel
paddles:
  - {link: thigh, distance: 0.2}
  - {link: shank, distance: 0.198}
  - {link: shank, label: heel, pitch_stiffness: 5000, distance: 0.473, radius: 0.074}
