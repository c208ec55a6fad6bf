# expect: :5:15: paddles[1].distance: lies beyond the end of link 'shank'
paddles:
  - {link: thigh, distance: 0.2}
  - link: shank
    distance: 0.5
