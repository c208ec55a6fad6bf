# expect: :4:72: leg.links[0].com_fraction: must be in [0, 1] (got 1.2)
leg:
  links:
    - {name: thigh, length: 0.4, mass: 12, radius: 0.06, com_fraction: 1.2}
paddles:
  - {link: thigh, distance: 0.2}
