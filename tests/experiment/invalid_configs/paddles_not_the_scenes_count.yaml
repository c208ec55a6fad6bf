# expect: :3:3: paddles: the right_leg's scene has 2 paddles; 3 were given
paddles:
  - {link: thigh, distance: 0.2}
  - {link: shank, distance: 0.198}
  - {link: shank, distance: 0.3}
