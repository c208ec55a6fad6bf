# expect: :5:55: leg.links[1].length: must be > 0 (got 0)
leg:
  links:
    - {name: thigh, length: 0.42672, mass: 12.3, radius: 0.06}
    - {name: shank, mass: 4.95, radius: 0.05, length: 0}
