# expect: :3:11: paddles[0].link: names no link of leg.links ('calf')
paddles:
  - link: calf
    distance: 0.1
