# expect: leg.links[0].length: is required
leg:
  links:
    - {name: thigh, mass: 12.3, radius: 0.06}
