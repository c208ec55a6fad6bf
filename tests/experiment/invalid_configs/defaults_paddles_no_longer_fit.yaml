# expect: paddles: paddle on 'shank' does not fit leg.links; set paddles too
leg:
  links:
    - {name: thigh, length: 0.4, mass: 12, radius: 0.06}
    - {name: calf, length: 0.4, mass: 5, radius: 0.05}
